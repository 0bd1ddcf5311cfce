#pragma once
// Kennedy's construction of the instant centres of a planar linkage, as a course teaches it:
// the primary centres from the joints (a pin is the centre of its two links, a slider's centre
// is at infinity perpendicular to the slide, a rolling contact's is the point of contact), then
// each secondary centre I_ij as the intersection of two Kennedy lines, I_ik-I_kj and I_il-I_lj
// (the three centres of three links lie on one line), in the order they can be found. Centres
// at infinity are directions. Points are homogeneous (x, y, w) in the xy plane of I, so a line
// through a centre at infinity is a parallel and two parallels meet at infinity.

#include <Eigen/Core>
#include <vector>

#include "kinematics/multibody/data.hpp"

namespace kinviz {

/// One instant centre of the construction.
struct KennedyCentre {
  enum class Source { Unknown, Pin, Slider, Rolling, Kennedy };
  Source source = Source::Unknown;  ///< Unknown: not found (the linkage leaves it open)
  bool at_infinity = false;
  Eigen::Vector3d I_r_OC = Eigen::Vector3d::Zero();     ///< finite: in the xy plane (z = 0)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< at infinity: unit, in the xy plane
  int step = -1;   ///< Kennedy: 0, 1, ... the order in which it was found
  int k = -1;      ///< Kennedy: the line through I_ik and I_kj (body indices into `bodies`) ...
  int l = -1;      ///< ... met the line through I_il and I_lj
  int joint = -1;  ///< Pin, Slider, Rolling: index into linkJoints(model)
};

struct KennedyConstruction {
  std::vector<int> bodies;                 ///< frames; bodies[0] is the ground of the ratios
  std::vector<KennedyCentre> centres;      ///< per pair i < j of bodies, at pairIndex(i, j)
  std::vector<std::pair<int, int>> order;  ///< the secondary centres (i, j) as found
  int pairIndex(int i, int j) const;       ///< i != j, indices into bodies, either order
  const KennedyCentre& centre(int i, int j) const { return centres[std::size_t(pairIndex(i, j))]; }
};

/// Kennedy's construction for the links `bodies` (frames, each a different link) at the
/// evaluated instant. The secondary pairs are tried in order (0,1), (0,2), ..., (1,2), ...; the
/// first that two known lines meet is found next, from the pair of lines that cross at the
/// widest angle; until none is left that can be found.
KennedyConstruction kennedyConstruction(const Model& model, const Data& data,
                                        const std::vector<int>& bodies);

/// The homogeneous point of a centre, scaled by `length` (x / length, y / length, 1), or
/// (dx, dy, 0) at infinity; unit norm.
Eigen::Vector3d homogeneousCentre(const KennedyCentre& c, double length);

/// The angular velocity ratio omega_j / omega_i of links i and j (indices into bodies, neither
/// the ground 0) from the centres I_0i, I_0j and I_ij: the point I_ij moves alike on both links,
/// so omega_i (I_ij - I_0i) = omega_j (I_ij - I_0j). NaN when omega_i is 0 (I_0i at infinity)
/// or a centre it needs is unknown.
double angularVelocityRatio(const KennedyConstruction& k, int i, int j);

}  // namespace kinviz
