#include "kinematics/multibody/coordinates.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "kinematics/bases/mobile_bases.hpp"
#include "kinematics/dynamics/simulation.hpp"
#include "kinematics/multibody/scene_error.hpp"
#include "kinematics/quadrotor/quadrotor_flight.hpp"

namespace kinviz {

namespace {

bool isFinite(const Jet& q) {
  return std::isfinite(q.v) && std::isfinite(q.d) && std::isfinite(q.dd);
}

// A motion that is not finite at t (a pole, an overflowing spline) is an input error at the
// place where the motion is written.
[[noreturn]] void notFinite(const Model& model, const Coordinate& c, const Jet& q, double t) {
  std::ostringstream os;
  os << "motion of '" << c.name << "' is not finite at t = " << t << " (value " << numberWord(q.v)
     << ", rate " << numberWord(q.d) << ", acceleration " << numberWord(q.dd) << ")";
  if (c.where.command_line) {
    os.str("");
    os << "in --set " << c.name << ": motion is not finite at t = " << t << " (value "
       << numberWord(q.v) << ", rate " << numberWord(q.d) << ", acceleration " << numberWord(q.dd)
       << ")";
  }
  throw EvaluationError(c.where.command_line ? "--set" : model.source, c.where.line, c.where.column,
                        os.str());
}

}  // namespace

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
      case MotionKind::Flown:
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
  if (!model.quadrotors.empty()) flyQuadrotors(model, data, t);
  // Simulated coordinates last of all: the dynamics need every prescribed one.
  if (hasSimulation(model)) simulateCoordinates(model, data, t);
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    if (model.coordinates[i].kind != MotionKind::Solved && !isFinite(data.q[i]))
      notFinite(model, model.coordinates[i], data.q[i], t);
  }
}

}  // namespace kinviz
