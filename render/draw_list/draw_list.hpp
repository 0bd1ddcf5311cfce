#pragma once
// The draw list: everything one picture shows, in plain data. No GL here.
//
// Two stages fill it, both on the CPU:
//   1. the scene view (scene_view.hpp) writes the items in world units: meshes, polylines,
//      arrows, markers and texts (each text names the item it labels, Text::names);
//   2. the finishing pass (picture.hpp, finishPicture) projects every item to pixels and lays
//      out and places the labels, writing DrawList::finished (FinishedPicture below):
//        ScreenArrow / ScreenPolyline / ScreenMarker / ScreenSolid  one per item, in pixels
//        FinishedLabel   glyphs at absolute pen positions, ink box, colour, halo, named item
//        LeaderLine      a thin line from a label moved away from its item back to it
// Backends (gl_renderer.hpp raster, the vector backend) only draw the finished list: they
// decide no layout. The types of stage 2 are stable; they only grow.
//
// Units: positions in world units (the scene's metres), sizes marked _px in pixels at
// scale 1; every _px size is multiplied by DrawList::scale (print figures). Everything in
// FinishedPicture is in output pixels (x right, y down, origin top-left), scale applied.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "render/draw_list/camera.hpp"
#include "render/text/font.hpp"

namespace kinviz {
struct TriangleMesh;  // kinematics/scene/mesh/triangle_mesh.hpp
}  // namespace kinviz

