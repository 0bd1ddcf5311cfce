#include "app/cli/message_number.hpp"

#include <sstream>

namespace kinviz {

std::string messageNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace kinviz
