#pragma once
// A number in a message of the command line ("option --to: 0.5 is not after --from 2, ..."):
// exact: a whole number in full (10000001), any other in the shortest digits that read back as
// it (1000.001, 0.1, 1e-300), so a message never rounds the number it is about.

#include <string>

namespace kinviz {

/// v as the command line's messages print it.
std::string messageNumber(double v);

}  // namespace kinviz
