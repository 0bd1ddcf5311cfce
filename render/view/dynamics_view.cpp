#include "render/view/dynamics_view.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/algorithm/centre_of_mass.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/figure/quantity_names.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/constraint_reactions_view.hpp"
#include "render/view/torque_arc_side.hpp"

namespace kinviz::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kLabelPx = 21.0f;
constexpr float kWidthPx = 3.2f;
constexpr float kHeadPx = 14.0f;
constexpr float kTorqueRadiusPx = 42.0f;  ///< radius of a torque's arc
constexpr double kMaxSweep = 1.8 * kPi;
constexpr double kMinSweep = 0.03;  ///< below it (rad) a torque draws nothing

Color rgb(int hex) {
  return {float((hex >> 16) & 0xff) / 255.f, float((hex >> 8) & 0xff) / 255.f,
          float(hex & 0xff) / 255.f, 1.0f};
}

Eigen::Vector3f f3(const Eigen::Vector3d& v) {
  return v.cast<float>();
}

bool sameColor(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

// A label of spans at `anchor`, moved by `offset`, naming item (kind, index).
Text label(std::vector<TextSpan> spans, const Eigen::Vector3f& anchor,
           const Eigen::Vector2f& offset, const DynamicsColors& colors, const Color& color,
           ItemKind kind, std::size_t index) {
  Text t;
  t.spans = std::move(spans);
  t.anchor = anchor;
  t.offset_px = offset;
  t.color = color;
  t.halo_color = colors.halo;
  t.size_px = kLabelPx;
  t.align = Align::Center;
  t.names = {kind, int(index)};
  return t;
}

// "m_2 g" in the seed's notation, set like every other label (label_markup.hpp):
// the variable in italic serif, its index an upright subscript, g bold (a vector).
std::vector<TextSpan> subscripted(const std::string& symbol, int index, const std::string& tail) {
  std::vector<TextSpan> s = mathSymbol(symbol, std::to_string(index), false);
  if (!tail.empty()) {
    s.push_back({" ", Script::Normal, false, false, true});
    for (TextSpan& t : mathSymbol(tail, "", true)) s.push_back(std::move(t));
  }
  return s;
}

// The textbook centre-of-mass symbol of `size_px`: an open disc under the quartered one.
void addCentreOfMassMarker(DrawList& list, const Eigen::Vector3f& at, float size_px,
                           const DynamicsColors& colors) {
  Marker under;
  under.position = at;
  under.color = colors.background;
  under.shape = MarkerShape::Dot;
  under.size_px = size_px;
  list.markers.push_back(under);
  Marker com = under;
  com.color = colors.centre_of_mass;
  com.shape = MarkerShape::CentreOfMass;
  list.markers.push_back(com);
}

// The model node moved by coordinate c (-1 if none).
int jointNode(const Model& m, int c) {
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (m.nodes[n].coordinate == c && m.nodes[n].joint != AxisJoint::Fixed) return int(n);
  return -1;
}

// The joint force of every coordinate from the evaluation (data.dynamics: tau = RNEA(q, qd, qdd)
// + d qd, with loops the reduced tau_r of the independent coordinates), NaN where it has none
// (the solved coordinates) or the evaluation computed none.
Eigen::VectorXd jointForces(const Model& m, const Data& data) {
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(Eigen::Index(m.coordinates.size()), std::nan(""));
  const DynamicsState& d = data.dynamics;
  if (!d.evaluated) return tau;
  for (std::size_t k = 0; k < d.coordinates.size(); ++k)
    tau(d.coordinates[k]) = d.tau(Eigen::Index(k));
  return tau;
}

// Directions from the joint at J that a torque arc of world radius r should stay away from: the
// links with an end within r of J (towards their other end), the x and y axes of the triads
// drawn at J, and the grid's axis lines through J (both ways); each keyed by what it comes from.
std::vector<BlockedDirection> blockedAt(const kinviz::Scene& scene, const Data& data,
                                        const Eigen::Vector3d& J, double r) {
  const Model& m = scene.model;
  std::vector<BlockedDirection> out;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodySpec& b = scene.bodies[i];
    if (b.shape != BodyShape::Link) continue;
    const NodeState s = frameState(m, data, b.frame);
    const Eigen::Vector3d from = s.I_r_ON + s.R_IN * (b.offset + b.R * b.from);
    const Eigen::Vector3d to = s.I_r_ON + s.R_IN * (b.offset + b.R * b.to);
    const int key = 2 * int(i);
    if ((from - J).norm() < r) out.push_back({to - J, key});
    if ((to - J).norm() < r) out.push_back({from - J, key + 1});
  }
  const int frames = 2 * int(scene.bodies.size());
  for (const int f : scene.show.frames) {
    const NodeState s = frameState(m, data, f);
    if ((s.I_r_ON - J).norm() >= r) continue;
    out.push_back({s.R_IN.col(0), frames + 2 * f});
    out.push_back({s.R_IN.col(1), frames + 2 * f + 1});
  }
  const int grid = frames + 2 * int(m.frames.size());
  if (scene.show.grid && scene.show.planar) {
    if (std::abs(J.y()) < 0.5 * r)
      out.insert(out.end(),
                 {{Eigen::Vector3d::UnitX(), grid}, {-Eigen::Vector3d::UnitX(), grid + 1}});
    if (std::abs(J.x()) < 0.5 * r)
      out.insert(out.end(),
                 {{Eigen::Vector3d::UnitY(), grid + 2}, {-Eigen::Vector3d::UnitY(), grid + 3}});
  }
  return out;
}

