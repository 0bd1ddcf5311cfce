#include "render/finish/labels/label_placement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "render/finish/convex_polygon.hpp"

namespace kinviz::render {
namespace {

constexpr int kW = 640, kH = 400;
// The halo margin of the labels below: their ink is the box less 3 px.
constexpr float kMargin = 3.0f;

Box2 box(float x, float y, float w = 40, float h = 20) {
  return {x, y, x + w, y + h};
}

Box2 moved(const Box2& b, const Eigen::Vector2f& s) {
  return {b.x0 + s.x(), b.y0 + s.y(), b.x1 + s.x(), b.y1 + s.y()};
}

Box2 inkOf(const Box2& b) {
  return {b.x0 + kMargin, b.y0 + kMargin, b.x1 - kMargin, b.y1 - kMargin};
}

float overlapArea(const Box2& a, const Box2& b) {
  const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0.0f;
}

InkPiece piece(std::vector<Eigen::Vector2f> polygon, ItemRef item) {
  InkPiece p;
  p.bounds = boundsOf(polygon);
  p.core = polygon;
  p.polygon = std::move(polygon);
  p.item = item;
  return p;
}

ItemRef arrow(int k) {
  return {ItemKind::Arrow, k};
}

// A label at `b` naming `items`, anchored at `at` (the item's reach there `radius`).
LabelBox label(const Box2& b, std::vector<ItemRef> items = {},
               std::optional<ItemAnchor> at = std::nullopt) {
  LabelBox l;
  l.box = b;
  l.margin = kMargin;
  l.items = std::move(items);
  if (at) l.anchors.push_back(*at);
  return l;
}

// Whether the label's ink box (less the 1 px graze) meets any of the pieces.
bool onInk(const Box2& b, const std::vector<InkPiece>& ink) {
  const Box2 i = inkOf(b);
  const Box2 core{i.x0 + 1, i.y0 + 1, i.x1 - 1, i.y1 - 1};
  return std::any_of(ink.begin(), ink.end(),
                     [&](const InkPiece& p) { return boxMeetsInk(core, p); });
}

std::vector<LabelSpot> place(const std::vector<LabelBox>& labels, const std::vector<InkPiece>& ink,
                             bool still = true) {
  PlacementOptions o;
  o.still = still;
  return placeLabels(labels, {&ink, kW, kH, 1.0f}, o);
}

TEST(PlaceLabels, ALabelOverlappingNothingStays) {
  const std::vector<InkPiece> ink;
  const auto spots = place({label(box(100, 100)), label(box(300, 100))}, ink);
  ASSERT_EQ(spots.size(), 2u);
  for (const LabelSpot& s : spots) {
    EXPECT_EQ(s.shift, Eigen::Vector2f::Zero());
    EXPECT_FALSE(s.leader);
    EXPECT_TRUE(s.settled);
  }
}

TEST(PlaceLabels, TheSecondOfTwoLabelsOnOneSpotMovesClearAndStaysNear) {
  const std::vector<LabelBox> labels = {label(box(200, 200)), label(box(205, 203))};
  const auto spots = place(labels, {});
  const Box2 a = moved(labels[0].box, spots[0].shift), b = moved(labels[1].box, spots[1].shift);
  EXPECT_EQ(overlapArea(inkOf(a), inkOf(b)), 0.0f);
  // One of them moved, by about a label's height, not far.
  EXPECT_LT(spots[0].shift.norm() + spots[1].shift.norm(), 30.0f);
}

TEST(PlaceLabels, FixedLabelsDoNotMoveAndMovableOnesAvoidThem) {
  LabelBox legend = label(box(200, 200));
  legend.movable = false;
  const std::vector<LabelBox> labels = {label(box(200, 200)), legend};
  const auto spots = place(labels, {});
  EXPECT_EQ(spots[1].shift, Eigen::Vector2f::Zero());
  EXPECT_EQ(overlapArea(inkOf(moved(labels[0].box, spots[0].shift)), inkOf(labels[1].box)), 0.0f);
}

// A velocity's label across its own arrow (the copied v_P of a velocity sum, labelled at its
// middle): it moves beside the arrow, off it, within the set distance (no leader line).
TEST(PlaceLabels, ALabelAcrossItsOwnArrowMovesBesideIt) {
  const std::vector<InkPiece> ink = {piece(thickSegment({100, 210}, {300, 210}, 3.0f), arrow(0))};
  const LabelBox l = label(box(180, 200), {arrow(0)}, ItemAnchor{{200, 210}, 3.0f});
  ASSERT_TRUE(onInk(l.box, ink));
  const LabelSpot s = place({l}, ink).at(0);
  const Box2 b = moved(l.box, s.shift);
  EXPECT_FALSE(onInk(b, ink));
  EXPECT_FALSE(s.leader);
  EXPECT_LE(distanceToOwnInk(inkOf(b), ink, {0}), 8.0f);
}

TEST(PlaceLabels, ALabelOnAnotherItemMovesOffIt) {
  const std::vector<InkPiece> ink = {piece(thickSegment({150, 210}, {300, 210}, 2.0f), arrow(1)),
                                     piece(discPolygon({120, 240}, 4.0f), {ItemKind::Marker, 0})};
  const LabelBox l = label(box(200, 200), {{ItemKind::Marker, 0}}, ItemAnchor{{120, 240}, 4.0f});
  const LabelSpot s = place({l}, ink).at(0);
  EXPECT_FALSE(onInk(moved(l.box, s.shift), ink));
}

// Two labels and few clear spots: the first label's cheapest spot is the second's only one.
// Placed one after another in the order given, the second would cover ink; placed together,
// the first takes its other spot.
TEST(PlaceLabels, LabelsAreChosenTogetherNotOneAfterAnother) {
  // Ink everywhere round the two labels' spots but for two slots of a label's size (and a few
  // px round them): one straight above the first label's spot, one at both spots.
  std::vector<InkPiece> ink;
  const Box2 slot_up = box(234, 157), slot_shared = box(240, 180);
  for (int y = 100; y < 340; y += 4)
    for (int x = 140; x < 380; x += 4) {
      const Box2 cell{float(x), float(y), float(x + 1), float(y + 1)};
      bool free = false;
      for (const Box2& s : {slot_up, slot_shared})
        free = free || (overlapArea(cell, {s.x0 - 5, s.y0 - 5, s.x1 + 5, s.y1 + 5}) > 0);
      if (!free)
        ink.push_back(piece({{cell.x0, cell.y0}, {cell.x1, cell.y0}, {cell.x1, cell.y1}},
                            {ItemKind::Polyline, 0}));
    }
  // The first label's preferred spot is the shared slot shifted a little; the second's too.
  const LabelBox first = label(moved(slot_shared, {-6, 4}));
  const LabelBox second = label(moved(slot_shared, {4, 6}));
  const auto spots = place({first, second}, ink);
  const Box2 a = moved(first.box, spots[0].shift), b = moved(second.box, spots[1].shift);
  EXPECT_FALSE(onInk(a, ink));
  EXPECT_FALSE(onInk(b, ink));
  EXPECT_EQ(overlapArea(inkOf(a), inkOf(b)), 0.0f);
}

// A point in a crowd (a joint with its links and axes): the label's spot below right is
// covered, and so is everything near the point but a narrow slot straight above it, between two
// arrows: going round the point (ItemAnchor) finds it, no leader line needed.
TEST(PlaceLabels, ALabelInACrowdGoesRoundItsPointToTheFreeSlot) {
  const Eigen::Vector2f point(200, 200);
  const ItemRef marker{ItemKind::Marker, 0};
  std::vector<InkPiece> ink = {piece(discPolygon(point, 4.0f), marker)};
  int k = 1;
  for (const auto& [a, b] : std::vector<std::pair<Eigen::Vector2f, Eigen::Vector2f>>{
           {{190.5f, 196}, {190.5f, 60}},  // the slot's left side
           {{209.5f, 196}, {209.5f, 60}},  // its right side
           {{200, 200}, {360, 200}},
           {{200, 200}, {40, 200}},
           {{200, 200}, {200, 360}},
           {{200, 200}, {320, 320}},
           {{200, 200}, {80, 320}}})
    ink.push_back(piece(thickSegment(a, b, 2.0f), arrow(k++)));
  ink.push_back(piece(discPolygon({240, 160}, 28.0f), {ItemKind::Marker, 1}));
  ink.push_back(piece(discPolygon({160, 160}, 28.0f), {ItemKind::Marker, 2}));
  const LabelBox l = label(box(204, 204, 12, 16), {marker}, ItemAnchor{point, 4.0f});
  const LabelSpot s = place({l}, ink).at(0);
  const Box2 b = moved(l.box, s.shift);
  EXPECT_FALSE(onInk(b, ink));
  EXPECT_FALSE(s.leader);
  EXPECT_GT(b.x0 + kMargin, 190.5f);
  EXPECT_LT(b.x1 - kMargin, 209.5f);
  EXPECT_LT(b.y1, point.y());
}

// No clear spot within the set distance: a clear one farther, flagged for a leader line.
TEST(PlaceLabels, ALabelWithNoClearSpotNearGoesFartherWithALeader) {
  const Eigen::Vector2f point(300, 200);
  const ItemRef marker{ItemKind::Marker, 0};
  std::vector<InkPiece> ink = {piece(discPolygon(point, 4.0f), marker)};
  // A solid block of lines round the point, 40 px each way.
  for (int y = 160; y <= 240; y += 3)
    ink.push_back(
        piece(thickSegment({250, float(y)}, {350, float(y)}, 1.0f), {ItemKind::Polyline, 0}));
  const LabelBox l = label(box(306, 206, 30, 16), {marker}, ItemAnchor{point, 4.0f});
  const LabelSpot s = place({l}, ink).at(0);
  EXPECT_FALSE(onInk(moved(l.box, s.shift), ink));
  EXPECT_TRUE(s.leader);
  EXPECT_FALSE(s.settled);
}

TEST(PlaceLabels, ShiftedLabelsStayInsideTheImage) {
  const auto spots = place({label(box(0, 0)), label(box(0, 0))}, {});
  for (int i = 0; i < 2; ++i) {
    const Box2 b = moved(box(0, 0), spots[std::size_t(i)].shift);
    EXPECT_GE(b.x0, 0.0f);
    EXPECT_GE(b.y0, 0.0f);
  }
  EXPECT_EQ(
      overlapArea(inkOf(moved(box(0, 0), spots[0].shift)), inkOf(moved(box(0, 0), spots[1].shift))),
      0.0f);
}

TEST(PlaceLabels, ManyLabelsEndClearAndTheSameInputGivesTheSameSpots) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> x(150, 250), y(150, 250);
  std::vector<LabelBox> labels;
  for (int i = 0; i < 12; ++i) labels.push_back(label(box(x(rng), y(rng), 30, 16)));
  const auto spots = place(labels, {});
  const auto again = place(labels, {});
  float after = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(spots[i].shift, again[i].shift);
    for (std::size_t j = 0; j < i; ++j)
      after += overlapArea(inkOf(moved(labels[i].box, spots[i].shift)),
                           inkOf(moved(labels[j].box, spots[j].shift)));
  }
  EXPECT_EQ(after, 0.0f);
}

