#include "app/commands/render_commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>

#include "app/cli/args.hpp"
#include "app/cli/configuration_options.hpp"
#include "app/cli/frame_count.hpp"
#include "app/cli/message_number.hpp"
#include "app/cli/output_path.hpp"
#include "app/cli/print_size.hpp"
#include "app/cli/progress.hpp"
#include "app/cli/stage_times.hpp"
#include "app/cli/written_message.hpp"
#include "app/commands/figure_output.hpp"
#include "app/commands/frame_pipeline.hpp"
#include "app/commands/kennedy_panels.hpp"
#include "app/commands/kennedy_steps.hpp"
#include "app/commands/panels_figure.hpp"
#include "app/commands/panels_option.hpp"
#include "app/commands/polygon_panels.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/png.hpp"
#include "app/io/scene_source.hpp"
#include "app/io/video_writer.hpp"
#include "app/plot/plot_panel_request.hpp"
#include "app/viewer/hud.hpp"
#include "app/viewer/view_args.hpp"
#include "render/backends/gl/gl_context.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/backends/vector/vector_backend.hpp"
#include "render/finish/picture.hpp"
#include "render/framing/crop.hpp"
#include "render/view/scene_view.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz {

namespace {

// Options shared by render and figure.
void declarePictureOptions(Args& args) {
  args.option("size",
              "image size WxH in pixels (before --scale); a figure's also in lengths: 12cmx8cm")
      .flag("transparent", "transparent background (PNG alpha; no background in SVG/PDF)")
      .option("set", "override a parameter or a coordinate's motion: NAME=VALUE", true)
      .flag("hud", "draw the time and each coordinate's q, q', q'' into the picture");
  declareStyleOptions(args);
  declareViewOptions(args);
  declarePlotPanelOptions(args);
  declarePlotPanelAxisOptions(args);
}

struct PictureSetup {
  render::ViewOptions view;
  render::RendererOptions renderer;
  bool hud = false;
};

// The picture options with the picture's size and text scale already known.
PictureSetup pictureSetupSized(const Args& args, int width, int height, float scale) {
  PictureSetup s;
  s.view.scale = scale;
  s.view.width = width;
  s.view.height = height;
  s.view.transparent = args.has("transparent");
  applyStyleOptions(args, s.view, s.renderer);
  applyViewOptions(args, s.view);
  s.hud = args.has("hud");
  return s;
}

PictureSetup pictureSetup(const Args& args, int default_w, int default_h, float scale) {
  auto [w, h] = args.get("size") ? parseSize(*args.get("size"), "size")
                                 : std::pair<int, int>{default_w, default_h};
  const int width = int(std::lround(w * scale));
  const int height = int(std::lround(h * scale));
  if (width > 8192 || height > 8192)
    throw UsageError("--size times --scale gives " + std::to_string(width) + "x" +
                     std::to_string(height) + ", larger than 8192x8192");
  return pictureSetupSized(args, width, height, scale);
}

// --scale: multiplies the pixel size, line widths and text; 0.25 .. 16 (docs/limits.md).
std::optional<double> parseScale(const Args& args) {
  return args.number("scale", 0.25, 16.0);
}

/// The text and line scale of a render without --scale: grows with the frame height beyond
/// 720 rows, so labels keep their size relative to the picture (1080p: 1.5).
float defaultRenderScale(int height) {
  return std::max(1.0f, float(height) / 720.0f);
}

std::vector<double> parseTimes(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    Args tmp("");
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw UsageError("--times needs comma-separated numbers, got '" + item + "'");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("--times needs at least one time");
  return out;
}

struct RenderJob {
  std::string scene;
  std::filesystem::path out_dir;
  std::optional<std::filesystem::path> video;
  double fps = 0;       // 0: the scene's
  double duration = 0;  // 0: the scene's span
  std::optional<std::pair<int, int>> range;
  PictureSetup setup;
  std::vector<Override> overrides;
  PlotPanelRequest plot;  // --plot: a plot panel beside the picture
  bool quiet = false;
  bool steps = false;  // --steps: Kennedy's construction step by step, at the figure time
};

/// How long each step of `render --steps` is held, seconds.
constexpr double kStepSeconds = 1.5;

int renderJob(const RenderJob& job) {
  const Scene scene = loadScene(job.scene, job.overrides);
  const double fps = job.fps > 0 ? job.fps : scene.fps;
  const double duration =
      job.duration > 0 ? job.duration : scene.model.end_time - scene.model.start_time;
  const std::optional<int> count = animationFrameCount(duration, fps);
  if (!count) {
    std::ostringstream os;
    os << messageNumber(duration) << " s at " << messageNumber(fps) << " frames/s is more than "
       << kMaxFrames << " frames, expected at most " << kMaxFrames
       << " frames (see docs/limits.md)";
    if (job.duration > 0) throw UsageError("option --duration: " + os.str());
    if (job.fps > 0) throw UsageError("option --fps: " + os.str());
    throw SceneError(scene.source, 1, 1,
                     "the scene's time span, " + os.str() + "; choose --duration or --fps");
  }
  // --steps: the construction at the figure time, each step held kStepSeconds.
  std::vector<render::Composition> step_pages;
  int hold = 1;
  if (job.steps) {
    if (scene.graphical.instant_centres.empty())
      throw UsageError("option --steps: scene '" + scene.name +
                       "' has no graphical instant_centres, expected a scene with Kennedy's "
                       "construction");
    Data at(scene.model);
    evaluate(scene.model, at,
             scene.figure_times.empty() ? scene.model.start_time : scene.figure_times.back());
    step_pages = kennedyStepPages(scene, at, job.setup.view);
    hold = std::max(1, int(std::lround(kStepSeconds * fps)));
  }
  const int total = job.steps ? int(step_pages.size()) * hold : *count;
  int first = 0, last = total;
  if (job.range) {
    first = job.range->first;
    last = std::min(job.range->second, total);
    if (first >= last)
      throw UsageError("--frames " + std::to_string(job.range->first) + ":" +
                       std::to_string(job.range->second) + " selects no frame of the " +
                       std::to_string(total) + " frames");
  }
  // With --plot the picture is the mechanism's panel of a composition (plot_panel.hpp).
  render::ViewOptions view_options = job.setup.view;
  const std::optional<PlotPanel> plot = plotPanelFor(scene, job.plot, view_options);
  // A scene with polygons: the mechanism beside its velocity and acceleration polygons, both
  // redrawn every frame (not with --plot or --hud).
  const bool polygons = scene.graphical.hasPolygons() && !plot && !job.setup.hud && !job.steps;
  const PolygonPanelsLayout polygon_layout =
      polygonPanelsLayout(job.setup.view.width, job.setup.view.height);
  if (polygons) {
    view_options.width = polygon_layout.mechanism.w;
    view_options.height = polygon_layout.mechanism.h;
  }
  render::SceneView view(scene, view_options);
  render::GlRenderer renderer(job.setup.renderer);
  std::filesystem::create_directories(job.out_dir);
  FramePipelineOptions po;
  po.outputDir = job.out_dir;
  std::unique_ptr<VideoWriter> video;
  if (job.video) {
    VideoOptions vo;
    vo.fps = fps;
    video =
        std::make_unique<VideoWriter>(*job.video, job.setup.view.width, job.setup.view.height, vo);
    po.forwardTo(*video);
  }
  FramePipeline pipeline(po);
  std::unique_ptr<Hud> hud;
  if (job.setup.hud)
    hud = std::make_unique<Hud>(job.setup.view.scale, job.setup.view.theme == render::Theme::Dark);
  // One evaluation per frame, shared by the draw list and the HUD.
  Data data(scene.model);
  // Label placement carries over from frame to frame; a part of a run (--frames A:B) replays
  // the placement of the frames before it so that its frames are those of the full run.
  render::LabelHistory history;
  for (int k = 0; k < first && !job.steps; ++k) {
    evaluate(scene.model, data, scene.model.start_time + double(k) / fps);
    render::DrawList list = view.build(data);
    render::finishPicture(list, &history);
  }
  ProgressBar progress(last - first);
  const auto t0 = std::chrono::steady_clock::now();
  double draw_ms = 0, readback_ms = 0, build_ms = 0;
  for (int k = first; k < last; ++k) {
    render::Image image = pipeline.recycledImage();
    if (job.steps) {
      renderer.render(step_pages[std::size_t(k / hold)], image);
      draw_ms += renderer.lastTimings().draw_ms;
      readback_ms += renderer.lastTimings().readback_ms;
      pipeline.push(k, std::move(image));
      progress.update(k - first + 1);
      continue;
    }
    const double t = scene.model.start_time + double(k) / fps;
    const auto b0 = std::chrono::steady_clock::now();
    evaluate(scene.model, data, t);
    render::DrawList list = view.build(data);
    render::finishPicture(list, &history);
    build_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - b0).count();
    if (polygons) {
      renderer.render(
          polygonComposition(scene, data, std::move(list), polygon_layout, job.setup.view,
                             job.setup.view.width, job.setup.view.height),
          image);
    } else if (plot) {
      renderer.render(plot->compose(std::move(list), t), image);
    } else if (hud) {
      hud->render(renderer, list, scene.model, data, image);
    } else {
      renderer.render(list, image);
    }
    draw_ms += renderer.lastTimings().draw_ms;
    readback_ms += renderer.lastTimings().readback_ms;
    pipeline.push(k, std::move(image));
    progress.update(k - first + 1);
  }
  pipeline.finish();
  if (video) video->finish();
  progress.finish();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int n = last - first;
  if (!job.quiet) {
    const FramePipelineStats st = pipeline.stats();
    std::printf("kinviz: wrote %d frames (%s .. %s) to %s\n", n, frameFileName(first).c_str(),
                frameFileName(last - 1).c_str(), job.out_dir.string().c_str());
    if (video) std::printf("kinviz: wrote %s\n", video->path().string().c_str());
    std::printf(
        "kinviz: %.1f frames/s (%dx%d, %d samples): scene %.2f ms, draw %.2f ms, read-back %.2f "
        "ms, encode %.2f ms per frame\n",
        n / secs, job.setup.view.width, job.setup.view.height, renderer.samples(), build_ms / n,
        draw_ms / n, readback_ms / n, st.encodeMsPerFrame());
  }
  return 0;
}