namespace kinviz::render {

/// Linear-light-agnostic RGBA colour, components in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

// ---------------------------------------------------------------------------------------------
// Items
// ---------------------------------------------------------------------------------------------

enum class Shape { Box, Cylinder, Sphere, Capsule, Cone, Triangles };

/// A shaded solid: the unit shape scaled by size and placed by pose (world <- shape).
/// Box: size = full extents. Cylinder, Capsule: radius size.x, length size.z along local z,
/// centred on the origin (a capsule's caps are added beyond the length). Sphere: radius size.x.
/// Cone: base radius size.x at z = 0, apex at z = size.z. Triangles: the loaded mesh
/// `triangles` (a body's mesh file, kinematics/scene/mesh/), shared, not copied, in its own
/// coordinates (size not used). Alpha < 1 draws it translucent (stroboscopic ghosts) after all
/// opaque items.
struct Mesh {
  Shape shape = Shape::Box;
  Eigen::Vector3f size{1, 1, 1};
  std::shared_ptr<const TriangleMesh> triangles{};  ///< Triangles: the mesh
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  Color color;
  bool outline = true;  ///< dark silhouette / edge lines so planar figures stay crisp
};

/// What a vector quantity is; the legend and the colour scheme are per kind.
enum class Quantity {
  Position,
  Velocity,
  Acceleration,
  AngularVelocity,
  AngularAcceleration,
  FrameAxis,
  Other
};

/// An arrow from tail to head (world), with a proper cone-shaped head; width and head length
/// in pixels. double_head draws the two-headed arrow used for angular quantities.
struct Arrow {
  Eigen::Vector3f tail{0, 0, 0};
  Eigen::Vector3f head{1, 0, 0};
  Color color;
  Quantity quantity = Quantity::Other;
  float width_px = 3.0f;
  float head_px = 14.0f;
  bool double_head = false;
};

/// A thick anti-aliased polyline. fade: alpha ramps from 0 at points.front() to color.a at
/// points.back() (trajectories). dashed: dashes dash_px long.
struct Polyline {
  std::vector<Eigen::Vector3f> points;
  Color color;
  float width_px = 2.0f;
  bool fade = false;
  bool dashed = false;
  float dash_px = 8.0f;
  bool on_top = false;          ///< drawn without depth test (grid stays under, traces over)
  bool label_obstacle = false;  ///< labels keep off it (annotations: arcs, supports, hatches)
  /// A dash pattern (on, off, on, off, ... pixels; an even count): when not empty, the line is
  /// dashed by it instead of by dashed / dash_px (scene styles, render/view/element_style.hpp).
  std::vector<float> dash_pattern_px{};
  bool backdrop = false;  ///< the ground grid: drawn, but not content (framing, --crop)
};

enum class MarkerShape { Dot, Circle, Cross, Icr, CentreOfMass };

/// A screen-facing marker of fixed pixel size at a world point. Icr: ring with a cross.
/// CentreOfMass: a ring with its upper-right and lower-left quarters filled (the textbook
/// symbol; put a Dot of the background colour under it for the two open quarters).
struct Marker {
  Eigen::Vector3f position{0, 0, 0};
  Color color;
  MarkerShape shape = MarkerShape::Dot;
  float size_px = 8.0f;
};

/// Where a span sits: on the baseline, in a subscript or superscript, or in a subscript's own
/// subscript (the 1 of v with subscript P₁, label_markup.hpp namedSymbol).
enum class Script { Normal, Subscript, Superscript, Subsubscript };

/// One run of text with one style. Text is UTF-8; a combining dot above (U+0307) or two dots
/// (U+0308) after a letter are drawn over it (phi-dot). serif: DejaVu Serif (mathematical
/// symbols, label_markup.hpp) instead of DejaVu Sans (words).
struct TextSpan {
  std::string text;
  Script script = Script::Normal;
  bool bold = false;
  bool italic = false;
  bool serif = false;
};

enum class Align { Left, Center, Right };

/// What kind of item a label names.
enum class ItemKind { None, Arrow, Marker, Mesh, Polyline };

/// The item a label names: DrawList::arrows[index] for ItemKind::Arrow, and so on. Set by
/// whoever creates the label; placement keeps the label beside it (no matching by position).
struct ItemRef {
  ItemKind kind = ItemKind::None;
  int index = -1;
  bool operator==(const ItemRef&) const = default;
};

/// A label: spans laid out left to right, anchored at a world point (or a pixel position when
/// screen_space), moved by offset_px (x right, y down), with an optional halo. The GL layer
/// keeps it inside the image.
struct Text {
  std::vector<TextSpan> spans;
  Eigen::Vector3f anchor{0, 0, 0};
  Eigen::Vector2f offset_px{0, 0};
  bool screen_space = false;  ///< anchor.x, anchor.y are pixels from the top-left
  float size_px = 18.0f;
  Color color;
  Color halo_color{1, 1, 1, 0.85f};
  bool halo = true;
  Align align = Align::Left;
  ItemRef names;  ///< the item this label names (None: free text, e.g. the legend)
  /// The scene file's key of the labelled item ("velocity.P", "point.Q"): what `labels:`
  /// re-words, hides or moves (render/view/label_overrides_view.hpp); empty for other text.
  std::string item_key;
  /// Not zero: the label lies on this side of its anchor (x right, y down, components -1, 0 or
  /// 1; (0, -1) is above), moved by offset_px, and placement keeps it on that side.
  Eigen::Vector2f side{0, 0};
  /// Placed where the scene asked (a side or an offset): placement moves it only off ink, with
  /// no preference of its own for a reading direction.
  bool hinted = false;
};

/// Directional light (towards the light, world) and an ambient term.
struct Light {
  Eigen::Vector3f direction{0.35f, 0.45f, 1.0f};
  float ambient = 0.35f;
};

// ---------------------------------------------------------------------------------------------
// The finished picture: every item in output pixels (finishPicture in picture.hpp fills it)
// ---------------------------------------------------------------------------------------------

/// A pixel box (x right, y down), x0 <= x1, y0 <= y1.
struct Box2 {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// A projected point: pixel position, NDC depth in [-1, 1] (smaller is nearer), and whether it
/// is in front of the eye and finite.
struct ScreenPoint {
  Eigen::Vector2f px{0, 0};
  float depth = 0;
  bool valid = false;
};

/// An arrow in pixels. Along the arrow u runs from the tail (u = 0) to the tip (u = length),
/// across it v = 0 on the axis (dir rotated by +90 degrees is +v). The shape: a shaft, the
/// rectangle u in [0, shaft_end], |v| <= shaft_half_width, and `heads` triangles with tips at
/// u = length (and length - 0.62 head_length for the second head), base head_length behind
/// the tip, base half width head_half_width. `outline` is that union as one simple polygon in
/// pixels; the drawn arrow is the polygon filled with `fill` and ringed outside by
/// `outline_px` of `outline_color`. Not visible: nothing to draw (zero length, behind the eye).
struct ScreenArrow {
  bool visible = false;
  Eigen::Vector2f tail{0, 0}, tip{0, 0};
  Eigen::Vector2f dir{1, 0};  ///< unit vector tail -> tip
  float length = 0;
  float shaft_half_width = 0;
  float shaft_end = 0;
  float head_length = 0;
  float head_half_width = 0;
  int heads = 1;
  float outline_px = 1;
  Color fill{}, outline_color{};
  std::vector<Eigen::Vector2f> outline{};  ///< the whole arrow as one polygon (pixels)
};

/// A polyline in pixels: runs of points in front of the eye (the line breaks where it passes
/// behind the eye), each point with its NDC depth and its distance along the whole line
/// (pixels, counted across runs; dashes and fading follow it). half_width: half the stroke
/// width. dash_px > 0: dashes of that length with gaps of the same length, starting "on" at
/// along = 0 (dashes() gives the pieces). fade: alpha at a point is color.a * along / length.
struct ScreenPolyline {
  struct Run {
    std::vector<Eigen::Vector2f> px{};
    std::vector<float> depth{};
    std::vector<float> along{};
  };
  std::vector<Run> runs{};
  float half_width = 1;
  float dash_px = 0;
  float length = 0;  ///< total length in pixels
  bool fade = false;
  bool on_top = false;  ///< drawn over the solids without depth test
  Color color{};
  /// Not empty: the dash pattern (on, off, ... pixels, scale applied) instead of dash_px;
  /// dashes() gives the pieces, which the GL renderer strokes as solid lines.
  std::vector<float> dash_pattern{};
};

/// A marker in pixels, centred at `centre` with radius `radius` and stroke half width
/// `line_half_width`. Dot: a disc of `radius` ringed outside by `outline_px` of
/// outline_color. Circle: a ring of mid radius radius - line_half_width. Cross: the two
/// diagonals from -0.7071 radius to +0.7071 radius in x and y. Icr: the ring plus a horizontal
/// and a vertical stroke from -1.3 radius to +1.3 radius. CentreOfMass: the ring plus the disc
/// of `radius` where x y < 0 in pixels (the upper-right and lower-left quarters on screen).
/// Strokes are 2 line_half_width wide.
struct ScreenMarker {
  bool visible = false;
  Eigen::Vector2f centre{0, 0};
  float depth = 0;
  MarkerShape shape = MarkerShape::Dot;
  float radius = 0;
  float line_half_width = 0;
  float outline_px = 0;
  Color fill{}, outline_color{};
};

/// A solid's footprint in pixels: the convex hull of its projected bounding box (what labels
/// keep off; the vector backend's shaded polygons come from solid_polygons.hpp). Empty when not
/// drawable or behind the eye.
struct ScreenSolid {
  std::vector<Eigen::Vector2f> hull{};
};

/// One glyph of a finished label at its absolute pen position (baseline, pixels).
struct FinishedGlyph {
  FontStyle style = FontStyle::Regular;
  int glyph = 0;  ///< glyph index in the DejaVu face of `style` (Sans or Serif)
  char32_t codepoint = 0;
  float x = 0, y = 0;
  float size_px = 0;  ///< output pixels (scale applied)
};

/// A laid-out, placed label: DrawList::texts[text] at its final place, inside the image.
/// Drawn as: the halo (each glyph's outline grown by halo_px in halo_color) under all glyphs,
/// then the glyphs in color. ink: the union of the glyph ink boxes (without halo).
struct FinishedLabel {
  int text = -1;    ///< index into DrawList::texts
  ItemRef names{};  ///< the item it names (copied from the text)
  /// The further items it names: one label for coinciding axes (label_join.hpp) names every
  /// arrow it labels, `names` the first, these the others in list order; empty otherwise.
  std::vector<ItemRef> also_names{};
  std::vector<FinishedGlyph> glyphs{};
  Eigen::Vector2f origin{0, 0};  ///< baseline origin (Align point) in pixels
  Eigen::Vector2f shift{0, 0};   ///< how far placement moved it from its preferred spot
  Box2 ink{};
  Color color{};
  Color halo_color{};
  float halo_px = 0;  ///< 0: no halo
  bool screen_space = false;
};

/// A thin line from a label that had to move away from its item back to the item.
struct LeaderLine {
  Eigen::Vector2f from{0, 0};  ///< on the label's box
  Eigen::Vector2f to{0, 0};    ///< on (or at) the item
  float half_width = 0.6f;
  Color color{};
  int label = -1;  ///< index into FinishedPicture::labels
};

/// The picture in output pixels. The item vectors are parallel to the draw list's (arrows[k]
/// is DrawList::arrows[k] on screen); labels hold only the visible texts, in drawing order.
struct FinishedPicture {
  bool done = false;  ///< set by finishPicture
  std::vector<ScreenSolid> solids{};
  std::vector<ScreenPolyline> polylines{};
  std::vector<ScreenArrow> arrows{};
  std::vector<ScreenMarker> markers{};
  std::vector<LeaderLine> leaders{};
  std::vector<FinishedLabel> labels{};
};

/// Everything one image shows.
struct DrawList {
  int width = 1280;
  int height = 720;
  float scale = 1.0f;  ///< multiplies every _px size (print figures)
  Camera camera;
  Light light;
  Color background{1, 1, 1, 1};
  bool transparent = false;  ///< background alpha 0
  std::vector<Mesh> meshes{};
  std::vector<Polyline> polylines{};
  std::vector<Arrow> arrows{};
  std::vector<Marker> markers{};
  std::vector<Text> texts{};
  FinishedPicture finished;  ///< filled by finishPicture (picture.hpp)
};

}  // namespace kinviz::render
