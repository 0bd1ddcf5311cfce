#pragma once
// Mobile bases (diff drive, bicycle): the planar pose (x, y, theta) and the wheel angles are
// integrated from the inputs with RK4 on a fixed step grid from the start time, so a state at
// time t does not depend on which times were evaluated before; the rates come from the inputs
// exactly (no differencing of integrated positions).

#include "kinematics/data.hpp"
#include "kinematics/jet.hpp"
#include "kinematics/model.hpp"

namespace kinviz {

/// Every signal of `base` at time t (MobileBase::Signal order) with exact rates and
/// accelerations; `cache` holds the last grid state reached going forwards.
void mobileBaseSignals(const Model& model, const MobileBase& base, Data::BaseCache& cache, double t,
                       Jet out[MobileBase::SignalCount]);

}  // namespace kinviz
