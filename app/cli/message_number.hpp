#pragma once
// A number in a message of the command line ("option --to: 0.5 is not after --from 2, ..."):
// the stream's default format, six significant digits, no trailing zeros (0.5, 2, 1e+06).

#include <string>

namespace kinviz {

/// v as the command line's messages print it.
std::string messageNumber(double v);

}  // namespace kinviz
