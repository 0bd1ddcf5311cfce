// The label census (label_census.hpp) on small pictures made by hand, and the labels of every
// built-in example's still figure and of the crowded scenes (tests/scenes: a three-link velocity
// sum, a wheel in a ring with five rim points, a car with construction lines to its ICR, a
// labelled stroboscope) at 640x400 and 1280x800: none covers ink, none is beyond the set distance
// without a leader line; in every frame of the crowded scenes' animations no label covers its own
// item. CPU only, on the finished draw list.
#include "render/finish/labels/label_census.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "render/finish/picture.hpp"
#include "tests/example_names.hpp"
#include "tests/render/finished_still.hpp"
#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

namespace fs = std::filesystem;

// An arrow from (-1, 0) to (1, 0) (200 px long across the picture's middle) and a label naming
// it, anchored at the world point `at` (100 px per unit) with no offset.
DrawList arrowWithLabel(const Eigen::Vector3f& at, bool names_it = true) {
  DrawList list = orthographicPicture(400, 300);
  Arrow a;
  a.tail = {-1, 0, 0};
  a.head = {1, 0, 0};
  list.arrows.push_back(a);
  Text t;
  t.spans = {{"v", Script::Normal, false, false, true}};
  t.anchor = at;
  t.names = names_it ? ItemRef{ItemKind::Arrow, 0} : ItemRef{};
  list.texts.push_back(t);
  return list;
}

// The census of a label placed where it was put: the finishing pass would move it, so the
// finished label is moved back to its anchor.
LabelCensus censusAtAnchor(DrawList list) {
  finishPicture(list);
  FinishedLabel& l = list.finished.labels.at(0);
  const Eigen::Vector2f s = l.shift;
  l.origin -= s;
  l.ink = {l.ink.x0 - s.x(), l.ink.y0 - s.y(), l.ink.x1 - s.x(), l.ink.y1 - s.y()};
  l.shift.setZero();
  list.finished.leaders.clear();
  return labelCensus(list);
}

TEST(LabelCensus, CountsALabelOnItsOwnArrowOnAnotherAndClear) {
  const LabelCensus own = censusAtAnchor(arrowWithLabel({0, -0.05f, 0}));
  EXPECT_EQ(own.labels, 1);
  EXPECT_EQ(own.over_own, 1);
  EXPECT_EQ(own.over_other, 0);
  DrawList other = arrowWithLabel({0, -0.05f, 0});
  other.texts[0].names = {ItemKind::Arrow, 1};
  Arrow b = other.arrows[0];
  b.tail = {-1, -1, 0};
  b.head = {1, -1, 0};
  other.arrows.push_back(b);  // the one it names, far below
  const LabelCensus on_other = censusAtAnchor(other);
  EXPECT_EQ(on_other.over_own, 0);
  EXPECT_EQ(on_other.over_other, 1);
  EXPECT_EQ(on_other.beyond, 0);  // 100 px from the arrow it names, but where it was put
  const LabelCensus clear = censusAtAnchor(arrowWithLabel({0, 0.3f, 0}));
  EXPECT_EQ(clear.over_own + clear.over_other + clear.beyond, 0);
}

// A label moved beyond the set distance from its item (26 px from its ink, and 8 px farther than
// where it was put) without a leader line is beyond; with one, or within it, it is not.
TEST(LabelCensus, CountsALabelMovedBeyondTheSetDistanceWithoutALeader) {
  for (const float moved : {10.0f, 40.0f}) {
    DrawList list = arrowWithLabel({0, 0.12f, 0});  // its baseline 12 px above the arrow
    finishPicture(list);
    FinishedLabel& l = list.finished.labels.at(0);
    ASSERT_TRUE(list.finished.leaders.empty());
    l.ink.y0 -= moved, l.ink.y1 -= moved, l.origin.y() -= moved, l.shift.y() -= moved;
    EXPECT_EQ(labelCensus(list).beyond, moved > 30.0f ? 1 : 0) << moved;
    LeaderLine leader;
    leader.label = 0;
    list.finished.leaders.push_back(leader);
    EXPECT_EQ(labelCensus(list).beyond, 0);
    EXPECT_EQ(labelCensus(list).leaders, 1);
  }
}