// The composition of a scene's panels (panels_figure.hpp): --size (or --width) is the whole figure,
// else each panel has the default panel size.
render::Composition panelsComposition(const Args& args, const Scene& scene,
                                      render::ViewOptions view) {
  if (!args.get("size") && !args.get("width")) {
    std::tie(view.width, view.height) = fittedPanelsSize(scene, view);
    if (view.width > 8192 || view.height > 8192)
      throw UsageError("option --size: the panels need " + std::to_string(view.width) + "x" +
                       std::to_string(view.height) +
                       " pixels, larger than 8192x8192; expected a --size or --scale that fits");
  }
  try {
    return scenePanelsComposition(scene, view);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --size: ") + e.what());
  }
}

}  // namespace

Args renderArgs() {
  Args args(
      "kinviz render SCENE [-o DIR] [--fps N] [--duration S] [--frames A:B] [--size WxH] "
      "[--scale K] [--samples N] [--video FILE.mp4|.webm|.gif] [--theme light|dark] "
      "[--transparent]");
  args.option("o", "output folder for frame_NNNN.png (default out/SCENE)")
      .option("fps", "frames per second (default: the scene's)")
      .option("duration", "seconds to render (default: the scene's time span)")
      .option("frames", "half-open frame range A:B, numbered as in the full run")
      .option("video", "also write a video: .mp4 (H.264), .webm or .gif")
      .option("scale",
              "multiplies the pixel size, line widths and text (default: pixel size as given, "
              "text and lines grown by max(1, height / 720))")
      .flag("quiet", "print nothing but errors")
      .flag("steps",
            "Kennedy's construction step by step at the figure time (a scene with "
            "graphical.instant_centres): each step held 1.5 s, with its caption");
  declarePictureOptions(args);
  addPackagePathOption(args);
  return args;
}

