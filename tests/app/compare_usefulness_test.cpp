// The golden comparison is useful (GL: real OSMesa/llvmpipe): at the golden tolerances of
// tests/app/golden.hpp it catches a missing one-pixel-wide arrow, a label moved by a few pixels
// and a faint change everywhere, while anti-aliasing noise (a sub-pixel camera shift) passes;
// the CLI's output does not depend on llvmpipe's thread count at all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/io/image_compare.hpp"
#include "app/io/png.hpp"
#include "app/io/scene_source.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/finish/picture.hpp"
#include "render/view/scene_view.hpp"
#include "tests/app/golden.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 400;

// One renderer for the whole program, as the CLI uses it (OSMesa, 4 samples).
render::GlRenderer& renderer() {
  // Never destroyed: GL contexts torn down by static destructors can crash inside Mesa's own
  // exit-time clean-up (see tests/render/backends/gl/gl_renderer_test.cpp).
  static render::GlRenderer* const r = new render::GlRenderer();
  return *r;
}

// The two_link figure (the default example) at golden-test size; annotations: its pin support
// and angle arcs.
render::DrawList twoLinkFigure(const std::optional<render::Camera>& camera = std::nullopt,
                               bool annotations = true) {
  static const Scene scene = loadScene("two_link");
  render::ViewOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.camera = camera;
  options.layers.annotations = annotations;
  render::SceneView view(scene, options);
  Data now(scene.model);
  evaluate(scene.model, now, scene.figure_times.at(0));
  view.frameFor(now);  // as `kinviz figure` frames a still
  return view.buildFigure(now);
}

render::Image draw(const render::DrawList& list) {
  render::Image image;
  renderer().render(list, image);
  return image;
}

// World point of pixel (x, y) for the planar orthographic camera of two_link.
Eigen::Vector3f worldAt(const render::Camera& cam, float x, float y) {
  const float wpp = cam.worldPerPixel(cam.target, kHeight);
  return cam.target + Eigen::Vector3f((x - 0.5f * kWidth) * wpp, (0.5f * kHeight - y) * wpp, 0.2f);
}

// With KINVIZ_TEST_PNG_DIR set, keeps the pictures of a comparison there (expected, actual and
// the diff image) for a look at what differs.
void keep(const std::string& name, const render::Image& expected, const render::Image& actual) {
  const char* dir = std::getenv("KINVIZ_TEST_PNG_DIR");
  if (dir == nullptr) return;
  render::Image diff;
  compareImages(expected, actual, {}, &diff);
  writePng(fs::path(dir) / (name + ".expected.png"), expected);
  writePng(fs::path(dir) / (name + ".actual.png"), actual);
  writePng(fs::path(dir) / (name + ".diff.png"), diff);
}

// Background or grid line: every channel at least 220.
bool isLight(const render::Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return p[0] >= 220 && p[1] >= 220 && p[2] >= 220;
}

TEST(CompareUsefulness, OnePixelWideArrowRemovedFails) {
  const render::DrawList without = twoLinkFigure();
  const render::Image base = draw(without);
  // A thin velocity-coloured arrow in an empty part of the picture (checked below), about 60 px.
  render::DrawList with = without;
  render::Arrow thin;
  thin.tail = worldAt(with.camera, 470, 250);
  thin.head = worldAt(with.camera, 525, 228);
  thin.color = render::palette(render::Theme::Light).velocity;
  thin.quantity = render::Quantity::Velocity;
  thin.width_px = 1.0f;
  thin.head_px = 8.0f;
  with.arrows.push_back(thin);
  for (int x = 465; x <= 530; ++x)
    for (int y = 222; y <= 256; ++y) ASSERT_TRUE(isLight(base, x, y)) << x << "," << y;
  const render::Image full = draw(with);
  const CompareResult r = compareImages(full, base);
  keep("thin_arrow", full, base);
  EXPECT_FALSE(golden::matches(r)) << golden::describe(r);
  EXPECT_GT(r.differentPixels, golden::kMaxDifferentPixels) << golden::describe(r);
}

TEST(CompareUsefulness, LabelShiftedByThreePixelsFails) {
  // Without the pin support and angle arcs, as before the placement kept labels off every item.
  // Each finished label is moved after placement, glyphs and all: what a placement that puts it
  // a few pixels off would draw.
  render::DrawList list = twoLinkFigure(std::nullopt, false);
  render::finishPicture(list);
  const render::Image base = draw(list);
  int labels = 0;
  for (std::size_t i = 0; i < list.finished.labels.size(); ++i) {
    const render::FinishedLabel& label = list.finished.labels[i];
    if (label.screen_space) continue;  // the legend
    const render::Text& text = list.texts.at(label.text);
    std::vector<Eigen::Vector2f> shifts = {{3, 0}, {-3, 0}, {2, -2}};
    // A lone upright "I" moved along its own stroke changes only its two ends (about 5 pixels):
    // the one vertical shift the pixel-count tolerance does not see (docs/testing.md).
    if (!(text.spans.size() == 1 && text.spans[0].text == "I")) {
      shifts.push_back({0, 3});
      shifts.push_back({0, -3});
    }
    for (const Eigen::Vector2f& shift : shifts) {
      render::DrawList moved = list;
      render::FinishedLabel& m = moved.finished.labels[i];
      for (render::FinishedGlyph& g : m.glyphs) {
        g.x += shift.x();
        g.y += shift.y();
      }
      m.origin += shift;
      m.ink = {m.ink.x0 + shift.x(), m.ink.y0 + shift.y(), m.ink.x1 + shift.x(),
               m.ink.y1 + shift.y()};
      const render::Image shifted = draw(moved);
      const CompareResult r = compareImages(base, shifted);
      if (golden::matches(r)) keep("label_shift_" + std::to_string(i), base, shifted);
      EXPECT_FALSE(golden::matches(r)) << "label " << i << " '" << text.spans.at(0).text
                                       << "' shifted by (" << shift.transpose() << ") px:\n"
                                       << golden::describe(r);
    }
    ++labels;
  }
  EXPECT_GE(labels, 10);  // axes, frame, points, vectors, velocities
}

