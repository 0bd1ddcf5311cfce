// The finishing pass on real scenes, on the CPU only (no GL): every label names its own item
// and stays beside it or gets a leader line, covers its own item in no frame, the legend keeps
// its corner over a whole render, and labels seldom jump from frame to frame. The built-in
// examples are the YAML files of assets/scenes. The per-example counts are printed ("label
// jump: ...") and noted in docs/architecture.md.

#include "render/finish/picture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "render/finish/convex_polygon.hpp"
#include "render/finish/labels/label_census.hpp"
#include "render/finish/labels/label_placement.hpp"
#include "render/finish/screen_geometry.hpp"
#include "render/framing/framing_items.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"
#include "tests/example_names.hpp"
#include "tests/render/finished_still.hpp"

namespace kinviz::render {
namespace {

using test_support::exampleNames;

namespace fs = std::filesystem;

// Farthest a label without a leader may be from its item (pixels at scale 1, as distanceToItem
// measures from the ink box to the item's line): the scene view puts labels 5 to 25 px from what
// they name (a frame's name below the origin of its axes); placement may move one to 26 px from
// its item's ink (kLeaderMinPx) before it gets a leader, which is a little more from its line
// at a wide arrow head.
constexpr float kBesidePx = 32.0f;

// A jump of a label's placement from one frame to the next: more than a fast glide (pixels at
// scale 1).
constexpr float kGlide = 3.0f * kMaxLabelStepPx + 0.5f;

Scene example(const std::string& name) {
  return loadSceneFile(
      (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml")).string());
}

ViewOptions smallView() {
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  return o;
}

// The frames of a whole render of the scene, finished in order with one label history, as
// `kinviz render` does.
std::vector<DrawList> animation(const Scene& scene, const ViewOptions& options) {
  const SceneView view(scene, options);
  const int total = std::max(
      1, int(std::floor((scene.model.end_time - scene.model.start_time) * scene.fps + 1e-9)));
  std::vector<DrawList> frames;
  Data data(scene.model);
  LabelHistory history;
  for (int k = 0; k < total; ++k) {
    evaluate(scene.model, data, scene.model.start_time + double(k) / scene.fps);
    frames.push_back(view.build(data));
    finishPicture(frames.back(), &history);
  }
  return frames;
}

bool near(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return (a - b).norm() <= 1e-4f * (1.0f + a.norm());
}

// The anchor of a label is where the scene view puts labels of that item: an arrow's head,
// middle or tail (a frame's name at its first axis), a marker's centre.
bool anchoredAtItsItem(const DrawList& list, const Text& text) {
  const ItemRef r = text.names;
  if (r.kind == ItemKind::Arrow) {
    const Arrow& a = list.arrows.at(std::size_t(r.index));
    return near(text.anchor, a.head) || near(text.anchor, a.tail) ||
           near(text.anchor, 0.5f * (a.tail + a.head));
  }
  if (r.kind == ItemKind::Marker)
    return near(text.anchor, list.markers.at(std::size_t(r.index)).position);
  if (r.kind == ItemKind::Polyline) return std::size_t(r.index) < list.polylines.size();
  return false;
}

bool hasLeader(const FinishedPicture& f, std::size_t label) {
  return std::any_of(f.leaders.begin(), f.leaders.end(),
                     [&](const LeaderLine& l) { return l.label == int(label); });
}

// Checks one finished frame: every label names its own item and lies beside it or has a
// leader. Returns the largest distance of a label without leader from its item.
float checkLabels(const DrawList& list, const std::string& where) {
  float farthest = 0;
  const FinishedPicture& f = list.finished;
  EXPECT_TRUE(f.done);
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const FinishedLabel& label = f.labels[i];
    const Text& text = list.texts.at(std::size_t(label.text));
    const std::string what = where + " label " + plainText(text.spans);
    EXPECT_TRUE(label.names == text.names) << what;
    // Inside the image.
    EXPECT_GE(label.ink.x0, -0.5f) << what;
    EXPECT_GE(label.ink.y0, -0.5f) << what;
    EXPECT_LE(label.ink.x1, float(list.width) + 0.5f) << what;
    EXPECT_LE(label.ink.y1, float(list.height) + 0.5f) << what;
    if (text.screen_space) continue;
    EXPECT_NE(text.names.kind, ItemKind::None) << what << " names no item";
    if (text.names.kind == ItemKind::None) continue;
    EXPECT_TRUE(anchoredAtItsItem(list, text)) << what << " is not anchored at the item it names";
    // From the nearest of the items it names (one label for coinciding axes names them all).
    float d = distanceToItem(label.ink, f, text.names);
    for (const ItemRef& r : label.also_names) d = std::min(d, distanceToItem(label.ink, f, r));
    if (!std::isfinite(d)) continue;  // its item is not on screen (an arrow seen end on)
    if (!hasLeader(f, i)) {
      EXPECT_LE(d, kBesidePx * list.scale) << what << " is " << d << " px from its item";
      farthest = std::max(farthest, d);
    }
  }
  // No label covers its own item; none is beyond the set distance without a leader line.
  const LabelCensus census = labelCensus(list);
  EXPECT_EQ(census.over_own, 0) << where << "\n" << labelsOverInk(list);
  EXPECT_EQ(census.beyond, 0) << where;
  return farthest;
}

// How many world-anchored labels of a finished frame lie on ink that is not theirs: another
// label's glyphs, or an arrow or marker they do not name (their ink boxes, less a pixel and a
// half on every side at scale 1, touch: grazing does not count).
int labelsOnOtherInk(const DrawList& list) {
  const FinishedPicture& f = list.finished;
  const float graze = 1.5f * list.scale;
  const auto meet = [](const Box2& a, const Box2& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
  };
  int on = 0;
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const FinishedLabel& l = f.labels[i];
    if (l.screen_space) continue;
    const Box2 ink{l.ink.x0 + graze, l.ink.y0 + graze, l.ink.x1 - graze, l.ink.y1 - graze};
    bool covers = false;
    for (std::size_t j = 0; j < f.labels.size() && !covers; ++j)
      covers = j != i && meet(ink, f.labels[j].ink);
    for (std::size_t k = 0; k < f.arrows.size() && !covers; ++k) {
      const ItemRef r{ItemKind::Arrow, int(k)};
      covers = !(r == l.names) && distanceToItem(ink, f, r) <= 0.0f;
    }
    for (std::size_t k = 0; k < f.markers.size() && !covers; ++k) {
      const ItemRef r{ItemKind::Marker, int(k)};
      covers = !(r == l.names) && distanceToItem(ink, f, r) <= 0.0f;
    }
    on += covers;
  }
  return on;
}

// The outlines of the opaque solids of a finished picture in pixels, as label placement sees
// them (the convex hull of each solid's silhouette points).
std::vector<std::vector<Eigen::Vector2f>> solidOutlines(const DrawList& list) {
  const Projector p(list);
  std::vector<std::vector<Eigen::Vector2f>> outlines;
  for (const Mesh& m : list.meshes) {
    if (m.color.a < 1.0f) continue;
    std::vector<Eigen::Vector2f> px;
    for (const Eigen::Vector3f& q : silhouettePoints(m, list.camera)) {
      const ScreenPoint s = p.project(q);
      if (s.valid) px.push_back(s.px);
    }
    if (px.size() >= 3) outlines.push_back(convexHull(std::move(px)));
  }
  return outlines;
}

// The fraction of a label's ink box that solids cover (at most 1).
float onSolids(const FinishedLabel& l, const std::vector<std::vector<Eigen::Vector2f>>& solids) {
  const float area = (l.ink.x1 - l.ink.x0) * (l.ink.y1 - l.ink.y0);
  float covered = 0;
  for (const auto& hull : solids) covered += coveredArea(l.ink, hull);
  return area > 0 ? std::min(1.0f, covered / area) : 0.0f;
}

// How many world-anchored labels straddle a solid's outline: partly on it, partly off (a
// tenth to nine tenths of the ink box on solids).
int labelsAcrossOutlines(const DrawList& list) {
  const auto solids = solidOutlines(list);
  int across = 0;
  for (const FinishedLabel& l : list.finished.labels) {
    if (l.screen_space) continue;
    const float on = onSolids(l, solids);
    across += on > 0.1f && on < 0.9f ? 1 : 0;
  }
  return across;
}

// The legend's corner: left or right, top or bottom.
int legendCorner(const DrawList& list) {
  for (const Text& t : list.texts) {
    if (!t.screen_space) continue;
    return (t.anchor.x() > 0.5f * float(list.width) ? 2 : 0) +
           (t.anchor.y() > 0.5f * float(list.height) ? 1 : 0);
  }
  return -1;
}

TEST(FinishPicture, EveryExampleLabelsItsOwnItemsKeepsTheLegendAndSeldomJumpsALabel) {
  // leaders: leader lines over all frames; leader fr.: frames with one; on ink: labels on
  // another label, arrow or marker over all frames.
  std::printf("label jump: %-21s %7s %12s %6s %13s %8s %7s %7s\n", "example", "frames",
              "shift jump", "jumps", "beyond item", "leaders", "ldr fr.", "on ink");
  std::size_t all_frames = 0, all_leader_frames = 0, all_on_ink = 0, all_jumps = 0;
  std::size_t all_label_frames = 0;
  for (const std::string& name : exampleNames()) {
    SCOPED_TRACE(name);
    const Scene scene = example(name);
    const std::vector<DrawList> frames = animation(scene, smallView());
    float max_shift_jump = 0, max_label_jump = 0;
    std::size_t label_frames = 0, jumps = 0;
    std::size_t leaders = 0, leader_frames = 0, on_ink = 0;
    int corner = -1;  // of the first frame with a legend (it lists only what is drawn)
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const DrawList& list = frames[k];
      checkLabels(list, name + " frame " + std::to_string(k));
      leaders += list.finished.leaders.size();
      leader_frames += list.finished.leaders.empty() ? 0 : 1;
      on_ink += std::size_t(labelsOnOtherInk(list));
      const int c = legendCorner(list);
      if (corner < 0) corner = c;
      if (c >= 0) {
        EXPECT_EQ(c, corner) << "frame " << k;
      }
      if (k == 0) continue;
      // The same label in consecutive frames: its shift and its place relative to its anchor.
      const DrawList& prev = frames[k - 1];
      const Projector pp(prev), pk(list);
      std::map<std::string, const FinishedLabel*> before;
      for (const FinishedLabel& l : prev.finished.labels)
        if (!l.screen_space) before[labelKey(prev, l.text)] = &l;
      for (const FinishedLabel& l : list.finished.labels) {
        if (l.screen_space) continue;
        const auto it = before.find(labelKey(list, l.text));
        if (it == before.end()) continue;
        const FinishedLabel& b = *it->second;
        const float jump = (l.shift - b.shift).norm();
        max_shift_jump = std::max(max_shift_jump, jump);
        ++label_frames;
        if (jump > kGlide) ++jumps;
        const ScreenPoint a0 = pp.project(prev.texts[std::size_t(b.text)].anchor);
        const ScreenPoint a1 = pk.project(list.texts[std::size_t(l.text)].anchor);
        if (!a0.valid || !a1.valid) continue;
        // How much farther the label moved than the point it is anchored at (a label kept
        // inside the image while its item runs off moves less, not more).
        const float beyond = (l.origin - b.origin).norm() - (a1.px - a0.px).norm();
        max_label_jump = std::max(max_label_jump, beyond);
      }
    }
    std::printf("label jump: %-21s %7zu %9.2f px %6zu %10.2f px %8zu %7zu %7zu\n", name.c_str(),
                frames.size(), double(max_shift_jump), jumps, double(max_label_jump), leaders,
                leader_frames, on_ink);
    all_frames += frames.size();
    all_leader_frames += leader_frames;
    all_on_ink += on_ink;
    all_jumps += jumps;
    all_label_frames += label_frames;
  }
  std::printf("label jump: %-21s %7zu %15s %6zu %18s %7zu %7zu\n", "all", all_frames, "", all_jumps,
              "", all_leader_frames, all_on_ink);
  // Labels sit beside their items, off every drawn item (their own in every frame, checked in
  // checkLabels): a leader line is rare, in 0.2% of the frames (11 of 5051); a label on another
  // label, arrow or marker is too (254 label-frames, 0.05 per frame: mostly an item passing
  // over a label for a frame or two, which it glides off rather than jump); and a label's
  // placement jumps (moves farther than a fast glide, 9 px) in 0.9% of the label-frames (423 of
  // 46,769: off its own item at once, off other ink after a few frames). The bounds below are
  // those figures with a little room.
  if (test_support::checksEveryExample()) {
    EXPECT_LE(double(all_leader_frames), 0.005 * double(all_frames));
    EXPECT_LE(double(all_on_ink), 0.06 * double(all_frames));
    EXPECT_LE(double(all_jumps), 0.012 * double(all_label_frames));
  }
}

TEST(FinishPicture, AStillFigureOfEveryExampleLabelsItsOwnItems) {
  for (const std::string& name : exampleNames()) {
    SCOPED_TRACE(name);
    const Scene scene = example(name);
    ViewOptions o = smallView();
    o.scale = 2.0f;
    o.width *= 2;
    o.height *= 2;
    const SceneView view(scene, o);
    Data now(scene.model);
    evaluate(scene.model, now,
             scene.figure_times.empty() ? scene.model.start_time : scene.figure_times.back());
    DrawList list = view.buildFigure(now);
    finishPicture(list);
    checkLabels(list, name + " figure");
    // A still is placed with no history to keep: no label on other ink.
    EXPECT_EQ(labelsOnOtherInk(list), 0) << labelsOverInk(list);
    // Every label on the picture is in the math typography (serif; label_markup.hpp).
    for (const Text& t : list.texts)
      for (const TextSpan& span : t.spans)
        if (!t.screen_space && span.text != " ") {
          EXPECT_TRUE(span.serif) << plainText(t.spans) << ": " << span.text;
        }
    std::printf("still leaders: %-21s %zu, labels across a solid's outline: %d\n", name.c_str(),
                list.finished.leaders.size(), labelsAcrossOutlines(list));
  }
}

// The precession rate at the tip of the spinning tops (omega_IB'' of spinning_top, omega_IB' of
// spinning_top_dynamics) is a short arrow on the z_I axis, where the cone's outline, the axes
// and the spin arrow meet: its label in the still (as the gallery draws it) lies clear of the
// cone, beside its arrow, without a leader line.
TEST(FinishPicture, TheSpinningTopsPrecessionLabelIsClearOfTheConeBesideItsArrow) {
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"spinning_top", "\u03c9_IB\u2033"},
        {"spinning_top_dynamics", "\u03c9_IB\u2032"}}) {
    SCOPED_TRACE(name);
    const Scene scene = example(name);
    ViewOptions o;
    o.width = 960;
    o.height = 600;
    const DrawList list = finishedStill(scene, o);
    const auto solids = solidOutlines(list);
    int found = 0;
    for (std::size_t i = 0; i < list.finished.labels.size(); ++i) {
      const FinishedLabel& l = list.finished.labels[i];
      if (plainText(list.texts[std::size_t(l.text)].spans) != text) continue;
      ++found;
      EXPECT_LE(onSolids(l, solids), 0.05f);
      EXPECT_LE(distanceToItem(l.ink, list.finished, l.names), kLeaderMinPx);
      EXPECT_FALSE(hasLeader(list.finished, i));
    }
    EXPECT_EQ(found, 1);
  }
}

