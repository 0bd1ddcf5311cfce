#pragma once
// Many instants of a QuantitySet into one row-major table (the Python module's evaluate over
// times): a row per instant, a column per quantity in QuantitySet::columns() order. A scene whose
// state at t is a function of t alone (no loops to solve, no simulated, flown or mobile-base
// coordinates: nothing carried from one instant to the next) is evaluated on several threads,
// each with its own QuantitySet and a contiguous run of rows, so the table is the same bytes as
// one thread's.

#include <vector>

#include "app/eval/quantities.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// Whether evaluating `model` at t depends on t alone, not on the instants evaluated before.
bool evaluatesEachInstantAlone(const Model& model);

/// Fills `cells` (times.size() rows of columns().size() values, row-major) with the quantities
/// of QuantitySet(scene, in_frame, in_given) at each time. Throws what evaluate() throws (the
/// error of the earliest failing row's thread).
void evaluateTable(const Scene& scene, int in_frame, bool in_given,
                   const std::vector<double>& times, double* cells);

}  // namespace kinviz
