#include "kinematics/scene/figure/color_names.hpp"

namespace kinviz {

const std::map<std::string, std::array<float, 4>>& colorNames() {
  static const std::map<std::string, std::array<float, 4>> named = {
      {"blue", {0.22f, 0.45f, 0.80f, 1}},   {"red", {0.85f, 0.22f, 0.20f, 1}},
      {"green", {0.20f, 0.62f, 0.30f, 1}},  {"orange", {0.95f, 0.55f, 0.15f, 1}},
      {"grey", {0.55f, 0.57f, 0.60f, 1}},   {"gray", {0.55f, 0.57f, 0.60f, 1}},
      {"black", {0.10f, 0.10f, 0.12f, 1}},  {"white", {0.96f, 0.96f, 0.96f, 1}},
      {"purple", {0.55f, 0.35f, 0.75f, 1}}, {"yellow", {0.95f, 0.80f, 0.20f, 1}},
      {"teal", {0.15f, 0.60f, 0.60f, 1}},   {"brown", {0.55f, 0.38f, 0.22f, 1}}};
  return named;
}

std::optional<std::array<float, 4>> hexColor(const std::string& s) {
  if (s.size() != 7 || s[0] != '#' ||
      s.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos)
    return std::nullopt;
  const auto hex = [&](int i) { return float(std::stoi(s.substr(i, 2), nullptr, 16)) / 255.f; };
  return std::array<float, 4>{hex(1), hex(3), hex(5), 1.0f};
}

}  // namespace kinviz
