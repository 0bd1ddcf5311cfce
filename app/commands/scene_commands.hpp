#pragma once
// `kinviz examples`, `kinviz check SCENE`, `kinviz eval SCENE --time T [--in FRAME] [--json]`.

#include <string>
#include <vector>

namespace kinviz {

/// Each command takes the words after its name and returns the exit status
/// (0 ok, 1 runtime failure, 2 bad input).
int runExamples(const std::vector<std::string>& words);
int runCheck(const std::vector<std::string>& words);
int runEval(const std::vector<std::string>& words);

}  // namespace kinviz
