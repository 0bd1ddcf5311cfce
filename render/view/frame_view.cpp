// The frames of a scene view (SceneView::addFrames): a triad of axis arrows per shown frame (an
// axis along the line of sight as the out-of-the-page or into-the-page symbol), the axes'
// letters when the triad is large enough on screen, and the frame's name.

#include "render/view/scene_view.hpp"

#include <cmath>
#include <string>

#include "render/text/label_markup.hpp"
#include "render/view/element_style.hpp"
#include "render/view/frame_axis_letters.hpp"
#include "render/view/ghost_contrast.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

void SceneView::addFrames(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const Palette& pal = palette(options_.theme);
  const Eigen::Vector3f view = (camera_.eye - camera_.target).normalized();
  const double L = scene_.show.frame_size;
  std::vector<Eigen::Vector3f> origins;
  for (int f : scene_.show.frames) {
    const NodeState s = frameState(m, data, f);
    const Eigen::Vector3f o = f3(s.I_r_ON);
    // Frames sharing an origin (Euler sequences) are told apart by their axis labels alone.
    bool shared_origin = false;
    for (const auto& p : origins)
      shared_origin |= (p - o).norm() < 1e-6f * float(motion_.characteristic);
    origins.push_back(o);
    // A triad small on screen is named, not lettered (frame_axis_letters.hpp).
    const bool lettered = letteredAxes(
        float(L) / (worldPerPixel() * options_.scale),
        shared_origin && originSharedThroughout(m, motion_.instants, scene_.show.frames,
                                                origins.size() - 1, 1e-6 * motion_.characteristic));
    const std::string& name = frameName(m, f);
    const ElementStyle fs =
        frameStyle(styleOf(scene_.styles.frames, f), scene_.styles.ghost, pal.trace);
    Color axis_colors[3] = {pal.axis_x, pal.axis_y, pal.axis_z};
    for (Color& c : axis_colors) {
      c = styledColor(fs.single_colour_triad ? pal.text : c, &fs);
      c.a = ghostOpacity(c, c.a, pal.background);  // as legible a ghost on every theme
    }
    ElementStyle axis_shape = fs;  // the colours above carry colour and opacity already
    axis_shape.color.reset();
    axis_shape.opacity.reset();
    ItemRef frame_item;  // what the frame's name labels: its first axis (or axis symbol)
    const char* letters[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3f dir = f3(s.R_IN.col(a));
      if (std::abs(dir.dot(view)) > 0.985f) {
        // Axis along the line of sight: the "out of the page" (or "into") symbol.
        Marker ring;
        ring.position = o;
        ring.color = axis_colors[a];
        ring.shape = dir.dot(view) > 0 ? MarkerShape::Circle : MarkerShape::Cross;
        ring.size_px = 13.0f;
        list.markers.push_back(ring);
        if (frame_item.kind == ItemKind::None)
          frame_item = {ItemKind::Marker, int(list.markers.size() - 1)};
        if (dir.dot(view) > 0) {
          Marker dot = ring;
          dot.shape = MarkerShape::Dot;
          dot.size_px = 4.0f;
          list.markers.push_back(dot);
        }
        continue;
      }
      Arrow arrow;
      arrow.tail = o;
      arrow.head = o + float(L) * dir;
      arrow.color = axis_colors[a];
      arrow.quantity = Quantity::FrameAxis;
      arrow.width_px = kAxisWidthPx;
      arrow.head_px = kAxisHeadPx;
      const std::size_t axis =
          addStyledArrow(list, arrow, &axis_shape, worldPerPixel() * options_.scale);
      if (frame_item.kind == ItemKind::None) frame_item = {ItemKind::Arrow, int(axis)};
      if (!lettered) continue;
      auto spans = parseLabel(name);
      for (auto& sp : spans) {
        if (sp.script == Script::Normal) sp.script = Script::Subscript;
        sp.bold = false;
      }
      std::vector<TextSpan> axis_label(1);
      axis_label[0].text = letters[a];
      axis_label[0].italic = true;
      axis_label[0].serif = true;
      axis_label.insert(axis_label.end(), spans.begin(), spans.end());
      // Place the letter beyond the tip, along the axis on screen.
      const Eigen::Vector3f p0 = camera_.project(o, list.width, list.height);
      const Eigen::Vector3f p1 = camera_.project(arrow.head, list.width, list.height);
      Eigen::Vector2f d(p1.x() - p0.x(), p1.y() - p0.y());
      d = d.norm() > 1e-3f ? Eigen::Vector2f(d.normalized()) : Eigen::Vector2f(1, 0);
      list.texts.push_back(label(axis_label, arrow.head, d * 14.0f + Eigen::Vector2f(0, 6),
                                 axis_colors[a], pal, kSmallPx));
      names(list, ItemKind::Arrow, axis);
    }
    if (!shared_origin) {
      // The name in the frame's colour when it has one, faded with it.
      list.texts.push_back(label(parseLabel(name), o, Eigen::Vector2f(-16, 22),
                                 styledColor(fs.color ? axis_colors[0] : pal.text, nullptr), pal,
                                 kLabelPx, Align::Right));
      if (!fs.color) {
        Color& c = list.texts.back().color;
        c.a = ghostOpacity(c, c.a * fs.opacity.value_or(1.0f), pal.background);
      }
      list.texts.back().names = frame_item;
    }
  }
}

}  // namespace kinviz::render
