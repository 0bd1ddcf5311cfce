#pragma once
// What the pictures of a scene show (`show:` in the scene file): triads, points, vectors, the
// kinematic and dynamic layers, grid and arrow scales.

#include <utility>
#include <vector>

namespace kinviz {

/// v_Q = v_P + omega x r_PQ drawn as a vector sum at Q.
struct VelocitySum {
  int point = -1;  ///< Q
  int base = -1;   ///< P
  int frame = 0;   ///< the body both are fixed to (its omega)
};

/// What the dynamics layer draws (render/view/dynamics_view.hpp).
struct DynamicsDisplay {
  std::vector<int> torques;         ///< coordinates: joint torques (revolute) or forces (prismatic)
  std::vector<int> gravity_forces;  ///< frames: m_i g at their centre of mass
  bool centre_of_mass = false;      ///< the whole mechanism's centre of mass
  double torque_scale = 0.1;        ///< radians of arc per N m (revolute), world units per N
  double force_scale = 0.02;        ///< world units per N (gravity forces, reactions)
  /// Loop reactions at the closing joints: on both ends' bodies, or only on these frames.
  bool constraint_reactions = false;
  std::vector<int> reaction_frames;  ///< empty: both ends of every loop
};

/// Which quantities the pictures draw.
struct DisplaySpec {
  std::vector<int> frames;  ///< triads (frame indices)
  double frame_size = 0.3;  ///< triad axis length (world units)
  bool labels = true;
  bool vectors = true;  ///< the scene's declared vectors
  std::vector<int> points;
  std::vector<int> velocity;          ///< points
  std::vector<int> acceleration;      ///< points
  std::vector<int> angular_velocity;  ///< frames
  std::vector<VelocitySum> velocity_sums;
  std::vector<int> traces;                     ///< points
  std::vector<int> icr;                        ///< frames (relative to I)
  std::vector<std::pair<int, int>> centrodes;  ///< (frame, relative_to)
  std::vector<int> instant_centres;  ///< frames of one planar mechanism (all pairs; 0 = ground)
  std::vector<int> screw_axes;       ///< frames
  bool grid = true;
  double velocity_scale = 0.25;          ///< world units per m/s
  double acceleration_scale = 0.08;      ///< world units per m/s^2
  double angular_velocity_scale = 0.25;  ///< world units per rad/s
  bool scale_in_pixels = false;          ///< the scales are pixels (not world units) per unit
  bool planar = true;  ///< the mechanism moves in the xy plane (orthographic front view)
  DynamicsDisplay dynamics;
};

}  // namespace kinviz
