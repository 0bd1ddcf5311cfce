// One label for coinciding axes, on the finished draw list (no GL): two frame axes drawn on one
// another get one label "z_I = z_B′" at their shared tip, naming both arrows; axes a little
// apart, axes in line only along the line of sight and coinciding vectors that are not axes keep
// their own labels; in an animation a joined pair holds within twice the tolerance.

#include "render/finish/labels/label_join.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/finish/picture.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/view_options.hpp"

#include "tests/render/finished_still.hpp"
#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

namespace fs = std::filesystem;

// A frame axis from tail to head, labelled `markup` beyond its head as the scene view labels
// axes.
void addAxis(DrawList& list, const Eigen::Vector3f& tail, const Eigen::Vector3f& head,
             const std::string& markup, Quantity quantity = Quantity::FrameAxis) {
  Arrow a;
  a.tail = tail;
  a.head = head;
  a.quantity = quantity;
  list.arrows.push_back(a);
  Text t;
  t.spans = parseLabel(markup);
  t.anchor = head;
  t.offset_px = {14, 6};
  t.names = {ItemKind::Arrow, int(list.arrows.size() - 1)};
  list.texts.push_back(t);
}

// The label's text from its glyphs (UTF-8).
std::string glyphText(const FinishedLabel& label) {
  std::string out;
  for (const FinishedGlyph& g : label.glyphs) {
    const char32_t c = g.codepoint;
    if (c < 0x80) {
      out += char(c);
    } else if (c < 0x800) {
      out += char(0xC0 | (c >> 6));
      out += char(0x80 | (c & 0x3F));
    } else {
      out += char(0xE0 | (c >> 12));
      out += char(0x80 | ((c >> 6) & 0x3F));
      out += char(0x80 | (c & 0x3F));
    }
  }
  return out;
}

TEST(LabelJoin, TwoCoincidingAxesGetOneLabelNamingBothAtTheirTip) {
  DrawList list = orthographicPicture(400, 300);
  addAxis(list, {0, 0, 0}, {0, 1, 0}, "z_I");
  addAxis(list, {0, 0, 0}, {0, 1, 0}, "z_B'");
  DrawList alone = orthographicPicture(400, 300);
  addAxis(alone, {0, 0, 0}, {0, 1, 0}, "z_I");
  finishPicture(list);
  finishPicture(alone);
  ASSERT_EQ(list.finished.labels.size(), 1u);
  const FinishedLabel& label = list.finished.labels[0];
  EXPECT_EQ(label.names, (ItemRef{ItemKind::Arrow, 0}));
  ASSERT_EQ(label.also_names.size(), 1u);
  EXPECT_EQ(label.also_names[0], (ItemRef{ItemKind::Arrow, 1}));
  EXPECT_EQ(glyphText(label), "zI=zB\u2032");  // a space has no glyph
  // Where the first axis's label alone would be: beyond the shared tip.
  ASSERT_EQ(alone.finished.labels.size(), 1u);
  EXPECT_NEAR(label.origin.x(), alone.finished.labels[0].origin.x(), 0.01f);
  EXPECT_NEAR(label.origin.y(), alone.finished.labels[0].origin.y(), 0.01f);
  const Eigen::Vector2f tip = list.finished.arrows[0].tip;
  EXPECT_GT(label.ink.x0, tip.x());
  EXPECT_LT(label.ink.x0 - tip.x(), 20.0f);
  EXPECT_LT(std::abs(0.5f * (label.ink.y0 + label.ink.y1) - tip.y()), 12.0f);
}

TEST(LabelJoin, ThreeCoincidingAxesGetOneLabelInListOrder) {
  DrawList list = orthographicPicture(400, 300);
  addAxis(list, {0, 0, 0}, {1, 0, 0}, "x_I");
  addAxis(list, {0, 0, 0}, {0, 1, 0}, "y_I");
  addAxis(list, {0, 0, 0}, {1, 0, 0}, "x_B'");
  addAxis(list, {0, 0, 0}, {1, 0, 0}, "x_B''");
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 2u);
  const FinishedLabel& x = list.finished.labels[0];
  EXPECT_EQ(glyphText(x), "xI=xB\u2032=xB\u2033");
  ASSERT_EQ(x.also_names.size(), 2u);
  EXPECT_EQ(x.also_names[0].index, 2);
  EXPECT_EQ(x.also_names[1].index, 3);
  EXPECT_EQ(glyphText(list.finished.labels[1]), "yI");
  EXPECT_TRUE(list.finished.labels[1].also_names.empty());
}