// The copied v_P of two_link's velocity sum names the copy at Q, not the v_P arrow at P.
TEST(FinishPicture, TheCopiedVelocityOfAVelocitySumNamesItsCopy) {
  const Scene scene = example("two_link");
  const SceneView view(scene, smallView());
  Data now(scene.model);
  evaluate(scene.model, now, 0.7);
  DrawList list = view.build(now);
  finishPicture(list);
  const int Q = scene.model.pointIndex("Q");
  const Eigen::Vector3f q = pointState(scene.model, now, Q).I_r_OP.cast<float>();
  int copies = 0;
  for (const Text& t : list.texts) {
    if (plainText(t.spans) != "v_P" || t.names.kind != ItemKind::Arrow) continue;
    const Arrow& a = list.arrows.at(std::size_t(t.names.index));
    if ((a.tail.head<2>() - q.head<2>()).norm() < 1e-5f) {
      ++copies;
      EXPECT_TRUE(near(t.anchor, 0.5f * (a.tail + a.head)));
    }
  }
  EXPECT_EQ(copies, 1);
}

// A wheel with six rim points, each with its velocity: every v_Pk names the arrow at Pk, and
// every label is beside its own item (the defect: v_P1 sat on P6).
constexpr const char* kSixRimPoints = R"(name: six_rim_points
parameters: {R: 0.5}
time: {start: 0, end: 2, fps: 15}
frames:
  - name: W
    joint: {type: revolute, axis: z, coordinate: phi, motion: "-2*t"}
