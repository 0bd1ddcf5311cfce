// SceneDescription -> Scene. Every error names file:line:col (1-based) of the offending text.
#include "kinematics/scene/scene_builder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "kinematics/dynamics/force_law.hpp"
#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene_annotations.hpp"
#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/scene_panels.hpp"
#include "kinematics/scene/scene_quadrotor.hpp"
#include "kinematics/scene/scene_style_yaml.hpp"
#include "kinematics/scene/velocity_sum_check.hpp"
#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

namespace {

class Builder {
 public:
  Builder(const SceneDescription& description, const std::vector<Override>& overrides)
      : d_(description), source_(description.source), overrides_(overrides) {}

  Scene build();

 private:
  [[noreturn]] void fail(const SourceLocation& at, const std::string& message) const {
    throw SceneError(source_, at.line, at.column, message);
  }

  // The names an expression may use besides t, pi and e, sorted (for "did you mean").
  std::vector<std::string> parameterNames() const {
    std::vector<std::string> names{"deg"};
    for (const auto& [k, v] : scene_.parameters) names.push_back(k);
    std::sort(names.begin(), names.end());
    return names;
  }

  // An error in the value of `--set NAME=VALUE`, placed at its column in "NAME=VALUE" (the
  // value's first column when the error has none of its own).
  static SceneError overrideError(const std::string& name, const SceneError& e) {
    return SceneError("--set", 1, int(name.size()) + 1 + std::max(1, e.column()), e.message());
  }

  // " (with --set a=1, --set b=2)" when the scene was changed by overrides: an error found in
  // the file may be caused by them.
  std::string overridesNote() const {
    std::string note;
    for (const Override& o : overrides_)
      note += (note.empty() ? " (with --set " : ", --set ") + excerpt(o.name + "=" + o.value);
    return note.empty() ? note : note + ")";
  }

  const Override* findOverride(const std::string& name) const {
    const auto over = std::find_if(overrides_.begin(), overrides_.end(),
                                   [&](const Override& o) { return o.name == name; });
    return over != overrides_.end() ? &*over : nullptr;
  }

  // Compiles the text as an expression (a force law of the coordinates with `law`, an
  // expression of `symbols`' state when given); errors point at the column inside it.
  Expression expression(const SourceText& node, const std::string& what, bool law = false,
                        const ExpressionSymbols* symbols = nullptr) const {
    try {
      const auto& params = scene_.parameters;
      const ParameterLookup lookup = [&params](std::string_view name) -> std::optional<double> {
        const auto it = params.find(name);
        if (it == params.end()) return std::nullopt;
        return it->second;
      };
      if (law) return compileForceLaw(node.text, scene_.model, lookup, parameterNames());
      if (symbols) return Expression::parseWith(node.text, lookup, parameterNames(), *symbols);
      return Expression::parseWith(node.text, lookup, parameterNames());
    } catch (const ExpressionError& e) {
      const int quote = node.quoted ? 1 : 0;  // quoted scalars start one column later
      const int col = node.at.column + quote + e.column() - 1;
      throw SceneError(source_, node.at.line, col,
                       "in " + what + " '" + excerpt(node.text) + "': " + e.detail());
    }
  }

  // A constant: a number or an expression of parameters (not of t), finite.
  double number(const SourceText& node, const std::string& what) const {
    const Expression e = expression(node, what);
    if (e.dependsOnTime()) fail(node.at, what + " must not depend on time t");
    const double v = e.value(0.0);
    if (!std::isfinite(v)) fail(node.at, what + " is not a finite number (got " + node.text + ")");
    return v;
  }

  double positive(const SourceText& node, const std::string& what) const {
    const double v = number(node, what);
    if (!(v > 0.0)) fail(node.at, what + " must be greater than 0");
    return v;
  }

  Eigen::Vector3d vec3(const SourceVector& node, const std::string& what) const {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < node.components.size(); ++i)
      v(Eigen::Index(i)) = number(node.components[i], what + " component " + std::to_string(i + 1));
    return v;
  }

  Eigen::Vector3d axisOrVector(const AxisDescription& node, const std::string& what) const {
    if (node.named) return axisVector(*node.named);
    const Eigen::Vector3d v = vec3(node.vector, what);
    if (v.norm() < 1e-12) fail(node.at, what + " must not be the zero vector");
    return v.normalized();
  }

  Rgba color(const ColorDescription& node, const std::string& what) const {
    if (node.fixed) return *node.fixed;
    Rgba c{0, 0, 0, 1};
    for (std::size_t i = 0; i < node.components.size(); ++i) {
      const double v = number(node.components[i], what);
      if (v < 0.0 || v > 1.0)
        fail(node.components[i].at, what + " components must be between 0 and 1");
      c[i] = float(v);
    }
    return c;
  }

  Eigen::Matrix3d rotation(const RotationDescription& node, const std::string& what) const {
    if (node.axis_angle) {
      const Eigen::Vector3d a = axisOrVector(node.axis, what + " axis");
      return Eigen::AngleAxisd(number(node.angle, what + " angle"), a).toRotationMatrix();
    }
    return eulerToRotation(node.sequence, vec3(node.angles, what + " angles"));
  }

