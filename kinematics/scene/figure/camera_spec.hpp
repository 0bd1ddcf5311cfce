#pragma once
// How a scene's pictures are looked at (`camera:` in the scene file); anything unset is chosen
// by the framing (render/framing/).

#include <Eigen/Core>
#include <optional>

namespace kinviz {

/// Camera hints; anything unset is chosen by auto-framing.
struct CameraSpec {
  std::optional<bool> orthographic;
  std::optional<Eigen::Vector3d> eye;
  std::optional<Eigen::Vector3d> target;
  std::optional<Eigen::Vector3d> up;
  std::optional<double> half_height;
  double fovy_deg = 35.0;
  double azimuth_deg = -60.0;   ///< orbit: around I's z axis, from +x
  double elevation_deg = 25.0;  ///< orbit: above the xy plane
  double margin = 0.04;         ///< auto-framing: free band on every side, fraction of min(W, H)
  /// A still figure is framed on this frame's part only (render/framing/framing_focus.hpp).
  std::optional<int> focus;
  /// `fit: mechanism`: the fit leaves out the arrows (velocities, accelerations, angular
  /// velocities, forces and torques) and their labels, so arrow scales change no framing.
  bool fit_arrows = true;
};

}  // namespace kinviz
