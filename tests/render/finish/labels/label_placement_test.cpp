#include "render/finish/labels/label_placement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kinviz::render {
namespace {

constexpr int kW = 640, kH = 400;

Box2 box(float x, float y, float w = 40, float h = 20) {
  return {x, y, x + w, y + h};
}

Box2 moved(const Box2& b, const Eigen::Vector2f& s) {
  return {b.x0 + s.x(), b.y0 + s.y(), b.x1 + s.x(), b.y1 + s.y()};
}

float overlapArea(const Box2& a, const Box2& b) {
  const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0.0f;
}

TEST(LabelOverlap, MeasuresBoxesSegmentsAndDiscs) {
  const Box2 b = box(100, 100);  // 40 x 20
  EXPECT_FLOAT_EQ(labelOverlap(b, {box(120, 110)}, {}), 20.0f * 10.0f);
  EXPECT_FLOAT_EQ(labelOverlap(b, {box(300, 300)}, {}), 0.0f);
  LabelObstacles o;
  o.segments.push_back({{90, 110}, {200, 110}, 2.0f});  // crosses the box horizontally
  // Clipped to the box grown by the half width: 44 px long, 4 px wide, half weight.
  EXPECT_FLOAT_EQ(labelOverlap(b, {}, o), 0.5f * 44.0f * 4.0f);
  o.segments = {{{0, 0}, {50, 0}, 2.0f}};  // far away
  EXPECT_FLOAT_EQ(labelOverlap(b, {}, o), 0.0f);
  o.segments.clear();
  o.discs.push_back({{100, 100}, 4.0f});  // a quarter of its square inside
  EXPECT_NEAR(labelOverlap(b, {}, o), 0.5f * 0.785398f * 16.0f, 1e-3f);
}

TEST(PlaceLabels, ALabelOverlappingNothingStays) {
  const auto shifts = placeLabels({{box(100, 100)}, {box(300, 100)}}, {}, kW, kH);
  ASSERT_EQ(shifts.size(), 2u);
  EXPECT_EQ(shifts[0], Eigen::Vector2f::Zero());
  EXPECT_EQ(shifts[1], Eigen::Vector2f::Zero());
}

TEST(PlaceLabels, TheSecondOfTwoLabelsOnOneSpotMovesClearAndStaysNear) {
  const std::vector<LabelBox> labels = {{box(200, 200)}, {box(205, 203)}};
  const auto shifts = placeLabels(labels, {}, kW, kH);
  EXPECT_EQ(shifts[0], Eigen::Vector2f::Zero());  // first come, first placed
  const Box2 second = moved(labels[1].box, shifts[1]);
  EXPECT_EQ(overlapArea(labels[0].box, second), 0.0f);
  EXPECT_LT(shifts[1].norm(), 4 * 0.45f * 20 + 1);  // within the rings of candidates
  // The nearest clear spot: straight down or up by about the height (20 px), not sideways by
  // the width.
  EXPECT_LT(std::abs(shifts[1].x()), std::abs(shifts[1].y()));
}

TEST(PlaceLabels, FixedLabelsDoNotMoveAndMovableOnesAvoidThem) {
  const std::vector<LabelBox> labels = {{box(200, 200), true}, {box(200, 200), false}};
  const auto shifts = placeLabels(labels, {}, kW, kH);
  EXPECT_EQ(shifts[1], Eigen::Vector2f::Zero());  // the legend-like fixed label
  EXPECT_EQ(overlapArea(moved(labels[0].box, shifts[0]), labels[1].box), 0.0f);
}

TEST(PlaceLabels, ALabelOnAnArrowMovesOffIt) {
  LabelObstacles o;
  o.segments.push_back({{150, 210}, {300, 210}, 2.0f});
  o.discs.push_back({{300, 210}, 6.0f});
  const std::vector<LabelBox> labels = {{box(200, 200)}};
  const auto shifts = placeLabels(labels, o, kW, kH);
  EXPECT_GT(shifts[0].norm(), 0.0f);
  EXPECT_EQ(labelOverlap(moved(labels[0].box, shifts[0]), {}, o), 0.0f);
}

// A label may touch its own arrow (the scene view put it at the head), not another one; lying
// across its own arrow, it moves beside it.
TEST(PlaceLabels, ALabelMayTouchItsOwnArrowButNotAnother) {
  LabelObstacles o;
  o.segments.push_back({{100, 210}, {196, 210}, 2.0f, 0});
  o.discs.push_back({{197, 210}, 6.0f, 0});  // the head, just touching the label's box
  LabelBox own{box(200, 200)};
  own.owner = 0;
  EXPECT_EQ(labelOverlap(own.box, {}, o, 0), 0.0f);
  EXPECT_GT(labelOverlap(own.box, {}, o, 1), 2.0f);
  EXPECT_EQ(placeLabels({own}, o, kW, kH)[0], Eigen::Vector2f::Zero());
  own.owner = 1;
  EXPECT_NE(placeLabels({own}, o, kW, kH)[0], Eigen::Vector2f::Zero());

  LabelObstacles across;  // its own arrow runs through the middle of the label
  across.segments.push_back({{150, 210}, {300, 210}, 2.0f, 0});
  own.owner = 0;
  const Eigen::Vector2f s = placeLabels({own}, across, kW, kH)[0];
  EXPECT_GT(s.norm(), 0.0f);
  EXPECT_EQ(labelOverlap(moved(own.box, s), {}, across, -1), 0.0f);
}

// A label pushed off its spot by another arrow takes a clear spot close to the point it names
// (below, beside the point) rather than the first clear one in the fixed order (up, farther
// from it): no leader line is needed.
TEST(PlaceLabels, ADisplacedLabelTakesTheClearSpotNearestItsItemFirst) {
  const Eigen::Vector2f point(200, 200);
  LabelObstacles o;
  o.discs.push_back({point, 4.0f, 0});                      // its point
  o.segments.push_back({{205, 190}, {400, 190}, 2.0f, 1});  // another arrow across the label
  LabelBox label{box(212, 180)};
  label.owner = 0;
  const auto distance = [&](std::size_t, const Box2& b) {
    const Eigen::Vector2f q(std::clamp(point.x(), b.x0, b.x1), std::clamp(point.y(), b.y0, b.y1));
    return std::max(0.0f, (q - point).norm() - 4.0f);
  };
  // Without distances: the first clear spot in order, up and away from the point.
  const Eigen::Vector2f first = placeLabels({label}, o, kW, kH)[0];
  EXPECT_LT(first.y(), 0.0f);
  EXPECT_GT(distance(0, moved(label.box, first)), 13.0f);
  // With them: the clear spot beside the point.
  constexpr float kBeside = 26.0f;
  const Eigen::Vector2f s = placeLabels({label}, o, kW, kH, 3.0f, distance, kBeside)[0];
  const Box2 b = moved(label.box, s);
  EXPECT_LE(labelOverlap(b, {}, o, 0), 2.0f);
  EXPECT_LE(distance(0, b), 0.5f * kBeside);
  EXPECT_LT(distance(0, b), distance(0, moved(label.box, first)));
}

// A point in a crowd (a joint with its links and axes): the label's spot below right is
// covered, and so is everything near the point but a narrow slot straight above it, between two
// arrows. The rings of shifts around the preferred spot miss the slot; going round the point
// (ItemAnchor) finds it: the label stays beside the point, no leader line needed.
TEST(PlaceLabels, ALabelInACrowdGoesRoundItsPointToTheFreeSlot) {
  const Eigen::Vector2f point(200, 200);
  LabelObstacles o;
  o.discs.push_back({point, 4.0f, 0});
  o.segments.push_back({{192.5f, 196}, {192.5f, 60}, 2.0f, 1});  // the slot's left side
  o.segments.push_back({{207.5f, 196}, {207.5f, 60}, 2.0f, 2});  // its right side
  o.segments.push_back({{200, 200}, {360, 200}, 2.0f, 3});       // right
  o.segments.push_back({{200, 200}, {40, 200}, 2.0f, 4});        // left
  o.segments.push_back({{200, 200}, {200, 360}, 2.0f, 5});       // down
  o.segments.push_back({{200, 200}, {320, 320}, 2.0f, 6});       // down right
  o.segments.push_back({{200, 200}, {80, 320}, 2.0f, 7});        // down left
  o.discs.push_back({{240, 165}, 30.0f, 8});                     // markers beside the slot
  o.discs.push_back({{160, 165}, 30.0f, 9});
  o.discs.push_back({{200, 245}, 42.0f, 10});  // and below the point
  LabelBox label{box(204, 204, 10, 14)};
  label.owner = 0;
  const auto distance = [&](std::size_t, const Box2& b) {
    const Eigen::Vector2f q(std::clamp(point.x(), b.x0, b.x1), std::clamp(point.y(), b.y0, b.y1));
    return std::max(0.0f, (q - point).norm() - 4.0f);
  };
  constexpr float kBeside = 26.0f;
  const Eigen::Vector2f rings = placeLabels({label}, o, kW, kH, 3.0f, distance, kBeside)[0];
  label.item = ItemAnchor{point, 4.0f};
  const Eigen::Vector2f round = placeLabels({label}, o, kW, kH, 3.0f, distance, kBeside)[0];
  const Box2 b = moved(label.box, round);
  EXPECT_LE(labelOverlap(b, {}, o, 0), 2.0f);
  EXPECT_LE(distance(0, b), 0.5f * kBeside);
  EXPECT_GT(distance(0, moved(label.box, rings)), kBeside);
  // In the slot above the point.
  EXPECT_GT(b.x0, 192.5f);
  EXPECT_LT(b.x1, 207.5f);
  EXPECT_LT(b.y1, point.y());
}

TEST(ConvexHull, KeepsTheOutlineAndCoveredAreaClipsItToTheBox) {
  // A square with a point inside and one on an edge: the hull is the four corners.
  const std::vector<Eigen::Vector2f> hull =
      convexHull({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}, {5, 0}});
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_FLOAT_EQ(coveredArea(box(-5, -5, 10, 10), hull), 25.0f);  // a corner
  EXPECT_FLOAT_EQ(coveredArea(box(2, 2, 4, 4), hull), 16.0f);      // inside
  EXPECT_FLOAT_EQ(coveredArea(box(20, 20), hull), 0.0f);           // apart
  // A diamond: the box over its right half covers half of it.
  const auto diamond = convexHull({{0, -10}, {10, 0}, {0, 10}, {-10, 0}});
  EXPECT_NEAR(coveredArea(box(0, -20, 40, 40), diamond), 100.0f, 1e-3f);
}

