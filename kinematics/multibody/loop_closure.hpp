#pragma once
// Loop closure: the Solved coordinates at time t from the loop-closure constraints, by Newton's
// method with continuation along a fixed time grid from the start time (so the assembly branch
// and the result do not depend on which times were evaluated before), then their exact rates
// and accelerations from the constraint Jacobian.

#include <stdexcept>
#include <string>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Raised when a loop-closure constraint cannot be satisfied (e.g. a non-Grashof crank driven
/// past its limit); the message names the loop and the time.
class LoopError : public std::runtime_error {
 public:
  LoopError(const std::string& loop, double time, const std::string& why);
  const std::string& loop() const { return loop_; }
  double time() const { return time_; }

 private:
  std::string loop_;
  double time_;
};

/// At most this many continuation steps from the start time (1000 s at the default step of
/// 10 ms, about 0.3 s of work); beyond, closeLoops throws EvaluationError (docs/limits.md).
inline constexpr long kMaxContinuationSteps = 100'000;

/// Leaves every coordinate of data.q at time t, the Solved ones closing the loops with their
/// rates and accelerations (data.nodes are then stale: run forwardKinematics); at a toggle
/// (sigma_min of the constraint Jacobian at most 1e-5 sigma_max) the rates and accelerations of
/// the Solved coordinates are not defined and left NaN. Throws LoopError when a loop cannot close.
void closeLoops(const Model& model, Data& data, double t);

}  // namespace kinviz