points:
  - {name: P1, frame: W, position: [R, 0, 0]}
  - {name: P2, frame: W, position: [0.25, 0.4330127, 0]}
  - {name: P3, frame: W, position: [-0.25, 0.4330127, 0]}
  - {name: P4, frame: W, position: [-0.5, 0, 0]}
  - {name: P5, frame: W, position: [-0.25, -0.4330127, 0]}
  - {name: P6, frame: W, position: [0.25, -0.4330127, 0]}
bodies:
  - {frame: W, shape: cylinder, radius: 0.5, length: 0.05, color: "#b8c4d4"}
show:
  frames: [W]
  points: [P1, P2, P3, P4, P5, P6]
  velocity: [P1, P2, P3, P4, P5, P6]
  scale: {velocity: 0.3}
)";

TEST(FinishPicture, SixRimPointsEachVelocityLabelNamesTheArrowAtItsPoint) {
  const Scene scene = parseScene(kSixRimPoints, "six_rim_points.yaml");
  for (const DrawList& list : animation(scene, smallView())) {
    checkLabels(list, "six rim points");
    for (const Text& t : list.texts) {
      const std::string s = plainText(t.spans);
      if (s.rfind("v_P", 0) != 0) continue;
      ASSERT_EQ(t.names.kind, ItemKind::Arrow) << s;
      const Arrow& a = list.arrows.at(std::size_t(t.names.index));
      EXPECT_EQ(a.quantity, Quantity::Velocity) << s;
      // The arrow starts at the point the label's subscript names.
      // (P1 is set as P with the subscript 1: "v_P_1" in plain text.)
      std::string name = s.substr(2);
      name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
      const int p = scene.model.pointIndex(name);
      ASSERT_GE(p, 0) << s;
      EXPECT_TRUE(near(t.anchor, a.head)) << s;
    }
  }
}

