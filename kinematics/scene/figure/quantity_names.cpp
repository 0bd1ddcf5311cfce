#include "kinematics/scene/figure/quantity_names.hpp"

#include <cctype>

namespace kinviz {

std::pair<std::string, std::string> symbolAndIndex(const std::string& name) {
  const std::size_t us = name.find('_');
  if (us != std::string::npos && us > 0) return {name.substr(0, us), name.substr(us + 1)};
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k == 0 || k == name.size()) return {name, ""};
  return {name.substr(0, k), name.substr(k)};
}

namespace {

// The subscript of the joint force of coordinate c (the rule of quantity_names.hpp).
std::string jointForceIndex(const Model& m, const std::vector<int>& drawn, int c) {
  const std::string& name = m.coordinates[std::size_t(c)].name;
  std::string index = symbolAndIndex(name).second;
  for (const int k : drawn)
    if (k != c && symbolAndIndex(m.coordinates[std::size_t(k)].name).second == index) index.clear();
  return index.empty() ? name : index;
}

}  // namespace

std::string jointForceMarkup(const Model& m, const std::vector<int>& drawn, int c) {
  return "tau_{" + jointForceIndex(m, drawn, c) + "}";
}

std::string jointForceText(const Model& m, const std::vector<int>& drawn, int c) {
  return "tau_" + jointForceIndex(m, drawn, c);
}

}  // namespace kinviz