// The torque arc of the revolute joint of node n at `data`: its axis and centre, its world
// radius (kTorqueRadiusPx on the screen of `cam`) and what it keeps away from.
struct ArcPlace {
  Eigen::Vector3d centre;
  double radius;
  ArcInstant instant;
};

ArcPlace arcPlace(const kinviz::Scene& scene, const Data& data, int n, const Camera& cam,
                  int height, float scale) {
  const NodeState& s = data.nodes[std::size_t(n)];
  const Node& node = scene.model.nodes[std::size_t(n)];
  ArcPlace p;
  p.centre = s.I_r_ON;
  p.radius = kTorqueRadiusPx * scale * cam.worldPerPixel(f3(p.centre), height);
  p.instant.axis = (s.R_IN * node.axis).normalized();
  p.instant.up = cam.up.cast<double>();
  p.instant.blocked = blockedAt(scene, data, p.centre, p.radius);
  return p;
}

void addTorques(DrawList& list, const kinviz::Scene& scene, const Data& data,
                const DynamicsColors& colors, const Eigen::Vector3f& lift,
                const std::vector<int>& gaps) {
  const Model& m = scene.model;
  const DynamicsDisplay& show = scene.show.dynamics;
  if (show.torques.empty() || !m.hasInertia()) return;
  const Eigen::VectorXd tau = jointForces(m, data);
  const Camera& cam = list.camera;
  for (std::size_t k = 0; k < show.torques.size(); ++k) {
    const int c = show.torques[k];
    const int n = jointNode(m, c);
    if (n < 0) continue;
    const NodeState& s = data.nodes[std::size_t(n)];
    const Node& node = m.nodes[std::size_t(n)];
    const Eigen::Vector3d axis = (s.R_IN * node.axis).normalized();
    const double t = tau(c);
    if (!std::isfinite(t)) continue;
    const LabelOverride* own = findLabel(scene.labels.torque, c);
    const std::vector<TextSpan> text =
        own ? (own->hidden ? std::vector<TextSpan>{} : parseLabel(own->markup))
            : parseLabel(jointForceMarkup(m, show.torques, c));
    if (node.joint == AxisJoint::Prismatic) {
      const Eigen::Vector3d vec = axis * t * show.torque_scale;
      if (vec.norm() < 1e-9) continue;
      Arrow a;
      a.tail = f3(s.I_r_ON) + lift;
      a.head = f3(s.I_r_ON + vec) + lift;
      a.color = colors.torque;
      a.width_px = kWidthPx;
      a.head_px = kHeadPx;
      list.arrows.push_back(a);
      if (!text.empty())
        list.texts.push_back(label(text, a.head, {0, -16}, colors, colors.torque, ItemKind::Arrow,
                                   list.arrows.size() - 1));
      continue;
    }
    double sweep = std::clamp(t * show.torque_scale, -kMaxSweep, kMaxSweep);
    if (!std::isfinite(sweep) || std::abs(sweep) < kMinSweep) continue;
    // The arc lies in the plane normal to the axis, centred on the side of the joint away from
    // the links and axes that meet there, in the free angle the render keeps for this joint
    // (torque_arc_side.hpp).
    const ArcPlace place = arcPlace(scene, data, n, cam, list.height, list.scale);
    const Eigen::Vector3d& centre = place.centre;
    const double r = place.radius;
    const int gap = k < gaps.size() ? gaps[k] : -1;
    const Eigen::Vector3d e1 =
        chooseArcSide(place.instant.axis, place.instant.up, place.instant.blocked, gap).direction;
    const Eigen::Vector3d e2 = axis.cross(e1);
    // a = pi/2 is e1; increasing a turns e1 towards e2 = axis x e1, positively about the axis
    // (right hand): a positive torque runs counterclockwise seen from the axis' tip.
    const auto at = [&](double a) {
      return Eigen::Vector3f(f3(centre + r * (std::cos(a) * -e2 + std::sin(a) * e1)) + lift);
    };
    const double begin = 0.5 * kPi - 0.5 * sweep, end = 0.5 * kPi + 0.5 * sweep;
    const double sense = sweep > 0 ? 1.0 : -1.0;
    // The last stretch of the arc is the arrow's head: about 1.2 head lengths of arc.
    const double head = std::min(0.6 * std::abs(sweep), 1.2 * kHeadPx / kTorqueRadiusPx);
    Polyline arc;
    arc.color = colors.torque;
    arc.width_px = kWidthPx;
    arc.on_top = true;
    const int steps = 48;
    for (int k = 0; k <= steps; ++k)
      arc.points.push_back(at(begin + (end - sense * head - begin) * double(k) / steps));
    list.polylines.push_back(arc);
    // The head along the arc's tangent in the middle of the head's stretch.
    const double a_mid = end - 0.5 * sense * head;
    const Eigen::Vector3f tangent =
        f3(sense * (-std::sin(a_mid) * -e2 + std::cos(a_mid) * e1)).normalized();
    Arrow tip;
    tip.tail = arc.points.back();
    tip.head = tip.tail + tangent * (at(end) - tip.tail).norm();
    tip.color = colors.torque;
    tip.width_px = kWidthPx;
    tip.head_px = kHeadPx;
    list.arrows.push_back(tip);
    const Eigen::Vector3f top = f3(centre + r * e1) + lift;
    const Eigen::Vector3f dir = f3(e1);
    const Eigen::Vector3f p0 = cam.project(f3(centre), list.width, list.height);
    const Eigen::Vector3f p1 = cam.project(f3(centre) + dir, list.width, list.height);
    Eigen::Vector2f out(p1.x() - p0.x(), p1.y() - p0.y());
    out = out.norm() > 1e-6f ? Eigen::Vector2f(out.normalized()) : Eigen::Vector2f(0, -1);
    if (!text.empty())
      list.texts.push_back(label(text, top, out * 18.0f + Eigen::Vector2f(0, 7), colors,
                                 colors.torque, ItemKind::Polyline, list.polylines.size() - 1));
  }
}

