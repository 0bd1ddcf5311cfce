// Golden-image tests (GL: real OSMesa/llvmpipe): two animation frames of every built-in example
// and a few figure stills and plots, rendered in-process exactly as `kinviz render` / `kinviz
// figure` do (SceneView -> GlRenderer, 4x MSAA), compared with tests/golden/NAME.png at the
// tolerances of tests/app/golden.hpp. On a mismatch the actual image and a diff image are written
// to BUILD/golden-failures/ and their paths printed.
//
// With KINVIZ_UPDATE_GOLDEN=1 (tools/update-golden) the cases write their image into
// tests/golden/ instead and print "golden: NAME new|unchanged|changed ..." with the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "app/commands/panels_figure.hpp"
#include "app/commands/panels_option.hpp"
#include "app/io/embedded_scenes.hpp"
#include "app/io/image_compare.hpp"
#include "app/io/input_files.hpp"
#include "app/io/png.hpp"
#include "app/io/scene_source.hpp"
#include "app/plot/plot_model.hpp"
#include "app/plot/plot_panel_request.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/backends/vector/vector_backend.hpp"
#include "render/finish/picture.hpp"
#include "render/framing/crop.hpp"
#include "render/plot/plot_picture.hpp"
#include "render/view/scene_view.hpp"
#include "tests/app/golden.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

/// One golden image: an animation frame numbered as `kinviz render` numbers it, or a figure.
struct GoldenCase {
  std::string name;   ///< file stem in tests/golden/
  std::string scene;  ///< built-in example
  bool figure = false;
  int frame = 0;              ///< animation frame: t = start + frame / fps
  std::vector<double> times;  ///< figure: ghosts, then the pose; empty: the scene's figure time
  int width = 640, height = 400;
  float scale = 1.0f;
  render::Theme theme = render::Theme::Light;
  std::string load_error;  ///< set when the scene could not be loaded while listing the cases
  std::vector<std::string> plot_y;  ///< a plot (`kinviz plot --y`) instead of a picture
  std::string plot_x = "time";
  std::vector<std::string> plot_panel;  ///< `--plot` quantities: a plot panel beside the picture
  bool plot_under = false;              ///< `--plot-under`: the plot panel under the picture
  bool panels = false;      ///< the figure of the scene's `panels:` (its own size at `scale`)
  std::string panel_times;  ///< with panels: the panels of `figure --panels` at these instants
  float crop = -1;  ///< a figure cropped to its content with this margin (`figure --crop N`)
};

// Frame count of the scene's own animation, as renderJob() computes it.
int frameCount(const Scene& scene) {
  const double span = scene.model.end_time - scene.model.start_time;
  return std::max(1, int(std::floor(span * scene.fps + 1e-9)));
}

