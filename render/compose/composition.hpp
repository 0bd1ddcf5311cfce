#pragma once
// A composition: one image made of several pictures. Each panel is a finished draw list placed
// in a pixel rectangle of the output (its own size, camera, time, layers); an overlay draw list
// the size of the whole output carries what belongs to no panel: the title, the captions under
// the panels, the arrows between panels with their labels, a plot's cursor. Everything is
// decided here, on the CPU: the grid layout (panelGrid), the overlay items in output pixels
// (CompositionOverlay). The backends only draw it (vector_backend.hpp: SVG, PDF and the CPU
// raster; gl_renderer.hpp: each panel into its viewport, then the overlay). No GL.
//
// Units: pixels of the output (x right, y down, origin top-left), scale applied.

#include <string>
#include <utility>
#include <vector>

#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// A rectangle of output pixels: first column x, first row y, width w, height h.
struct PanelRect {
  int x = 0, y = 0, w = 0, h = 0;
  bool operator==(const PanelRect&) const = default;
};

/// One panel: `list` (list.width == rect.w, list.height == rect.h) drawn at rect.
struct CompositionPanel {
  PanelRect rect;
  DrawList list;
};

/// The whole image. background fills the output first (unless transparent), then each panel's
/// list is drawn into its rectangle (over its own background, clipped to it), then the overlay
/// over everything. The overlay is a transparent list of the output's size whose items are in
/// output pixels (see overlayList); it has no meshes.
struct Composition {
  int width = 1280;
  int height = 720;
  float scale = 1.0f;
  Color background{1, 1, 1, 1};
  bool transparent = false;
  std::vector<CompositionPanel> panels{};
  DrawList overlay{};
};

// ---------------------------------------------------------------------------------------------
// Layout
// ---------------------------------------------------------------------------------------------

/// Sizes of a grid of panels, in pixels at scale 1 (multiplied by `scale`).
struct GridRequest {
  int count = 1;                    ///< panels
  int columns = 0;                  ///< panels per row; 0: all in one row
  int width = 1600, height = 1000;  ///< the output (scale applied)
  float scale = 1.0f;
  bool title = false;     ///< a title band above the panels
  bool captions = false;  ///< a caption band under each row of panels
  /// Width of the gap between neighbouring panels of a row (scale applied): room for an arrow
  /// and its label; at least the plain gap.
  float gap_px = 0.0f;
  /// A gap of gap_px also before the first panel of every row (arrows from the row above).
  bool lead_gap = false;
};

/// Margins and bands of a grid (pixels at scale 1).
inline constexpr float kGridMarginPx = 16.0f;
inline constexpr float kGridPlainGapPx = 16.0f;
inline constexpr float kTitlePx = 26.0f;    ///< title text size
inline constexpr float kCaptionPx = 20.0f;  ///< caption text size
inline constexpr float kArrowLabelPx = 20.0f;

/// Where everything of a grid goes.
struct GridLayout {
  std::vector<PanelRect> panels;  ///< row by row, left to right
  int columns = 1, rows = 1;
  float title_baseline = 0;  ///< y of the title's baseline (centred at width / 2)
  /// Caption baseline of each panel (centred under it).
  std::vector<Eigen::Vector2f> captions;
};

/// Lays out `count` panels in rows of `columns`, equal sizes, filling the output inside the
/// margins, the title band and the caption bands. Throws std::invalid_argument when they do not
/// fit (a panel smaller than 16 x 16 pixels) or count < 1.
GridLayout panelGrid(const GridRequest& request);

/// The output size (request.width and height aside) whose grid has panels of panel_w x panel_h.
std::pair<int, int> gridSize(const GridRequest& request, int panel_w, int panel_h);

/// The smallest total gap (scale applied) that holds an arrow and the widest of `labels` (label
/// markup of label_markup.hpp): the label's width plus room on both sides.
float arrowGapPx(const std::vector<std::string>& labels, float scale);

// ---------------------------------------------------------------------------------------------
// The overlay
// ---------------------------------------------------------------------------------------------

/// An empty transparent list of the output's size whose camera maps world (x, height - y) to
/// pixel (x, y): items written through CompositionOverlay are in output pixels.
DrawList overlayList(int width, int height, float scale);

/// Writes the overlay items of a composition in output pixels.
class CompositionOverlay {
 public:
  explicit CompositionOverlay(DrawList& overlay) : list_(overlay) {}
  /// A label (markup of label_markup.hpp) with its baseline at (x, y), size in pixels at scale 1.
  void text(const std::string& markup, Eigen::Vector2f at, float size_px, Align align,
            const Color& color, bool bold = false);
  /// The same for text already set in spans.
  void text(std::vector<TextSpan> spans, Eigen::Vector2f at, float size_px, Align align,
            const Color& color, bool bold = false);
  /// An arrow from `from` to `to` (pixels), width and head in pixels at scale 1.
  void arrow(Eigen::Vector2f from, Eigen::Vector2f to, const Color& color, float width_px = 3.0f,
             float head_px = 14.0f);
  /// A polyline through `points` (pixels).
  void line(const std::vector<Eigen::Vector2f>& points, const Color& color, float width_px,
            bool dashed = false);
  /// A dot marker at `at` (pixels).
  void dot(Eigen::Vector2f at, const Color& color, float size_px);

 private:
  Eigen::Vector3f world(Eigen::Vector2f px) const;
  DrawList& list_;
};

/// The arrow between two panels of a grid (pixels): across the gap between them when they are
/// in the same row (at mid height), else in the lead gap (gap_px wide) before `to` (at its mid
/// height). `label_at` receives the label's baseline centre (above the arrow).
void arrowBetween(const PanelRect& from, const PanelRect& to, float gap_px, float scale,
                  Eigen::Vector2f& tail, Eigen::Vector2f& head, Eigen::Vector2f& label_at);

/// Finishes every panel's list and the overlay (picture.hpp), each as a still.
void finishComposition(Composition& composition);

}  // namespace kinviz::render
