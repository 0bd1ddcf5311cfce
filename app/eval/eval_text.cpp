#include "app/eval/eval_text.hpp"

#include <cmath>
#include <cstdio>

namespace kinviz {

std::string textNumber(double v) {
  // Anything that rounds to zero at six decimals is written as +0.
  if (std::abs(v) < 5e-7) v = 0.0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%12.6f", v);
  return buf;
}

std::string textShort(double v) {
  if (std::abs(v) < 5e-7) v = 0.0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string textVec(const Eigen::Vector3d& v) {
  return "(" + textNumber(v.x()) + " " + textNumber(v.y()) + " " + textNumber(v.z()) + ")";
}

std::string textLabel(const std::string& label, std::size_t width) {
  return label.size() >= width ? label + " " : label + std::string(width - label.size(), ' ');
}

void appendTextBlock(std::ostream& os, const std::string& label, const Eigen::MatrixXd& M,
                     std::size_t width) {
  const std::string first = textLabel(label, width);
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    os << (r == 0 ? first : std::string(first.size(), ' ')) << "(";
    for (Eigen::Index c = 0; c < M.cols(); ++c) os << (c ? " " : "") << textNumber(M(r, c));
    os << ")\n";
  }
}

}  // namespace kinviz