  int frameRef(const SourceText& node, const std::string& what) const {
    const std::string& name = node.text;
    const int i = scene_.model.frameIndex(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& f : scene_.model.frames) names.push_back(f.name);
      fail(node.at, what + " '" + name + "' is not a frame" + didYouMean(name, names));
    }
    return i;
  }

  int pointRef(const SourceText& node, const std::string& what) const {
    const std::string& name = node.text;
    const int i = scene_.model.pointIndex(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& p : scene_.model.points) names.push_back(p.name);
      fail(node.at, what + " '" + name + "' is not a point" + didYouMean(name, names));
    }
    return i;
  }

  std::vector<int> frameList(const NameList& node, const std::string& what) const {
    std::vector<int> out;
    if (node.all) {
      for (std::size_t i = 0; i < scene_.model.frames.size(); ++i) out.push_back(int(i));
      return out;
    }
    for (const auto& n : node.names) out.push_back(frameRef(n, what));
    return out;
  }

  std::vector<int> pointList(const NameList& node, const std::string& what) const {
    std::vector<int> out;
    if (node.all) {
      for (std::size_t i = 0; i < scene_.model.points.size(); ++i) out.push_back(int(i));
      return out;
    }
    for (const auto& n : node.names) out.push_back(pointRef(n, what));
    return out;
  }

  void buildParameters();
  void buildTime();
  void buildFrames();
  void addJoint(const FrameDescription& fd, Frame& frame, int parent_node, const Eigen::Matrix3d& R,
                const Eigen::Vector3d& r);
  int addCoordinate(const std::string& name, const MotionDescription& motion,
                    const SourceLocation& where, const std::string& what);
  void applyMotion(Coordinate& c, const MotionDescription& motion, const std::string& what);
  void resolveFollows();
  void buildPoints();
  void buildVectors();
  void buildBodies();
  void buildLoops();
  void buildShow();
  void buildCamera();
  void checkMotions();

  const SceneDescription& d_;
  std::string source_;
  const std::vector<Override>& overrides_;
  std::set<std::string> used_overrides_;
  std::set<int> overridden_;  ///< coordinates whose motion comes from --set
  Scene scene_;
  struct PendingFollow {
    int coordinate;
    SourceText target;
  };
  std::vector<PendingFollow> follows_;
  struct PendingForce {
    int coordinate;
    SourceText text;
    std::string what;
  };
  std::vector<PendingForce> forces_;
  std::vector<SourceLocation> coordinate_at_;  ///< where each coordinate's motion is written
  std::vector<SourceLocation> base_at_;        ///< the joint of each mobile base
  std::unordered_set<std::string> coordinate_names_, point_names_;
};

void Builder::buildParameters() {
  for (const auto& [key, value] : d_.parameters) {
    const std::string& name = key.text;
    double v;
    if (const Override* over = findOverride(name)) {
      used_overrides_.insert(name);
      try {
        v = number(SourceText{over->value, {1, 1}, false}, "--set " + name);
      } catch (const SceneError& e) {
        throw overrideError(name, e);
      }
    } else {
      v = number(value, "parameter '" + name + "'");
    }
    scene_.parameters[name] = v;
  }
}

void Builder::buildTime() {
  const TimeDescription& t = d_.time;
  if (!t.present) return;
  Model& m = scene_.model;
  if (t.start) m.start_time = number(*t.start, "time start");
  if (t.end) m.end_time = number(*t.end, "time end");
  if (!(m.end_time > m.start_time)) fail(t.at, "time end must be after time start");
  if (t.fps) scene_.fps = positive(*t.fps, "time fps");
  if (t.step) m.integration_step = positive(*t.step, "time step");
  for (const SourceText& f : t.figure) scene_.figure_times.push_back(number(f, "figure time"));
}

void Builder::applyMotion(Coordinate& c, const MotionDescription& motion, const std::string& what) {
  switch (motion.kind) {
    case MotionDescription::Kind::None:
      c.kind = MotionKind::Constant;
      return;
    case MotionDescription::Kind::Expression: {
      Expression e = expression(motion.expression, what);
      if (!e.dependsOnTime()) {
        c.kind = MotionKind::Constant;
        c.value = e.value(0.0);
        if (!std::isfinite(c.value)) fail(motion.at, what + " is not a finite number");
      } else {
        c.kind = MotionKind::Expression;
        c.expression = std::move(e);
      }
      return;
    }
    case MotionDescription::Kind::Keyframes: {
      std::vector<double> times, values;
      for (const auto& k : motion.keys) {
        times.push_back(number(k[0], what + " keyframe time"));
        values.push_back(number(k[1], what + " keyframe value"));
        if (times.size() > 1 && !(times.back() > times[times.size() - 2]))
          fail(k[0].at, what + " keyframe times must increase");
      }
      c.kind = MotionKind::Keyframes;
      c.keyframes = Keyframes(times, values, motion.interpolation);
      return;
    }
    case MotionDescription::Kind::Follow:
      c.kind = MotionKind::Linked;
      if (motion.scale) c.link.scale = number(*motion.scale, what + " scale");
      if (motion.offset) c.link.offset = number(*motion.offset, what + " offset");
      follows_.push_back({int(&c - scene_.model.coordinates.data()), motion.follow});
      return;
    case MotionDescription::Kind::Solve:
      c.kind = MotionKind::Solved;
      c.value = number(motion.expression, what + " initial guess");
      return;
    case MotionDescription::Kind::Simulate:
      c.kind = MotionKind::Simulated;
      c.value = number(motion.expression, what + " initial value");
      if (motion.rate) c.rate = number(*motion.rate, what + " rate");
      if (motion.force)  // compiled once every coordinate exists (it may read them all)
        forces_.push_back({int(&c - scene_.model.coordinates.data()), *motion.force, what});
      return;
  }
}

