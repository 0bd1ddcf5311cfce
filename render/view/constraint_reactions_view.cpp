#include "render/view/constraint_reactions_view.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/text/label_markup.hpp"

namespace kinviz::render {

namespace {

constexpr float kLabelPx = 21.0f;
constexpr float kWidthPx = 3.2f;
constexpr float kHeadPx = 14.0f;

// "43" for the force of body 4 on body 3; "I,rod" when a label is longer than one character.
std::string pair(const std::string& from, const std::string& on) {
  return from.size() == 1 && on.size() == 1 ? from + on : from + "," + on;
}

}  // namespace

void addConstraintReactions(DrawList& list, const kinviz::Scene& scene, const Data& data,
                            const Color& color, const Color& halo, const Eigen::Vector3f& lift) {
  const Model& m = scene.model;
  const DynamicsDisplay& show = scene.show.dynamics;
  const DynamicsState& r = data.dynamics;
  if (!show.constraint_reactions || m.loops.empty() || !r.evaluated || r.singular) return;
  const Camera& cam = list.camera;
  const auto wanted = [&](int frame) {
    return show.reaction_frames.empty() ||
           std::find(show.reaction_frames.begin(), show.reaction_frames.end(), frame) !=
               show.reaction_frames.end();
  };
  for (std::size_t l = 0; l < m.loops.size(); ++l) {
    const LoopConstraint& loop = m.loops[l];
    const Eigen::Vector3d& at = r.reactions[l].I_r_a;
    // The force on each end's body, from the other end's body.
    const struct {
      int on, from;
      Eigen::Vector3d F;
    } ends[2] = {{loop.frame_a, loop.frame_b, r.reactions[l].I_F_a},
                 {loop.frame_b, loop.frame_a, -r.reactions[l].I_F_a}};
    for (const auto& e : ends) {
      if (!wanted(e.on)) continue;
      const Eigen::Vector3d vec = e.F * show.force_scale;
      if (!vec.allFinite() || vec.norm() < 1e-9) continue;
      Arrow a;
      a.tail = at.cast<float>() + lift;
      a.head = (at + vec).cast<float>() + lift;
      a.color = color;
      a.width_px = kWidthPx;
      a.head_px = kHeadPx;
      list.arrows.push_back(a);
      // The label beyond the head, along the arrow on the screen.
      const Eigen::Vector3f p0 = cam.project(a.tail, list.width, list.height);
      const Eigen::Vector3f p1 = cam.project(a.head, list.width, list.height);
      Eigen::Vector2f dir(p1.x() - p0.x(), p1.y() - p0.y());
      dir = dir.norm() > 1e-6f ? Eigen::Vector2f(dir.normalized()) : Eigen::Vector2f(0, -1);
      Text t;
      t.spans = mathSymbol(
          "F", pair(m.frames[std::size_t(e.from)].label, m.frames[std::size_t(e.on)].label), true);
      t.anchor = a.head;
      t.offset_px = dir * 18.0f;
      t.color = color;
      t.halo_color = halo;
      t.size_px = kLabelPx;
      t.align = Align::Center;
      t.names = {ItemKind::Arrow, int(list.arrows.size() - 1)};
      list.texts.push_back(t);
    }
  }
}

}  // namespace kinviz::render
