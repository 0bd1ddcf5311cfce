#include "render/framing/framing_focus.hpp"

#include <algorithm>

namespace kinviz::render {

bool inFocus(const kinviz::Model& model, int root, int f) {
  // Parents come before children, so the walk up ends in at most f steps.
  while (f >= 0 && std::size_t(f) < model.frames.size()) {
    if (f == root) return true;
    f = model.frames[std::size_t(f)].parent_frame;
  }
  return false;
}

kinviz::Scene focusedScene(const kinviz::Scene& scene, int root) {
  kinviz::Scene s = scene;
  const kinviz::Model& m = scene.model;
  const auto frameIn = [&](int f) { return inFocus(m, root, f); };
  const auto pointIn = [&](int p) {
    return p >= 0 && std::size_t(p) < m.points.size() && frameIn(m.points[std::size_t(p)].frame);
  };
  const auto keep = [](std::vector<int>& list, const auto& in) {
    list.erase(std::remove_if(list.begin(), list.end(), [&](int i) { return !in(i); }), list.end());
  };
  DisplaySpec& show = s.show;
  keep(show.frames, frameIn);
  keep(show.points, pointIn);
  keep(show.velocity, pointIn);
  keep(show.acceleration, pointIn);
  keep(show.angular_velocity, frameIn);
  keep(show.icr, frameIn);
  show.velocity_sums.erase(
      std::remove_if(show.velocity_sums.begin(), show.velocity_sums.end(),
                     [&](const VelocitySum& v) { return !pointIn(v.point) || !pointIn(v.base); }),
      show.velocity_sums.end());
  // Declared vectors are drawn from one point to another: kept when both ends are in focus.
  show.vectors = show.vectors &&
                 std::all_of(m.vectors.begin(), m.vectors.end(), [&](const kinviz::VectorSpec& v) {
                   return pointIn(v.from) && pointIn(v.to);
                 });
  // The context: drawn where it falls.
  show.traces.clear();
  show.centrodes.clear();
  show.instant_centres.clear();
  show.screw_axes.clear();
  show.dynamics = {};
  s.annotations.clear();
  s.bodies.erase(std::remove_if(s.bodies.begin(), s.bodies.end(),
                                [&](const BodySpec& b) { return !frameIn(b.frame); }),
                 s.bodies.end());
  return s;
}

}  // namespace kinviz::render