int Builder::addCoordinate(const std::string& name, const MotionDescription& motion,
                           const SourceLocation& where, const std::string& what) {
  if (!coordinate_names_.insert(name).second)
    fail(where, "duplicate coordinate name '" + name + "'");
  scene_.model.coordinates.push_back({});
  coordinate_at_.push_back(motion.given ? motion.at : where);
  Coordinate& c = scene_.model.coordinates.back();
  c.name = name;
  if (const Override* over = findOverride(name)) {
    used_overrides_.insert(name);
    MotionDescription m;
    m.kind = MotionDescription::Kind::Expression;
    m.given = true;
    m.expression = SourceText{over->value, {1, 1}, false};
    overridden_.insert(int(scene_.model.coordinates.size()) - 1);
    try {
      applyMotion(c, m, "--set " + name);
    } catch (const SceneError& e) {
      throw overrideError(name, e);
    }
  } else {
    applyMotion(c, motion, what);
  }
  return int(scene_.model.coordinates.size()) - 1;
}

Node makeNode(const std::string& name, int parent, AxisJoint joint, const Eigen::Vector3d& axis,
              int coordinate) {
  Node n;
  n.name = name;
  n.parent = parent;
  n.joint = joint;
  n.axis = axis;
  n.coordinate = coordinate;
  n.is_frame = false;
  return n;
}

