#pragma once
// Scene styles (kinematics/scene/figure/element_style.hpp) applied to draw-list items: a style's
// colour, opacity, width and dash pattern over the scene view's defaults, the ghost style of frames
// and bodies, and dashed arrows (a dashed shaft with a solid head). No GL.

#include <map>
#include <optional>
#include <vector>

#include "kinematics/scene/figure/element_style.hpp"
#include "render/draw_list/draw_list.hpp"

namespace kinviz::render {

/// The style of element `index`, or nothing.
const ElementStyle* styleOf(const std::map<int, ElementStyle>& styles, int index);

/// `base` with the style's colour (if any) and its alpha multiplied by the style's opacity.
Color styledColor(const Color& base, const ElementStyle* style);

/// The effective style of a frame: its own, or when it is a ghost the ghost style (one-colour
/// triad in the ghost colour, or the frame's own colour, or `ghost_grey`; faded; dashed; thinner
/// axes) with the frame's own settings where it has them.
ElementStyle frameStyle(const ElementStyle* own, const GhostStyle& ghost, const Color& ghost_grey);

/// Colour, opacity, width and dash of a style on a polyline (traces).
void stylePolyline(Polyline& line, const ElementStyle* style);
/// Colour and opacity of a style on a point marker; its width is the dot's diameter.
void styleMarker(Marker& marker, const ElementStyle* style);
/// Colour and opacity of a style on a body's mesh; a ghost body is faded by the ghost opacity
/// and drawn without its silhouette outline.
void styleMesh(Mesh& mesh, const ElementStyle* style, const GhostStyle& ghost);

/// Adds `arrow` to the list with the style's colour, opacity and width (the shaft; the head
/// grows with it). With a dash pattern the shaft is a dashed polyline (`dash_px`, pixels at
/// scale 1) and the arrow keeps only its head, head_px long (world_per_px converts). Returns
/// the index of the arrow added (what its label names).
std::size_t addStyledArrow(DrawList& list, Arrow arrow, const ElementStyle* style,
                           float world_per_px);

/// The label of a stroboscope ghost at time t: "t = 0.50 s" (`decimals` after the point), the
/// variable italic, number and unit upright.
std::vector<TextSpan> ghostTimeLabel(double t, int decimals = 2);

/// The label of a stroboscope instant by the coordinate `ghost` names (GhostStyle::
/// label_coordinate) at value q: "θ₂ = 15°" (degrees, whole or to a tenth) or "s = 0.25 m".
std::vector<TextSpan> ghostValueLabel(const GhostStyle& ghost, double q);

/// Labels an instant of a stroboscope whose bodies are list.meshes[first_mesh, end) with
/// `spans` beyond the far end of the mesh that is highest on screen (a link) or above it,
/// naming it (nothing when the instant has no bodies).
void addGhostLabel(DrawList& list, std::size_t first_mesh, std::vector<TextSpan> spans,
                   const Color& color, const Color& halo);

}  // namespace kinviz::render
