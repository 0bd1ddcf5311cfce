#include "app/eval/quantities.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>

#include "app/cli/args.hpp"
#include "app/eval/eval_dynamics.hpp"
#include "app/eval/eval_graphical.hpp"
#include "app/eval/eval_terms.hpp"
#include "kinematics/algorithm/icr.hpp"
#include "kinematics/algorithm/planar_motion.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/multibody/utf8_text.hpp"

namespace kinviz {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kXyz[3] = {"x", "y", "z"};

// The one walk over the state of an instant. Sink receives, in a fixed order per scene:
//   begin(key, one_line) / end()        objects
//   number(key, v, unit)                a number
//   boolean(key, b) -> slot             a boolean; its slot conditions later members
//   text(key, s)                        constant text
//   vec(key, v, unit[, conditions])     three numbers as an array
//   mat(key, R)                         three rows of three
//   matrix(key, M)                      n rows of n (elements named 0, 1, ...)
// The builder sink records the tree and the columns; the filling sink only stores values.
template <typename Sink>
void walk(const Scene& scene, const Data& data, const DynamicsAtT* dyn, int in, bool in_given,
          double t, const EvalExtras& extras, const TermsRequest& terms, DynamicsData* scratch,
          Sink& sink) {
  const Model& m = scene.model;
  const NodeState F = frameState(m, data, in);
  const Eigen::Matrix3d R_FI = F.R_IN.transpose();
  const auto pos = [&](const Eigen::Vector3d& I_r) -> Eigen::Vector3d {
    return R_FI * (I_r - F.I_r_ON);
  };
  sink.begin("", false);
  sink.text("scene", scene.name);
  sink.number("time", t, "s");
  sink.text("expressed_in", m.frames[in].name);
  sink.begin("coordinates", false);
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    // The unit of q: rad when a revolute axis turns by it, m when a prismatic axis slides.
    std::string unit;
    for (const Node& n : m.nodes) {
      if (n.coordinate == int(i) && n.joint != AxisJoint::Fixed)
        unit = n.joint == AxisJoint::Revolute ? "rad" : "m";
    }
    const Jet& q = data.q[i];
    sink.begin(m.coordinates[i].name, true);
    sink.number("q", q.v, unit);
    sink.number("qd", q.d, unit.empty() ? "1/s" : unit + "/s");
    sink.number("qdd", q.dd, unit.empty() ? "1/s²" : unit + "/s²");
    sink.end();
  }
  sink.end();
  sink.begin("frames", false);
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const NodeState s = frameState(m, data, int(i));
    sink.begin(m.frames[i].name, false);
    sink.vec("position", pos(s.I_r_ON), "m");
    sink.mat("rotation", R_FI * s.R_IN);
    sink.vec("angular_velocity", R_FI * s.I_omega_IN, "rad/s");
    sink.vec("angular_acceleration", R_FI * s.I_alpha_IN, "rad/s²");
    sink.vec("velocity", R_FI * s.I_v_N, "m/s");
    sink.vec("acceleration", R_FI * s.I_a_N, "m/s²");
    if (i > 0 && scene.show.planar) {
      const Icr icr = planarIcr(s);
      sink.begin("icr", true);
      const int rest = sink.boolean("at_rest", icr.at_rest);
      const int inf = sink.boolean("at_infinity", icr.at_infinity);
      sink.vec("direction", R_FI * icr.direction, "", {{rest, 0.0}, {inf, 1.0}});
      sink.vec("position", pos(icr.I_r_OC), "m", {{rest, 0.0}, {inf, 0.0}});
      // false: the frame leaves the xy plane of I, and this is the ICR of the projection.
      sink.boolean("planar_motion", movesInThePlane(s));
      sink.end();
    } else if (i > 0) {
      const ScrewAxis ax = screwAxis(s);
      sink.begin("screw_axis", true);
      sink.boolean("at_rest", ax.at_rest);
      sink.boolean("pure_translation", ax.pure_translation);
      sink.vec("point", pos(ax.I_r_OA), "m");
      sink.vec("direction", R_FI * ax.direction, "");
      sink.number("pitch", ax.pitch, "m/rad");
      sink.end();
    }
    sink.end();
  }
  sink.end();
  sink.begin("points", false);
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const PointState p = pointState(m, data, int(i));
    sink.begin(m.points[i].name, true);
    sink.vec("position", pos(p.I_r_OP), "m");
    sink.vec("velocity", R_FI * p.I_v_P, "m/s");
    sink.vec("acceleration", R_FI * p.I_a_P, "m/s²");
    sink.end();
  }
  sink.end();
  sink.begin("vectors", false);
  for (const VectorSpec& v : m.vectors) {
    const int frame = in_given ? in : v.expressed_in;
    const Eigen::Vector3d I_r =
        pointState(m, data, v.to).I_r_OP - pointState(m, data, v.from).I_r_OP;
    sink.begin(v.name, true);
    sink.text("from", m.points[v.from].name);
    sink.text("to", m.points[v.to].name);
    sink.text("in", m.frames[frame].name);
    sink.vec("components", frameState(m, data, frame).R_IN.transpose() * I_r, "m");
    sink.end();
  }
  sink.end();
  walkEvalExtras(scene, data, extras, in, pos, R_FI, sink);
  walkEvalGraphical(scene, data, pos, R_FI, sink);
  if (dyn) {
    // Joint forces: N m about a revolute axis, N along a prismatic one.
    const auto perCoordinate = [&](std::string_view key, const Eigen::VectorXd& x) {
      sink.begin(key, true);
      for (std::size_t k = 0; k < dyn->coordinates.size(); ++k) {
        const int i = dyn->coordinates[k];
        std::string_view unit;
        for (const Node& n : m.nodes) {
          if (n.coordinate == i && n.joint != AxisJoint::Fixed)
            unit = n.joint == AxisJoint::Revolute ? "N m" : "N";
        }
        sink.number(m.coordinates[std::size_t(i)].name, x(Eigen::Index(k)), unit);
      }
      sink.end();
    };
    sink.begin("dynamics", false);
    perCoordinate("tau", dyn->tau);
    sink.matrix("mass_matrix", dyn->M);
    perCoordinate("bias", dyn->bias);
    sink.begin("energy", true);
    sink.number("kinetic", dyn->energy.kinetic, "J");
    sink.number("potential", dyn->energy.potential, "J");
    sink.number("total", dyn->energy.total(), "J");
    sink.end();
    if (!dyn->reactions.empty()) {
      // The force of end b's body on end a's body at the loop point a; -force acts on b's.
      sink.begin("reactions", false);
      for (std::size_t l = 0; l < m.loops.size(); ++l) {
        const LoopConstraint& loop = m.loops[l];
        sink.begin(loop.name, true);
        sink.text("on", m.frames[std::size_t(loop.frame_a)].name);
        sink.text("by", m.frames[std::size_t(loop.frame_b)].name);
        sink.vec("at", pos(dyn->reactions[l].I_r_a), "m");
        sink.vec("force", R_FI * dyn->reactions[l].I_F_a, "N");
        sink.end();
      }
      sink.end();
    }
    sink.end();
  }
  walkEvalTerms(m, data, terms, R_FI, scratch, sink);
  sink.end();
}

