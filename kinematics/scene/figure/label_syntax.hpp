#pragma once
// The syntax a label's markup (render/text/label_markup.hpp sets it) must keep: every group "{...}"
// of a sub- or superscript and every "quoted" upright text is closed, as label_grammar.hpp
// delimits them. Checked when a scene is read, so that bad markup is an error at its place in
// the file instead of a garbled label.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "kinematics/scene/scene_description.hpp"

namespace kinviz {

/// Where and how a label's markup is bad.
struct LabelSyntaxError {
  std::size_t offset = 0;  ///< byte offset in the label of the opening '{' or '"'
  std::string message;     ///< what is wrong and what was expected
};

/// The first syntax error of `markup`, if any.
std::optional<LabelSyntaxError> labelSyntaxError(std::string_view markup);

/// Throws the SceneError of `source` at the character of a label where its markup is bad, the
/// message starting with `what` ("point label"). The label is a scalar as written on one line
/// at `at` (`quoted`: in quotes, its text starts one column later).
void checkLabelSyntax(const std::string& source, const std::string& text, SourceLocation at,
                      bool quoted, const std::string& what);

}  // namespace kinviz
