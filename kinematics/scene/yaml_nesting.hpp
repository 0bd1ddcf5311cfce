#pragma once
// A cheap scan of YAML text for its nesting depth (lists and mappings inside each other), run
// before yaml-cpp parses it: yaml-cpp recurses once per level, so a file of a few kilobytes of
// "[[[[..." or "- - - -..." would otherwise cost deep recursion and give no useful message.

#include <optional>
#include <string_view>

namespace kinviz {

/// A 1-based place in a text.
struct TextPosition {
  int line = 1;
  int column = 1;
};

/// The place where the nesting of `yaml` first exceeds `limit` levels, or std::nullopt. Counts
/// block levels (each deeper indentation and each "- " of a compact nested list) plus the open
/// flow brackets ([ and {, outside quotes and comments). It may overestimate slightly (e.g.
/// brackets inside a block scalar), never underestimates the levels yaml-cpp recurses through.
std::optional<TextPosition> findExcessNesting(std::string_view yaml, int limit);

/// `position` moved onto the text: a line past the last goes to the last line, a column past
/// the end of its line to the line's last character (column 1 for an empty line).
TextPosition clampToText(std::string_view text, TextPosition position);

}  // namespace kinviz
