#pragma once
// Label markup of scene files -> styled text spans, in the notation of the seeds.
//
//   "_I r_OP"   leading frame subscript, bold vector r, subscript OP   ->  _I r_OP
//   "F_1"       subscript                                              ->  F_1
//   "omega_IB"  Greek names become letters (omega, alpha, phi, theta, psi, ...)
//   "phidot"    a trailing "dot" puts a dot over the letter (ddot: two dots)
//   "x^2"       superscript; "{...}" groups a subscript of several words: "v_{Q/P}"
//   "B''"       apostrophes after a letter are primes: B′, B″, B‴ (also in scripts: "R_z''")
//   "l = 0.75 \"m\""  quoted text is upright, a unit after a number a thin space away (0.75 m,
//               "m/s^2", "N*m" as N·m, "deg" as °, as quantityText sets them); "F_\"s\""
// Vector symbols (r, v, a, omega, alpha, e) written as the main symbol are bold.
//
// Typography, as a textbook sets a formula: every span is DejaVu Serif; variables (one letter,
// or a lower-case Greek name) and the names of frames and points in subscripts are italic, so
// the frame I, the letter l and the digit 1 differ; digits, punctuation, operators (times,
// cdot), upper-case Greek and words of several letters ("ICR", "max") are upright.

#include <string>
#include <string_view>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// Spans of a label written in the markup above.
std::vector<TextSpan> parseLabel(std::string_view markup);

/// A symbol with a subscript, as the scene view draws quantities: `name` (a letter or a word,
/// already in Unicode, e.g. "v", "\u03c9", "ICR") in the markup's typography (bold when `bold`),
/// followed by `sub` (markup, e.g. "F_A" or "Q'") flattened into one subscript whose letters
/// keep their italics ("FA").
std::vector<TextSpan> mathSymbol(std::string_view name, std::string_view sub, bool bold);

/// A name given in a scene file (a point's or a frame's, or its label) as a textbook sets it in
/// a subscript: its stem and the stem's own index. The index is what follows the first '_'
/// ("P_1", "B_{12}") or else the trailing digits ("P1", "B2"); a stem that is a lower-case word
/// of several letters describes what is numbered ("link3", "body_2"), and the index alone names
/// it ("3", "2"). Names without an index ("B", "Q'", "wheel", "3") are their own stem. Braces
/// are dropped.
struct NameParts {
  std::string stem;
  std::string index;  ///< empty when the name has none
};
NameParts nameParts(std::string_view name);

/// A symbol subscripted by the names of points or frames, as the scene view draws quantities:
/// `symbol` as in mathSymbol, then each name's stem in the subscript (its letters italic, as
/// pushed by the markup's scripts) with the stem's index as a subscript of its own (upright
/// digits): v with subscript P₁ for the point "P_1" or "P1", r with P₁Q for the
/// points "P1" and "Q", ω with 3 for the frame "link3".
std::vector<TextSpan> namedSymbol(std::string_view symbol, const std::vector<std::string>& names,
                                  bool bold);

/// A legend entry's text: words in upright DejaVu Sans, the mathematical symbols in it (a lone
/// letter, a Greek letter, written in Unicode: "\u03c9 \u00d7 r (relative part)") in bold
/// italic DejaVu Serif, as they appear on the picture.
std::vector<TextSpan> legendText(std::string_view text);

/// A number with its unit as ISO 80000 sets them: both upright (only variables are italic),
/// separated by a thin space U+2009 ("0.75 m", "2.5 m/s^2" with the 2 a superscript, "1.2 N*m" as
/// N·m, "30 deg" as 30°). `number` is the digits as written; `units` may be empty (the number
/// alone).
std::vector<TextSpan> quantityText(std::string_view number, std::string_view units);

/// Upright unit symbols as ISO 80000 writes them: "N m" and "N*m" as N·m, "m/s^2" with the 2 a
/// superscript, "deg" as °, others as written ("rad/s²", "m").
std::vector<TextSpan> unitText(std::string_view units);

/// The label's plain text (for tests and logs): spans concatenated, a subscript after one '_'
/// (a subscript's subscript after another: "v_P_1").
std::string plainText(const std::vector<TextSpan>& spans);

}  // namespace kinviz::render
