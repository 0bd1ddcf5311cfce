#include "kinematics/dynamics/dynamics_data.hpp"

namespace kinviz {

namespace {

bool moves(const Node& n) {
  return n.coordinate >= 0 && n.joint != AxisJoint::Fixed;
}

// Pose (R, r) of a frame in another one.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  Pose then(const Eigen::Matrix3d& R2, const Eigen::Vector3d& r2) const {
    return {R * R2, r + R * r2};
  }
};

std::vector<Node> weldFixedNodes(const Model& model, std::vector<int>& body_node) {
  std::vector<Node> bodies;
  // Per node: the body it is welded to (-1: the ground) and its pose in that body's frame.
  std::vector<int> anchor(model.nodes.size(), -1);
  std::vector<Pose> pose(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    const int parent_anchor = n.parent >= 0 ? anchor[n.parent] : -1;
    const Pose parent_pose = n.parent >= 0 ? pose[n.parent] : Pose{};
    // Fixed nodes keep any joint at q = 0, which is the bare placement.
    const Pose placed = parent_pose.then(n.R_placement, n.r_placement);
    if (moves(n)) {
      Node body = n;
      body.parent = parent_anchor;
      body.R_placement = placed.R;
      body.r_placement = placed.r;
      bodies.push_back(body);
      body_node.push_back(int(i));
      anchor[i] = int(bodies.size()) - 1;
    } else {
      anchor[i] = parent_anchor;
      pose[i] = placed;
      if (parent_anchor >= 0 && n.inertia.mass() > 0.0)
        bodies[parent_anchor].inertia += n.inertia.expressedIn(placed.R, placed.r);
    }
  }
  return bodies;
}

}  // namespace

DynamicsData::DynamicsData(const Model& model) {
  bodies = weldFixedNodes(model, body_node);
  const std::size_t n = bodies.size();
  for (const Node& b : bodies) {
    inertia.push_back(OriginInertia::of(b.inertia));
    rigid_articulated.push_back(ArticulatedInertia::fromRigid(b.inertia));
  }
  X.resize(n);
  v.resize(n);
  a.resize(n);
  f.resize(n);
  composite.resize(n);
  c.resize(n);
  articulated.resize(n);
  bias.resize(n);
  U.resize(n);
  D.assign(n, 0.0);
  u.assign(n, 0.0);
  const auto dof = Eigen::Index(model.coordinates.size());
  tau = Eigen::VectorXd::Zero(dof);
  M = Eigen::MatrixXd::Zero(dof, dof);
  qdd = Eigen::VectorXd::Zero(dof);
}

}  // namespace kinviz