// In an animation a label keeps its previous spot while it stays clear (it does not jump home),
// gliding home by at most glide_px a frame.
TEST(PlaceLabels, AnAnimatedLabelGlidesHomeFromItsPreviousSpot) {
  LabelBox l = label(box(200, 200));
  l.previous = Eigen::Vector2f(0, -30);
  const LabelSpot s = place({l}, {}, /*still=*/false).at(0);
  EXPECT_LE((s.shift - *l.previous).norm(), 3.0f + 1e-3f);
  EXPECT_LT(s.shift.norm(), 30.0f);  // towards home
  EXPECT_TRUE(place({l}, {}, /*still=*/true).at(0).shift.isZero());
}

// Its own arrow turning into its spot: it jumps off at once (never lies across its own item);
// another item coming over it: it stays for a frame (gliding, the item has usually passed in
// a frame or two) and jumps only when it has been unsettled for a few frames.
TEST(PlaceLabels, AnAnimatedLabelJumpsOffItsOwnItemAtOnceAndOffAnotherLater) {
  const Box2 b = box(200, 200, 40, 20);
  const Eigen::Vector2f previous(0, 0);
  for (const bool own : {true, false}) {
    // A wide band (a body) across the label and far round it: no glide gets clear of it.
    const std::vector<InkPiece> ink = {
        piece(thickSegment({100, 210}, {340, 210}, 20.0f), own ? arrow(0) : arrow(1))};
    LabelBox l = label(b, {arrow(0)}, ItemAnchor{{150, 210}, 20.0f});
    l.previous = previous;
    const LabelSpot first = place({l}, ink, /*still=*/false).at(0);
    if (own) {
      EXPECT_FALSE(onInk(moved(b, first.shift), ink));
    } else {
      EXPECT_LE((first.shift - previous).norm(), 9.0f + 1e-3f);  // at most a fast glide
      EXPECT_FALSE(first.settled);
      l.unsettled = 3;
      EXPECT_FALSE(onInk(moved(b, place({l}, ink, /*still=*/false).at(0).shift), ink));
    }
  }
}

}  // namespace
}  // namespace kinviz::render
