#include "app/cli/message_number.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace kinviz {

std::string messageNumber(double v) {
  // Whole numbers in full (10000001, not 1e+07); others in the shortest digits that read back
  // as the same number (1000.001, not 1000).
  if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v == 0.0 ? 0.0 : v);
    return buf;
  }
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

}  // namespace kinviz