// A label on a thin link moves beside it when a clear spot is near; a label on a large solid
// (the disc of a rotating frame) stays where the scene view put it.
TEST(PlaceLabels, SolidsAreLeftWhenASpotNearbyIsClearElseTheLabelStays) {
  LabelObstacles thin;
  thin.solids.push_back(convexHull({{100, 205}, {400, 205}, {400, 215}, {100, 215}}));
  const std::vector<LabelBox> on_link = {{box(200, 200)}};
  const auto moved_off = placeLabels(on_link, thin, kW, kH);
  EXPECT_GT(moved_off[0].norm(), 0.0f);
  EXPECT_LT(coveredArea(moved(on_link[0].box, moved_off[0]), thin.solids[0]), 40.0f);

  LabelObstacles disc;
  disc.solids.push_back(convexHull({{50, 50}, {450, 50}, {450, 380}, {50, 380}}));
  EXPECT_EQ(placeLabels(on_link, disc, kW, kH)[0], Eigen::Vector2f::Zero());
}

// The label of a short arrow at the tip of a cone (spinning_top's omega_IB'' on the z_I axis):
// its preferred spot is on the axis, and the spots close to the arrow straddle the cone's
// outline. A still takes a spot beside the arrow clear of the cone; an animation the nearer one
// on the cone (the body carries it along from frame to frame).
TEST(PlaceLabels, AStillPrefersAClearSpotBesideItsItemToANearerOneOnASolid) {
  const Eigen::Vector2f tip(200, 260);
  LabelObstacles o;
  o.segments.push_back({tip, {200, 220}, 2.0f, 0});              // its arrow, short
  o.segments.push_back({tip, {200, 80}, 2.0f, 1});               // the axis it lies on
  o.segments.push_back({tip, {260, 80}, 2.0f, 2});               // another arrow from the tip
  o.segments.push_back({tip, {320, 320}, 2.0f, 3});              // and one down the right
  o.solids.push_back(convexHull({tip, {60, 100}, {340, 100}}));  // the cone, tip down
  LabelBox frame_name{box(175, 264, 20, 20)};                    // "I" below the tip, fixed
  frame_name.movable = false;
  LabelBox label{box(180, 195)};  // above the arrow's head, on the axis
  label.owner = 0;
  const std::vector<LabelBox> labels = {frame_name, label};
  const auto distance = [&](std::size_t k, const Box2& b) {
    if (k != 1) return 0.0f;
    // From the box to the arrow's segment x = 200, y in [220, 260].
    const float dx = std::max({b.x0 - 200.0f, 200.0f - b.x1, 0.0f});
    const float dy = std::max({b.y0 - 260.0f, 220.0f - b.y1, 0.0f});
    return std::hypot(dx, dy);
  };
  constexpr float kBeside = 26.0f;
  const float area = 40.0f * 20.0f;
  const auto place = [&](bool still) {
    return moved(label.box, placeLabels(labels, o, kW, kH, 3.0f, distance, kBeside, still).at(1));
  };
  const Box2 in_still = place(true), in_animation = place(false);
  for (const Box2& b : {in_still, in_animation}) {
    EXPECT_LE(labelOverlap(b, {frame_name.box}, o, 0), 2.0f);  // clear of the axis and arrows
    EXPECT_LE(distance(1, b), kBeside);                        // beside its arrow
  }
  EXPECT_LE(coveredArea(in_still, o.solids[0]), 0.05f * area);
  EXPECT_GT(coveredArea(in_animation, o.solids[0]), 0.05f * area);
  EXPECT_LE(distance(1, in_animation), 0.5f * kBeside);
}

