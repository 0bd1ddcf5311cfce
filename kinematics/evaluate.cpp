#include "kinematics/evaluate.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <sstream>

namespace kinviz {

namespace {

Jet jetCos(Jet a) {
  return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v));
}
Jet jetSin(Jet a) {
  return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v));
}
Jet jetTan(Jet a) {
  const double t = std::tan(a.v), s2 = 1.0 + t * t;
  return chain(a, t, s2, 2.0 * t * s2);
}

// R * (rotation by q about a unit axis). About a coordinate axis only two columns of R change
// (R Rz(q) = [c r0 + s r1, c r1 - s r0, r2]); other axes use Rodrigues.
Eigen::Matrix3d rotateAbout(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis, double q) {
  const double c = std::cos(q), s = std::sin(q);
  Eigen::Matrix3d out;
  if (axis == Eigen::Vector3d::UnitZ()) {
    out << c * R.col(0) + s * R.col(1), c * R.col(1) - s * R.col(0), R.col(2);
  } else if (axis == Eigen::Vector3d::UnitX()) {
    out << R.col(0), c * R.col(1) + s * R.col(2), c * R.col(2) - s * R.col(1);
  } else if (axis == Eigen::Vector3d::UnitY()) {
    out << c * R.col(0) - s * R.col(2), R.col(1), c * R.col(2) + s * R.col(0);
  } else {
    out = R * Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Mobile bases
// ------------------------------------------------------------------------------------------

using BaseState = Eigen::Matrix<double, 5, 1>;

// d/dt of (x, y, theta, wheel_a, wheel_b) given the inputs' values at one instant.
BaseState baseRates(const MobileBase& base, const BaseState& s, double ua, double ub) {
  BaseState ds;
  double v = 0.0, omega = 0.0;
  if (base.kind == MobileBase::Kind::DiffDrive) {
    v = base.wheel_radius * (ua + ub) / 2.0;
    omega = base.wheel_radius * (ub - ua) / base.track;
    ds(3) = ua;
    ds(4) = ub;
  } else {
    v = ua;
    omega = v * std::tan(ub) / base.wheelbase;
    ds(3) = v / base.wheel_radius;
    ds(4) = v / (base.wheel_radius * std::cos(ub));
  }
  ds(0) = v * std::cos(s(2));
  ds(1) = v * std::sin(s(2));
  ds(2) = omega;
  return ds;
}

BaseState rk4Step(const MobileBase& base, const BaseState& s, double t, double h) {
  auto f = [&](const BaseState& x, double tau) {
    return baseRates(base, x, base.input_a.evaluate(tau).v, base.input_b.evaluate(tau).v);
  };
  const BaseState k1 = f(s, t);
  const BaseState k2 = f(s + 0.5 * h * k1, t + 0.5 * h);
  const BaseState k3 = f(s + 0.5 * h * k2, t + 0.5 * h);
  const BaseState k4 = f(s + h * k3, t + h);
  return s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// State at time t: from the cached grid point (or the start) along the fixed grid, then one
// partial step. Stepping goes backwards for t before the start time.
BaseState integrateBase(const Model& model, const MobileBase& base, Data::BaseCache& cache,
                        double t) {
  const double h = model.integration_step, t0 = model.start_time;
  const long target = static_cast<long>(std::floor((t - t0) / h));
  const long dir = target >= 0 ? 1 : -1;
  const long goal = target >= 0 ? target : target + 1;  // grid point between start and t
  BaseState s;
  s << base.initial(0), base.initial(1), base.initial(2), 0.0, 0.0;
  long k = 0;
  if (cache.step >= 0 && dir > 0 && cache.step <= goal) {
    k = cache.step;
    s = cache.state;
  }
  while (k != goal) {
    s = rk4Step(base, s, t0 + double(k) * h, double(dir) * h);
    k += dir;
  }
  if (dir > 0) {
    cache.step = k;
    cache.state = s;
  }
  const double rest = t - (t0 + double(k) * h);
  if (rest != 0.0) s = rk4Step(base, s, t0 + double(k) * h, rest);
  return s;
}

// Jets of every signal of a base at time t from its integrated state and its inputs: the
// rates come from the inputs exactly (no differencing of the integrated positions).
void baseSignals(const MobileBase& base, const BaseState& s, double t,
                 Jet out[MobileBase::SignalCount]) {
  const Jet ua = base.input_a.evaluate(t), ub = base.input_b.evaluate(t);
  Jet v, omega, wa, wb;
  if (base.kind == MobileBase::Kind::DiffDrive) {
    v = 0.5 * base.wheel_radius * (ua + ub);
    omega = (base.wheel_radius / base.track) * (ub - ua);
    wa = ua;
    wb = ub;
  } else {
    v = ua;
    omega = (1.0 / base.wheelbase) * (v * jetTan(ub));
    wa = (1.0 / base.wheel_radius) * v;
    wb = (1.0 / base.wheel_radius) * (v / jetCos(ub));
  }
  const Jet theta{s(2), omega.v, omega.d};
  const Jet vx = v * jetCos(theta), vy = v * jetSin(theta);
  out[MobileBase::X] = {s(0), vx.v, vx.d};
  out[MobileBase::Y] = {s(1), vy.v, vy.d};
  out[MobileBase::Theta] = theta;
  out[MobileBase::WheelA] = {s(3), wa.v, wa.d};
  out[MobileBase::WheelB] = {s(4), wb.v, wb.d};
  out[MobileBase::Steer] = base.kind == MobileBase::Kind::Bicycle ? ub : Jet{};
}

// ------------------------------------------------------------------------------------------
// Coordinates
// ------------------------------------------------------------------------------------------

// Every coordinate at time t except the Solved ones (left as they are in data.q).
void evaluateCoordinates(const Model& model, Data& data, double t) {
  std::vector<std::array<Jet, MobileBase::SignalCount>> signals(model.bases.size());
  for (std::size_t b = 0; b < model.bases.size(); ++b) {
    const BaseState s = integrateBase(model, model.bases[b], data.base_cache[b], t);
    baseSignals(model.bases[b], s, t, signals[b].data());
  }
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
}

// ------------------------------------------------------------------------------------------
// Loop closure
// ------------------------------------------------------------------------------------------

std::vector<int> solvedCoordinates(const Model& model) {
  std::vector<int> out;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].kind == MotionKind::Solved) out.push_back(int(i));
  return out;
}

// Residual rows of every loop: (p_a - p_b) in the chosen components; `which` selects position
// (0), velocity (1) or acceleration (2) of the two points.
Eigen::VectorXd loopResidual(const Model& model, const Data& data, int which) {
  Eigen::VectorXd g(model.loopEquationCount());
  int row = 0;
  for (const LoopConstraint& loop : model.loops) {
    const PointState a = pointState(model, data, loop.frame_a, loop.a);
    const PointState b = pointState(model, data, loop.frame_b, loop.b);
    const Eigen::Vector3d d = which == 0   ? Eigen::Vector3d(a.I_r_OP - b.I_r_OP)
                              : which == 1 ? Eigen::Vector3d(a.I_v_P - b.I_v_P)
                                           : Eigen::Vector3d(a.I_a_P - b.I_a_P);
    for (int c : loop.components) g(row++) = d(c);
  }
  return g;
}

// d(residual)/d(solved coordinates).
Eigen::MatrixXd loopJacobian(const Model& model, const Data& data, const std::vector<int>& solved) {
  Eigen::MatrixXd J(model.loopEquationCount(), solved.size());
  int row = 0;
  for (const LoopConstraint& loop : model.loops) {
    const Eigen::Matrix3Xd Ja = pointJacobian(model, data, loop.frame_a, loop.a);
    const Eigen::Matrix3Xd Jb = pointJacobian(model, data, loop.frame_b, loop.b);
    for (int c : loop.components) {
      for (std::size_t k = 0; k < solved.size(); ++k)
        J(row, Eigen::Index(k)) = Ja(c, solved[k]) - Jb(c, solved[k]);
      ++row;
    }
  }
  return J;
}

std::string worstLoop(const Model& model, const Eigen::VectorXd& g) {
  int row = 0, best = 0;
  double worst = -1.0;
  for (std::size_t l = 0; l < model.loops.size(); ++l) {
    for (std::size_t c = 0; c < model.loops[l].components.size(); ++c, ++row) {
      if (std::abs(g(row)) > worst) {
        worst = std::abs(g(row));
        best = int(l);
      }
    }
  }
  return model.loops.empty() ? std::string() : model.loops[best].name;
}

// Newton's method on the loop positions at the coordinates already in data.q (driven ones at
// the right time), starting from `guess`. Returns the solution or throws LoopError.
Eigen::VectorXd solveLoops(const Model& model, Data& data, const std::vector<int>& solved,
                           Eigen::VectorXd guess, double t) {
  const double tol = 1e-12;
  for (int it = 0; it < 60; ++it) {
    for (std::size_t k = 0; k < solved.size(); ++k)
      data.q[solved[k]] = Jet::constant(guess(Eigen::Index(k)));
    forwardKinematics(model, data);
    const Eigen::VectorXd g = loopResidual(model, data, 0);
    if (g.lpNorm<Eigen::Infinity>() < tol) return guess;
    const Eigen::MatrixXd J = loopJacobian(model, data, solved);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
    if (qr.rank() < J.cols()) {
      if (g.lpNorm<Eigen::Infinity>() < 1e-9) return guess;
      throw LoopError(worstLoop(model, g), t,
                      "the constraint Jacobian is singular (the mechanism is at a dead point)");
    }
    Eigen::VectorXd step = qr.solve(-g);
    const double big = step.lpNorm<Eigen::Infinity>();
    if (big > 0.5) step *= 0.5 / big;  // damped: stay on the current assembly branch
    guess += step;
  }
  for (std::size_t k = 0; k < solved.size(); ++k)
    data.q[solved[k]] = Jet::constant(guess(Eigen::Index(k)));
  forwardKinematics(model, data);
  const Eigen::VectorXd g = loopResidual(model, data, 0);
  std::ostringstream why;
  why << "cannot close (residual " << g.lpNorm<Eigen::Infinity>()
      << "): the driven coordinates are outside the mechanism's range";
  throw LoopError(worstLoop(model, g), t, why.str());
}

// Positions of the Solved coordinates at time t by continuation along the fixed grid.
void closeLoops(const Model& model, Data& data, double t) {
  const std::vector<int> solved = solvedCoordinates(model);
  if (solved.empty()) return;
  const double h = model.continuation_step, t0 = model.start_time;
  const long target = static_cast<long>(std::floor((t - t0) / h));
  const long dir = target >= 0 ? 1 : -1;
  const long goal = target >= 0 ? target : target + 1;
  Eigen::VectorXd x(solved.size());
  long k = 0;
  if (data.loop_step >= 0 && dir > 0 && data.loop_step <= goal) {
    k = data.loop_step;
    x = data.loop_solution;
  } else {
    for (std::size_t i = 0; i < solved.size(); ++i)
      x(Eigen::Index(i)) = model.coordinates[solved[i]].value;
    evaluateCoordinates(model, data, t0);
    x = solveLoops(model, data, solved, x, t0);
  }
  while (k != goal) {
    k += dir;
    const double tk = t0 + double(k) * h;
    evaluateCoordinates(model, data, tk);
    x = solveLoops(model, data, solved, x, tk);
  }
  if (dir > 0) {
    data.loop_step = k;
    data.loop_solution = x;
  }
  evaluateCoordinates(model, data, t);
  x = solveLoops(model, data, solved, x, t);

  // Rates and accelerations from the constraint Jacobian: J_u qd_u = -(velocity residual with
  // qd_u = 0), then J_u qdd_u = -(acceleration residual with qdd_u = 0).
  const Eigen::MatrixXd J = loopJacobian(model, data, solved);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  const Eigen::VectorXd qd = qr.solve(-loopResidual(model, data, 1));
  for (std::size_t k2 = 0; k2 < solved.size(); ++k2) data.q[solved[k2]].d = qd(Eigen::Index(k2));
  forwardKinematics(model, data);
  const Eigen::VectorXd qdd = qr.solve(-loopResidual(model, data, 2));
  for (std::size_t k2 = 0; k2 < solved.size(); ++k2) data.q[solved[k2]].dd = qdd(Eigen::Index(k2));
}

}  // namespace

