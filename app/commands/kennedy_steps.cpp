#include "app/commands/kennedy_steps.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "app/commands/kennedy_panels.hpp"
#include "app/io/atomic_file.hpp"
#include "render/backends/vector/vector_backend.hpp"
#include "render/finish/picture.hpp"
#include "render/view/palette.hpp"
#include "render/view/scene_view.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz {

namespace {

/// The caption band under each picture, pixels at scale 1.
constexpr float kCaptionPx = 17.0f;
constexpr float kCaptionBand = 40.0f;

}  // namespace

std::string kennedyStepCaption(const Scene& scene, const KennedyConstruction& k, int step) {
  const auto name = [&](int i) { return render::bodyName(scene.model, k.bodies[std::size_t(i)]); };
  // I_ij with the lower number first, as the centres are named.
  const auto centre = [&](int i, int j) {
    return "I_{" + name(std::min(i, j)) + name(std::max(i, j)) + "}";
  };
  if (step <= 0) {
    int primary = 0;
    for (const KennedyCentre& c : k.centres)
      primary +=
          c.source != KennedyCentre::Source::Unknown && c.source != KennedyCentre::Source::Kennedy;
    return "The " + std::to_string(primary) + " primary centres: pins, sliders, rolling contacts";
  }
  const auto [i, j] = k.order[std::size_t(step - 1)];
  const KennedyCentre& c = k.centre(i, j);
  return std::to_string(step) + ". " + centre(i, j) + " on the line " + centre(i, c.k) + " " +
         centre(c.k, j) + " and on the line " + centre(i, c.l) + " " + centre(c.l, j);
}

std::vector<render::Composition> kennedyStepPages(const Scene& scene, const Data& data,
                                                  const render::ViewOptions& view) {
  const KennedyConstruction k =
      kennedyConstruction(scene.model, data, scene.graphical.instant_centres);
  const int steps = int(k.order.size()) + 1;
  const float s = view.scale;
  const render::Palette& pal = render::palette(view.theme);
  // One page per step: the mechanism (framed once, on the whole construction) beside the
  // circle diagram, the caption under both.
  const int band = int(std::lround(kCaptionBand * s));
  const KennedyPanelsLayout layout = kennedyPanelsLayout(view.width, view.height - band);
  render::ViewOptions mech = view;
  mech.width = layout.mechanism.w;
  mech.height = layout.mechanism.h;
  render::SceneView v(scene, mech);
  v.frameFor(data);
  mech.camera = v.camera();
  std::vector<render::Composition> pages;
  for (int step = 0; step < steps; ++step) {
    mech.kennedy_steps = step;
    v.setOptions(mech);
    render::DrawList list = v.buildFigure(data);
    render::finishPicture(list);
    render::Composition c = kennedyComposition(scene, data, std::move(list), layout, view,
                                               view.width, view.height - band, step);
    // The caption band under the pictures: the composition grows by it.
    c.height = view.height;
    render::DrawList overlay = render::overlayList(view.width, view.height, s);
    render::CompositionOverlay o(overlay);
    o.text(kennedyStepCaption(scene, k, step), {20.0f * s, float(view.height) - 14.0f * s},
           kCaptionPx, render::Align::Left, pal.text);
    o.line({{12.0f, float(view.height - band)},
            {float(view.width) - 12.0f, float(view.height - band)}},
           pal.grid, 1.0f);
    const float rule_x = float(layout.diagram.x);
    o.line({{rule_x, 12.0f}, {rule_x, float(view.height - band) - 12.0f}}, pal.grid, 1.0f);
    c.overlay = std::move(overlay);
    render::finishPicture(c.overlay);
    pages.push_back(std::move(c));
  }
  return pages;
}

int writeKennedySteps(const std::filesystem::path& path, const Scene& scene, const Data& data,
                      const render::ViewOptions& view, FigureFormat format, double dpi,
                      render::SvgText svg_text) {
  const KennedyConstruction k =
      kennedyConstruction(scene.model, data, scene.graphical.instant_centres);
  const int steps = int(k.order.size()) + 1;
  const float s = view.scale;
  const render::Palette& pal = render::palette(view.theme);
  if (format == FigureFormat::Pdf) {
    writeFileAtomic(
        path, render::renderPdfPages(kennedyStepPages(scene, data, view), dpi > 0 ? dpi : 96.0),
        Durability::Replaced);
    return steps;
  }
  // One figure: the mechanism at each step in a grid, its caption under it.
  const int columns = int(std::ceil(std::sqrt(double(steps))));
  const int rows = (steps + columns - 1) / columns;
  const int cell_w = view.width / columns, cell_h = view.height / rows;
  const int band = int(std::lround(kCaptionBand * s));
  render::ViewOptions cell = view;
  cell.layers.legend = false;  // one legend a panel would repeat itself nine times
  cell.width = cell_w;
  cell.height = std::max(1, cell_h - band);
  render::SceneView v(scene, cell);
  v.frameFor(data);
  cell.camera = v.camera();
  render::Composition c;
  c.width = cell_w * columns;
  c.height = cell_h * rows;
  c.scale = s;
  c.background = pal.background;
  c.transparent = view.transparent;
  c.overlay = render::overlayList(c.width, c.height, s);
  render::CompositionOverlay o(c.overlay);
  for (int step = 0; step < steps; ++step) {
    cell.kennedy_steps = step;
    v.setOptions(cell);
    render::DrawList list = v.buildFigure(data);
    const int x = (step % columns) * cell_w, y = (step / columns) * cell_h;
    c.panels.push_back({{x, y, cell.width, cell.height}, std::move(list)});
    o.text(kennedyStepCaption(scene, k, step),
           {float(x) + 0.5f * float(cell_w), float(y + cell_h) - 14.0f * s}, kCaptionPx - 3.0f,
           render::Align::Center, pal.text);
  }
  render::finishComposition(c);
  writeCompositionFigure(path, c, format, dpi, nullptr, svg_text);
  return steps;
}

}  // namespace kinviz