// Expands the joint of one frame into nodes; the last node carries the frame.
void Builder::addJoint(const FrameDescription& fd, Frame& frame, int parent_node,
                       const Eigen::Matrix3d& R, const Eigen::Vector3d& r) {
  Model& m = scene_.model;
  const JointDescription& j = fd.joint;
  frame.joint_type = j.type;
  const std::string what = "joint of frame '" + frame.name + "'";
  // The placement node (fixed), then the joint's elementary nodes.
  std::vector<Node> chain;
  // Extrinsic intermediate frames: nodes hanging from the node before the rotations (parent
  // -1), or from the previous side node (parent -2).
  std::vector<Node> side;
  std::size_t rotations_from = 0;  // index in chain of the first rotation node
  Node placement =
      makeNode(frame.name, parent_node, AxisJoint::Fixed, Eigen::Vector3d::UnitZ(), -1);
  placement.R_placement = R;
  placement.r_placement = r;

  const auto coordinateNames = [&](std::vector<std::string> defaults) {
    if (j.coordinates) {
      for (std::size_t i = 0; i < defaults.size(); ++i) defaults[i] = (*j.coordinates)[i].text;
    } else {
      for (auto& d : defaults) d = frame.name + "." + d;
    }
    return defaults;
  };
  const auto single = [&](AxisJoint kind, const char* default_coordinate) {
    const Eigen::Vector3d axis =
        j.axis ? axisOrVector(*j.axis, what + " axis") : Eigen::Vector3d::UnitZ();
    const std::string cname =
        j.coordinate ? j.coordinate->text : frame.name + "." + default_coordinate;
    const int c = addCoordinate(cname, j.motion, j.at, what + " motion");
    chain.push_back(makeNode(frame.name, -1, kind, axis, c));
  };

  switch (j.type) {
    case JointType::Fixed:
    case JointType::Intermediate:
      break;
    case JointType::Revolute:
      single(AxisJoint::Revolute, "angle");
      break;
    case JointType::Prismatic:
      single(AxisJoint::Prismatic, "position");
      break;
    case JointType::Planar: {
      const auto names = coordinateNames({"x", "y", "theta"});
      const auto& mo = j.motions;
      chain.push_back(makeNode(frame.name + ".x", -1, AxisJoint::Prismatic,
                               Eigen::Vector3d::UnitX(),
                               addCoordinate(names[0], mo[0], j.at, what + " motion x")));
      chain.push_back(makeNode(frame.name + ".y", -1, AxisJoint::Prismatic,
                               Eigen::Vector3d::UnitY(),
                               addCoordinate(names[1], mo[1], j.at, what + " motion y")));
      chain.push_back(makeNode(frame.name, -1, AxisJoint::Revolute, Eigen::Vector3d::UnitZ(),
                               addCoordinate(names[2], mo[2], j.at, what + " motion theta")));
      break;
    }
    case JointType::Spherical:
    case JointType::Free: {
      const EulerSequence seq = j.sequence;
      const bool is_free = j.type == JointType::Free;
      std::vector<std::string> defaults;
      if (is_free) defaults = {"x", "y", "z"};
      for (int i = 0; i < 3; ++i) defaults.push_back(std::string("q") + char('1' + i));
      const auto names = coordinateNames(defaults);
      const auto& mo = j.motions;
      std::size_t k = 0;
      if (is_free) {
        for (; k < 3; ++k)
          chain.push_back(makeNode(frame.name + "." + "xyz"[k], -1, AxisJoint::Prismatic,
                                   Eigen::Vector3d::Unit(Eigen::Index(k)),
                                   addCoordinate(names[k], mo[k], j.at, what + " motion")));
      }
      // Intrinsic a-b-c: rotate about a, then the new b, then c. Extrinsic a-b-c with angles
      // (q1, q2, q3) equals intrinsic c-b-a with (q3, q2, q1).
      std::array<int, 3> order{0, 1, 2};
      if (!seq.intrinsic) order = {2, 1, 0};
      std::array<int, 3> coords{};
      for (int i = 0; i < 3; ++i)
        coords[i] = addCoordinate(names[k + i], mo[k + i], j.at, what + " motion");
      rotations_from = chain.size();
      for (int i = 0; i < 3; ++i) {
        const int a = order[i];
        const std::string nname = i == 2 ? frame.name : frame.name + std::string(i + 1, '\'');
        Node n = makeNode(nname, -1, AxisJoint::Revolute, axisVector(seq.axes[a]), coords[a]);
        // Intrinsic: the nodes after the first and second rotation are the intermediate frames.
        n.is_frame = j.intermediate_frames && seq.intrinsic && i < 2;
        chain.push_back(n);
      }
      if (j.intermediate_frames && !seq.intrinsic) {
        // Extrinsic: after the first rotation R_a(q1), after the second R_b(q2) R_a(q1), both
        // about the parent's fixed axes: side branches, not on the chain to the final frame.
        const std::string once = frame.name + "'", twice = frame.name + "''";
        side.push_back(makeNode(once, -1, AxisJoint::Revolute, axisVector(seq.axes[0]), coords[0]));
        side.back().is_frame = true;
        side.push_back(
            makeNode(twice + ".b", -1, AxisJoint::Revolute, axisVector(seq.axes[1]), coords[1]));
        side.push_back(
            makeNode(twice, -2, AxisJoint::Revolute, axisVector(seq.axes[0]), coords[0]));
        side.back().is_frame = true;
      }
      break;
    }
    case JointType::Rolling: {
      // A wheel rolling without slipping along `along` of the parent frame (the ground line),
      // turning about `axis`: travel = -radius * angle for a wheel about +z rolling along +x.
      const double radius = positive(j.radius, what + " radius");
      const Eigen::Vector3d axis =
          j.axis ? axisOrVector(*j.axis, what + " axis") : Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d along =
          j.along ? axisOrVector(*j.along, what + " along") : Eigen::Vector3d::UnitX();
      // Rolling without slipping needs the direction of travel perpendicular to the axle.
      const SourceLocation along_at = j.along ? j.along->at : j.at;
      if (axis.cross(along).norm() < 1e-9)
        fail(along_at, what +
                           " along is parallel to its axis: the wheel would spin in place; "
                           "expected a direction perpendicular to the axis");
      if (std::abs(axis.dot(along)) > 1e-9)
        fail(along_at, what +
                           " along is not perpendicular to its axis: the wheel would slip; "
                           "expected a direction perpendicular to the axis");
      const std::string cname = j.coordinate ? j.coordinate->text : frame.name + ".angle";
      const int angle = addCoordinate(cname, j.motion, j.at, what + " motion");
      // Contact point at -radius * (axis x along) from the centre: v_centre = omega x
      // r_contact,centre.
      const Eigen::Vector3d down = along.cross(axis);  // from the centre to the contact point
      // v = omega * axis x (centre - contact) = omega * axis x (-down)
      const double sign = axis.cross(-down).dot(along);
      Coordinate travel;
      travel.name = frame.name + ".travel";
      travel.kind = MotionKind::Linked;
      travel.link.coordinate = angle;
      travel.link.scale = sign * radius;
      coordinate_names_.insert(travel.name);
      m.coordinates.push_back(travel);
      coordinate_at_.push_back(j.at);
      chain.push_back(makeNode(frame.name + ".travel", -1, AxisJoint::Prismatic, along,
                               int(m.coordinates.size()) - 1));
      chain.push_back(makeNode(frame.name, -1, AxisJoint::Revolute, axis, angle));
      break;
    }
    case JointType::RollingOnCircle: {
      // rolling_on_circle.hpp: the carrier O -> C turns by psi, the wheel on it by phi - psi.
      RollingOnCircle g;
      g.radius = positive(j.radius, what + " radius");
      g.circle_radius = positive(j.circle_radius, what + " circle_radius");
      g.side = j.side;
      if (const auto problem = g.problem()) fail(j.radius.at, what + " " + *problem);
      const std::string cname = j.coordinate ? j.coordinate->text : frame.name + ".angle";
      const int angle = addCoordinate(cname, j.motion, j.at, what + " motion");
      const auto linked = [&](const std::string& name, double scale) {
        Coordinate c;
        c.name = name;
        c.kind = MotionKind::Linked;
        c.link.coordinate = angle;
        c.link.scale = scale;
        if (!coordinate_names_.insert(name).second)
          fail(j.at, "duplicate coordinate name '" + name + "'");
        m.coordinates.push_back(c);
        coordinate_at_.push_back(j.at);
        return int(m.coordinates.size()) - 1;
      };
      const int carrier = linked(frame.name + ".carrier", g.carrierScale());
      const int spin = linked(frame.name + ".spin", g.spinScale());
      chain.push_back(makeNode(frame.name + ".carrier", -1, AxisJoint::Revolute,
                               Eigen::Vector3d::UnitZ(), carrier));
      Node wheel = makeNode(frame.name, -1, AxisJoint::Revolute, Eigen::Vector3d::UnitZ(), spin);
      wheel.r_placement = Eigen::Vector3d(g.centreDistance(), 0.0, 0.0);
      chain.push_back(wheel);
      break;
    }
    case JointType::DiffDrive:
    case JointType::Bicycle:
    case JointType::Ackermann: {
      MobileBase base;
      base.name = frame.name;
      const bool diff = j.type == JointType::DiffDrive;
      base.kind = diff                           ? MobileBase::Kind::DiffDrive
                  : j.type == JointType::Bicycle ? MobileBase::Kind::Bicycle
                                                 : MobileBase::Kind::Ackermann;
      if (j.type == JointType::Ackermann) base.track = positive(j.track, what + " track");
      if (diff) {
        base.track = positive(j.track, what + " track");
        base.input_a = expression(j.input_a, what + " left wheel speed");
        base.input_b = expression(j.input_b, what + " right wheel speed");
      } else {
        base.wheelbase = positive(j.wheelbase, what + " wheelbase");
        base.input_a = expression(j.input_a, what + " speed");
        base.input_b = expression(j.input_b, what + " steering");
      }
      base.wheel_radius = positive(j.wheel_radius, what + " wheel_radius");
      if (j.initial) base.initial = vec3(*j.initial, what + " initial [x, y, theta]");
      m.bases.push_back(base);
      base_at_.push_back(j.at);
      const int b = int(m.bases.size()) - 1;
      const char* names[3] = {"x", "y", "theta"};
      for (int i = 0; i < 3; ++i) {
        Coordinate c;
        c.name = frame.name + "." + names[i];
        c.kind = MotionKind::Linked;
        c.link.base = b;
        c.link.signal = i;
        coordinate_names_.insert(c.name);
        m.coordinates.push_back(c);
        coordinate_at_.push_back(j.at);
        chain.push_back(makeNode(i == 2 ? frame.name : frame.name + "." + names[i], -1,
                                 i == 2 ? AxisJoint::Revolute : AxisJoint::Prismatic,
                                 Eigen::Vector3d::Unit(i), int(m.coordinates.size()) - 1));
      }
      break;
    }
  }

  // Link the chain: placement first, each next node child of the previous.
  if (chain.empty()) {
    placement.is_frame = true;
    m.nodes.push_back(placement);
  } else {
    placement.name = frame.name + ".placement";
    m.nodes.push_back(placement);
    for (auto& n : chain) {
      n.parent = int(m.nodes.size()) - 1;
      m.nodes.push_back(n);
    }
    m.nodes.back().is_frame = true;
    const std::size_t frame_node = m.nodes.size() - 1;
    const int side_root = int(frame_node - chain.size() + rotations_from);
    for (auto& n : side) {
      n.parent = n.parent == -2 ? int(m.nodes.size()) - 1 : side_root;
      m.nodes.push_back(n);
    }
    // Intermediate frames of a spherical joint become frames of the scene too.
    for (std::size_t i = frame_node + 1 - chain.size(); i < m.nodes.size(); ++i) {
      if (i == frame_node) continue;
      if (m.nodes[i].is_frame && m.frameIndex(m.nodes[i].name) < 0) {
        Frame inter;
        inter.name = m.nodes[i].name;
        inter.label = (frame.label.empty() ? frame.name : frame.label) +
                      m.nodes[i].name.substr(frame.name.size());
        inter.node = int(i);
        inter.parent_frame = frame.parent_frame;
        inter.joint_type = JointType::Intermediate;
        m.frames.push_back(inter);
      }
    }
    frame.node = int(frame_node);
    return;
  }
  frame.node = int(m.nodes.size()) - 1;
}

