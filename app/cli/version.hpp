#pragma once
#include <string_view>

namespace kinviz {

/// The kinviz version, "major.minor.patch".
std::string_view version();

}  // namespace kinviz
