// The points and declared vectors of a scene view (SceneView::addPointsAndVectors): a dot and
// its name per shown point, an arrow from point to point per position vector of the model,
// labelled beside its middle.

#include "render/view/scene_view.hpp"

#include <string>

#include "render/text/label_markup.hpp"
#include "render/view/element_style.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

void SceneView::addPointsAndVectors(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const Palette& pal = palette(options_.theme);
  if (options_.layers.points) {
    for (int p : scene_.show.points) {
      Marker mk;
      mk.position = f3(pointState(m, data, p).I_r_OP);
      mk.color = pal.point;
      mk.shape = MarkerShape::Dot;
      mk.size_px = 9.0f;
      styleMarker(mk, styleOf(scene_.styles.points, p));
      list.markers.push_back(mk);
      const std::string& name = pointName(m, p);
      list.texts.push_back(label(parseLabel(name), mk.position, Eigen::Vector2f(12, -12), pal.text,
                                 pal, kLabelPx, Align::Left));
      names(list, ItemKind::Marker, list.markers.size() - 1);
      list.texts.back().item_key = "point." + m.points[p].name;
    }
  }
  if (!options_.layers.vectors || !scene_.show.vectors) return;
  for (const VectorSpec& v : m.vectors) {
    Arrow a;
    a.tail = f3(pointState(m, data, v.from).I_r_OP);
    a.head = f3(pointState(m, data, v.to).I_r_OP);
    if ((a.head - a.tail).norm() < 1e-9f) continue;
    a.color = pal.position;
    a.quantity = Quantity::Position;
    a.width_px = 2.6f;
    a.head_px = 13.0f;
    const ElementStyle* vstyle = styleOf(scene_.styles.vectors, int(&v - m.vectors.data()));
    const std::size_t vector_arrow =
        addStyledArrow(list, a, vstyle, worldPerPixel() * options_.scale);
    a.color = list.arrows[vector_arrow].color;
    // Label beside the middle of the arrow, on its left (screen space).
    const Eigen::Vector3f p0 = camera_.project(a.tail, list.width, list.height);
    const Eigen::Vector3f p1 = camera_.project(a.head, list.width, list.height);
    Eigen::Vector2f d(p1.x() - p0.x(), p1.y() - p0.y());
    const Eigen::Vector2f n =
        d.norm() > 1e-3f ? Eigen::Vector2f(d.y(), -d.x()).normalized() : Eigen::Vector2f(0, -1);
    const float reach = shortArrowReach(d.norm(), options_.scale);
    list.texts.push_back(label(parseLabel(v.label), 0.5f * (a.tail + a.head),
                               n * (18.0f * reach) + Eigen::Vector2f(0, 7), a.color, pal));
    names(list, ItemKind::Arrow, vector_arrow);
    list.texts.back().item_key = "vector." + v.name;
  }
}

}  // namespace kinviz::render