// The names of the intermediate frames a frame's joint adds (NAME' and NAME''), if any.
std::vector<std::string> intermediateFrameNames(const FrameDescription& f) {
  const JointDescription& j = f.joint;
  if ((j.type != JointType::Spherical && j.type != JointType::Free) || !j.intermediate_frames)
    return {};
  return {f.name.text + "'", f.name.text + "''"};
}

void Builder::buildFrames() {
  Model& m = scene_.model;
  Frame inertial;
  inertial.name = "I";
  inertial.label = "I";
  m.frames.push_back(inertial);
  // Frames may be listed in any order: each is placed after its parent (a cycle is an error).
  const std::vector<FrameDescription>& pending = d_.frames;
  const std::size_t n = pending.size();
  // Every name a parent may refer to, with the frame that brings it (intermediate frames come
  // with the frame whose joint adds them); n stands for I.
  std::unordered_map<std::string, std::size_t> owner{{"I", n}};
  std::set<std::string> names{"I"};
  for (std::size_t k = 0; k < n; ++k) {
    const FrameDescription& f = pending[k];
    if (!names.insert(f.name.text).second)
      fail(f.name.at, "duplicate frame name '" + f.name.text + "'");
    owner[f.name.text] = k;
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (const std::string& inter : intermediateFrameNames(pending[k])) {
      if (!names.insert(inter).second)
        fail(pending[k].joint.at, "joint of frame '" + pending[k].name.text +
                                      "' adds the intermediate frame '" + inter +
                                      "', which is also the name of a declared frame; rename "
                                      "that frame");
      owner[inter] = k;
    }
  }
  // The placement order is that of repeated scans in file order that place every frame whose
  // parent is placed: scan(f) = scan(parent), plus one when the parent comes later in the file.
  // Computed along the parent chains in linear time; unknown parents fail in the first scan,
  // frames not reachable from I (a cycle) after all others.
  constexpr long kUnknownParent = 1, kUnreached = std::numeric_limits<long>::max();
  std::vector<std::size_t> parent(n, n);
  std::vector<bool> unknown(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (!pending[k].parent) continue;
    const auto it = owner.find(pending[k].parent->text);
    if (it == owner.end()) {
      unknown[k] = true;
    } else {
      parent[k] = it->second;
    }
  }
  std::vector<long> scan(n, 0);  // 0: not yet known
  std::vector<bool> on_walk(n, false);
  std::vector<std::size_t> walk;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t cur = k;
    walk.clear();
    while (scan[cur] == 0 && !on_walk[cur] && !unknown[cur] && parent[cur] != n) {
      on_walk[cur] = true;
      walk.push_back(cur);
      cur = parent[cur];
    }
    if (scan[cur] == 0) {
      if (unknown[cur]) {
        scan[cur] = kUnknownParent;  // fails when reached, in the first scan
      } else if (parent[cur] == n) {
        scan[cur] = 1;
      } else {
        scan[cur] = kUnreached;  // on a cycle
      }
    }
    for (auto w = walk.rbegin(); w != walk.rend(); ++w) {
      if (*w == cur && scan[cur] != 0) continue;
      const long ps = unknown[parent[*w]] ? kUnreached : scan[parent[*w]];
      scan[*w] = ps == kUnreached ? kUnreached : ps + (parent[*w] > *w ? 1 : 0);
    }
    for (const std::size_t w : walk) on_walk[w] = false;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scan[a] < scan[b]; });
  std::unordered_map<std::string, int> frame_index{{"I", 0}};
  for (const std::size_t k : order) {
    const FrameDescription& f = pending[k];
    if (unknown[k]) {
      const std::string& parent_name = f.parent->text;
      std::vector<std::string> all;
      for (const auto& nm : names)
        if (nm != f.name.text) all.push_back(nm);
      fail(f.parent->at, "frame '" + f.name.text + "' has parent '" + parent_name +
                             "', which is not a frame" + didYouMean(parent_name, all));
    }
    if (scan[k] == kUnreached) {
      std::string cycle;
      std::size_t first = n;
      for (std::size_t u = 0; u < n; ++u) {
        if (scan[u] != kUnreached) continue;
        if (first == n) first = u;
        cycle += (cycle.empty() ? "'" : ", '") + pending[u].name.text + "'";
      }
      fail(pending[first].parent->at, "frames " + cycle + " form a cycle of parents");
    }
    const int parent_frame = frame_index.at(f.parent ? f.parent->text : "I");
    Frame frame;
    frame.name = f.name.text;
    frame.label = f.label ? f.label->text : frame.name;
    frame.parent_frame = parent_frame;
    const Eigen::Vector3d r = f.position ? vec3(*f.position, "frame '" + frame.name + "' position")
                                         : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d R = f.rotation
                                  ? rotation(*f.rotation, "frame '" + frame.name + "' rotation")
                                  : Eigen::Matrix3d::Identity();
    const std::size_t before = m.frames.size();
    addJoint(f, frame, m.frames[parent_frame].node, R, r);
    for (std::size_t i = before; i < m.frames.size(); ++i) frame_index[m.frames[i].name] = int(i);
    frame_index[frame.name] = int(m.frames.size());
    m.frames.push_back(frame);
  }
}