LoopError::LoopError(const std::string& loop, double time, const std::string& why)
    : std::runtime_error([&] {
        std::ostringstream os;
        os << "loop '" << loop << "' at t = " << time << " s: " << why;
        return os.str();
      }()),
      loop_(loop),
      time_(time) {}

Data::Data(const Model& model)
    : q(model.coordinates.size()), nodes(model.nodes.size()), base_cache(model.bases.size()) {}

void forwardKinematics(const Model& model, Data& data) {
  static const NodeState kInertial{};
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const Node& n = model.nodes[i];
    const NodeState& p = n.parent >= 0 ? data.nodes[n.parent] : kInertial;
    NodeState& s = data.nodes[i];
    // Placement on the parent, R_IN0 = R_IP R_PN0 and I_r = R_IP P_r_PN0 (from the parent's
    // origin to the node's); joint nodes have the identity / zero placement, which costs nothing.
    const Eigen::Matrix3d R_IN0 = n.R_placement == Eigen::Matrix3d::Identity()
                                      ? p.R_IN
                                      : Eigen::Matrix3d(p.R_IN * n.R_placement);
    Eigen::Vector3d I_r = n.r_placement.isZero(0.0) ? Eigen::Vector3d::Zero()
                                                    : Eigen::Vector3d(p.R_IN * n.r_placement);
    const Jet q = n.coordinate >= 0 ? data.q[n.coordinate] : Jet{};
    s.I_omega_IN = p.I_omega_IN;
    s.I_alpha_IN = p.I_alpha_IN;
    Eigen::Vector3d I_v_rel = Eigen::Vector3d::Zero(), I_a_rel = Eigen::Vector3d::Zero();
    if (n.joint == AxisJoint::Revolute) {
      s.R_IN = rotateAbout(R_IN0, n.axis, q.v);
      const Eigen::Vector3d I_axis = R_IN0 * n.axis;
      s.I_omega_IN += I_axis * q.d;
      s.I_alpha_IN += I_axis * q.dd + p.I_omega_IN.cross(I_axis * q.d);
    } else if (n.joint == AxisJoint::Prismatic) {
      s.R_IN = R_IN0;
      const Eigen::Vector3d I_axis = R_IN0 * n.axis;
      I_r += I_axis * q.v;
      I_v_rel = I_axis * q.d;  // velocity relative to the parent frame, in I
      I_a_rel = I_axis * q.dd;
    } else {
      s.R_IN = R_IN0;
    }
    const Eigen::Vector3d wxr = p.I_omega_IN.cross(I_r);
    s.I_r_ON = p.I_r_ON + I_r;
    s.I_v_N = p.I_v_N + wxr + I_v_rel;
    s.I_a_N = p.I_a_N + p.I_alpha_IN.cross(I_r) + p.I_omega_IN.cross(wxr) +
              2.0 * p.I_omega_IN.cross(I_v_rel) + I_a_rel;
  }
}