TEST(LabelJoin, AFramesNameIsNotJoinedWithItsAxes) {
  // A frame's name names its first axis but is anchored at the axis's tail.
  DrawList list = orthographicPicture(400, 300);
  addAxis(list, {0, 0, 0}, {1, 0, 0}, "x_I");
  addAxis(list, {0, 0, 0}, {1, 0, 0}, "x_B");
  Text name = list.texts[0];
  name.spans = parseLabel("I");
  name.anchor = {0, 0, 0};
  list.texts.push_back(name);
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 2u);
  EXPECT_EQ(glyphText(list.finished.labels[0]), "xI=xB");
  EXPECT_EQ(glyphText(list.finished.labels[1]), "I");
  EXPECT_TRUE(list.finished.labels[1].also_names.empty());
}

TEST(LabelJoin, AxesAPixelOrADegreeApartKeepTheirLabels) {
  // 100 px per world unit: 0.02 is 2 px, 2 degrees over 100 px is 3.5 px at the tip.
  const float c = std::cos(0.035f), s = std::sin(0.035f);
  for (const Eigen::Vector3f& other :
       {Eigen::Vector3f(0.02f, 1, 0), Eigen::Vector3f(s, c, 0), Eigen::Vector3f(0, 1.03f, 0)}) {
    DrawList list = orthographicPicture(400, 300);
    addAxis(list, {0, 0, 0}, {0, 1, 0}, "z_I");
    addAxis(list, other.x() == 0.02f ? Eigen::Vector3f(0.02f, 0, 0) : Eigen::Vector3f::Zero(),
            other, "z_B'");
    finishPicture(list);
    EXPECT_EQ(list.finished.labels.size(), 2u) << other.transpose();
  }
  // Within the tolerance: half a pixel and half a degree.
  DrawList list = orthographicPicture(400, 300);
  addAxis(list, {0, 0, 0}, {0, 1, 0}, "z_I");
  addAxis(list, {0.005f, 0, 0}, {0.005f + std::sin(0.003f), std::cos(0.003f), 0}, "z_B'");
  finishPicture(list);
  EXPECT_EQ(list.finished.labels.size(), 1u);
}

TEST(LabelJoin, ADashedAxisWhoseArrowIsItsHeadJoinsTheSolidAxisUnderIt) {
  // A ghost frame's dashed axis: a polyline shaft and an arrow that is only the head.
  DrawList list = orthographicPicture(400, 300);
  addAxis(list, {0, 0, 0}, {0, 1, 0}, "z_I");
  addAxis(list, {0, 0.86f, 0}, {0, 1, 0}, "z_B'");
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 1u);
  EXPECT_EQ(list.finished.labels[0].also_names.size(), 1u);
  // A head-only arrow beside the axis (not on it) is another axis.
  DrawList apart = orthographicPicture(400, 300);
  addAxis(apart, {0, 0, 0}, {0, 1, 0}, "z_I");
  addAxis(apart, {0.05f, 0.86f, 0}, {0, 1, 0}, "z_B'");
  finishPicture(apart);
  EXPECT_EQ(apart.finished.labels.size(), 2u);
}

TEST(LabelJoin, AxesInLineOnlyAlongTheLineOfSightOrNotAxesStayApart) {
  // The same pixels, one axis a unit behind the other (the camera looks down -z).
  DrawList behind = orthographicPicture(400, 300);
  addAxis(behind, {0, 0, 0}, {1, 0, 0}, "x_I");
  addAxis(behind, {0, 0, -1}, {1, 0, -1}, "x_B");
  finishPicture(behind);
  ASSERT_EQ(behind.finished.arrows[0].tip, behind.finished.arrows[1].tip);
  EXPECT_EQ(behind.finished.labels.size(), 2u);
  // Two velocities drawn alike are two quantities: two labels.
  DrawList vectors = orthographicPicture(400, 300);
  addAxis(vectors, {0, 0, 0}, {1, 0, 0}, "v_P", Quantity::Velocity);
  addAxis(vectors, {0, 0, 0}, {1, 0, 0}, "v_Q", Quantity::Velocity);
  finishPicture(vectors);
  EXPECT_EQ(vectors.finished.labels.size(), 2u);
}