void Builder::resolveFollows() {
  Model& m = scene_.model;
  for (const auto& f : follows_) {
    Coordinate& c = m.coordinates[f.coordinate];
    const std::string& target = f.target.text;
    const auto dot = target.rfind('.');
    if (dot != std::string::npos) {
      const std::string base = target.substr(0, dot), signal = target.substr(dot + 1);
      const auto it = std::find_if(m.bases.begin(), m.bases.end(),
                                   [&](const MobileBase& b) { return b.name == base; });
      if (it != m.bases.end()) {
        const auto s = MobileBase::signalByName(it->kind, signal);
        if (!s)
          fail(f.target.at, "'" + signal + "' is not a signal of mobile base '" + base +
                                (it->kind == MobileBase::Kind::DiffDrive
                                     ? "'; expected x, y, theta, left_wheel, right_wheel"
                                 : it->kind == MobileBase::Kind::Bicycle
                                     ? "'; expected x, y, theta, rear_wheel, front_wheel, steer"
                                     : "'; expected x, y, theta, rear_left_wheel, "
                                       "rear_right_wheel, front_left_wheel, front_right_wheel, "
                                       "steer, steer_left, steer_right"));
        c.link.base = int(it - m.bases.begin());
        c.link.signal = *s;
        continue;
      }
    }
    const int src = m.coordinateIndex(target);
    if (src < 0) {
      std::vector<std::string> names;
      for (const auto& co : m.coordinates) names.push_back(co.name);
      for (const auto& b : m.bases) names.push_back(b.name + ".x");
      fail(f.target.at, "follow '" + target + "' is neither a coordinate nor a mobile base signal" +
                            didYouMean(target, names));
    }
    if (m.coordinates[src].kind == MotionKind::Linked ||
        m.coordinates[src].kind == MotionKind::Solved)
      fail(f.target.at, "follow '" + target +
                            "': a coordinate may follow only a coordinate with its own motion");
    c.link.coordinate = src;
  }
}

void Builder::buildPoints() {
  for (const PointDescription& p : d_.points) {
    Point pt;
    pt.name = p.name.text;
    if (!point_names_.insert(pt.name).second)
      fail(p.name.at, "duplicate point name '" + pt.name + "'");
    pt.label = p.label ? p.label->text : pt.name;
    pt.frame = p.frame ? frameRef(*p.frame, "point frame") : 0;
    if (p.position) pt.position = vec3(*p.position, "point '" + pt.name + "' position");
    scene_.model.points.push_back(pt);
  }
}

void Builder::buildVectors() {
  for (const VectorDescription& v : d_.vectors) {
    VectorSpec vs;
    vs.from = pointRef(v.from, "vector start");
    vs.to = pointRef(v.to, "vector end");
    const auto& pts = scene_.model.points;
    vs.name = v.name ? v.name->text : "r_" + pts[vs.from].name + pts[vs.to].name;
    vs.label = v.label ? v.label->text : vs.name;
    vs.expressed_in = v.in ? frameRef(*v.in, "vector frame") : 0;
    scene_.model.vectors.push_back(vs);
  }
}

