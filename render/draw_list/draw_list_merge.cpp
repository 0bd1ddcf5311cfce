#include "render/draw_list/draw_list_merge.hpp"

#include <utility>

namespace kinviz::render {

namespace {

template <typename T>
void prepend(std::vector<T>& to, std::vector<T>&& items) {
  items.insert(items.end(), std::make_move_iterator(to.begin()), std::make_move_iterator(to.end()));
  to = std::move(items);
}

int count(const DrawList& list, ItemKind kind) {
  switch (kind) {
    case ItemKind::Arrow:
      return int(list.arrows.size());
    case ItemKind::Marker:
      return int(list.markers.size());
    case ItemKind::Mesh:
      return int(list.meshes.size());
    case ItemKind::Polyline:
      return int(list.polylines.size());
    case ItemKind::None:
      break;
  }
  return 0;
}

}  // namespace

void mergeUnder(DrawList& list, DrawList under) {
  // The list's own labels name items that move back by the number of items put before them.
  for (Text& t : list.texts)
    if (t.names.kind != ItemKind::None && t.names.index >= 0)
      t.names.index += count(under, t.names.kind);
  prepend(list.meshes, std::move(under.meshes));
  prepend(list.polylines, std::move(under.polylines));
  prepend(list.arrows, std::move(under.arrows));
  prepend(list.markers, std::move(under.markers));
  prepend(list.texts, std::move(under.texts));
  list.finished = {};
}

void fade(DrawList& list, float opacity) {
  for (Mesh& m : list.meshes) m.color.a *= opacity;
  for (Polyline& p : list.polylines) p.color.a *= opacity;
  for (Arrow& a : list.arrows) a.color.a *= opacity;
  for (Marker& m : list.markers) m.color.a *= opacity;
  for (Text& t : list.texts) {
    t.color.a *= opacity;
    t.halo_color.a *= opacity;
  }
}

}  // namespace kinviz::render
