#pragma once
// The text `kinviz eval` prints at one instant: coordinates, frames (pose, angular velocity and
// acceleration, origin velocity and acceleration, rotation, ICR or screw axis), points,
// vectors, the extras (eval_extras.hpp), the dynamics and the terms (eval_terms.hpp). Numbers
// in the layout of eval_text.hpp.
//
// With --in F (not I) vectors are in F's components, and the text also gives R_IF (F's
// orientation in I, where R_FF would be the identity) and each frame's angular velocity in I
// beside the one in F. With --angles deg, angles and angular rates are in degrees, labelled.

#include <ostream>

#include "app/eval/eval_extras.hpp"
#include "app/eval/eval_terms.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

struct EvalReport {
  int in = 0;             ///< frame of expression
  bool in_given = false;  ///< --in was given (vectors then take it too)
  JacobianTarget jacobian;
  TermsRequest terms;
  TextStyle style;
};

/// Writes the text of the evaluated state `data` at time t.
void appendEvalReport(std::ostream& os, const Scene& scene, const Data& data, double t,
                      const EvalReport& report);

}  // namespace kinviz