std::vector<GoldenCase> goldenCases() {
  std::vector<GoldenCase> cases;
  // Every example: its first frame (traces start empty, the motion at rest or starting) and the
  // middle frame (mid-motion, with the fading trace so far).
  for (const EmbeddedScene& e : embeddedScenes()) {
    int frames = 2;  // distinct case names even when loading fails
    std::string error;
    try {
      frames = frameCount(loadScene(std::string(e.name)));
    } catch (const std::exception& x) {
      error = x.what();  // reported by the case itself, so listing the tests never aborts
    }
    for (const int frame : {0, frames / 2}) {
      GoldenCase c;
      c.scene = std::string(e.name);
      c.frame = frame;
      c.load_error = error;
      char number[16];
      std::snprintf(number, sizeof number, "%04d", frame);
      c.name = c.scene + "_frame_" + number;
      cases.push_back(c);
    }
  }
  // Figures. two_link: the default figure at its figure time, with the whole trace and the
  // velocity sum v_Q = v_P + omega x r_PQ drawn head to tail.
  GoldenCase two_link;
  two_link.name = "two_link_figure";
  two_link.scene = "two_link";
  two_link.figure = true;
  two_link.width = 800;
  two_link.height = 500;
  cases.push_back(two_link);
  // euler_zxz: a stroboscope (translucent ghosts) after each of the three rotations.
  GoldenCase euler = two_link;
  euler.name = "euler_zxz_strobe";
  euler.scene = "euler_zxz";
  euler.times = {1.0, 2.1, 3.5};
  cases.push_back(euler);
  // four_bar: print scale 2 in the dark theme (line widths and text scaled), with the six
  // instant centres and both centrodes.
  GoldenCase four_bar = two_link;
  four_bar.name = "four_bar_figure_dark_scale2";
  four_bar.scene = "four_bar";
  four_bar.width = 400;
  four_bar.height = 250;
  four_bar.scale = 2.0f;
  four_bar.theme = render::Theme::Dark;
  cases.push_back(four_bar);
  // --crop 12: the two_link figure trimmed to its content plus 12 px, at print scale 2.
  GoldenCase crop = two_link;
  crop.name = "two_link_figure_crop";
  crop.width = 400;
  crop.height = 400;
  crop.scale = 2.0f;
  crop.crop = 12;
  cases.push_back(crop);
  // Plots (kinviz plot): time series of quantities with different units (the legend names
  // them with units), and a coupler curve x against y in the dark theme at print scale 2.
  GoldenCase plot = two_link;
  plot.name = "two_link_plot";
  plot.figure = false;
  plot.plot_y = {"coordinates.theta1.q", "coordinates.theta2.q", "coordinates.theta1.qd",
                 "points.Q.velocity.x"};
  cases.push_back(plot);
  GoldenCase coupler = plot;
  coupler.name = "four_bar_coupler_plot_dark_scale2";
  coupler.scene = "four_bar";
  coupler.plot_x = "points.K.position.x";
  coupler.plot_y = {"points.K.position.y"};
  coupler.width = 400;
  coupler.height = 250;
  coupler.scale = 2.0f;
  coupler.theme = render::Theme::Dark;
  cases.push_back(coupler);
  // A plot panel beside the mechanism (render/figure --plot, render/plot/plot_panel.hpp): a render
  // frame drawn by GL (each panel into its viewport) and a figure by the CPU raster (cairo), each
  // with the cursor at its time.
  GoldenCase plot_frame;
  plot_frame.name = "two_link_frame_0067_plot";
  plot_frame.scene = "two_link";
  plot_frame.frame = 67;
  plot_frame.width = 960;
  plot_frame.height = 400;
  plot_frame.plot_panel = {"coordinates.theta1.qd", "points.Q.velocity.x"};
  cases.push_back(plot_frame);
  GoldenCase plot_figure = plot_frame;
  plot_figure.name = "slider_crank_figure_plot";
  plot_figure.scene = "slider_crank";
  plot_figure.figure = true;
  plot_figure.plot_panel = {"points.B.position.x", "points.B.velocity.x"};
  cases.push_back(plot_figure);
  // The short plot panel under the mechanism (--plot-under): smaller texts, the title on the
  // legend's row, so the data area keeps most of the panel's height.
  GoldenCase plot_under = plot_frame;
  plot_under.name = "two_link_frame_0067_plot_under";
  plot_under.height = 640;
  plot_under.plot_under = true;
  cases.push_back(plot_under);
  // Annotations: each kind in a small figure, the scenes of the pictures of
  // docs/scene-format.md (docs/annotations/NAME.yaml).
  std::vector<fs::path> annotation_scenes;
  for (const auto& entry :
       fs::directory_iterator(fs::path(KINVIZ_SOURCE_DIR) / "docs" / "annotations"))
    if (entry.path().extension() == ".yaml") annotation_scenes.push_back(entry.path());
  std::sort(annotation_scenes.begin(), annotation_scenes.end());
  for (const fs::path& path : annotation_scenes) {
    GoldenCase a = two_link;
    a.name = "annotation_" + path.stem().string();
    a.scene = path.string();
    a.width = 400;
    a.height = 250;
    cases.push_back(a);
  }
  // A figure of panels (scene key `panels:`, app/commands/panels_figure.hpp) as `kinviz figure`
  // draws it (CPU raster): z-x-z Euler angles one rotation per panel, the previous frame faded,
  // arrows with the rotations between the panels, captions and a title.
  GoldenCase panels;
  panels.name = "euler_zxz_panels_figure";
  panels.scene = "euler_zxz_panels";
  panels.figure = true;
  panels.panels = true;
  panels.scale = 0.75f;
  cases.push_back(panels);
  // `figure slider_crank --panels 0:1.5:0.5` (app/commands/panels_option.hpp): a stroboscopic
  // strip, one panel per instant captioned with its time, the panels as high as the flat mechanism
  // needs.
  GoldenCase strip = panels;
  strip.name = "slider_crank_panels";
  strip.scene = "slider_crank";
  strip.panel_times = "0:1.5:0.5";
  strip.scale = 0.6f;
  cases.push_back(strip);
  // Meshes (docs/scene-format.md, "Meshes"): the six-axis arm of tests/scenes/mesh_arm.yaml
  // drawn with the test robots' meshes, a frame of its animation (GL raster).
  GoldenCase meshes;
  meshes.name = "mesh_arm_frame_0045";
  meshes.scene = (fs::path(KINVIZ_SOURCE_DIR) / "tests" / "scenes" / "mesh_arm.yaml").string();
  meshes.frame = 45;
  cases.push_back(meshes);
  // Element styles (docs/scene-format.md, "Styles"): the scenes of its pictures.
  for (const char* style : {"frames", "lines", "bodies", "strobe"}) {
    GoldenCase a = two_link;
    a.name = std::string("style_") + style;
    a.scene =
        (fs::path(KINVIZ_SOURCE_DIR) / "docs" / "styles" / (std::string(style) + ".yaml")).string();
    a.width = 400;
    a.height = 250;
    cases.push_back(a);
  }
  return cases;
}

