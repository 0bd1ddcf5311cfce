// The bodies of a scene view (SceneView::addBodies): one mesh per body of the scene, posed by
// its frame and styled, and a pin at each revolute joint of a planar mechanism.

#include "render/view/scene_view.hpp"

#include "render/view/element_style.hpp"
#include "render/view/ghost_contrast.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

void SceneView::addBodies(DrawList& list, const Data& data, float alpha) const {
  const Model& m = scene_.model;
  const bool planar = scene_.show.planar;
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const BodySpec& b = scene_.bodies[i];
    const NodeState s = frameState(m, data, b.frame);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = s.R_IN * b.R;
    pose.translation() = s.I_r_ON + s.R_IN * b.offset;
    Mesh mesh;
    mesh.color = {b.color[0], b.color[1], b.color[2], b.color[3] * alpha};
    styleMesh(mesh, styleOf(scene_.styles.bodies, int(i)), scene_.styles.ghost);
    if (b.shape == BodyShape::Link) {
      const Eigen::Vector3d from = pose * b.from, to = pose * b.to;
      const Eigen::Vector3d d = to - from;
      const double len = d.norm();
      if (len < 1e-12) continue;
      Eigen::Isometry3d lp = Eigen::Isometry3d::Identity();
      lp.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / len).toRotationMatrix();
      lp.translation() = 0.5 * (from + to);
      mesh.shape = Shape::Capsule;
      mesh.size = Eigen::Vector3f(float(b.width / 2), float(b.width / 2), float(len));
      pose = lp;
    } else if (b.shape == BodyShape::Mesh) {
      if (!b.mesh) continue;
      mesh.shape = Shape::Triangles;
      mesh.triangles = b.mesh;
    } else if (b.shape == BodyShape::Box) {
      mesh.shape = Shape::Box;
      mesh.size = b.size.cast<float>();
    } else {
      mesh.shape = b.shape == BodyShape::Cylinder  ? Shape::Cylinder
                   : b.shape == BodyShape::Sphere  ? Shape::Sphere
                   : b.shape == BodyShape::Capsule ? Shape::Capsule
                                                   : Shape::Cone;
      mesh.size = b.size.cast<float>();
    }
    // Planar figures: later bodies lie a little above earlier ones (no z-fighting).
    if (planar) pose.translation().z() += 1e-3 * motion_.characteristic * double(i);
    mesh.pose = pose.cast<float>();
    mesh.color.a = ghostMeshOpacity(list, mesh);  // as legible a ghost on every theme
    list.meshes.push_back(mesh);
  }
  // Revolute joints of planar mechanisms get a pin.
  if (planar && alpha >= 1.0f) {
    const Palette& pal = palette(options_.theme);
    for (std::size_t f = 1; f < m.frames.size(); ++f) {
      if (m.frames[f].joint_type != JointType::Revolute) continue;
      Marker pin;
      pin.position = f3(frameState(m, data, int(f)).I_r_ON);
      pin.position.z() += float(0.02 * motion_.characteristic);
      pin.color = pal.pin;
      pin.shape = MarkerShape::Circle;
      pin.size_px = 11.0f;
      list.markers.push_back(pin);
    }
  }
}

}  // namespace kinviz::render
