#pragma once
// "Did you mean" suggestions for misspelt names in scene files and expressions.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kinviz {

/// Levenshtein distance between two strings (bytes).
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `name` when it is close enough to be a likely typo
/// (distance <= max(1, size / 3)), else nullopt.
std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" for the closest candidate, or "" when none is close.
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace kinviz
