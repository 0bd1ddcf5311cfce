#include "app/commands/plot_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/cli/args.hpp"
#include "app/cli/message_number.hpp"
#include "app/cli/output_path.hpp"
#include "app/cli/print_size.hpp"
#include "app/cli/written_message.hpp"
#include "app/commands/figure_output.hpp"
#include "app/io/png.hpp"
#include "app/io/scene_source.hpp"
#include "app/plot/plot_axis_options.hpp"
#include "app/plot/plot_model.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/plot/plot_picture.hpp"

namespace kinviz {

Args plotArgs() {
  Args args(
      "kinviz plot SCENE -o FILE.png|.svg|.pdf --y Q1,Q2,... [--x Q] [--from T] [--to T] "
      "[--samples N] [--units deg|rad] [--xlabel TEXT] [--ylabel TEXT] [--xrange A:B] "
      "[--yrange A:B] [--in FRAME] [--size WxH] [--width L] [--font-size L] [--scale K] [--dpi N] "
      "[--theme light|dark]");
  args.option("o", "output file (required): .png (raster), .svg or .pdf (vectors)")
      .option("y",
              "quantities on the y axis, comma-separated or repeated; NAME:deg shows an angle "
              "in degrees (docs/plot.md)",
              true)
      .option("x", "quantity on the x axis (default time): a phase portrait or a curve")
      .option("from", "first time (default: the scene's start time)")
      .option("to", "last time (default: the scene's end time)")
      .option("samples", "instants evenly from --from to --to, 2..100000 (default 600)");
  declarePlotAxisOptions(args, "");
  args.option("in", "express every vector in this frame (default I)")
      .option("size",
              "image size WxH in pixels (before --scale; default 1200x750), or printed in "
              "lengths: 16cmx10cm")
      .option("width", "printed width (12cm, 4.7in); the height keeps 16:10")
      .option("font-size", "printed size of the axis labels (default 9pt) of a printed plot")
      .option("scale", "screen scale: multiplies the pixel size, line widths and text (default 1)")
      .option("dpi",
              "print resolution in pixels per inch, 1..10000: the PNG's pHYs chunk (default 300 "
              "for a printed PNG), the SVG/PDF page size (points = pixels * 72 / dpi)")
      .option("theme", "light or dark (default light)")
      .flag("transparent", "transparent background")
      .option("set", "override a parameter or a coordinate's motion: NAME=VALUE", true);
  addPackagePathOption(args);
  return args;
}

int runPlot(const std::vector<std::string>& words) {
  Args args = plotArgs();
  return runCommand<SceneError>(args, [&] {
    args.parse(words);
    usePackagePaths(args);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Plots quantities over time (or against another quantity). Names are the\n"
                   "columns of 'kinviz eval SCENE --csv', e.g. coordinates.theta1.q,\n"
                   "points.P.velocity.x, frames.B.angular_velocity.z.\n";
      return 0;
    }
    return plotFromArgs(args, true);
  });
}

int plotFromArgs(const Args& args, bool report) {
  if (args.positional().size() != 1) throw UsageError("plot needs exactly one SCENE");
  const auto out = args.get("o");
  if (!out) throw UsageError("plot needs -o FILE.png, FILE.svg or FILE.pdf");
  checkNotAnInput(*out, {args.positional()[0]}, "o");
  FigureFormat format = FigureFormat::Png;
  try {
    format = figureFormatForPath(*out);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option -o: ") + e.what());
  }
  PlotRequest request;
  request.y = quantityList(args.all("y"), "y");
  if (request.y.empty())
    throw UsageError("option --y: missing, expected the quantities to plot (docs/plot.md)");
  if (const auto x = args.get("x")) request.x = *x;
  const PlotAxisOptions axes = plotAxisOptions(args, "");
  request.angles = axes.angles;
  request.x_axis = axes.x;
  request.y_axis = axes.y;
  if (const auto n = args.integer("samples")) {
    if (*n < 2 || *n > kMaxPlotSamples)
      throw UsageError("option --samples: " + *args.get("samples") +
                       " is out of range, expected 2.." + std::to_string(kMaxPlotSamples));
    request.samples = *n;
  }
  render::PlotStyle style;
  const PrintLayout print =
      printLayout(args, format != FigureFormat::Png, 1200, 750, render::kPlotLabelPx);
  style.scale = print.scale;
  style.width = print.width;
  style.height = print.height;
  if (float(style.width) < 320.0f * style.scale || float(style.height) < 200.0f * style.scale)
    throw UsageError("option --size: " + std::to_string(style.width) + "x" +
                     std::to_string(style.height) +
                     " pixels is too small for a plot at its text size, expected at least " +
                     "320x200 (at --scale 1; with 9pt labels at least 12cm x 7.5cm)");
  const double dpi = print.dpi;  // 0: a screen picture
  if (const auto theme = args.get("theme")) {
    if (*theme == "dark") {
      style.theme = render::Theme::Dark;
    } else if (*theme != "light") {
      throw UsageError("option --theme: '" + *theme + "' is not a theme, expected light or dark");
    }
  }
  style.transparent = args.has("transparent");
  const Scene scene = loadScene(args.positional()[0], parseOverrides(args.all("set")));
  const Model& m = scene.model;
  request.from = args.number("from").value_or(m.start_time);
  request.to = args.number("to").value_or(m.end_time);
  if (!(request.from < request.to))
    throw UsageError("option --to: " + messageNumber(request.to) + " is not after --from " +
                     messageNumber(request.from) + ", expected a time range with from < to");
  if (const auto f = args.get("in")) {
    request.in_frame = m.frameIndex(*f);
    if (request.in_frame < 0)
      throw UsageError("option --in: '" + *f + "' is not a frame of the scene");
    request.in_given = true;
  }
  const render::PlotModel model = buildPlotModel(scene, request);
  const render::DrawList list = render::plotDrawList(model, style);
  if (format != FigureFormat::Png) {
    writeVectorFigure(*out, list, format, dpi > 0 ? dpi : 96.0);
    if (report) reportWritten(*out, pixelsAtDpi(list.width, list.height, dpi > 0 ? dpi : 96.0));
    return 0;
  }
  render::GlRenderer renderer;
  render::Image image;
  renderer.render(list, image);
  PngOptions png;
  png.dpi = dpi;
  writePng(*out, image, png, Durability::Replaced);
  if (report)
    reportWritten(*out,
                  "(" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
  return 0;
}

}  // namespace kinviz
