// The traces of a scene view (SceneView::addTraces): each traced point's path from the motion
// samples, up to now (fading) or over the whole span, as cubic Hermite pieces cut into chords
// at the picture's resolution (trace_curve.hpp).

#include "render/view/scene_view.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "render/view/element_style.hpp"
#include "render/view/trace_curve.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

void SceneView::addTraces(DrawList& list, const Data& data, bool whole_span) const {
  const double t = data.time;
  const Palette& pal = palette(options_.theme);
  for (const auto& trace : motion_.traces) {
    const std::size_t index = std::size_t(&trace - motion_.traces.data());
    const ElementStyle* style = index < scene_.show.traces.size()
                                    ? styleOf(scene_.styles.traces, scene_.show.traces[index])
                                    : nullptr;
    // A tail: the last tail_s seconds up to now, fading out, in stills too.
    const bool tail = style && style->tail_s;
    const bool whole = whole_span && !tail;
    Polyline line;
    line.color = pal.trace;
    line.width_px = 2.2f;
    line.fade = !whole;
    // Cubic Hermite pieces between the exact samples (trace_curve.hpp), ending exactly at the
    // point's current state.
    std::optional<TraceKnot> end;
    if (!whole && index < scene_.show.traces.size()) {
      const PointState s = pointState(scene_.model, data, scene_.show.traces[index]);
      end = TraceKnot{t, f3(s.I_r_OP), f3(s.I_v_P)};
    }
    line.points = traceCurve(motion_.trace_times, trace, motion_.trace_velocities[index],
                             tail ? t - double(*style->tail_s) : -HUGE_VAL, whole ? HUGE_VAL : t,
                             kTraceChordTolerancePx * worldPerPixel(), end);
    if (!scene_.show.traces.empty())
      stylePolyline(line, styleOf(scene_.styles.traces,
                                  scene_.show.traces[std::size_t(&trace - motion_.traces.data())]));
    // A point at rest traces nothing (no line of zero length, no legend entry for it).
    const float pixel = worldPerPixel() * options_.scale;
    const bool moves = std::any_of(line.points.begin(), line.points.end(), [&](const auto& p) {
      return (p - line.points.front()).norm() > pixel;
    });
    if (line.points.size() > 1 && moves) list.polylines.push_back(line);
  }
}

}  // namespace kinviz::render
