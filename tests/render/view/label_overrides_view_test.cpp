// `labels:` of the scene file on every labelled item (render/view/label_overrides_view.hpp):
// a point's and a position vector's label re-worded or left off like the generated ones, and
// placement hints (a side in TikZ's words, an offset) kept in the finished picture, on the side
// asked for even where the spot there is taken. Scenes are real YAML, finished on the CPU.

#include <gtest/gtest.h>

#include <string>

#include "render/text/label_markup.hpp"
#include "tests/render/finished_still.hpp"

namespace kinviz::render {
namespace {

// A two-link arm: O, P, Q and the vectors r_OP, r_PQ, the velocity of Q.
constexpr const char* kArm = R"(
frames:
  - name: F1
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "0.5"}
  - name: F2
    parent: F1
    position: [1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.9 + 0.3*t"}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [1, 0, 0]}
  - {name: Q, frame: F2, position: [0.8, 0, 0]}
vectors:
  - {from: O, to: P}
  - {from: P, to: Q}
show:
  points: [O, P, Q]
  velocity: [Q]
  scale: {velocity: 0.3}
)";

// Three points on a fixed frame, P in the middle of the picture: every side of P is clear.
constexpr const char* kLone = R"(
frames:
  - {name: F1, position: [1, 0.4, 0]}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1}
  - {name: R, frame: F1, position: [1, 0.4, 0]}
show:
  frames: []
  points: [O, P, R]
)";

Scene lone(const std::string& labels) {
  return parseScene(std::string(kLone) + "labels:\n" + labels, "lone.yaml");
}

ViewOptions options() {
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  return o;
}

const FinishedLabel* labelOf(const DrawList& list, const std::string& key) {
  for (const FinishedLabel& l : list.finished.labels)
    if (list.texts.at(std::size_t(l.text)).item_key == key) return &l;
  return nullptr;
}

Eigen::Vector2f pixelOf(const DrawList& list, const std::string& point_key) {
  for (const Text& t : list.texts)
    if (t.item_key == point_key) return list.finished.markers.at(std::size_t(t.names.index)).centre;
  ADD_FAILURE() << "no " << point_key;
  return {0, 0};
}

Scene arm(const std::string& labels) {
  return parseScene(std::string(kArm) + "labels:\n" + labels, "arm.yaml");
}

TEST(LabelOverrides, APointsAndAVectorsLabelAreReWordedOrLeftOff) {
  const DrawList list = finishedStill(arm("  point.P: \"A\"\n  vector.r_OP: \"l_1\"\n"
                                          "  point.O: false\n  vector.r_PQ: false\n"),
                                      options());
  ASSERT_NE(labelOf(list, "point.P"), nullptr);
  EXPECT_EQ(plainText(list.texts.at(std::size_t(labelOf(list, "point.P")->text)).spans), "A");
  ASSERT_NE(labelOf(list, "vector.r_OP"), nullptr);
  EXPECT_EQ(plainText(list.texts.at(std::size_t(labelOf(list, "vector.r_OP")->text)).spans), "l_1");
  EXPECT_EQ(labelOf(list, "point.O"), nullptr);
  EXPECT_EQ(labelOf(list, "vector.r_PQ"), nullptr);
  EXPECT_NE(labelOf(list, "point.Q"), nullptr);
}

// Each of the eight sides: the label's ink lies wholly on that side of the point.
TEST(LabelOverrides, ALabelGoesOnTheSideAskedFor) {
  for (const std::string side : {"above", "below", "left", "right", "above left", "above right",
                                 "below left", "below right"}) {
    SCOPED_TRACE(side);
    const DrawList list = finishedStill(lone("  point.P: {side: " + side + "}\n"), options());
    const FinishedLabel* l = labelOf(list, "point.P");
    ASSERT_NE(l, nullptr);
    const Eigen::Vector2f at = pixelOf(list, "point.P");
    const bool above = side.find("above") != std::string::npos;
    const bool below = side.find("below") != std::string::npos;
    const bool left = side.find("left") != std::string::npos;
    const bool right = side.find("right") != std::string::npos;
    if (above) {
      EXPECT_LE(l->ink.y1, at.y() + 0.5f);
    }
    if (below) {
      EXPECT_GE(l->ink.y0, at.y() - 0.5f);
    }
    if (left) {
      EXPECT_LE(l->ink.x1, at.x() + 0.5f);
    }
    if (right) {
      EXPECT_GE(l->ink.x0, at.x() - 0.5f);
    }
    if (!left && !right) {
      EXPECT_NEAR(0.5f * (l->ink.x0 + l->ink.x1), at.x(), 12.0f);
    }
    if (!above && !below) {
      EXPECT_NEAR(0.5f * (l->ink.y0 + l->ink.y1), at.y(), 12.0f);
    }
  }
}

// "below" where the link P-Q runs down from P would cover it: the label stays below P, at the
// nearest clear spot there, and covers no ink.
TEST(LabelOverrides, ASideWhoseSpotIsTakenGivesTheNearestClearSpotOnThatSide) {
  std::string yaml = kArm;
  yaml.replace(yaml.find("motion: \"0.9 + 0.3*t\""), 21, "motion: \"-2.07\"");
  const Scene scene = parseScene(yaml + "labels:\n  point.P: {side: below}\n", "arm.yaml");
  const DrawList list = finishedStill(scene, options());
  const FinishedLabel* l = labelOf(list, "point.P");
  ASSERT_NE(l, nullptr);
  const Eigen::Vector2f at = pixelOf(list, "point.P");
  EXPECT_GE(l->ink.y0, at.y() - 0.5f);
  EXPECT_GT(l->shift.norm(), 1.0f) << "the spot straight below P lies on the link";
}

// An offset moves the label by that many pixels (x right, y down) from the side's spot.
TEST(LabelOverrides, AnOffsetMovesTheLabelFromItsSpot) {
  const DrawList plain = finishedStill(lone("  point.P: {side: below}\n"), options());
  const DrawList moved =
      finishedStill(lone("  point.P: {side: below, offset: [-10, 6]}\n"), options());
  const FinishedLabel* a = labelOf(plain, "point.P");
  const FinishedLabel* b = labelOf(moved, "point.P");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->ink.x0 - a->ink.x0, -10.0f, 0.01f);
  EXPECT_NEAR(b->ink.y0 - a->ink.y0, 6.0f, 0.01f);
}

TEST(LabelOverrides, AnUnknownSideIsAnErrorThatListsTheSides) {
  try {
    arm("  point.P: {side: abov}\n");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arm.yaml:21:19:"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'above'?"), std::string::npos) << what;
    EXPECT_NE(what.find("below right"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace kinviz::render
