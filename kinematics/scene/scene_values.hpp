#pragma once
// The values of a scene file as written, before the builder gives them meaning: scalars (a
// number, an expression of the parameters, a name or a keyword) with the place they were
// written, and the lists, axes, rotations, colours and name lists made of them. Numbers stay
// text (the builder compiles them); keywords such as axis letters, Euler sequences and colour
// names are already decoded.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

/// Longest name or label (frames, points, vectors, bodies, loops, coordinates, parameters) and
/// longest title or description, in bytes (docs/limits.md).
inline constexpr std::size_t kMaxNameLength = 256;
inline constexpr std::size_t kMaxTextLength = 4096;

/// `text` for a one-line message: itself up to 60 bytes, else its first 57 (fewer, so as not to
/// cut a UTF-8 character) and "...".
inline std::string excerpt(const std::string& text) {
  if (text.size() <= 60) return text;
  std::size_t n = 57;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n) + "...";
}

/// A scalar as written: a number or expression (compiled by the builder) or a name.
struct SourceText {
  std::string text;
  SourceLocation at;
  bool quoted = false;  ///< written in quotes: the text starts one column after `at`
};

/// A list of 2 or 3 numbers [x, y(, z)].
struct SourceVector {
  std::vector<SourceText> components;
  SourceLocation at;
};

/// An axis: a letter x, y, z or a vector (normalised by the builder).
struct AxisDescription {
  std::optional<Axis> named;
  SourceVector vector;  ///< when not named
  SourceLocation at;
};

/// rotation: {axis: z, angle: 30 deg} or {euler: zxz, angles: [a, b, c]}.
struct RotationDescription {
  bool axis_angle = true;
  AxisDescription axis;
  SourceText angle;
  EulerSequence sequence;
  SourceVector angles;
  SourceLocation at;
};

/// A colour: a name or '#rrggbb' (decoded), or a list [r, g, b(, a)] of numbers.
struct ColorDescription {
  std::optional<std::array<float, 4>> fixed;
  std::vector<SourceText> components;
  SourceLocation at;
};

/// A list of names or 'all'.
struct NameList {
  bool all = false;
  std::vector<SourceText> names;
};

}  // namespace kinviz