TEST(FinishPicture, ALabelMovedAwayFromItsItemGetsALeaderLine) {
  // Many labels on one point: all but the first have to move; those that find no room round the
  // point end up far away, and a leader joins each of them to its marker.
  DrawList list;
  list.width = 400;
  list.height = 300;
  list.camera.projection = Projection::Orthographic;
  list.camera.half_height = 1.5f;
  Marker m;
  m.position = {0, 0, 0};
  list.markers.push_back(m);
  for (int i = 0; i < 16; ++i) {
    Text t;
    t.spans = {{"label" + std::to_string(i), Script::Normal, false, false}};
    t.anchor = m.position;
    t.offset_px = {10, -10};
    t.names = {ItemKind::Marker, 0};
    list.texts.push_back(t);
  }
  finishPicture(list);
  const FinishedPicture& f = list.finished;
  ASSERT_EQ(f.labels.size(), 16u);
  int leaders = 0;
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const float d = distanceToItem(f.labels[i].ink, f, f.labels[i].names);
    if (hasLeader(f, i)) {
      ++leaders;
      EXPECT_GT(d, kLeaderMinPx);
    } else {
      EXPECT_LE(d, kBesidePx);
    }
  }
  EXPECT_GT(leaders, 0);
  for (const LeaderLine& l : f.leaders) {
    // From the label's box towards the marker.
    const Box2& ink = f.labels[std::size_t(l.label)].ink;
    EXPECT_LT((l.to - f.markers[0].centre).norm(), (l.from - f.markers[0].centre).norm());
    EXPECT_LE(distanceToItem(ink, f, {ItemKind::Marker, 0}), (l.from - f.markers[0].centre).norm());
  }
}

