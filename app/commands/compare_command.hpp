#pragma once
// `kinviz compare EXPECTED.png ACTUAL.png [--metric rms|max|perceptual] [--tol X] [--diff OUT.png]`

#include <ostream>
#include <string>
#include <vector>

namespace kinviz {

/// Runs `kinviz compare` with the arguments after the word "compare", printing to std::cout and
/// std::cerr; returns 0 within tolerance, 1 when the images differ (or a file cannot be
/// written), 2 on bad input (usage, unreadable or non-PNG file).
int runCompare(const std::vector<std::string>& args);

/// As runCompare(args), printing figures to `out` and errors to `err`.
int runCompare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The usage text printed by --help.
std::string compareUsage();

}  // namespace kinviz
