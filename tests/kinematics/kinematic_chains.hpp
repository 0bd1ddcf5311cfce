#pragma once
// Kinematic chains for the evaluation tests: a chain mixing every elementary joint and the
// built-in scenes with spatial, rolling and Euler joints, random coordinates, setting q by hand.

#include <random>
#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz::test_chains {

inline Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

// A chain mixing every elementary joint: revolute, prismatic on a turning parent (Coriolis),
// a spherical joint about an oblique placement and a revolute about a general axis.
inline const char* kMixedChain = R"(
name: mixed
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: qa, motion: "0.3*t"}
  - name: S
    parent: A
    position: [0.4, 0.1, 0.2]
    rotation: {axis: [1, 1, 0], angle: 30 deg}
    joint: {type: prismatic, axis: x, coordinate: qs, motion: "0.5*t"}
  - name: C
    parent: S
    position: [0.2, 0, 0.3]
    joint: {type: spherical, sequence: zyx, coordinates: [c1, c2, c3]}
  - name: D
    parent: C
    position: [0, 0.5, 0]
    joint: {type: revolute, axis: [1, 2, 3], coordinate: qd}
  - name: E
    parent: D
    position: [0.3, -0.2, 0.1]
    joint: {type: prismatic, axis: [0, 1, 1], coordinate: qe}
)";

inline Eigen::VectorXd randomVector(std::mt19937& rng, Eigen::Index n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

inline void setQ(Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                 const Eigen::VectorXd& qdd) {
  for (std::size_t i = 0; i < data.q.size(); ++i)
    data.q[i] = {q(Eigen::Index(i)), qd(Eigen::Index(i)), qdd(Eigen::Index(i))};
}

inline std::vector<Scene> jacobianScenes() {
  std::vector<Scene> out;
  out.push_back(parseScene(kMixedChain, "mixed.yaml"));
  for (const char* name : {"spatial_arm", "quadrotor", "two_link", "rolling_wheel", "euler_zxz"})
    out.push_back(load(name));
  return out;
}

}  // namespace kinviz::test_chains
