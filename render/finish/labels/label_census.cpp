#include "render/finish/labels/label_census.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/finish/convex_polygon.hpp"
#include "render/finish/labels/label_ink.hpp"
#include "render/finish/labels/label_placement.hpp"
#include "render/finish/picture.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/text/label_markup.hpp"

namespace kinviz::render {

namespace {

Box2 shrunk(const Box2& b, float d) {
  const float cx = 0.5f * (b.x0 + b.x1), cy = 0.5f * (b.y0 + b.y1);
  return {std::min(b.x0 + d, cx), std::min(b.y0 + d, cy), std::max(b.x1 - d, cx),
          std::max(b.y1 - d, cy)};
}

bool meet(const Box2& a, const Box2& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

bool names(const FinishedLabel& l, ItemRef r) {
  return l.names == r ||
         std::find(l.also_names.begin(), l.also_names.end(), r) != l.also_names.end();
}

const char* kindName(ItemKind k) {
  switch (k) {
    case ItemKind::Arrow:
      return "arrow";
    case ItemKind::Marker:
      return "marker";
    case ItemKind::Mesh:
      return "solid";
    case ItemKind::Polyline:
      return "line";
    case ItemKind::None:
      break;
  }
  return "item";
}

// What label i covers: "" for nothing, else "own", an item kind, "label" or "leader".
std::string covers(const DrawList& list, const std::vector<InkPiece>& ink, std::size_t i) {
  const FinishedPicture& f = list.finished;
  const FinishedLabel& l = f.labels[i];
  const float graze = kCensusGrazePx * list.scale;
  const Box2 core = shrunk(l.ink, graze);
  std::string other;
  for (const InkPiece& piece : ink) {
    if (piece.soft || !boxMeetsInk(core, piece)) continue;
    if (names(l, piece.item)) return "own";
    if (other.empty()) other = kindName(piece.item.kind);
  }
  if (!other.empty()) return other;
  for (std::size_t j = 0; j < f.labels.size(); ++j)
    if (j != i && meet(core, shrunk(f.labels[j].ink, graze))) return "label";
  for (const LeaderLine& leader : f.leaders) {
    if (leader.label == int(i)) continue;
    if (boxMeetsPolygon(core, thickSegment(leader.from, leader.to, leader.half_width)))
      return "leader";
  }
  return "";
}

// Whether the label lies beyond the set distance from the ink of what it names (as placement
// decides a leader line, label_placement.hpp).
bool beyondTheSetDistance(const FinishedLabel& l, const std::vector<InkPiece>& ink, float scale) {
  std::vector<std::size_t> own;
  for (std::size_t k = 0; k < ink.size(); ++k)
    if (names(l, ink[k].item)) own.push_back(k);
  if (own.empty()) return false;
  const Box2 preferred{l.ink.x0 - l.shift.x(), l.ink.y0 - l.shift.y(), l.ink.x1 - l.shift.x(),
                       l.ink.y1 - l.shift.y()};
  const float limit = std::max(kLeaderMinPx * scale,
                               distanceToOwnInk(preferred, ink, own) + kLeaderAfterPx * scale);
  return distanceToOwnInk(l.ink, ink, own) > limit;
}

}  // namespace

LabelCensus& LabelCensus::operator+=(const LabelCensus& o) {
  labels += o.labels;
  over_own += o.over_own;
  over_other += o.over_other;
  beyond += o.beyond;
  leaders += o.leaders;
  return *this;
}

LabelCensus labelCensus(const DrawList& list) {
  const FinishedPicture& f = list.finished;
  const std::vector<InkPiece> ink = pictureInk(list, Projector(list));
  LabelCensus c;
  c.leaders = int(f.leaders.size());
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const FinishedLabel& l = f.labels[i];
    if (l.screen_space) continue;
    ++c.labels;
    const std::string what = covers(list, ink, i);
    if (what == "own") ++c.over_own;
    if (!what.empty() && what != "own") ++c.over_other;
    const bool leader = std::any_of(f.leaders.begin(), f.leaders.end(),
                                    [&](const LeaderLine& x) { return x.label == int(i); });
    if (!leader && beyondTheSetDistance(l, ink, list.scale)) ++c.beyond;
  }
  return c;
}

std::string labelsOverInk(const DrawList& list) {
  const FinishedPicture& f = list.finished;
  const std::vector<InkPiece> ink = pictureInk(list, Projector(list));
  std::string out;
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    if (f.labels[i].screen_space) continue;
    const std::string what = covers(list, ink, i);
    if (!what.empty())
      out += plainText(list.texts.at(std::size_t(f.labels[i].text)).spans) + " on " + what + "\n";
  }
  return out;
}

int labelJumps(const DrawList& before, const DrawList& now, float* largest,
               std::vector<LabelJump>* details) {
  const Projector pb(before), pn(now);
  std::map<std::string, const FinishedLabel*> was;
  for (const FinishedLabel& l : before.finished.labels)
    if (!l.screen_space) was[labelKey(before, l.text)] = &l;
  int jumps = 0;
  for (const FinishedLabel& l : now.finished.labels) {
    if (l.screen_space) continue;
    const auto it = was.find(labelKey(now, l.text));
    if (it == was.end()) continue;
    const FinishedLabel& b = *it->second;
    const ScreenPoint a0 = pb.project(before.texts[std::size_t(b.text)].anchor);
    const ScreenPoint a1 = pn.project(now.texts[std::size_t(l.text)].anchor);
    if (!a0.valid || !a1.valid) continue;
    const float beyond = (l.origin - b.origin).norm() - (a1.px - a0.px).norm();
    if (largest) *largest = std::max(*largest, beyond);
    if (beyond > kCensusJumpPx * now.scale) {
      ++jumps;
      if (details)
        details->push_back(
            {plainText(now.texts[std::size_t(l.text)].spans), beyond, (l.shift - b.shift).norm()});
    }
  }
  return jumps;
}

}  // namespace kinviz::render
