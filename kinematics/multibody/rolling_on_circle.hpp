#pragma once
// A wheel of radius r rolling without slipping on a fixed circle of radius R, outside it (the
// rim points trace epicycloids) or inside it (hypocycloids; r = R/2 traces straight lines,
// Cardano). The fixed circle's centre O is the joint's placement; the wheel's centre C turns
// about O's z axis at the distance R + r (outside) or R - r (inside), and starts on O's +x axis.
//
// The joint coordinate phi is the wheel's rotation angle about +z, relative to the placement.
// Rolling without slipping (the contact point has zero velocity, so it is the ICR) fixes the
// angle psi of the centre around O:
//   outside: (R + r) psi' = r phi'    psi = r / (R + r) phi   (phi' > 0: C goes anticlockwise)
//   inside:  (R - r) psi' = -r phi'   psi = -r / (R - r) phi  (phi' > 0: C goes clockwise)
// The model carries it as two revolute nodes: the carrier O -> C turning by psi, and the wheel
// on the carrier turning by phi - psi. Both are linear in phi, so positions, velocities and
// accelerations are exact (forward kinematics of jets).

#include <optional>
#include <string>

namespace kinviz {

/// Which side of the fixed circle the wheel rolls on.
enum class RollingSide { Outside, Inside };

/// Wheel of radius r on a fixed circle of radius R; valid when r > 0, R > 0 and, inside, r < R.
struct RollingOnCircle {
  double circle_radius = 1.0;  ///< R
  double radius = 0.5;         ///< r
  RollingSide side = RollingSide::Outside;

  /// |OC|: R + r outside, R - r inside.
  double centreDistance() const;
  /// psi / phi, the carrier's angle per wheel angle: r / (R + r) outside, -r / (R - r) inside.
  double carrierScale() const;
  /// (phi - psi) / phi, the wheel's angle on its carrier: R / (R + r) outside, R / (R - r)
  /// inside.
  double spinScale() const;
  /// Why this geometry cannot roll ("radius ... must be smaller than ..."), or nothing.
  std::optional<std::string> problem() const;
};

/// "outside" or "inside".
const char* rollingSideName(RollingSide side);

}  // namespace kinviz