int runRender(const std::vector<std::string>& words) {
  Args args = renderArgs();
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    usePackagePaths(args);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Renders an animation as a PNG sequence (and a video). Without --scale, text\n"
                   "and lines grow by max(1, height / 720): a 1920x1080 video is drawn at scale\n"
                   "1.5, legible on a projector.\n";
      return 0;
    }
    return renderFromArgs(args);
  });
}

int renderFromArgs(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("render needs exactly one SCENE");
  RenderJob job;
  job.scene = args.positional()[0];
  if (const auto scale = parseScale(args)) {
    job.setup = pictureSetup(args, 1280, 720, float(*scale));
  } else {
    job.setup = pictureSetup(args, 1280, 720, 1.0f);
    job.setup.view.scale = defaultRenderScale(job.setup.view.height);
  }
  job.overrides = parseOverrides(args.all("set"));
  job.fps = args.number("fps", 0.0, kMaxFps, true).value_or(0);
  job.duration = args.number("duration", 0.0, kMaxDuration, true).value_or(0);
  if (const auto r = args.get("frames")) {
    const auto colon = r->find(':');
    const auto whole = [](std::string_view text, int& out) {
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
      return !text.empty() && ec == std::errc() && ptr == text.data() + text.size();
    };
    int a = 0, b = 0;
    if (colon == std::string::npos || !whole(std::string_view(*r).substr(0, colon), a) ||
        !whole(std::string_view(*r).substr(colon + 1), b) || a < 0 || b <= a)
      throw UsageError("option --frames: '" + *r +
                       "' is not a frame range, expected A:B with 0 <= A < B (half-open)");
    job.range = {a, b};
  }
  const std::string name = std::filesystem::path(job.scene).stem().string();
  job.out_dir = args.get("o").value_or("out/" + name);
  checkOutputFolder(job.out_dir.string(), "o");
  if (const auto v = args.get("video")) {
    checkOutputFile(*v, "video");
    checkNotAnInput(*v, {job.scene}, "video");
    try {
      videoFormatForPath(*v);  // rejects an unknown extension before any rendering
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("option --video: ") + e.what());
    }
    job.video = *v;
  }
  job.quiet = args.has("quiet");
  job.steps = args.has("steps");
  job.plot = plotPanelRequest(args);
  if (job.steps && (!job.plot.y.empty() || job.setup.hud))
    throw UsageError("option --steps: not with --plot or --hud");
  if (!job.plot.y.empty() && job.setup.hud)
    throw UsageError("option --hud: not with --plot, expected one of them");
  try {
    return renderJob(job);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

namespace {

constexpr const char* kCropHelp =
    "trim to the content (every item and label) plus a margin of N pixels before --scale "
    "(default 12)";

// --crop [N]: the margin in pixels before --scale, or nullopt without --crop.
std::optional<double> cropMargin(const Args& args, bool hud) {
  if (!args.has("crop")) return std::nullopt;
  if (hud)
    throw UsageError("option --crop: the HUD is drawn at the image's corner, not with --hud");
  if (args.get("crop")->empty()) return 12.0;
  return args.number("crop", 0.0, 1000.0);
}

constexpr const char* kSvgTextHelp =
    "the labels of an SVG: text (default: <text> elements in the DejaVu fonts, editable and "
    "searchable) or outlines (glyph outlines: the same look where the fonts are missing)";

// --svg-text text|outlines, for an SVG only.
render::SvgText svgTextOption(const Args& args, FigureFormat format) {
  const auto value = args.get("svg-text");
  if (!value) return render::SvgText::Text;
  if (*value != "text" && *value != "outlines")
    throw UsageError("option --svg-text: '" + *value + "' is not a way to draw text, expected " +
                     "text or outlines");
  if (format != FigureFormat::Svg)
    throw UsageError(std::string("option --svg-text: only for an .svg output, not .") +
                     (format == FigureFormat::Png ? "png" : "pdf"));
  return *value == "text" ? render::SvgText::Text : render::SvgText::Outlines;
}

}  // namespace

Args figureArgs() {
  Args args(
      "kinviz figure SCENE -o FILE.png|.svg|.pdf [--time T | --times T1,T2,... | --panels "
      "T1,T2,... [--columns N]] [--size WxH] [--width L] [--font-size L] [--scale K] [--dpi N] "
      "[--crop [N]] [--transparent] "
      "[--svg-text text|outlines] [--gl osmesa|egl]");
  args.option("o", "output file (required): .png (raster), .svg or .pdf (vectors)")
      .option("time", "time of the figure (default: the scene's figure time)")
      .option("times", "stroboscopic figure: earlier poses as fading ghosts, the last solid")
      .option("panels", kPanelsHelp)
      .option("columns", "panels per row of a figure of panels (default: at most 4 for --panels)")
      .option("scale", "screen scale: multiplies the pixel size, line widths and text (default 1)")
      .option("width", "printed width (8.5cm, 60mm, 3.2in, 240pt); the height keeps 16:10")
      .option("font-size", "printed label size (default 9pt) of a printed figure")
      .option("dpi",
              "print resolution in pixels per inch, 1..10000: the PNG's pHYs chunk (default 300 "
              "for a printed PNG), the SVG/PDF page size (points = pixels * 72 / dpi)")
      .flagWithNumber("crop", kCropHelp)
      .option("svg-text", kSvgTextHelp)
      .flag("steps",
            "Kennedy's construction step by step (a scene with graphical.instant_centres): a PDF "
            "of one page per step, or a PNG/SVG of one panel per step")
      .option("q", "NAME=VALUE[,...]: set coordinates' values at the figure's time (40deg)", true)
      .option("qd", "NAME=VALUE[,...]: set coordinates' rates at the figure's time", true)
      .option("qdd", "NAME=VALUE[,...]: set coordinates' accelerations at the figure's time", true)
      .flag("stage-times",
            "print the wall time of each stage (scene, motion, framing, fonts, finishing, "
            "drawing, encode, write) to stderr");
  declarePictureOptions(args);
  addPackagePathOption(args);
  return args;
}

int runFigure(const std::vector<std::string>& words) {
  Args args = figureArgs();
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    usePackagePaths(args);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Renders one print-quality still. The extension of -o picks the format:\n"
                   ".png (raster), .svg or .pdf (vectors: shaded polygons, real text:\n"
                   "selectable in the PDF, <text> elements in the SVG, or glyph outlines with\n"
                   "--svg-text outlines).\n"
                   "A printed figure (an .svg or .pdf without --size; --size in lengths such as\n"
                   "12cmx8cm; --width; --font-size; --dpi) has its page, labels and lines in\n"
                   "points at the printed size: labels --font-size (default 9pt), an .svg or\n"
                   ".pdf 16cm x 10cm by default, a .png at --dpi (default 300) pixels per inch;\n"
                   "--size 1000x650 --dpi 300 is 8.47cm x 5.5cm with 9pt labels. A --size in\n"
                   "pixels alone is a picture for the screen (labels 21 px times --scale).\n"
                   "A .png is drawn by the vector backend's drawing rasterised on the CPU\n"
                   "(cairo, no GL); with --hud (the overlay needs GL) or an explicit --gl it is\n"
                   "drawn by the GL renderer, as `render` draws frames. --samples applies to the\n"
                   "GL path only.\n";
      return 0;
    }
    return figureFromArgs(args, true);
  });
}

