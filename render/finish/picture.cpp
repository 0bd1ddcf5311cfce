#include "render/finish/picture.hpp"

#include <algorithm>
#include <cmath>

#include "render/finish/backdrop_gaps.hpp"
#include "render/finish/labels/label_halo.hpp"
#include "render/finish/labels/label_placement.hpp"
#include "render/finish/labels/label_surface.hpp"
#include "render/finish/labels/label_vanishing_vector.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/text/label_markup.hpp"
#include "render/text/text_layout.hpp"

namespace kinviz::render {

namespace {

// The points of the item `text` names to try spots round (label_beside_item.hpp): first where
// the label is anchored (`at`, on screen) with the reach of the item's ink there; for an arrow
// labelled along its shaft (a copied vector at its middle), points along the shaft too; none
// for a label naming no arrow or marker, or one not drawn.
std::vector<ItemAnchor> itemAnchors(const Text& text, const FinishedPicture& f,
                                    const Eigen::Vector2f& at) {
  const ItemRef r = text.names;
  if (r.index < 0) return {};
  if (r.kind == ItemKind::Marker && std::size_t(r.index) < f.markers.size()) {
    const ScreenMarker& m = f.markers[std::size_t(r.index)];
    const float reach = m.shape == MarkerShape::Icr ? 1.3f * m.radius : m.radius;
    if (m.visible) return {ItemAnchor{m.centre, reach + m.line_half_width}};
  }
  if (r.kind == ItemKind::Arrow && std::size_t(r.index) < f.arrows.size()) {
    const ScreenArrow& a = f.arrows[std::size_t(r.index)];
    if (!a.visible) return {};
    // At the head: its half width; along the shaft: the shaft's.
    const bool at_head = (at - a.tip).norm() <= std::max(a.head_length, 1.0f);
    std::vector<ItemAnchor> anchors{{at, at_head ? a.head_half_width : a.shaft_half_width}};
    if (!at_head)
      for (const float t : {0.3f, 0.7f})
        anchors.push_back({a.tail + t * (a.tip - a.tail), a.shaft_half_width});
    return anchors;
  }
  return {{at, 0.0f}};
}

// Moves `pos` so that [pos + lo, pos + hi] lies inside [0, limit]; keeps the low end inside
// when it does not fit.
float inside(float lo, float hi, float pos, float limit) {
  if (pos + hi > limit) pos = limit - hi;
  if (pos + lo < 0) pos = -lo;
  return pos;
}

std::vector<std::string> labelKeys(const DrawList& list) {
  std::vector<std::string> keys(list.texts.size());
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < list.texts.size(); ++i) {
    const Text& t = list.texts[i];
    std::string key = (t.screen_space ? "screen:" : "") + plainText(t.spans);
    keys[i] = key + "#" + std::to_string(seen[key]++);
  }
  return keys;
}

// A world label whose item lies wholly outside the image (a still framed on one part of the
// mechanism, camera focus) is not drawn: kept inside, it would name nothing there. Free text
// (naming no item) is kept inside as before.
bool offPicture(const Text& text, const FinishedPicture& f, int width, int height) {
  if (text.names.kind == ItemKind::None) return false;
  const float d = distanceToItem({0.0f, 0.0f, float(width), float(height)}, f, text.names);
  return std::isfinite(d) && d > 0.0f;
}

}  // namespace

void finishImpl(DrawList& list, const FontSet* fonts, LabelHistory* history);

const FontSet& defaultFonts() {
  static const FontSet fonts;
  return fonts;
}

std::string labelKey(const DrawList& list, int text) {
  return labelKeys(list).at(std::size_t(text));
}

void finishPicture(DrawList& list, LabelHistory* history) {
  // Fonts are loaded only when there is text to lay out.
  const bool any_text = std::any_of(list.texts.begin(), list.texts.end(),
                                    [](const Text& t) { return !t.spans.empty(); });
  finishImpl(list, any_text ? &defaultFonts() : nullptr, history);
}

void finishPicture(DrawList& list, const FontSet& fonts, LabelHistory* history) {
  finishImpl(list, &fonts, history);
}