void evaluate(const Model& model, Data& data, double t) {
  data.time = t;
  if (!model.loops.empty()) {
    closeLoops(model, data, t);  // leaves every coordinate at time t
  } else {
    evaluateCoordinates(model, data, t);
  }
  forwardKinematics(model, data);
}

NodeState frameState(const Model& model, const Data& data, int frame) {
  const int node = model.frames[frame].node;
  return node >= 0 ? data.nodes[node] : NodeState{};
}

PointState pointState(const Model& model, const Data& data, int frame,
                      const Eigen::Vector3d& F_r_FP) {
  const NodeState f = frameState(model, data, frame);
  const Eigen::Vector3d I_r_FP = f.R_IN * F_r_FP;
  const Eigen::Vector3d wxr = f.I_omega_IN.cross(I_r_FP);
  return {f.I_r_ON + I_r_FP, f.I_v_N + wxr,
          f.I_a_N + f.I_alpha_IN.cross(I_r_FP) + f.I_omega_IN.cross(wxr)};
}

PointState pointState(const Model& model, const Data& data, int point) {
  const Point& p = model.points[point];
  return pointState(model, data, p.frame, p.position);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const Model& model, const Data& data,
                                                       int frame) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, Eigen::Index(model.coordinates.size()));
  int node = model.frames[frame].node;
  if (node < 0) return J;
  const Eigen::Vector3d I_r_OF = data.nodes[node].I_r_ON;
  for (; node >= 0; node = model.nodes[node].parent) {
    const Node& n = model.nodes[node];
    if (n.coordinate < 0 || n.joint == AxisJoint::Fixed) continue;
    const Eigen::Matrix3d R_parent =
        n.parent >= 0 ? data.nodes[n.parent].R_IN : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d I_axis = R_parent * n.R_placement * n.axis;
    if (n.joint == AxisJoint::Revolute) {
      J.block<3, 1>(0, n.coordinate) += I_axis;
      J.block<3, 1>(3, n.coordinate) += I_axis.cross(I_r_OF - data.nodes[node].I_r_ON);
    } else {
      J.block<3, 1>(3, n.coordinate) += I_axis;
    }
  }
  return J;
}

Eigen::Matrix3Xd pointJacobian(const Model& model, const Data& data, int frame,
                               const Eigen::Vector3d& F_r_FP) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J = frameJacobian(model, data, frame);
  const Eigen::Vector3d I_r_FP = frameState(model, data, frame).R_IN * F_r_FP;
  Eigen::Matrix3Xd Jp = J.bottomRows<3>();
  for (Eigen::Index c = 0; c < J.cols(); ++c)
    Jp.col(c) += Eigen::Vector3d(J.block<3, 1>(0, c)).cross(I_r_FP);
  return Jp;
}

}  // namespace kinviz