// A JSON string literal: '"' and '\\' escaped, every control character (NUL included) as
// \u00XX, valid UTF-8 as it is, and each byte that is not part of a valid UTF-8 sequence as
// \uFFFD (the replacement character): every byte printed is valid UTF-8 (docs/eval-json.md).
void appendString(std::string& out, const std::string& s) {
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    const std::size_t n = utf8SequenceLength(s, i);
    if (n == 0) {
      out += "\\uFFFD";
      ++i;
      continue;
    }
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", unsigned(u));
      out += buf;
    } else {
      out.append(s, i, n);
    }
    i += n;
  }
  out += '"';
}

// Records the tree and the columns.
struct BuildSink {
  QuantityNode root;
  std::vector<QuantityNode*> stack;
  std::vector<std::string> path;
  std::vector<QuantityColumn> columns;
  int slots = 0;

  QuantityNode& add(std::string_view key, QuantityNode::Kind kind) {
    QuantityNode& parent = *stack.back();
    parent.children.push_back({});
    QuantityNode& n = parent.children.back();
    n.kind = kind;
    n.key = key;
    appendString(n.json_key, n.key);
    n.json_key += ": ";
    return n;
  }
  std::string dotted(std::string_view key) const {
    std::string s;
    for (const std::string& p : path) s += p + ".";
    s.append(key);
    return s;
  }
  void begin(std::string_view key, bool one_line) {
    if (stack.empty()) {
      root.kind = QuantityNode::Kind::Object;
      stack.push_back(&root);
      return;
    }
    QuantityNode& n = add(key, QuantityNode::Kind::Object);
    n.one_line = one_line;
    stack.push_back(&n);
    path.emplace_back(key);
  }
  void end() {
    stack.pop_back();
    if (!path.empty() && !stack.empty()) path.pop_back();
  }
  int leaf(std::string_view key, QuantityNode::Kind kind, std::string_view unit,
           const std::string& column_path) {
    QuantityNode& n = add(key, kind);
    n.slot = slots++;
    columns.push_back({column_path, n.slot, std::string(unit), kind == QuantityNode::Kind::Bool});
    return n.slot;
  }
  void number(std::string_view key, double, std::string_view unit) {
    leaf(key, QuantityNode::Kind::Number, unit, dotted(key));
  }
  int boolean(std::string_view key, bool) {
    return leaf(key, QuantityNode::Kind::Bool, "", dotted(key));
  }
  void text(std::string_view key, const std::string& s) {
    QuantityNode& n = add(key, QuantityNode::Kind::String);
    n.text = s;
    appendString(n.json_text, s);
  }
  void vec(std::string_view key, const Eigen::Vector3d&, std::string_view unit,
           std::initializer_list<QuantityCondition> when = {}) {
    QuantityNode& a = add(key, QuantityNode::Kind::Array);
    a.when = when;
    const std::string base = dotted(key);
    for (int k = 0; k < 3; ++k) {
      a.children.push_back({});
      QuantityNode& e = a.children.back();
      e.kind = QuantityNode::Kind::Number;
      e.slot = slots++;
      columns.push_back({base + "." + kXyz[k], e.slot, std::string(unit), false});
    }
  }
  void mat(std::string_view key, const Eigen::Matrix3d&) {
    QuantityNode& a = add(key, QuantityNode::Kind::Array);
    const std::string base = dotted(key);
    for (int r = 0; r < 3; ++r) {
      a.children.push_back({});
      QuantityNode& row = a.children.back();
      row.kind = QuantityNode::Kind::Array;
      for (int c = 0; c < 3; ++c) {
        row.children.push_back({});
        QuantityNode& e = row.children.back();
        e.kind = QuantityNode::Kind::Number;
        e.slot = slots++;
        columns.push_back({base + "." + kXyz[r] + "." + kXyz[c], e.slot, "", false});
      }
    }
  }
  void matrix(std::string_view key, const Eigen::MatrixXd& M) {
    QuantityNode& a = add(key, QuantityNode::Kind::Array);
    const std::string base = dotted(key);
    for (Eigen::Index r = 0; r < M.rows(); ++r) {
      a.children.push_back({});
      QuantityNode& row = a.children.back();
      row.kind = QuantityNode::Kind::Array;
      for (Eigen::Index c = 0; c < M.cols(); ++c) {
        row.children.push_back({});
        QuantityNode& e = row.children.back();
        e.kind = QuantityNode::Kind::Number;
        e.slot = slots++;
        columns.push_back(
            {base + "." + std::to_string(r) + "." + std::to_string(c), e.slot, "", false});
      }
    }
  }
};

