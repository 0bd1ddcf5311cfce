#include "kinematics/scene/figure/label_overrides.hpp"

#include <array>
#include <utility>

namespace kinviz {

namespace {

struct SideInfo {
  LabelSide side;
  const char* name;
  int x, y;
};

constexpr std::array<SideInfo, 8> kSides = {{{LabelSide::Above, "above", 0, -1},
                                             {LabelSide::Below, "below", 0, 1},
                                             {LabelSide::Left, "left", -1, 0},
                                             {LabelSide::Right, "right", 1, 0},
                                             {LabelSide::AboveLeft, "above left", -1, -1},
                                             {LabelSide::AboveRight, "above right", 1, -1},
                                             {LabelSide::BelowLeft, "below left", -1, 1},
                                             {LabelSide::BelowRight, "below right", 1, 1}}};

const SideInfo& info(LabelSide side) {
  for (const SideInfo& s : kSides)
    if (s.side == side) return s;
  return kSides[0];
}

}  // namespace

const char* labelSideName(LabelSide side) {
  return info(side).name;
}

const std::vector<std::string>& labelSideNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const SideInfo& s : kSides) out.emplace_back(s.name);
    return out;
  }();
  return names;
}

std::optional<LabelSide> labelSideNamed(const std::string& name) {
  for (const SideInfo& s : kSides)
    if (name == s.name) return s.side;
  return std::nullopt;
}

void labelSideDirection(LabelSide side, int& x, int& y) {
  const SideInfo& s = info(side);
  x = s.x;
  y = s.y;
}

}  // namespace kinviz
