// A frame's triad small on screen is named, not lettered; lettered once it is drawn large
// enough (frame_axis_letters.hpp). On the CPU: the draw list's texts.

#include "render/view/frame_axis_letters.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

TEST(FrameAxisLetters, ShortAxesAreNotLetteredUnlessTheirOriginIsShared) {
  EXPECT_FALSE(letteredAxes(14.0f, false));
  EXPECT_TRUE(letteredAxes(kMinLetteredAxisPx, false));
  EXPECT_TRUE(letteredAxes(60.0f, false));
  EXPECT_TRUE(letteredAxes(14.0f, true));  // an Euler sequence's frames: told apart by them
}

// The axis letters and frame names of a draw list: texts naming a frame axis arrow.
int axisLetters(const DrawList& list) {
  int n = 0;
  for (const Text& t : list.texts) {
    if (t.names.kind != ItemKind::Arrow) continue;
    if (list.arrows.at(std::size_t(t.names.index)).quantity != Quantity::FrameAxis) continue;
    const std::string s = plainText(t.spans);
    n += !s.empty() && (s[0] == 'x' || s[0] == 'y' || s[0] == 'z');
  }
  return n;
}

bool hasText(const DrawList& list, const std::string& text) {
  for (const Text& t : list.texts)
    if (plainText(t.spans) == text) return true;
  return false;
}

Scene example(const std::string& name) {
  namespace fs = std::filesystem;
  return loadSceneFile(
      (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml")).string());
}

std::vector<Data> instants(const Scene& scene) {
  std::vector<Data> out;
  for (const double t : {0.0, 0.5, 1.0, 2.0}) {
    out.emplace_back(scene.model);
    evaluate(scene.model, out.back(), scene.model.start_time + t);
  }
  return out;
}

TEST(FrameAxisLetters, AnOriginIsSharedThroughoutWhenItCoincidesAtEveryInstant) {
  // The bicycle's car starts at the inertial origin and drives off.
  const Scene bicycle = example("bicycle");
  const std::vector<int>& frames = bicycle.show.frames;  // I, car, fork
  EXPECT_FALSE(originSharedThroughout(bicycle.model, instants(bicycle), frames, 1, 1e-9));
  EXPECT_FALSE(originSharedThroughout(bicycle.model, instants(bicycle), frames, 0, 1e-9));
  // An Euler sequence's frames all turn about one point.
  const Scene euler = example("euler_zxz");
  ASSERT_GE(euler.show.frames.size(), 2u);
  EXPECT_TRUE(originSharedThroughout(euler.model, instants(euler), euler.show.frames, 1, 1e-9));
}

TEST(FrameAxisLetters, TheBicycleInItsWholePathIsNamedAndLetteredWhenZoomedIn) {
  const Scene scene = example("bicycle");
  Data now(scene.model);
  evaluate(scene.model, now, 2.0);
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  // The animation's framing keeps the whole path in view: 0.3 m axes are about 14 px.
  const DrawList whole = SceneView(scene, o).build(now);
  EXPECT_EQ(axisLetters(whole), 0);
  for (const char* name : {"I", "B", "fork"}) EXPECT_TRUE(hasText(whole, name)) << name;
  // Zoomed in four times, the same axes are 56 px: x and y of I, B and fork.
  o.zoom = 4.0;
  const DrawList close = SceneView(scene, o).build(now);
  EXPECT_EQ(axisLetters(close), 6);
  EXPECT_TRUE(hasText(close, "x_B"));
}

}  // namespace
}  // namespace kinviz::render