// Stores the values in walk order.
struct FillSink {
  double* begin_values;
  double* out;
  void begin(std::string_view, bool) {}
  void end() {}
  void number(std::string_view, double v, std::string_view) { *out++ = v; }
  int boolean(std::string_view, bool b) {
    *out++ = b ? 1.0 : 0.0;
    return int(out - begin_values) - 1;
  }
  void text(std::string_view, const std::string&) {}
  void vec(std::string_view, const Eigen::Vector3d& v, std::string_view,
           std::initializer_list<QuantityCondition> when = {}) {
    bool present = true;
    for (const QuantityCondition& c : when)
      present = present && begin_values[std::size_t(c.slot)] == c.value;
    *out++ = present ? v.x() : kNaN;
    *out++ = present ? v.y() : kNaN;
    *out++ = present ? v.z() : kNaN;
  }
  void mat(std::string_view, const Eigen::Matrix3d& R) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) *out++ = R(r, c);
  }
  void matrix(std::string_view, const Eigen::MatrixXd& M) {
    for (Eigen::Index r = 0; r < M.rows(); ++r)
      for (Eigen::Index c = 0; c < M.cols(); ++c) *out++ = M(r, c);
  }
};

bool present(const QuantityNode& n, const std::vector<double>& values) {
  for (const QuantityCondition& c : n.when)
    if (values[std::size_t(c.slot)] != c.value) return false;
  return true;
}