// One renderer for the whole program, as the CLI uses it (OSMesa, 4 samples).
render::GlRenderer& renderer() {
  // Never destroyed: GL contexts torn down by static destructors can crash inside Mesa's own
  // exit-time clean-up (see tests/render/backends/gl/gl_renderer_test.cpp).
  static render::GlRenderer* const r = new render::GlRenderer();
  return *r;
}

render::Image renderCase(const GoldenCase& c) {
  Scene scene = loadScene(c.scene);
  if (c.panels) {
    render::ViewOptions v;
    v.scale = c.scale;
    if (!c.panel_times.empty()) scene.panels = panelsAtTimes(scene, c.panel_times, std::nullopt);
    std::tie(v.width, v.height) = fittedPanelsSize(scene, v);
    return render::renderRaster(scenePanelsComposition(scene, v));
  }
  if (!c.plot_y.empty()) {
    // As `kinviz plot SCENE --y ... [--x ...] --size WxH --scale K --theme ...` draws it.
    PlotRequest request;
    request.y = c.plot_y;
    request.x = c.plot_x;
    request.from = scene.model.start_time;
    request.to = scene.model.end_time;
    render::PlotStyle style;
    style.width = int(std::lround(c.width * c.scale));
    style.height = int(std::lround(c.height * c.scale));
    style.scale = c.scale;
    style.theme = c.theme;
    render::Image image;
    renderer().render(render::plotDrawList(buildPlotModel(scene, request), style), image);
    return image;
  }
  render::ViewOptions options;
  options.width = int(std::lround(c.width * c.scale));
  options.height = int(std::lround(c.height * c.scale));
  options.scale = c.scale;
  options.theme = c.theme;
  PlotPanelRequest request;  // as render_commands.cpp makes it for --plot
  request.y = c.plot_panel;
  if (c.plot_under) request.placement = render::PlotPlacement::Under;
  const std::optional<PlotPanel> plot = plotPanelFor(scene, request, options);
  render::SceneView view(scene, options);
  double t = scene.model.start_time + double(c.frame) / scene.fps;
  render::DrawList list;
  if (c.figure) {
    std::vector<double> times = c.times;
    if (times.empty()) times = scene.figure_times;
    if (times.empty()) times = {scene.model.start_time};
    t = times.back();
    times.pop_back();
    Data now(scene.model);
    evaluate(scene.model, now, t);
    std::vector<Data> ghost_data(times.size(), Data(scene.model));
    std::vector<const Data*> ghosts;
    for (std::size_t g = 0; g < times.size(); ++g) {
      evaluate(scene.model, ghost_data[g], times[g]);
      ghosts.push_back(&ghost_data[g]);
    }
    view.frameFor(now, ghosts);  // a still is framed on its own picture
    list = view.buildFigure(now, ghosts);
    render::finishPicture(list);
  } else {
    // An animation frame is placed as in a render from the first frame on.
    Data now(scene.model);
    render::LabelHistory history;
    for (int k = 0; k <= c.frame; ++k) {
      evaluate(scene.model, now, scene.model.start_time + double(k) / scene.fps);
      list = view.build(now);
      render::finishPicture(list, &history);
    }
  }
  render::Image image;
  if (plot && c.figure) return render::renderRaster(plot->compose(std::move(list), t));
  if (plot) {
    renderer().render(plot->compose(std::move(list), t), image);
    return image;
  }
  renderer().render(list, image);
  if (c.crop >= 0)
    image = render::cropImage(image, render::cropRectOf(list, c.crop * c.scale), list.background,
                              list.transparent);
  return image;
}