TEST(LabelJoin, InAnAnimationAJoinedPairHoldsWithinTwiceTheTolerance) {
  // Frame 0: coinciding; frame 1: 1.5 px apart at the tail (over the tolerance, within twice
  // it); frame 2: 3 px apart.
  LabelHistory history;
  std::vector<std::size_t> counts;
  for (const float dx : {0.0f, 0.015f, 0.03f}) {
    DrawList list = orthographicPicture(400, 300);
    addAxis(list, {0, 0, 0}, {0, 1, 0}, "z_I");
    addAxis(list, {dx, 0, 0}, {dx, 1, 0}, "z_B'");
    finishPicture(list, &history);
    counts.push_back(list.finished.labels.size());
  }
  EXPECT_EQ(counts, (std::vector<std::size_t>{1, 1, 2}));
  // Without the history the second frame is two labels.
  DrawList still = orthographicPicture(400, 300);
  addAxis(still, {0, 0, 0}, {0, 1, 0}, "z_I");
  addAxis(still, {0.015f, 0, 0}, {0.015f, 1, 0}, "z_B'");
  finishPicture(still);
  EXPECT_EQ(still.finished.labels.size(), 2u);
}

// Every pair of lettered frame axes that coincide on the finished picture is one label, and
// every joined label's arrows coincide.
void expectJoinsExactly(const DrawList& list, const std::string& what) {
  const FinishedPicture& f = list.finished;
  std::vector<int> label_of(list.arrows.size(), -1);
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const FinishedLabel& l = f.labels[i];
    // An axis letter (anchored at the tip), not a frame's name (at its first axis's tail).
    if (l.names.kind != ItemKind::Arrow ||
        list.texts[std::size_t(l.text)].anchor != list.arrows[std::size_t(l.names.index)].head)
      continue;
    label_of[std::size_t(l.names.index)] = int(i);
    for (const ItemRef& r : l.also_names) {
      ASSERT_EQ(r.kind, ItemKind::Arrow) << what;
      label_of[std::size_t(r.index)] = int(i);
      EXPECT_TRUE(arrowsCoincide(list, l.names.index, r.index)) << what;
    }
  }
  for (std::size_t a = 0; a < list.arrows.size(); ++a) {
    for (std::size_t b = a + 1; b < list.arrows.size(); ++b) {
      const bool axes = list.arrows[a].quantity == Quantity::FrameAxis &&
                        list.arrows[b].quantity == Quantity::FrameAxis;
      if (label_of[a] < 0 || label_of[b] < 0 || !axes || !arrowsCoincide(list, int(a), int(b)))
        continue;
      EXPECT_EQ(label_of[a], label_of[b]) << what << ": arrows " << a << " and " << b;
    }
  }
}

DrawList still(const std::string& name, double t) {
  const Scene scene = loadSceneFile(
      (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml")).string());
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  return finishedStill(scene, o, t);
}

int joinedLabels(const DrawList& list) {
  int n = 0;
  for (const FinishedLabel& l : list.finished.labels) n += l.also_names.empty() ? 0 : 1;
  return n;
}

TEST(LabelJoin, EulerSequencesAndARotatingFrameAtRestJoinTheirCoincidingAxes) {
  // z-x-z at its end: z_I = z_B' (first turn about z), x_B' = x_B'' (about x'), z_B'' = z_B.
  const DrawList euler = still("euler_zxz", 3.5);
  expectJoinsExactly(euler, "euler_zxz");
  EXPECT_EQ(joinedLabels(euler), 3);
  // z-y-x: z_I = z_B', y_B' = y_B'', x_B'' = x_B.
  const DrawList tait = still("tait_bryan_zyx", 3.5);
  expectJoinsExactly(tait, "tait_bryan_zyx");
  EXPECT_EQ(joinedLabels(tait), 3);
  // A frame rotating about z, at t = 0: x_I = x_B, y_I = y_B (z points at the eye: a symbol).
  const DrawList rotating = still("rotating_frame", 0.0);
  expectJoinsExactly(rotating, "rotating_frame");
  EXPECT_EQ(joinedLabels(rotating), 2);
  // Once it has turned, none.
  EXPECT_EQ(joinedLabels(still("rotating_frame", 0.9)), 0);
}

}  // namespace
}  // namespace kinviz::render