void Builder::buildBodies() {
  for (const BodyDescription& b : d_.bodies) {
    BodySpec body;
    body.frame = frameRef(b.frame, "body frame");
    body.name = b.name ? b.name->text : scene_.model.frames[body.frame].name;
    body.shape = b.shape;
    const std::string what = "body '" + body.name + "'";
    if (body.shape == BodyShape::Link) {
      body.from = b.from ? vec3(*b.from, what + " from") : Eigen::Vector3d::Zero();
      body.to = vec3(*b.to, what + " to");
      body.width = b.width ? positive(*b.width, what + " width") : 0.08;
    } else if (body.shape == BodyShape::Box) {
      body.size = b.size ? vec3(*b.size, what + " size") : Eigen::Vector3d(0.2, 0.2, 0.2);
      if (body.size.minCoeff() <= 0.0) fail(b.size->at, what + " size must be positive");
    } else {
      const double radius = positive(*b.radius, what + " radius");
      double length = radius;
      if (body.shape != BodyShape::Sphere) length = positive(*b.length, what + " length");
      body.size = Eigen::Vector3d(radius, radius, length);
    }
    if (b.position) body.offset = vec3(*b.position, what + " position");
    if (b.rotation) body.R = rotation(*b.rotation, what + " rotation");
    if (b.color) body.color = color(*b.color, what + " color");
    scene_.bodies.push_back(body);
  }
}

void Builder::buildLoops() {
  if (!d_.has_loops) {
    const std::vector<Coordinate>& cs = scene_.model.coordinates;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (cs[i].kind == MotionKind::Solved)
        fail(coordinate_at_[i], "coordinate '" + cs[i].name +
                                    "' is marked {solve: ...} but the scene has no loops; "
                                    "expected a loops: list whose equations determine it");
    }
    return;
  }
  for (const LoopDescription& l : d_.loops) {
    LoopConstraint loop;
    loop.name = l.name;
    loop.frame_a = frameRef(l.frame_a, "loop end frame");
    if (l.a) loop.a = vec3(*l.a, "loop end position");
    loop.frame_b = frameRef(l.frame_b, "loop end frame");
    if (l.b) loop.b = vec3(*l.b, "loop end position");
    if (l.components) {
      loop.components.clear();
      for (const Axis k : *l.components) loop.components.push_back(axisIndex(k));
    }
    scene_.model.loops.push_back(loop);
  }
  const int eq = scene_.model.loopEquationCount(), unknown = scene_.model.solvedCount();
  if (eq != unknown)
    fail(d_.loops_at, "the loops give " + std::to_string(eq) + " equations but " +
                          std::to_string(unknown) +
                          " coordinates are marked {solve: ...}; they must be equal");
}

void Builder::buildShow() {
  DisplaySpec& s = scene_.show;
  const ShowDescription& d = d_.show;
  if (!d.present) {
    for (std::size_t i = 0; i < scene_.model.frames.size(); ++i) s.frames.push_back(int(i));
    return;
  }
  if (d.frames) s.frames = frameList(*d.frames, "show frames");
  if (d.frame_size) s.frame_size = positive(*d.frame_size, "show frame_size");
  if (d.labels) s.labels = *d.labels;
  if (d.vectors) s.vectors = *d.vectors;
  if (d.points) s.points = pointList(*d.points, "show points");
  if (d.velocity) s.velocity = pointList(*d.velocity, "show velocity");
  if (d.acceleration) s.acceleration = pointList(*d.acceleration, "show acceleration");
  if (d.angular_velocity)
    s.angular_velocity = frameList(*d.angular_velocity, "show angular_velocity");
  if (d.velocity_sum) {
    for (const auto& e : *d.velocity_sum) {
      s.velocity_sums.push_back({pointRef(e.point, "velocity_sum point"),
                                 pointRef(e.base, "velocity_sum base"),
                                 frameRef(e.frame, "velocity_sum frame")});
    }
  }
  if (d.traces) s.traces = pointList(*d.traces, "show traces");
  if (d.icr) s.icr = frameList(*d.icr, "show icr");
  if (d.centrodes) {
    for (const auto& e : *d.centrodes) {
      s.centrodes.push_back({frameRef(e.frame, "centrode frame"),
                             e.relative_to ? frameRef(*e.relative_to, "centrode relative_to") : 0});
    }
  }
  if (d.instant_centres) s.instant_centres = frameList(*d.instant_centres, "show instant_centres");
  if (d.screw_axis) s.screw_axes = frameList(*d.screw_axis, "show screw_axis");
  if (d.grid) s.grid = *d.grid;
  if (d.planar) s.planar = *d.planar;
  if (d.scale_in_pixels) s.scale_in_pixels = *d.scale_in_pixels;
  if (d.velocity_scale) s.velocity_scale = positive(*d.velocity_scale, "velocity scale");
  if (d.acceleration_scale)
    s.acceleration_scale = positive(*d.acceleration_scale, "acceleration scale");
  if (d.angular_velocity_scale)
    s.angular_velocity_scale = positive(*d.angular_velocity_scale, "angular_velocity scale");
}

void Builder::buildCamera() {
  const CameraDescription& d = d_.camera;
  CameraSpec& c = scene_.camera;
  if (d.orthographic) c.orthographic = *d.orthographic;
  if (d.eye) c.eye = vec3(*d.eye, "camera eye");
  if (d.target) c.target = vec3(*d.target, "camera target");
  if (d.up) c.up = vec3(*d.up, "camera up");
  if (d.half_height) c.half_height = positive(*d.half_height, "camera half_height");
  if (d.fov) c.fovy_deg = positive(*d.fov, "camera fov (degrees)");
  if (d.azimuth) c.azimuth_deg = number(*d.azimuth, "camera azimuth (degrees)");
  if (d.elevation) c.elevation_deg = number(*d.elevation, "camera elevation (degrees)");
  if (d.margin) c.margin = number(*d.margin, "camera margin");
  if (d.focus) c.focus = frameRef(*d.focus, "camera focus");
  // A focused still is fitted to its part: a fixed eye or size would leave nothing to fit.
  if (d.focus && (d.eye || d.half_height))
    fail(d.focus->at,
         "camera focus frames the still by fitting the camera, so it takes azimuth and "
         "elevation, not a fixed eye or half_height");
}