void appendNode(std::string& out, const QuantityNode& n, const std::vector<double>& values,
                bool one_line, int depth) {
  switch (n.kind) {
    case QuantityNode::Kind::Number:
      appendNumber(out, values[std::size_t(n.slot)]);
      return;
    case QuantityNode::Kind::Bool:
      out += values[std::size_t(n.slot)] != 0.0 ? "true" : "false";
      return;
    case QuantityNode::Kind::String:
      out += n.json_text;
      return;
    case QuantityNode::Kind::Array:
      out += '[';
      for (std::size_t i = 0; i < n.children.size(); ++i) {
        if (i) out += ", ";
        appendNode(out, n.children[i], values, true, depth + 1);
      }
      out += ']';
      return;
    case QuantityNode::Kind::Object:
      break;
  }
  const bool flat = one_line || n.one_line;
  out += '{';
  bool first = true;
  for (const QuantityNode& c : n.children) {
    if (!present(c, values)) continue;
    if (flat) {
      if (!first) out += ", ";
    } else {
      out += first ? "\n" : ",\n";
      out.append(std::size_t(2 * (depth + 1)), ' ');
    }
    first = false;
    out += c.json_key;
    appendNode(out, c, values, flat, depth + 1);
  }
  if (!flat) {
    out += '\n';
    out.append(std::size_t(2 * depth), ' ');
  }
  out += '}';
}

}  // namespace

void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  if (v == 0.0) {  // also -0; zeros are common (planar z components, the frame I)
    out += '0';
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string jsonNumber(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

QuantitySet::QuantitySet(const Scene& scene, int in_frame, bool in_given, JacobianTarget jacobian,
                         TermsRequest terms)
    : scene_(scene),
      in_(in_frame),
      in_given_(in_given),
      data_(scene.model),
      extras_(scene, jacobian),
      terms_(terms) {
  if (hasEvalDynamics(scene.model)) dynamics_.emplace(scene.model);
  // The structure does not depend on the state: walk the (zero) initial state once.
  BuildSink b;
  const std::optional<DynamicsAtT> dyn =
      dynamics_ ? dynamicsAt(scene.model, data_, *dynamics_) : std::nullopt;
  walk(scene_, data_, dyn ? &*dyn : nullptr, in_, in_given_, scene.model.start_time, extras_,
       terms_, dynamics_ ? &*dynamics_ : nullptr, b);
  root_ = std::move(b.root);
  columns_ = std::move(b.columns);
  slot_count_ = b.slots;
}

int QuantitySet::columnIndex(std::string_view path) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i].path == path) return int(i);
  return -1;
}

std::vector<std::string> QuantitySet::paths() const {
  std::vector<std::string> out;
  out.reserve(columns_.size());
  for (const QuantityColumn& c : columns_) out.push_back(c.path);
  return out;
}

void QuantitySet::evaluate(double t, std::vector<double>& values) {
  kinviz::evaluate(scene_.model, data_, t);
  values.resize(std::size_t(slot_count_));
  FillSink f{values.data(), values.data()};
  const std::optional<DynamicsAtT> dyn =
      dynamics_ ? dynamicsAt(scene_.model, data_, *dynamics_) : std::nullopt;
  walk(scene_, data_, dyn ? &*dyn : nullptr, in_, in_given_, t, extras_, terms_,
       dynamics_ ? &*dynamics_ : nullptr, f);
}

void QuantitySet::appendJson(std::string& out, const std::vector<double>& values,
                             bool pretty) const {
  appendNode(out, root_, values, !pretty, 0);
  out += '\n';
}

void QuantitySet::appendCsvHeader(std::string& out) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) out += ',';
    out += columns_[i].path;
  }
  out += '\n';
}

void QuantitySet::appendCsvRow(std::string& out, const std::vector<double>& values) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) out += ',';
    const double v = values[std::size_t(columns_[i].slot)];
    if (std::isfinite(v)) appendNumber(out, v);
  }
  out += '\n';
}

int expressedInFrame(const Model& m, const std::optional<std::string>& name) {
  if (!name) return 0;
  const int in = m.frameIndex(*name);
  if (in < 0) throw UsageError("--in '" + *name + "' is not a frame of the scene");
  return in;
}

}  // namespace kinviz
