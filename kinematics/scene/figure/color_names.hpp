#pragma once
// The colour names of scene files (bodies' `color`, `styles:`), as RGBA in 0..1.

#include <array>
#include <map>
#include <optional>
#include <string>

namespace kinviz {

/// Name -> RGBA: blue, red, green, orange, grey/gray, black, white, purple, yellow, teal, brown.
const std::map<std::string, std::array<float, 4>>& colorNames();

/// '#rrggbb' decoded (alpha 1), or nothing when `s` is not of that form.
std::optional<std::array<float, 4>> hexColor(const std::string& s);

}  // namespace kinviz
