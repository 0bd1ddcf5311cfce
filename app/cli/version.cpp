#include "app/cli/version.hpp"

namespace kinviz {

std::string_view version() {
  return "0.1.0";
}

}  // namespace kinviz
