#pragma once
// Label markup of scene files -> styled text spans, in the notation of the seeds.
//
//   "_I r_OP"   leading frame subscript, bold vector r, subscript OP   ->  _I r_OP
//   "F_1"       subscript                                              ->  F_1
//   "omega_IB"  Greek names become letters (omega, alpha, phi, theta, psi, ...)
//   "phidot"    a trailing "dot" puts a dot over the letter (ddot: two dots)
//   "x^2"       superscript; "{...}" groups a subscript of several words: "v_{Q/P}"
// Vector symbols (r, v, a, omega, alpha, e) written as the main symbol are bold.

#include <string>
#include <string_view>
#include <vector>

#include "render/draw_list.hpp"

namespace kinviz::render {

/// Spans of a label written in the markup above.
std::vector<TextSpan> parseLabel(std::string_view markup);

/// The label's plain text (for tests and logs): spans concatenated, subscripts after '_'.
std::string plainText(const std::vector<TextSpan>& spans);

}  // namespace kinviz::render