void addGravityForces(DrawList& list, const kinviz::Scene& scene, const Data& data,
                      const DynamicsColors& colors, const Eigen::Vector3f& lift) {
  const Model& m = scene.model;
  const DynamicsDisplay& show = scene.show.dynamics;
  for (std::size_t i = 0; i < show.gravity_forces.size(); ++i) {
    const int f = show.gravity_forces[i];
    const int n = m.frames[std::size_t(f)].node;
    if (n < 0) continue;
    const SpatialInertia& I = m.nodes[std::size_t(n)].inertia;
    if (!(I.mass() > 0.0)) continue;
    const NodeState& s = data.nodes[std::size_t(n)];
    const Eigen::Vector3d C = s.I_r_ON + s.R_IN * I.centreOfMass();
    const Eigen::Vector3d w = I.mass() * m.gravity * show.force_scale;
    addCentreOfMassMarker(list, f3(C) + lift, 11.0f, colors);
    if (w.norm() < 1e-9) continue;
    Arrow a;
    a.tail = f3(C) + lift;
    a.head = f3(C + w) + lift;
    a.color = colors.force;
    a.width_px = kWidthPx;
    a.head_px = kHeadPx;
    list.arrows.push_back(a);
    list.texts.push_back(label(subscripted("m", int(i) + 1, "g"), a.head, {0, 18}, colors,
                               colors.force, ItemKind::Arrow, list.arrows.size() - 1));
  }
}

}  // namespace

