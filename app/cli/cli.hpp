#pragma once

namespace kinviz {

/// Runs the kinviz command line; returns the process exit status (0 ok, 1 runtime failure,
/// 2 bad input or usage).
int runCli(int argc, char** argv);

}  // namespace kinviz