TEST(LabelCensus, CountsTwoLabelsOnEachOtherAndAcrossASolidsEdge) {
  DrawList list = arrowWithLabel({0, 0.5f, 0});
  Text second = list.texts[0];
  second.names = {};
  list.texts.push_back(second);
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 2u);
  list.finished.labels[1].ink = list.finished.labels[0].ink;  // on top of the first
  EXPECT_EQ(labelCensus(list).over_other, 2);

  // A label across the edge of a box (a solid); wholly inside it, on its face, it is clear.
  for (const float y : {0.6f, 0.0f}) {
    DrawList solid = orthographicPicture(400, 300);
    Mesh m;
    m.shape = Shape::Box;
    m.size = {2.0f, 1.2f, 0.1f};
    m.pose.translation() = Eigen::Vector3f(0, y, 0);
    solid.meshes.push_back(m);
    Text t;
    t.spans = {{"label", Script::Normal, false, false, true}};
    solid.texts.push_back(t);
    finishPicture(solid);
    solid.finished.labels.at(0).shift.setZero();
    FinishedLabel& l = solid.finished.labels[0];
    const float h = l.ink.y1 - l.ink.y0;
    l.ink.y0 = 150.0f - 0.5f * h, l.ink.y1 = 150.0f + 0.5f * h;  // centred on y = 0
    EXPECT_EQ(labelCensus(solid).over_other, y != 0.0f ? 1 : 0) << y;
  }
}

TEST(LabelCensus, CountsAJumpButNotAGlideOrAMoveWithTheItem) {
  DrawList a = arrowWithLabel({0, 0.3f, 0}), b = a;
  finishPicture(a);
  finishPicture(b);
  float largest = 0;
  EXPECT_EQ(labelJumps(a, b, &largest), 0);
  b.finished.labels[0].origin += Eigen::Vector2f(3, 0);  // a glide
  EXPECT_EQ(labelJumps(a, b), 0);
  b.finished.labels[0].origin += Eigen::Vector2f(9, 0);  // a jump
  EXPECT_EQ(labelJumps(a, b, &largest), 1);
  EXPECT_NEAR(largest, 12.0f, 1e-3f);
  // The anchor moved as far: no jump.
  DrawList c = arrowWithLabel({0.12f, 0.3f, 0});
  finishPicture(c);
  c.finished.labels[0].origin = b.finished.labels[0].origin;
  EXPECT_EQ(labelJumps(a, c), 0);
}

std::vector<std::pair<std::string, fs::path>> examplesAndCrowdedScenes() {
  std::vector<std::pair<std::string, fs::path>> out;
  const fs::path root(KINVIZ_SOURCE_DIR);
  for (const std::string& name : test_support::exampleNames())
    out.push_back({name, root / "assets" / "scenes" / (name + ".yaml")});
  for (const char* name :
       {"crowded_three_link", "crowded_wheel_ring", "crowded_car", "crowded_strobe"})
    out.push_back({name, root / "tests" / "scenes" / (std::string(name) + ".yaml")});
  return out;
}

ViewOptions sized(int width, int height) {
  ViewOptions o;
  o.width = width;
  o.height = height;
  return o;
}

TEST(LabelCensus, NoLabelOfAStillFigureCoversInk) {
  for (const auto& [name, path] : examplesAndCrowdedScenes()) {
    const Scene scene = loadSceneFile(path.string());
    for (const auto& [w, h] : {std::pair{640, 400}, std::pair{1280, 800}}) {
      SCOPED_TRACE(name + " " + std::to_string(w) + "x" + std::to_string(h));
      const DrawList list = finishedFigure(scene, sized(w, h));
      const LabelCensus c = labelCensus(list);
      EXPECT_GT(c.labels, 0);
      EXPECT_EQ(c.over_own, 0) << labelsOverInk(list);
      EXPECT_EQ(c.over_other, 0) << labelsOverInk(list);
      EXPECT_EQ(c.beyond, 0);
    }
  }
}

TEST(LabelCensus, NoLabelOfACrowdedAnimationCoversItsOwnItemInAnyFrame) {
  const fs::path root(KINVIZ_SOURCE_DIR);
  for (const char* name :
       {"crowded_three_link", "crowded_wheel_ring", "crowded_car", "crowded_strobe"}) {
    SCOPED_TRACE(name);
    const Scene scene =
        loadSceneFile((root / "tests" / "scenes" / (std::string(name) + ".yaml")).string());
    const SceneView view(scene, sized(640, 400));
    const int total = std::max(
        1, int(std::floor((scene.model.end_time - scene.model.start_time) * scene.fps + 1e-9)));
    Data data(scene.model);
    LabelHistory history;
    for (int k = 0; k < total; ++k) {
      evaluate(scene.model, data, scene.model.start_time + double(k) / scene.fps);
      DrawList list = view.build(data);
      finishPicture(list, &history);
      const LabelCensus c = labelCensus(list);
      EXPECT_EQ(c.over_own, 0) << "frame " << k << "\n" << labelsOverInk(list);
      EXPECT_EQ(c.beyond, 0) << "frame " << k;
    }
  }
}

}  // namespace
}  // namespace kinviz::render