fs::path goldenDir() {
  return fs::path(KINVIZ_SOURCE_DIR) / "tests" / "golden";
}
fs::path failureDir() {
  return fs::path(KINVIZ_BINARY_DIR) / "golden-failures";
}

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool updating() {
  const char* v = std::getenv("KINVIZ_UPDATE_GOLDEN");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

// Writes the new golden image and reports what changed.
void updateGolden(const GoldenCase& c, const render::Image& actual) {
  const fs::path path = goldenDir() / (c.name + ".png");
  const std::vector<std::uint8_t> bytes = encodePng(actual);
  std::ostringstream line;
  line << "golden: " << c.name << " ";
  if (!fs::exists(path)) {
    line << "new " << actual.width << "x" << actual.height;
  } else if (readBytes(path) == bytes) {
    line << "unchanged";
  } else {
    const CompareResult r = compareImages(readPng(path), actual);
    if (r.sizeMismatch) {
      line << "changed: size " << r.expectedWidth << "x" << r.expectedHeight << " -> "
           << r.actualWidth << "x" << r.actualHeight;
    } else {
      line << "changed: perceptual " << r.differentPixels << " px (anti-aliasing "
           << r.antialiasedPixels << " px), rms " << r.rms << ", max " << r.maxDifference
           << (golden::matches(r) ? " (within tolerance)" : " (beyond tolerance)");
    }
  }
  // The old image was read to compare (an input of this process): replacing it is the point.
  forgetInputFiles();
  if (line.str().find("unchanged") == std::string::npos) writePng(path, actual);
  std::printf("%s\n", line.str().c_str());
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesGoldenImage) {
  const GoldenCase& c = GetParam();
  ASSERT_TRUE(c.load_error.empty()) << c.scene << ": " << c.load_error;
  const render::Image actual = renderCase(c);
  if (c.crop >= 0) {
    ASSERT_LT(actual.width, int(std::lround(c.width * c.scale)));  // trimmed
  } else if (!c.panels) {
    ASSERT_EQ(actual.width, int(std::lround(c.width * c.scale)));
  }
  if (updating()) {
    updateGolden(c, actual);
    return;
  }
  const fs::path golden_path = goldenDir() / (c.name + ".png");
  ASSERT_TRUE(fs::exists(golden_path))
      << golden_path << " does not exist; run tools/update-golden (docs/testing.md)";
  const render::Image expected = readPng(golden_path);
  render::Image diff;
  const CompareResult result = compareImages(expected, actual, {}, &diff);
  const fs::path actual_path = failureDir() / (c.name + ".actual.png");
  const fs::path diff_path = failureDir() / (c.name + ".diff.png");
  if (golden::matches(result)) {
    fs::remove(actual_path);
    fs::remove(diff_path);
    return;
  }
  fs::create_directories(failureDir());
  writePng(actual_path, actual);
  if (!result.sizeMismatch) writePng(diff_path, diff);
  ADD_FAILURE() << c.name << " differs from " << golden_path.string() << "\n"
                << golden::describe(result) << "actual image: " << actual_path.string() << "\n"
                << (result.sizeMismatch ? std::string("(no diff image: the sizes differ)")
                                        : "diff image:   " + diff_path.string())
                << "\nIf the change is intended, run tools/update-golden and review the images.";
}

INSTANTIATE_TEST_SUITE_P(Golden, Golden, testing::ValuesIn(goldenCases()),
                         [](const testing::TestParamInfo<GoldenCase>& info) {
                           return info.param.name;
                         });

// Every PNG in tests/golden/ belongs to a case (nothing stale is kept), and every example has
// its frames.
TEST(GoldenFiles, EveryImageBelongsToACaseAndEveryExampleIsCovered) {
  const std::vector<GoldenCase> cases = goldenCases();
  for (const auto& entry : fs::directory_iterator(goldenDir())) {
    if (entry.path().extension() != ".png") continue;
    const std::string stem = entry.path().stem().string();
    EXPECT_TRUE(std::any_of(cases.begin(), cases.end(),
                            [&](const GoldenCase& c) { return c.name == stem; }))
        << entry.path() << " is not rendered by any golden case (stale: delete it)";
  }
  for (const EmbeddedScene& e : embeddedScenes()) {
    const auto frames = std::count_if(cases.begin(), cases.end(), [&](const GoldenCase& c) {
      return c.scene == e.name && !c.figure && c.plot_y.empty() && c.plot_panel.empty();
    });
    EXPECT_EQ(frames, 2) << e.name;
  }
}

}  // namespace
}  // namespace kinviz
