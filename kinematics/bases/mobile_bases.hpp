#pragma once
// Mobile bases (diff drive, bicycle, Ackermann): the planar pose (x, y, theta) and the wheel angles
// at time t. With constant inputs (neither depends on t) the state is exact, in closed form (a
// circular arc or a line). Otherwise it is integrated from the inputs with RK4 on a fixed step
// grid from the start time, so a state at time t does not depend on which times were
// evaluated before, and the work is bounded by kMaxIntegrationSteps. The rates always come
// from the inputs exactly (no differencing of integrated positions).

#include "kinematics/motion/jet.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// At most this many RK4 steps from the start time (2000 s at the default step of 1 ms, about
/// 0.7 s of work); beyond, mobileBaseSignals throws EvaluationError (docs/limits.md).
inline constexpr long kMaxIntegrationSteps = 2'000'000;

/// Every signal of `base` at time t (MobileBase::Signal order) with exact rates and
/// accelerations; `cache` holds the last grid state reached going forwards.
void mobileBaseSignals(const Model& model, const MobileBase& base, Data::BaseCache& cache, double t,
                       Jet out[MobileBase::SignalCount]);

}  // namespace kinviz