void finishImpl(DrawList& list, const FontSet* fonts, LabelHistory* history) {
  FinishedPicture& f = list.finished;
  f = {};
  const Projector p(list);
  const float scale = list.scale;
  const int width = list.width, height = list.height;
  f.solids.reserve(list.meshes.size());
  for (const Mesh& m : list.meshes) f.solids.push_back(screenSolid(m, p));
  f.polylines.reserve(list.polylines.size());
  for (const Polyline& l : list.polylines) f.polylines.push_back(screenPolyline(l, p));
  f.arrows.reserve(list.arrows.size());
  for (const Arrow& a : list.arrows) f.arrows.push_back(screenArrow(a, p));
  f.markers.reserve(list.markers.size());
  for (const Marker& m : list.markers) f.markers.push_back(screenMarker(m, p));

  // Lay out every text at its preferred spot, kept inside the image.
  struct Plan {
    int text;
    TextLayout layout;
    Eigen::Vector2f origin;
    float margin;
  };
  std::vector<Plan> plans;
  std::vector<LabelBox> boxes;
  std::set<std::string> unlabelled;  // vanishing vectors' labels left out this frame
  const std::vector<std::string> keys = labelKeys(list);
  // Coinciding axes get one label (label_join.hpp), the first text's, naming all their arrows:
  // the label is beside all of them.
  const LabelJoins joins = joinCoincidingLabels(list, keys, history ? &history->joins : nullptr);
  for (std::size_t i = 0; i < list.texts.size(); ++i) {
    const Text& text = list.texts[i];
    if (joins.lead[i] != int(i)) continue;  // shown by the label of the axis it coincides with
    const float size = text.size_px * scale;
    if (!(size > 0.0f) || text.spans.empty() || !fonts) continue;
    Eigen::Vector2f origin;
    std::vector<ItemAnchor> anchors;
    if (text.screen_space) {
      origin = text.anchor.head<2>();
    } else {
      const ScreenPoint q = p.project(text.anchor);
      if (!q.valid) continue;
      origin = q.px;
      anchors = itemAnchors(text, f, q.px);
    }
    if (!text.screen_space && offPicture(text, f, width, height)) continue;
    if (!text.screen_space && text.names.kind == ItemKind::Arrow && text.names.index >= 0 &&
        std::size_t(text.names.index) < list.arrows.size()) {
      const std::size_t a = std::size_t(text.names.index);
      const bool before = history && history->unlabelled.count(keys[i]) > 0;
      if (vectorTooShortToLabel(list.arrows[a], f.arrows[a], scale, before)) {
        unlabelled.insert(keys[i]);
        continue;
      }
    }
    origin += text.offset_px * scale;
    TextLayout layout =
        layoutText(joins.joined(int(i)) ? joinedSpans(list, joins.members[i]) : text.spans, size,
                   text.align, *fonts);
    if (layout.glyphs.empty()) continue;
    const float halo = labelHalo(text, list, size).px;
    // Keep the inked box (with halo) inside the image; if it does not fit, keep its top-left.
    const float margin = halo + 1.0f;
    origin.x() = inside(layout.ink_x0 - margin, layout.ink_x1 + margin, origin.x(), float(width));
    origin.y() = inside(layout.ink_y0 - margin, layout.ink_y1 + margin, origin.y(), float(height));
    LabelBox box;
    box.box = {origin.x() + layout.ink_x0 - margin, origin.y() + layout.ink_y0 - margin,
               origin.x() + layout.ink_x1 + margin, origin.y() + layout.ink_y1 + margin};
    box.margin = margin;
    box.movable = !text.screen_space;
    if (box.movable) {
      if (joins.joined(int(i))) {
        for (const int m : joins.members[i]) box.items.push_back(list.texts[std::size_t(m)].names);
      } else if (text.names.kind != ItemKind::None) {
        box.items.push_back(text.names);
      }
      box.anchors = std::move(anchors);
    }
    if (history && box.movable) {
      const auto it = history->shifts.find(keys[i]);
      if (it != history->shifts.end()) box.previous = it->second * scale;
      const auto u = history->unsettled.find(keys[i]);
      if (u != history->unsettled.end()) box.unsettled = u->second;
    }
    boxes.push_back(box);
    plans.push_back({int(i), std::move(layout), origin, margin});
  }
  // Every drawn item is ink the labels keep off (label_ink.hpp), placed all together.
  const std::vector<InkPiece> ink = pictureInk(list, p);
  PlacementOptions placement;
  placement.still = history == nullptr;
  placement.leader_px = kLeaderMinPx;
  placement.leader_after_px = kLeaderAfterPx;
  placement.glide_px = kMaxLabelStepPx;
  const std::vector<LabelSpot> spots = placeLabels(boxes, {&ink, width, height, scale}, placement);
  std::vector<Eigen::Vector2f> shifts;
  for (const LabelSpot& s : spots) shifts.push_back(s.shift);

  if (history) {
    history->shifts.clear();
    history->unsettled.clear();
    history->unlabelled = std::move(unlabelled);
  }
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const Plan& plan = plans[k];
    const Text& text = list.texts[std::size_t(plan.text)];
    FinishedLabel label;
    label.text = plan.text;
    label.names = text.names;
    label.shift = shifts[k];
    label.origin = plan.origin + shifts[k];
    label.color = text.color;
    if (joins.joined(plan.text)) {
      // Names every axis; drawn in the colour of the most opaque one (a ghost's label is faded).
      for (const int m : joins.members[std::size_t(plan.text)]) {
        const Text& member = list.texts[std::size_t(m)];
        if (m != plan.text) label.also_names.push_back(member.names);
        if (member.color.a > label.color.a) label.color = member.color;
      }
    }
    const LabelHalo halo = labelHalo(text, list, text.size_px * scale);
    label.halo_color = halo.color;
    label.halo_px = halo.px;
    label.screen_space = text.screen_space;
    const TextLayout& layout = plan.layout;
    label.ink = {label.origin.x() + layout.ink_x0, label.origin.y() + layout.ink_y0,
                 label.origin.x() + layout.ink_x1, label.origin.y() + layout.ink_y1};
    label.glyphs.reserve(layout.glyphs.size());
    for (const PlacedGlyph& g : layout.glyphs)
      label.glyphs.push_back({g.style, g.glyph, g.codepoint, label.origin.x() + g.x,
                              label.origin.y() + g.y, g.size_px});
    if (history && !text.screen_space) {
      const std::string& key = keys[std::size_t(plan.text)];
      history->shifts[key] = shifts[k] / scale;
      if (!spots[k].settled) history->unsettled[key] = boxes[k].unsettled + 1;
    }

    // A label beyond the set distance from its item gets a leader line back to it.
    if (!text.screen_space && text.names.kind != ItemKind::None && spots[k].leader) {
      Eigen::Vector2f item_point;
      const float now = distanceToItem(label.ink, f, text.names, &item_point);
      if (std::isfinite(now)) {
        LeaderLine leader;
        leader.to = item_point;
        leader.from = {std::clamp(item_point.x(), label.ink.x0, label.ink.x1),
                       std::clamp(item_point.y(), label.ink.y0, label.ink.y1)};
        // Start a little off the ink and end a little off the item.
        const Eigen::Vector2f d = leader.to - leader.from;
        const float len = d.norm();
        if (len > 12.0f * scale) {
          leader.from += d * (2.0f * scale / len);
          leader.to -= d * (3.0f * scale / len);
          // Legible at print size: 1.7 px wide, nearly the label's colour.
          leader.half_width = 0.85f * scale;
          leader.color = text.color;
          leader.color.a *= 0.9f;
          leader.label = int(f.labels.size());
          f.leaders.push_back(leader);
        }
      }
    }
    f.labels.push_back(std::move(label));
  }
  suitLabelsToSurfaces(list);  // halo and colour for a label on a body (label_surface.hpp)
  cutBackdropUnderLabels(list, 3.0f * scale);
  f.done = true;
}

const DrawList& finishedOrCopy(const DrawList& given, std::optional<DrawList>& storage) {
  if (given.finished.done) return given;
  storage = given;
  finishPicture(*storage);
  return *storage;
}

}  // namespace kinviz::render