// Anti-aliasing noise: moving the camera by a twentieth of a pixel changes the MSAA coverage of
// every edge (4 samples, the most llvmpipe offers), yet stays within the tolerances.
TEST(CompareUsefulness, SubPixelCameraShiftPassesButIsNotIdentical) {
  // With the camera given, as the shifted ones are (the legend's corner then comes alike).
  // The labels keep their spots, moved with the picture by the sub-pixel shift: placement may
  // choose another spot of about the same cost for a shifted picture, which is a real change of
  // the picture (of discrete candidates), not the noise this test is about.
  render::DrawList list = twoLinkFigure(twoLinkFigure().camera);
  render::finishPicture(list);
  const render::Image base = draw(list);
  const float wpp = list.camera.worldPerPixel(list.camera.target, kHeight);
  const std::vector<Eigen::Vector2f> shifts = {
      {0.05f, 0.0f}, {-0.05f, 0.0f}, {0.0f, 0.05f}, {0.0f, -0.05f}, {0.05f, 0.05f}};
  for (const Eigen::Vector2f& px : shifts) {
    render::Camera cam = list.camera;
    const Eigen::Vector3f d(px.x() * wpp, px.y() * wpp, 0.0f);
    cam.target += d;
    cam.eye += d;
    render::DrawList moved = twoLinkFigure(cam);
    render::finishPicture(moved);
    const Eigen::Vector2f on_screen =
        moved.finished.markers.at(0).centre - list.finished.markers.at(0).centre;
    ASSERT_NEAR(on_screen.norm(), px.norm(), 1e-3f);
    moved.finished.labels = list.finished.labels;
    for (render::FinishedLabel& label : moved.finished.labels) {
      if (label.screen_space) continue;  // the legend stays in its corner
      for (render::FinishedGlyph& g : label.glyphs) {
        g.x += on_screen.x();
        g.y += on_screen.y();
      }
    }
    moved.finished.leaders = list.finished.leaders;
    for (render::LeaderLine& leader : moved.finished.leaders) {
      leader.from += on_screen;
      leader.to += on_screen;
    }
    const render::Image shifted = draw(moved);
    const CompareResult r = compareImages(base, shifted);
    keep("camera_shift", base, shifted);
    EXPECT_TRUE(golden::matches(r)) << "camera shifted by (" << px.transpose() << ") px:\n"
                                    << golden::describe(r);
    EXPECT_GT(r.antialiasedPixels, 0) << "the shift changed nothing: the test proves nothing";
  }
}

// A faint change everywhere (the background 5 levels darker) is below pixelmatch's colour
// threshold, so only the RMS guard catches it.
TEST(CompareUsefulness, FaintChangeEverywhereFailsByTheRmsGuard) {
  render::DrawList list = twoLinkFigure();
  const render::Image base = draw(list);
  list.background = {250.0f / 255.0f, 250.0f / 255.0f, 250.0f / 255.0f, 1.0f};
  const CompareResult r = compareImages(base, draw(list));
  EXPECT_LE(r.differentPixels, golden::kMaxDifferentPixels) << golden::describe(r);
  EXPECT_GT(r.rms, golden::kMaxRms) << golden::describe(r);
  EXPECT_FALSE(golden::matches(r));
}

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// llvmpipe reads LP_NUM_THREADS once per process, so each count runs the CLI as a child (with
// --gl osmesa: without it a figure PNG is the CPU raster, which uses no llvmpipe threads).
TEST(CompareUsefulness, ThreadCountGivesByteIdenticalImages) {
  const fs::path kinviz = fs::path(KINVIZ_BINARY_DIR) / "app" / "kinviz";
  ASSERT_TRUE(fs::exists(kinviz)) << kinviz << " not found: build the kinviz target";
  const fs::path dir =
      fs::temp_directory_path() / ("kinviz_compare_usefulness_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::vector<std::uint8_t>> files;
  for (const int threads : {1, 2}) {
    const fs::path out = dir / ("threads" + std::to_string(threads) + ".png");
    const std::string command = "LP_NUM_THREADS=" + std::to_string(threads) + " '" +
                                kinviz.string() + "' figure two_link --gl osmesa --size " +
                                std::to_string(kWidth) + "x" + std::to_string(kHeight) + " -o '" +
                                out.string() + "' > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    files.push_back(readBytes(out));
    ASSERT_FALSE(files.back().empty()) << out;
  }
  EXPECT_TRUE(files[0] == files[1]) << "LP_NUM_THREADS=1 and 2 give different PNG files";
  // The CLI's figure is also the in-process picture, pixel for pixel.
  const render::Image cli = decodePng(files[0], "threads1.png");
  const CompareResult r = compareImages(draw(twoLinkFigure()), cli);
  EXPECT_EQ(r.maxDifference, 0) << golden::describe(r);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kinviz
