#include "kinematics/dynamics_data.hpp"

namespace kinviz {

DynamicsData::DynamicsData(const Model& model)
    : X(model.nodes.size()),
      v(model.nodes.size()),
      a(model.nodes.size()),
      f(model.nodes.size()),
      composite(model.nodes.size()),
      c(model.nodes.size()),
      articulated(model.nodes.size()),
      bias(model.nodes.size()),
      U(model.nodes.size()),
      D(model.nodes.size(), 0.0),
      u(model.nodes.size(), 0.0),
      tau(Eigen::VectorXd::Zero(Eigen::Index(model.coordinates.size()))),
      M(Eigen::MatrixXd::Zero(Eigen::Index(model.coordinates.size()),
                              Eigen::Index(model.coordinates.size()))),
      qdd(Eigen::VectorXd::Zero(Eigen::Index(model.coordinates.size()))) {}

}  // namespace kinviz