// Every motion must be finite over the time span: sample it and name the first bad time.
void Builder::checkMotions() {
  const Model& m = scene_.model;
  const int samples = 64;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const Coordinate& c = m.coordinates[i];
    if (c.kind != MotionKind::Expression) continue;
    for (int k = 0; k <= samples; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * k / samples;
      const Jet q = c.expression->evaluate(t);
      if (!std::isfinite(q.v) || !std::isfinite(q.d) || !std::isfinite(q.dd)) {
        std::ostringstream os;
        os << "motion of '" << c.name << "' is not finite at t = " << t << " (value " << q.v
           << ", rate " << q.d << ", acceleration " << q.dd << ")";
        if (overridden_.count(int(i)))
          throw SceneError("--set", 1, int(c.name.size()) + 2, os.str());
        fail(coordinate_at_[i], os.str());
      }
    }
  }
  for (std::size_t i = 0; i < m.bases.size(); ++i) {
    const MobileBase& b = m.bases[i];
    for (int k = 0; k <= samples; ++k) {
      const double t = m.start_time + (m.end_time - m.start_time) * k / samples;
      const Jet a = b.input_a.evaluate(t), bb = b.input_b.evaluate(t);
      if (!std::isfinite(a.v + a.d + a.dd + bb.v + bb.d + bb.dd)) {
        std::ostringstream os;
        os << "inputs of mobile base '" << b.name << "' are not finite at t = " << t;
        fail(base_at_[i], os.str());
      }
    }
  }
}

Scene Builder::build() {
  scene_.source = source_;
  if (d_.name) scene_.name = *d_.name;
  if (d_.title) scene_.title = *d_.title;
  if (d_.description) scene_.description = *d_.description;
  buildParameters();
  buildTime();
  buildFrames();
  resolveFollows();
  for (const PendingForce& f : forces_)
    scene_.model.coordinates[f.coordinate].force = expression(f.text, f.what + " force", true);
  buildPoints();
  buildVectors();
  buildBodies();
  buildLoops();
  buildShow();
  buildCamera();
  buildSceneDynamics(
      d_, scene_,
      [this](const SourceText& text, const std::string& what) { return number(text, what); },
      coordinate_at_);
  buildQuadrotors(
      d_, scene_, [this](const SourceText& t, const std::string& w) { return number(t, w); },
      [this](const SourceText& t, const std::string& w, const ExpressionSymbols* symbols) {
        return expression(t, w, false, symbols);
      });
  buildAnnotations(
      d_.annotations, source_, scene_,
      [this](const SourceText& text, const std::string& what) { return number(text, what); });
  buildScenePanels(d_, scene_, [this](const SourceText& text, const std::string& what) {
    return number(text, what);
  });
  buildStyles(d_.styles, source_, scene_);
  if (d_.show.velocity_sum) checkVelocitySums(scene_, *d_.show.velocity_sum, source_);
  for (const Override& o : overrides_) {
    if (!used_overrides_.count(o.name)) {
      std::vector<std::string> names = parameterNames();
      for (const auto& c : scene_.model.coordinates) names.push_back(c.name);
      // Coordinates computed from others (a mobile base's x, y, theta, a rolling joint's
      // travel) are listed by check but have no motion of their own to replace.
      if (const int c = scene_.model.coordinateIndex(o.name); c >= 0) {
        const Coordinate& coord = scene_.model.coordinates[std::size_t(c)];
        std::string from = "is computed from other coordinates";
        if (coord.link.base >= 0)
          from = "is integrated from the inputs of mobile base '" +
                 scene_.model.bases[std::size_t(coord.link.base)].name + "'";
        else if (coord.link.coordinate >= 0)
          from = "follows coordinate '" +
                 scene_.model.coordinates[std::size_t(coord.link.coordinate)].name + "'";
        throw SceneError("--set", 1, 1,
                         "'" + o.name + "' " + from +
                             " and cannot be set; expected a parameter or a coordinate with "
                             "its own motion");
      }
      throw SceneError("--set", 1, 1,
                       "'" + o.name + "' is neither a parameter nor a coordinate of the scene" +
                           didYouMean(o.name, names));
    }
  }
  Model& m = scene_.model;
  m.source = source_;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) m.coordinates[i].where = coordinate_at_[i];
  for (std::size_t i = 0; i < m.bases.size(); ++i) m.bases[i].where = base_at_[i];
  for (LoopConstraint& l : m.loops) l.where = d_.loops_at;
  checkMotions();
  // A loop that cannot close at the start is an input error too: say so now.
  if (!scene_.model.loops.empty()) {
    Data data(scene_.model);
    try {
      evaluate(scene_.model, data, scene_.model.start_time);
    } catch (const LoopError& e) {
      fail(d_.loops_at, e.what() + overridesNote());
    }
  }
  return scene_;
}

}  // namespace

Scene buildScene(const SceneDescription& description, const std::vector<Override>& overrides) {
  return Builder(description, overrides).build();
}

}  // namespace kinviz