TEST(FinishPicture, LabelsKeepOffEveryLineButTheGroundGridsThinLines) {
  // A free label on a line: it moves off any line (a construction line, a trace, an annotation,
  // the grid's axis) but stays on a thin line of the ground grid, which gives way under it.
  for (const int kind : {0, 1, 2}) {  // a line, the grid's axis, a thin grid line
    DrawList list;
    list.width = 400;
    list.height = 300;
    list.camera.projection = Projection::Orthographic;
    list.camera.half_height = 1.5f;
    Polyline line;
    line.points = {{-1, 0, 0}, {1, 0, 0}};
    line.backdrop = kind != 0;
    line.width_px = kind == 2 ? 1.0f : 1.6f;
    list.polylines.push_back(line);
    if (kind != 0) {
      Polyline other = line;  // the grid's other lines: one thin, one as wide as the axis
      other.width_px = 2.6f - line.width_px;
      other.points = {{-1, 1, 0}, {1, 1, 0}};
      list.polylines.push_back(other);
    }
    Text t;
    t.spans = {{"text", Script::Normal, false, false}};
    t.anchor = {0, 0, 0};
    t.offset_px = {0, 6};
    list.texts.push_back(t);
    finishPicture(list);
    ASSERT_EQ(list.finished.labels.size(), 1u);
    const Box2& ink = list.finished.labels[0].ink;
    const float y = 150.0f;
    EXPECT_EQ(ink.y0 <= y && y <= ink.y1, kind == 2) << kind;
  }
}

TEST(FinishPicture, GlyphsAreAtAbsolutePixelsAndTheSameListGivesTheSamePicture) {
  const Scene scene = example("one_link");
  const SceneView view(scene, smallView());
  Data now(scene.model);
  evaluate(scene.model, now, 0.4);
  DrawList a = view.build(now), b = a;
  finishPicture(a);
  finishPicture(b);
  ASSERT_EQ(a.finished.labels.size(), b.finished.labels.size());
  for (std::size_t i = 0; i < a.finished.labels.size(); ++i) {
    const FinishedLabel& l = a.finished.labels[i];
    ASSERT_FALSE(l.glyphs.empty());
    EXPECT_EQ(l.glyphs.size(), b.finished.labels[i].glyphs.size());
    EXPECT_EQ(l.origin, b.finished.labels[i].origin);
    // The first glyph's pen is at the label's origin or left of it (centred / right text).
    EXPECT_LE(l.glyphs.front().x, l.origin.x() + 0.01f);
    EXPECT_GE(l.ink.x1, l.ink.x0);
  }
}

}  // namespace
}  // namespace kinviz::render
