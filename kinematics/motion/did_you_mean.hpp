#pragma once
// "Did you mean" suggestions for misspelt names in scene files and expressions.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kinviz {

/// Optimal string alignment distance (Levenshtein plus adjacent transpositions), ASCII
/// case-insensitive.
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `name` when it is close enough to be a likely typo (distance 1 for
/// names of up to 3 characters, else 2; ties go to the longer common prefix), else nullopt.
std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for the closest candidate, or "" when none is close.
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace kinviz
