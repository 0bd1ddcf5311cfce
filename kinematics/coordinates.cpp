#include "kinematics/coordinates.hpp"

#include <array>

#include "kinematics/mobile_bases.hpp"
#include "kinematics/simulation.hpp"

namespace kinviz {

// Every coordinate at time t except the Solved ones (left as they are in data.q).
void evaluateCoordinates(const Model& model, Data& data, double t) {
  std::vector<std::array<Jet, MobileBase::SignalCount>> signals(model.bases.size());
  for (std::size_t b = 0; b < model.bases.size(); ++b)
    mobileBaseSignals(model, model.bases[b], data.base_cache[b], t, signals[b].data());
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    const Coordinate& c = model.coordinates[i];
    switch (c.kind) {
      case MotionKind::Constant:
        data.q[i] = Jet::constant(c.value);
        break;
      case MotionKind::Expression:
        data.q[i] = c.expression->evaluate(t);
        break;
      case MotionKind::Keyframes:
        data.q[i] = c.keyframes->evaluate(t);
        break;
      case MotionKind::Solved:
        break;
      case MotionKind::Linked:
      case MotionKind::Simulated:
        break;
    }
  }
  // Linked coordinates last: they follow a base signal or an already evaluated coordinate.
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    const Coordinate& c = model.coordinates[i];
    if (c.kind != MotionKind::Linked) continue;
    const Jet src =
        c.link.base >= 0 ? signals[c.link.base][c.link.signal] : data.q[c.link.coordinate];
    data.q[i] = c.link.scale * src + Jet::constant(c.link.offset);
  }
  // Simulated coordinates last of all: the dynamics need every prescribed one.
  if (hasSimulation(model)) simulateCoordinates(model, data, t);
}

}  // namespace kinviz
