#pragma once
// `kinviz eval --times`: every instant of a time list printed in one process, as JSON Lines
// (each line the object `eval --json` prints for that time) or CSV (a header of quantity
// names, one row per instant), both from QuantitySet (quantities.hpp). A progress bar on a
// terminal's stderr for long tables.

#include <cstdio>
#include <vector>

#include "app/eval/eval_extras.hpp"
#include "app/eval/eval_terms.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

enum class TableFormat { JsonLines, Csv };

/// Writes the table to `out` in chunks as it goes. in / in_given / jacobian / terms as for
/// QuantitySet. Throws what evaluation throws and std::runtime_error when writing fails.
void writeEvalTable(const Scene& scene, int in, bool in_given, const std::vector<double>& times,
                    TableFormat format, std::FILE* out, JacobianTarget jacobian = {},
                    TermsRequest terms = {});

}  // namespace kinviz