DynamicsColors dynamicsColors(bool dark) {
  if (dark)
    return {rgb(0xff80ab), rgb(0x9fa8da), rgb(0xeceff4),
            rgb(0x1d1f24), rgb(0x1d1f24), rgb(0x4db6ac)};
  return {rgb(0xd81b60), rgb(0x3949ab), rgb(0x1c1e22), rgb(0xffffff), rgb(0xffffff), rgb(0x00796b)};
}

std::vector<int> steadyTorqueGaps(const kinviz::Scene& scene,
                                  const std::vector<const Data*>& instants, const Camera& camera,
                                  int height, float scale) {
  const Model& m = scene.model;
  std::vector<int> out;
  for (const int c : scene.show.dynamics.torques) {
    const int n = jointNode(m, c);
    std::vector<ArcInstant> at;
    if (n >= 0 && m.nodes[std::size_t(n)].joint == AxisJoint::Revolute)
      for (const Data* d : instants)
        at.push_back(arcPlace(scene, *d, n, camera, height, scale).instant);
    out.push_back(at.empty() ? -1 : steadyArcGap(at));
  }
  return out;
}

void addDynamics(DrawList& list, const kinviz::Scene& scene, const Data& data, bool dark,
                 float lift, const std::vector<int>& torque_gaps) {
  const DynamicsDisplay& show = scene.show.dynamics;
  DynamicsColors colors = dynamicsColors(dark);
  colors.halo.a = 0.9f;
  const Eigen::Vector3f up(0, 0, lift);
  addTorques(list, scene, data, colors, up, torque_gaps);
  addGravityForces(list, scene, data, colors, up);
  addConstraintReactions(list, scene, data, colors.reaction, colors.halo, up * 1.2f);
  if (show.centre_of_mass && scene.model.hasInertia()) {
    const CentreOfMass c = centreOfMass(scene.model, data);
    if (c.mass > 0.0) {
      addCentreOfMassMarker(list, f3(c.I_r_OC) + up * 1.5f, 18.0f, colors);
      list.texts.push_back(label(parseLabel("C"), f3(c.I_r_OC) + up * 1.5f, {16, -14}, colors,
                                 colors.centre_of_mass, ItemKind::Marker, list.markers.size() - 1));
    }
  }
}

void addDynamicsLegend(const DrawList& list, bool dark,
                       std::vector<std::pair<std::string, Color>>& entries) {
  const DynamicsColors colors = dynamicsColors(dark);
  const auto arrow = [&](const Color& c) {
    return std::any_of(list.arrows.begin(), list.arrows.end(),
                       [&](const Arrow& a) { return sameColor(a.color, c); });
  };
  if (arrow(colors.torque)) entries.push_back({"joint torque \u03c4", colors.torque});
  if (arrow(colors.force)) entries.push_back({"gravity force m g", colors.force});
  if (arrow(colors.reaction)) entries.push_back({"constraint reaction F", colors.reaction});
  if (std::any_of(list.markers.begin(), list.markers.end(),
                  [](const Marker& m) { return m.shape == MarkerShape::CentreOfMass; }))
    entries.push_back({"centre of mass", colors.centre_of_mass});
}

}  // namespace kinviz::render
