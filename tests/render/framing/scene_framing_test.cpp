// Auto-framing of the built-in examples (render/framing/scene_framing.cpp), on the CPU: in every
// frame of a render and in every still figure, every finished item (arrows with their heads,
// markers, lines, solids) lies inside the image with the scene's margin and every label is at
// its own spot, not pushed in from the border; a still figure's content touches the margin on
// one axis (no needlessly empty margins); a render's framing is the same in every frame; hiding
// a layer or zooming frames again. Scenes that fix their camera's size are left alone.
// Instantaneous centres and centrodes run off to infinity and are drawn where they fall, so these
// checks leave them out.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "render/finish/picture.hpp"
#include "render/framing/crop.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"
#include "tests/example_names.hpp"
#include "tests/render/finished_still.hpp"

namespace kinviz::render {
namespace {

using test_support::exampleNames;

namespace fs = std::filesystem;

Scene example(const std::string& name) {
  return loadSceneFile(
      (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml")).string());
}

ViewOptions view(int w, int h) {
  ViewOptions o;
  o.width = w;
  o.height = h;
  o.layers.icr = o.layers.centrodes = false;  // left out of the framing (see above)
  return o;
}

float marginOf(const Scene& scene, const DrawList& list) {
  return float(scene.camera.margin * double(std::min(list.width, list.height)));
}

// The ink box of the finished items other than labels, and whether every label is at the spot
// its text asks for (its projected anchor plus offset, moved only by placement).
struct Check {
  std::optional<Box2> items;
  std::string clamped;  ///< the first label that was pushed in from the border
};

Check check(const DrawList& list) {
  DrawList items_only = list;
  items_only.finished.labels.clear();
  items_only.finished.leaders.clear();
  Check c;
  c.items = contentBox(items_only);
  for (const FinishedLabel& label : list.finished.labels) {
    const Text& t = list.texts[std::size_t(label.text)];
    if (t.screen_space) continue;
    const Eigen::Vector3f p = list.camera.project(t.anchor, list.width, list.height);
    const Eigen::Vector2f wanted = p.head<2>() + t.offset_px * list.scale;
    if ((label.origin - label.shift - wanted).norm() > 0.01f && c.clamped.empty())
      c.clamped = plainText(t.spans);
  }
  return c;
}

void expectInside(const Check& c, const DrawList& list, float margin, const std::string& what) {
  EXPECT_EQ(c.clamped, "") << what << ": a label was kept inside the image by force";
  ASSERT_TRUE(c.items) << what;
  // contentBox clips to the image: an item across the border would show as touching it.
  const float tol = 0.6f * list.scale;
  EXPECT_GE(c.items->x0, margin - tol) << what;
  EXPECT_GE(c.items->y0, margin - tol) << what;
  EXPECT_LE(c.items->x1, float(list.width) - margin + tol) << what;
  EXPECT_LE(c.items->y1, float(list.height) - margin + tol) << what;
}

TEST(SceneFraming, EveryStillFigureFitsItsContentInsideTheMarginAndFillsOneAxis) {
  for (const std::string& name : exampleNames()) {
    const Scene scene = example(name);
    if (scene.camera.eye || scene.camera.half_height) continue;  // the scene frames itself
    if (scene.camera.focus) continue;  // framed on one part: framing_focus_test.cpp
    for (const auto& [w, h] : {std::pair{960, 600}, std::pair{600, 600}}) {
      SceneView sv(scene, view(w, h));
      Data now(scene.model);
      const std::vector<double> times = scene.figure_times.empty()
                                            ? std::vector<double>{scene.model.start_time}
                                            : scene.figure_times;
      std::vector<Data> ghost_data(times.size() - 1, Data(scene.model));
      std::vector<const Data*> ghosts;
      for (std::size_t g = 0; g + 1 < times.size(); ++g) {
        evaluate(scene.model, ghost_data[g], times[g]);
        ghosts.push_back(&ghost_data[g]);
      }
      evaluate(scene.model, now, times.back());
      sv.frameFor(now, ghosts);
      DrawList list = sv.buildFigure(now, ghosts);
      finishPicture(list);
      const std::string what = name + " figure " + std::to_string(w) + "x" + std::to_string(h);
      const float margin = marginOf(scene, list);
      const Check c = check(list);
      expectInside(c, list, margin, what);
      // Labels count too, at their own spots (placement may move one inwards): the whole
      // content touches the margin on both sides of one axis.
      Box2 b = *c.items;
      for (const FinishedLabel& l : list.finished.labels) {
        if (l.screen_space) continue;
        b.x0 = std::min(b.x0, l.ink.x0 - l.shift.x() - l.halo_px);
        b.y0 = std::min(b.y0, l.ink.y0 - l.shift.y() - l.halo_px);
        b.x1 = std::max(b.x1, l.ink.x1 - l.shift.x() + l.halo_px);
        b.y1 = std::max(b.y1, l.ink.y1 - l.shift.y() + l.halo_px);
      }
      const float tol = 3.0f;
      const bool fills_x = b.x0 < margin + tol && b.x1 > float(w) - margin - tol;
      const bool fills_y = b.y0 < margin + tol && b.y1 > float(h) - margin - tol;
      EXPECT_TRUE(fills_x || fills_y)
          << what << ": content " << b.x0 << " " << b.y0 << " " << b.x1 << " " << b.y1;
    }
  }
}

// A body's ICR within the mechanism's reach is framed with the rest: ackermann's, at the centre
// of the turn, is on the still figure with its label, inside the margin.
TEST(SceneFraming, AnIcrNearTheMechanismIsFramed) {
  const Scene scene = example("ackermann");
  ViewOptions o = view(960, 600);
  o.layers.icr = true;
  const DrawList list = finishedStill(scene, o);
  const float margin = marginOf(scene, list);
  int icrs = 0;
  for (std::size_t k = 0; k < list.markers.size(); ++k) {
    if (list.markers[k].shape != MarkerShape::Icr) continue;
    ++icrs;
    const ScreenMarker& m = list.finished.markers[k];
    EXPECT_GE(m.centre.x() - m.radius, margin - 1.0f);
    EXPECT_GE(m.centre.y() - m.radius, margin - 1.0f);
  }
  EXPECT_EQ(icrs, 1);
  for (const FinishedLabel& l : list.finished.labels) {
    if (plainText(list.texts[std::size_t(l.text)].spans) != "ICR") continue;
    // Its own spot is not pushed in from the edge (placement may move it off the construction
    // lines below it, within the frame).
    EXPECT_GE(l.ink.x0 - l.shift.x(), margin - l.halo_px - 1.0f);
    EXPECT_GE(l.ink.x0, margin - l.halo_px - 1.0f);
    EXPECT_GE(l.ink.y0, margin - l.halo_px - 1.0f);
  }
}

TEST(SceneFraming, ARenderIsFramedOnceForItsWholeMotionAndEveryFrameFits) {
  for (const std::string& name : exampleNames()) {
    const Scene scene = example(name);
    if (scene.camera.eye || scene.camera.half_height) continue;  // the scene frames itself
    const SceneView sv(scene, view(640, 400));
    const int total = std::max(
        1, int(std::floor((scene.model.end_time - scene.model.start_time) * scene.fps + 1e-9)));
    Data data(scene.model);
    LabelHistory history;
    for (int k = 0; k < total; ++k) {
      evaluate(scene.model, data, scene.model.start_time + double(k) / scene.fps);
      DrawList list = sv.build(data);
      finishPicture(list, &history);
      const std::string what = name + " frame " + std::to_string(k);
      // One camera for the whole render.
      ASSERT_EQ(list.camera.eye, sv.camera().eye) << what;
      ASSERT_EQ(list.camera.target, sv.camera().target) << what;
      ASSERT_EQ(list.camera.half_height, sv.camera().half_height) << what;
      if (k % 3 != 0) continue;  // every third frame checked (the motion between is sampled)
      const Check c = check(list);
      EXPECT_EQ(c.clamped, "") << what;
      ASSERT_TRUE(c.items) << what;
      // Between the framing's samples of the motion an item may reach a little farther.
      const float margin = 0.5f * marginOf(scene, list);
      EXPECT_GE(c.items->x0, margin) << what;
      EXPECT_GE(c.items->y0, margin) << what;
      EXPECT_LE(c.items->x1, float(list.width) - margin) << what;
      EXPECT_LE(c.items->y1, float(list.height) - margin) << what;
    }
  }
}

TEST(SceneFraming, HidingALayerOrZoomingFramesAgain) {
  const Scene scene = example("two_link");
  const SceneView all(scene, view(640, 400));
  ViewOptions o = view(640, 400);
  o.layers.velocity = false;
  o.layers.labels = false;
  const SceneView fewer(scene, o);
  // Without the velocity arrows and labels the mechanism alone fills the picture: it is drawn
  // larger (a smaller half height).
  EXPECT_LT(fewer.camera().half_height, 0.95f * all.camera().half_height);
  // The viewer's setOptions frames again too.
  SceneView changed(scene, view(640, 400));
  changed.setOptions(o);
  EXPECT_EQ(changed.camera().half_height, fewer.camera().half_height);
  // Zoom divides the fitted size about the same target.
  ViewOptions z = view(640, 400);
  z.zoom = 2.0;
  const SceneView zoomed(scene, z);
  EXPECT_NEAR(zoomed.camera().half_height, 0.5f * all.camera().half_height, 1e-5f);
  EXPECT_NEAR((zoomed.camera().target - all.camera().target).norm(), 0.0f, 1e-5f);
  // Perspective: the eye comes twice as close.
  const Scene top = example("spinning_top");
  const SceneView far(top, view(640, 400));
  ViewOptions zt = view(640, 400);
  zt.zoom = 2.0;
  const SceneView near(top, zt);
  EXPECT_NEAR((near.camera().eye - near.camera().target).norm(),
              0.5f * (far.camera().eye - far.camera().target).norm(), 1e-4f);
}

TEST(SceneFraming, AGivenCameraIsKept) {
  const Scene scene = example("two_link");
  ViewOptions o = view(640, 400);
  Camera c;
  c.half_height = 7.0f;
  o.camera = c;
  SceneView sv(scene, o);
  Data now(scene.model);
  evaluate(scene.model, now, 0.5);
  sv.frameFor(now);
  EXPECT_EQ(sv.camera().half_height, 7.0f);
}

}  // namespace
}  // namespace kinviz::render
