#pragma once
// The names of generated quantities, in label markup (render/text/label_markup.hpp), decided in
// one place for the picture, the plot legend and eval: whoever names a joint force calls this.
//
// The joint force (torque about a revolute axis, force along a prismatic one) of a coordinate is
// tau with the coordinate's own index as its subscript: "theta1" -> tau_1, "phi_r" -> tau_r;
// a coordinate without an index, or one whose index a coordinate of `show: torques` (other than
// itself) shares, gives its whole name: "phi" -> tau_phi; with theta1 and s1 both drawn,
// tau_{theta1} and tau_{s1}; with only theta1 drawn, tau_1 and (plotted) tau_{s1}.

#include <string>
#include <utility>
#include <vector>

#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// "theta1" -> ("theta", "1"); "phi_r" -> ("phi", "r"); "x" -> ("x", "").
std::pair<std::string, std::string> symbolAndIndex(const std::string& name);

/// The joint force of coordinate `c` of `m` in label markup, "tau_{1}" for "theta1", with
/// `drawn` the coordinates of `show: torques`.
std::string jointForceMarkup(const Model& m, const std::vector<int>& drawn, int c);
/// The same name in plain text for a terminal (eval): "tau_1", "tau_s1".
std::string jointForceText(const Model& m, const std::vector<int>& drawn, int c);

}  // namespace kinviz