TEST(PlaceLabels, ShiftedLabelsStayInsideTheImage) {
  // Two labels stacked in the top-left corner: the second cannot go up or left.
  const std::vector<LabelBox> labels = {{box(0, 0)}, {box(0, 0)}};
  const auto shifts = placeLabels(labels, {}, kW, kH);
  const Box2 b = moved(labels[1].box, shifts[1]);
  EXPECT_GE(b.x0, 0.0f);
  EXPECT_GE(b.y0, 0.0f);
  EXPECT_EQ(overlapArea(labels[0].box, b), 0.0f);
}

TEST(PlaceLabels, ManyLabelsOverlapLessAndTheSameInputGivesTheSameShifts) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> x(150, 250), y(150, 250);
  std::vector<LabelBox> labels;
  for (int i = 0; i < 12; ++i) labels.push_back({box(x(rng), y(rng), 30, 16)});
  const auto shifts = placeLabels(labels, {}, kW, kH);
  EXPECT_EQ(placeLabels(labels, {}, kW, kH), shifts);
  float before = 0, after = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      before += overlapArea(labels[i].box, labels[j].box);
      after += overlapArea(moved(labels[i].box, shifts[i]), moved(labels[j].box, shifts[j]));
    }
  }
  EXPECT_LT(after, 0.1f * before);
}

}  // namespace
}  // namespace kinviz::render
