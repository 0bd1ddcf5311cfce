#include "kinematics/scene/joints/rolling.hpp"

#include <cmath>

#include "kinematics/multibody/rolling_on_circle.hpp"
#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readRollingJoint(const YAML::Node& j, const std::string& what, JointDescription& d,
                      const YamlReader& r) {
  if (d.type == JointType::Rolling) {
    r.checkKeys(j, {"type", "radius", "axis", "along", "coordinate", "motion"}, what);
    d.radius = r.scalar(r.require(j, "radius", what), what + " radius");
    d.axis = r.optionalAxis(j["axis"], what + " axis");
    d.along = r.optionalAxis(j["along"], what + " along");
    d.coordinate = r.optionalName(j["coordinate"], what + " coordinate");
    d.motion = readMotion(j["motion"], what + " motion", r);
    return;
  }
  r.checkKeys(j, {"type", "radius", "circle_radius", "side", "coordinate", "motion"}, what);
  d.radius = r.scalar(r.require(j, "radius", what), what + " radius");
  d.circle_radius = r.scalar(r.require(j, "circle_radius", what), what + " circle_radius");
  if (const YAML::Node side = j["side"]) {
    const std::string s = r.text(side, what + " side");
    if (s != "outside" && s != "inside")
      r.fail(side, what + " side must be outside or inside (got '" + excerpt(s) + "')");
    d.side = s == "inside" ? RollingSide::Inside : RollingSide::Outside;
  }
  d.coordinate = r.optionalName(j["coordinate"], what + " coordinate");
  d.motion = readMotion(j["motion"], what + " motion", r);
}

namespace {

// A wheel rolling without slipping along `along` of the parent frame (the ground line),
// turning about `axis`: travel = -radius * angle for a wheel about +z rolling along +x.
void buildRollingAlongALine(const JointDescription& j, const Frame& frame, const std::string& what,
                            JointNodes& nodes, BuildContext& b) {
  Model& m = b.scene.model;
  const double radius = b.positive(j.radius, what + " radius");
  const Eigen::Vector3d axis =
      j.axis ? b.axisOrVector(*j.axis, what + " axis") : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d along =
      j.along ? b.axisOrVector(*j.along, what + " along") : Eigen::Vector3d::UnitX();
  // Rolling without slipping needs the direction of travel perpendicular to the axle.
  const SourceLocation along_at = j.along ? j.along->at : j.at;
  if (axis.cross(along).norm() < 1e-9)
    b.fail(along_at, what +
                         " along is parallel to its axis: the wheel would spin in place; "
                         "expected a direction perpendicular to the axis");
  if (std::abs(axis.dot(along)) > 1e-9)
    b.fail(along_at, what +
                         " along is not perpendicular to its axis: the wheel would slip; "
                         "expected a direction perpendicular to the axis");
  const std::string cname = j.coordinate ? j.coordinate->text : frame.name + ".angle";
  const int angle = addCoordinate(cname, j.motion, j.at, what + " motion", b);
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
  b.coordinate_names.insert(travel.name);
  m.coordinates.push_back(travel);
  b.coordinate_at.push_back(j.at);
  nodes.chain.push_back(makeNode(frame.name + ".travel", -1, AxisJoint::Prismatic, along,
                                 int(m.coordinates.size()) - 1));
  // The travel node moves with the centre and turns not: the contact is a fixed point of it.
  b.rolling_contacts[frame.name] = {frame.name + ".travel", radius * down};
  nodes.chain.push_back(makeNode(frame.name, -1, AxisJoint::Revolute, axis, angle));
}

// rolling_on_circle.hpp: the carrier O -> C turns by psi, the wheel on it by phi - psi.
void buildRollingOnACircle(const JointDescription& j, const Frame& frame, const std::string& what,
                           JointNodes& nodes, BuildContext& b) {
  Model& m = b.scene.model;
  RollingOnCircle g;
  g.radius = b.positive(j.radius, what + " radius");
  g.circle_radius = b.positive(j.circle_radius, what + " circle_radius");
  g.side = j.side;
  if (const auto problem = g.problem()) b.fail(j.radius.at, what + " " + *problem);
  const std::string cname = j.coordinate ? j.coordinate->text : frame.name + ".angle";
  const int angle = addCoordinate(cname, j.motion, j.at, what + " motion", b);
  const auto linked = [&](const std::string& name, double scale) {
    Coordinate c;
    c.name = name;
    c.kind = MotionKind::Linked;
    c.link.coordinate = angle;
    c.link.scale = scale;
    if (!b.coordinate_names.insert(name).second)
      b.fail(j.at, "duplicate coordinate name '" + name + "'");
    m.coordinates.push_back(c);
    b.coordinate_at.push_back(j.at);
    return int(m.coordinates.size()) - 1;
  };
  const int carrier = linked(frame.name + ".carrier", g.carrierScale());
  const int spin = linked(frame.name + ".spin", g.spinScale());
  nodes.chain.push_back(makeNode(frame.name + ".carrier", -1, AxisJoint::Revolute,
                                 Eigen::Vector3d::UnitZ(), carrier));
  // The contact lies on the carrier's x axis at the track's radius, outside or inside.
  b.rolling_contacts[frame.name] = {frame.name + ".carrier",
                                    Eigen::Vector3d(g.circle_radius, 0.0, 0.0)};
  Node wheel = makeNode(frame.name, -1, AxisJoint::Revolute, Eigen::Vector3d::UnitZ(), spin);
  wheel.r_placement = Eigen::Vector3d(g.centreDistance(), 0.0, 0.0);
  nodes.chain.push_back(wheel);
}

}  // namespace

void buildRollingJoint(const JointDescription& j, const Frame& frame, const std::string& what,
                       JointNodes& nodes, BuildContext& b) {
  if (j.type == JointType::Rolling) {
    buildRollingAlongALine(j, frame, what, nodes, b);
  } else {
    buildRollingOnACircle(j, frame, what, nodes, b);
  }
}

}  // namespace kinviz
