#pragma once
// The instants of a table or plot from the command line: "A:B:STEP" (A, A + STEP, ... up to B,
// each A + k STEP, so no rounding error accumulates; B itself when it is on the grid within
// 1e-9 STEP) or a comma-separated list "0,0.5,2". At most kMaxInstants (docs/limits.md).

#include <string>
#include <vector>

namespace kinviz {

/// The largest number of instants one command evaluates.
inline constexpr long kMaxInstants = 10'000'000;

/// Parses the text of option `option` (e.g. "times"). Throws UsageError "option --times: ..."
/// for anything that is not numbers, a step that is not positive, an end before the start, or
/// more than kMaxInstants instants.
std::vector<double> parseTimeList(const std::string& text, const std::string& option);

/// `samples` instants evenly from `from` to `to` inclusive (samples >= 2; from < to).
std::vector<double> evenTimes(double from, double to, int samples);

}  // namespace kinviz