int figureFromArgs(const Args& args, bool report) {
  if (args.positional().size() != 1) throw UsageError("figure needs exactly one SCENE");
  const auto out = args.get("o");
  if (!out) throw UsageError("figure needs -o FILE.png, FILE.svg or FILE.pdf");
  checkOutputFile(*out, "o");
  checkNotAnInput(*out, {args.positional()[0]}, "o");
  FigureFormat format = FigureFormat::Png;
  try {
    format = figureFormatForPath(*out);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option -o: ") + e.what());
  }
  const render::SvgText svg_text = svgTextOption(args, format);
  const PrintLayout print =
      printLayout(args, format != FigureFormat::Png, 1600, 1000, render::kLabelPx);
  const double scale = print.scale;
  const double dpi = print.dpi;  // 0: a screen picture
  const PictureSetup setup = pictureSetupSized(args, print.width, print.height, print.scale);
  const std::optional<double> crop = cropMargin(args, setup.hud);
  if (setup.hud && format != FigureFormat::Png)
    throw UsageError("option --hud: the HUD is drawn into PNG figures only, not into ." +
                     std::string(format == FigureFormat::Svg ? "svg" : "pdf"));
  StageTimes stages(args.has("stage-times"));
  Scene scene = loadScene(args.positional()[0], parseOverrides(args.all("set")));
  // --q/--qd/--qdd: the configuration at the one instant the figure shows.
  const std::vector<CoordinateSetting> settings =
      parseConfiguration(args.all("q"), args.all("qd"), args.all("qdd"));
  if (!settings.empty()) {
    if (args.get("times") || args.get("panels"))
      throw UsageError(std::string("option --") + (args.get("times") ? "times" : "panels") +
                       ": --q, --qd and --qdd set one instant, expected --time");
    const double T = args.number("time").value_or(
        scene.figure_times.size() == 1 ? scene.figure_times[0] : scene.model.start_time);
    scene = loadConfiguredScene(args.positional()[0], parseOverrides(args.all("set")), settings, T);
    scene.figure_times = {T};
  }
  applyPanelsOptions(args, scene);
  std::vector<double> times;
  if (const auto ts = args.get("times")) {
    times = parseTimes(*ts);
  } else if (const auto t = args.number("time")) {
    times = {*t};
  } else if (!scene.figure_times.empty()) {
    times = scene.figure_times;
  } else {
    times = {scene.model.start_time};
  }
  const PlotPanelRequest plot_request = plotPanelRequest(args);
  if (!scene.panels.panels.empty() && !args.get("time") && !args.get("times")) {
    if (crop)
      throw UsageError(
          "option --crop: not with a figure of panels (their height is fitted to the content), "
          "expected --time T for one picture");
    if (setup.hud || !plot_request.y.empty())
      throw UsageError(std::string("option ") + (setup.hud ? "--hud" : "--plot") +
                       ": not with a figure of panels, expected --time T for one picture");
    const auto [w, h] =
        writeCompositionFigure(*out, panelsComposition(args, scene, setup.view), format, dpi,
                               args.has("gl") ? &setup.renderer : nullptr, svg_text);
    if (report)
      reportWritten(*out, "(" + std::to_string(w) + "x" + std::to_string(h) + ", " +
                              std::to_string(scene.panels.panels.size()) + " panels)");
    return 0;
  }
  if (!plot_request.y.empty() && setup.hud)
    throw UsageError("option --hud: not with --plot, expected one of them");
  if (!plot_request.y.empty() && crop)
    throw UsageError("option --crop: not with --plot, expected one of them");
  if (args.has("steps")) {
    if (scene.graphical.instant_centres.empty())
      throw UsageError("option --steps: scene '" + scene.name +
                       "' has no graphical instant_centres, expected a scene with Kennedy's "
                       "construction");
    if (!plot_request.y.empty() || setup.hud || crop || times.size() > 1)
      throw UsageError("option --steps: not with --plot, --hud, --crop or --times");
    Data data(scene.model);
    evaluate(scene.model, data, times.back());
    const int n = writeKennedySteps(*out, scene, data, setup.view, format, dpi, svg_text);
    if (report)
      reportWritten(*out, "(" + std::to_string(setup.view.width) + "x" +
                              std::to_string(setup.view.height) + ", " + std::to_string(n) +
                              (format == FigureFormat::Pdf ? " pages)" : " steps)"));
    return 0;
  }
  render::ViewOptions view_options = setup.view;
  const std::optional<PlotPanel> plot = plotPanelFor(scene, plot_request, view_options);
  // A scene with polygons: the mechanism beside its velocity and acceleration polygons (not
  // with --plot, --hud or --crop, which keep the mechanism's picture alone).
  const bool polygons = scene.graphical.hasPolygons() && !plot && !setup.hud && !crop;
  const PolygonPanelsLayout polygon_layout =
      polygonPanelsLayout(view_options.width, view_options.height);
  const int output_w = view_options.width, output_h = view_options.height;
  if (polygons) {
    view_options.width = polygon_layout.mechanism.w;
    view_options.height = polygon_layout.mechanism.h;
  }
  // A scene with Kennedy's construction and no polygons: the mechanism beside its circle
  // diagram (the same exceptions).
  const bool diagram =
      !polygons && !scene.graphical.instant_centres.empty() && !plot && !setup.hud && !crop;
  const KennedyPanelsLayout diagram_layout =
      kennedyPanelsLayout(view_options.width, view_options.height);
  if (diagram) {
    view_options.width = diagram_layout.mechanism.w;
    view_options.height = diagram_layout.mechanism.h;
  }
  const double t = times.back();
  times.pop_back();
  // One evaluation per instant, shared by the draw list and the HUD.
  Data data(scene.model);
  evaluate(scene.model, data, t);
  std::vector<Data> ghost_data(times.size(), Data(scene.model));
  std::vector<const Data*> ghosts;
  for (std::size_t g = 0; g < times.size(); ++g) {
    evaluate(scene.model, ghost_data[g], times[g]);
    ghosts.push_back(&ghost_data[g]);
  }
  stages.mark("scene");
  render::MotionSamples motion = render::sampleMotion(scene, view_options);
  stages.mark("motion");
  render::SceneView view(scene, view_options, std::move(motion));
  view.frameFor(data, ghosts);  // framed on this picture, not on the whole motion
  stages.mark("framing");
  render::DrawList list = view.buildFigure(data, ghosts);
  render::finishPicture(list);
  stages.mark("finishing");
  if (polygons) {
    const auto [w, h] =
        writeCompositionFigure(*out,
                               polygonComposition(scene, data, std::move(list), polygon_layout,
                                                  setup.view, output_w, output_h),
                               format, dpi, args.has("gl") ? &setup.renderer : nullptr, svg_text);
    if (report)
      reportWritten(*out, "(" + std::to_string(w) + "x" + std::to_string(h) + ", with polygons)");
    return 0;
  }
  if (diagram) {
    const auto [w, h] =
        writeCompositionFigure(*out,
                               kennedyComposition(scene, data, std::move(list), diagram_layout,
                                                  setup.view, output_w, output_h),
                               format, dpi, args.has("gl") ? &setup.renderer : nullptr, svg_text);
    if (report)
      reportWritten(*out,
                    "(" + std::to_string(w) + "x" + std::to_string(h) + ", with circle diagram)");
    return 0;
  }
  if (plot) {
    const auto [w, h] =
        writeCompositionFigure(*out, plot->compose(std::move(list), t), format, dpi,
                               args.has("gl") ? &setup.renderer : nullptr, svg_text);
    if (report) reportWritten(*out, "(" + std::to_string(w) + "x" + std::to_string(h) + ")");
    return 0;
  }
  const render::CropRect rect = crop ? render::cropRectOf(list, float(*crop * scale))
                                     : render::CropRect{0, 0, list.width, list.height};
  if (format != FigureFormat::Png) {
    writeVectorFigure(*out, list, format, dpi > 0 ? dpi : 96.0, rect, svg_text, &stages);
    stages.print();
    if (report) reportWritten(*out, pixelsAtDpi(rect.width, rect.height, dpi > 0 ? dpi : 96.0));
    return 0;
  }
  render::Image image;
  if (!setup.hud && !args.has("gl")) {
    // A still without HUD: the vector backend's drawing rasterised by cairo on the CPU, no
    // GL context (a fraction of the time and memory of the GL path).
    image = render::renderRaster(list, rect);
  } else {
    render::GlRenderer renderer(setup.renderer);
    if (setup.hud) {
      Hud hud(setup.view.scale, setup.view.theme == render::Theme::Dark);
      hud.render(renderer, list, scene.model, data, image);
    } else {
      renderer.render(list, image);
    }
    if (crop) image = render::cropImage(image, rect, list.background, list.transparent);
  }
  stages.mark("drawing");
  PngOptions png;
  png.dpi = dpi;
  PngEncoder encoder;
  const std::span<const std::uint8_t> bytes = encoder.encode(image, png);
  stages.mark("encode");
  writeFileAtomic(*out, bytes, Durability::Replaced);
  stages.mark("write");
  stages.print();
  if (report)
    reportWritten(*out,
                  "(" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
  return 0;
}

int runMainJob() {
  RenderJob job;
  job.scene = kDefaultExample;
  job.out_dir = std::filesystem::path("out") / kDefaultExample;
  job.video = job.out_dir / (std::string(kDefaultExample) + ".mp4");
  Args args("kinviz");
  return runCommand<SceneError>(args, [&] { return renderJob(job); });
}

}  // namespace kinviz
