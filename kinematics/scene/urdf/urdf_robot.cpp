#include "kinematics/scene/urdf/urdf_robot.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "kinematics/multibody/scene_error.hpp"
#include "kinematics/scene/mesh/mesh_cache.hpp"
#include "kinematics/scene/urdf/urdf_package_path.hpp"
#include "kinematics/scene/urdf/urdf_xml.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"

namespace kinviz {

namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& message) {
  throw SceneError(source, std::max(line, 1), 1, message);
}

// A number as text the builder reads back to the same double.
SourceText number(double x, int line) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return {buf, {line, 1}, false};
}

SourceVector vector(double x, double y, double z, int line) {
  return {{number(x, line), number(y, line), number(z, line)}, {line, 1}};
}

SourceVector vector(const urdf::Vector3& v, int line) {
  return vector(v.x, v.y, v.z, line);
}

// rotation: {euler: zyx, angles: [yaw, pitch, roll]}, URDF's rpy.
RotationDescription rotation(const urdf::Rotation& q, int line) {
  double roll = 0, pitch = 0, yaw = 0;
  q.getRPY(roll, pitch, yaw);
  RotationDescription r;
  r.axis_angle = false;
  r.sequence = kTaitBryanZyx;
  r.angles = vector(yaw, pitch, roll, line);
  r.at = {line, 1};
  return r;
}

bool isIdentity(const urdf::Rotation& q) {
  return q.x == 0.0 && q.y == 0.0 && q.z == 0.0;
}

Eigen::Matrix3d matrix(const urdf::Rotation& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
}

// A label that shows the link's name as written (upright text).
std::string upright(const std::string& name) {
  if (name.find('"') != std::string::npos || name.find('\\') != std::string::npos) return name;
  return "\"" + name + "\"";
}

// urdfdom's messages (console_bridge), kept for the error when it refuses the file.
class Messages : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && last_error.empty()) last_error = text;
  }
  std::string last_error;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text, const std::string& source) {
  static std::mutex mutex;  // console_bridge's handler is process-wide
  const std::lock_guard<std::mutex> lock(mutex);
  Messages messages;
  console_bridge::useOutputHandler(&messages);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    messages.last_error = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    fail(source, 1,
         "urdfdom cannot read the robot: " +
             (messages.last_error.empty() ? std::string("no reason given") : messages.last_error) +
             "; expected a valid URDF file");
  return model;
}

void addInertia(const urdf::Link& link, const UrdfXmlLink& at, const std::string& source,
                FrameDescription& f) {
  const urdf::Inertial& in = *link.inertial;
  const int line = at.inertial_line;
  if (!std::isfinite(in.mass) || in.mass < 0.0)
    fail(source, line,
         "link '" + link.name + "' has the mass " + numberWord(in.mass) +
             ", expected a mass >= 0 (kg)");
  Eigen::Matrix3d I_C;
  I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I_C.allFinite())
    fail(source, line, "link '" + link.name + "' has an inertia that is not finite");
  if (const auto problem = inertiaProblem(in.mass, I_C))
    fail(source, line,
         "link '" + link.name + "' has a non-physical inertia: " + *problem +
             " (ixx, iyy, izz must be the moments of a body, each at most the sum of the other "
             "two)");
  // The tensor in the link's axes: R I_C R^T, R the inertial origin's rotation.
  const Eigen::Matrix3d R = matrix(in.origin.rotation);
  Eigen::Matrix3d I_L = R * I_C * R.transpose();
  I_L = 0.5 * (I_L + I_L.transpose()).eval();
  InertiaDescription d;
  d.at = {line, 1};
  d.tensor_at = {line, 1};
  d.mass = number(in.mass, line);
  d.com = vector(in.origin.position, line);
  for (const double v : {I_L(0, 0), I_L(1, 1), I_L(2, 2), I_L(0, 1), I_L(0, 2), I_L(1, 2)})
    d.tensor.push_back(number(v, line));
  f.inertia = d;
}

void addVisuals(const urdf::Link& link, const UrdfXmlLink& at, const std::string& path,
                const std::string& source, const std::vector<std::string>& search_paths,
                UrdfRobot& robot) {
  for (std::size_t k = 0; k < link.visual_array.size(); ++k) {
    const urdf::Visual& v = *link.visual_array[k];
    const int line = k < at.visual_lines.size() ? at.visual_lines[k] : at.line;
    if (!v.geometry) continue;
    std::optional<Rgba> color;
    if (v.material) {
      const urdf::Color& c = v.material->color;
      color = Rgba{c.r, c.g, c.b, c.a};
    }
    if (v.geometry->type == urdf::Geometry::MESH) {
      const auto& mesh = static_cast<const urdf::Mesh&>(*v.geometry);
      const ResolvedMeshPath found = resolveMeshPath(mesh.filename, path, search_paths);
      if (!found.path) {
        std::string tried;
        for (const std::string& t : found.tried) tried += (tried.empty() ? "" : ", ") + t;
        fail(source, line,
             "the mesh '" + mesh.filename + "' of link '" + link.name +
                 "' is not found; looked in: " + tried);
      }
      // Loaded here, so that a file that is not a mesh is an error at this <visual>; the body
      // builder finds it loaded (mesh_cache.hpp).
      const std::string file = std::filesystem::absolute(*found.path).lexically_normal().string();
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (!scale.allFinite() || scale.cwiseAbs().minCoeff() == 0.0)
        fail(source, line,
             "the mesh '" + mesh.filename + "' of link '" + link.name +
                 "' has a zero or non-finite scale, expected non-zero factors");
      try {
        loadMesh(file, scale);
      } catch (const MeshError& e) {
        fail(source, line,
             "the mesh '" + mesh.filename + "' of link '" + link.name + "' (" + *found.path +
                 "): " + e.message());
      }
      BodyDescription b;
      b.at = {line, 1};
      if (!v.name.empty()) b.name = SourceText{v.name, {line, 1}, false};
      b.frame = {link.name, {line, 1}, false};
      b.shape = BodyShape::Mesh;
      b.file = SourceText{file, {line, 1}, false};
      b.scale_xyz = vector(mesh.scale, line);
      b.position = vector(v.origin.position, line);
      if (!isIdentity(v.origin.rotation)) b.rotation = rotation(v.origin.rotation, line);
      if (color) {
        ColorDescription c;
        c.fixed = *color;
        c.at = {line, 1};
        b.color = c;
      }
      robot.bodies.push_back(b);
      continue;
    }
    BodyDescription b;
    b.at = {line, 1};
    if (!v.name.empty()) b.name = SourceText{v.name, {line, 1}, false};
    b.frame = {link.name, {line, 1}, false};
    b.position = vector(v.origin.position, line);
    if (!isIdentity(v.origin.rotation)) b.rotation = rotation(v.origin.rotation, line);
    if (color) {
      ColorDescription c;
      c.fixed = *color;
      c.at = {line, 1};
      b.color = c;
    }
    switch (v.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*v.geometry);
        b.shape = BodyShape::Box;
        b.size = vector(box.dim, line);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(*v.geometry);
        b.shape = BodyShape::Cylinder;
        b.radius = number(cyl.radius, line);
        b.length = number(cyl.length, line);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*v.geometry);
        b.shape = BodyShape::Sphere;
        b.radius = number(s.radius, line);
        break;
      }
      default:
        continue;
    }
    robot.bodies.push_back(b);
  }
}

Eigen::Vector3d axisOf(const urdf::Joint& j) {
  return {j.axis.x, j.axis.y, j.axis.z};
}

// The joint of a link's frame, and its coordinates' names.
void addJoint(const urdf::Joint& j, const UrdfXmlJoint& at, const std::string& source,
              FrameDescription& f, UrdfRobot& robot) {
  JointDescription& d = f.joint;
  d.at = {at.line, 1};
  const int axis_line = at.axis_line ? at.axis_line : at.line;
  const auto axis = [&] {
    const Eigen::Vector3d a = axisOf(j);
    if (!a.allFinite() || a.norm() < 1e-12)
      fail(source, axis_line,
           "joint '" + j.name + "' has the axis (0 0 0), expected a non-zero direction");
    AxisDescription ad;
    ad.vector = vector(j.axis, axis_line);
    ad.at = {axis_line, 1};
    return ad;
  };
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
    case urdf::Joint::PRISMATIC:
      d.type = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
      d.axis = axis();
      d.coordinate = SourceText{j.name, {at.line, 1}, false};
      robot.joints.push_back(j.name);
      if (j.type != urdf::Joint::CONTINUOUS && j.limits) {
        if (!(j.limits->lower <= j.limits->upper))
          fail(source, at.limit_line,
               "joint '" + j.name + "' has the limits lower " + numberWord(j.limits->lower) +
                   " > upper " + numberWord(j.limits->upper) + ", expected lower <= upper");
        robot.limits.push_back({j.name, j.limits->lower, j.limits->upper, at.limit_line});
      }
      break;
    case urdf::Joint::FIXED:
      d.type = JointType::Fixed;
      break;
    case urdf::Joint::FLOATING: {
      d.type = JointType::Free;
      d.sequence = kTaitBryanZyx;
      std::vector<SourceText> names;
      for (const char* c : {".x", ".y", ".z", ".yaw", ".pitch", ".roll"})
        names.push_back({j.name + c, {at.line, 1}, false});
      d.coordinates = names;
      d.motions.assign(6, MotionDescription{});
      robot.joints.push_back(j.name);
      break;
    }
    case urdf::Joint::PLANAR: {
      const Eigen::Vector3d a = axisOf(j);
      if ((a.normalized() - Eigen::Vector3d::UnitZ()).norm() > 1e-12)
        fail(source, axis_line,
             "planar joint '" + j.name +
                 "' moves in the plane normal to its axis, which kinviz reads when it is z "
                 "(0 0 1); turn the joint's <origin> so that the plane is its xy plane");
      d.type = JointType::Planar;
      std::vector<SourceText> names;
      for (const char* c : {".x", ".y", ".theta"})
        names.push_back({j.name + c, {at.line, 1}, false});
      d.coordinates = names;
      d.motions.assign(3, MotionDescription{});
      robot.joints.push_back(j.name);
      break;
    }
    default:
      fail(source, at.line, "joint '" + j.name + "' has an unknown type");
  }
}

}  // namespace

UrdfRobot readUrdf(const std::string& path, const std::string& source, const UrdfOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(source, 1, "cannot read the URDF file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.size() > kMaxUrdfFileBytes)
    fail(source, 1,
         "the URDF file has " + std::to_string(text.size()) + " bytes, more than the limit of " +
             std::to_string(kMaxUrdfFileBytes) + " (see docs/limits.md)");
  const UrdfXml xml = readUrdfXml(text, source);
  const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(text, source);
  UrdfRobot robot;
  robot.source = source;
  robot.name = model->getName();
  robot.root = xml.root;
  robot.notes = xml.notes;
  const std::vector<std::string> search_paths = packageSearchPaths(options.package_paths);
  // Links parents first: breadth first from the root, children in file order of their joints.
  std::vector<std::string> order{xml.root};
  for (std::size_t k = 0; k < order.size(); ++k)
    for (const UrdfXmlJoint& j : xml.joints)
      if (j.parent == order[k]) order.push_back(j.child);
  std::map<std::string, const UrdfXmlJoint*> parent_joint;
  for (const UrdfXmlJoint& j : xml.joints) parent_joint[j.child] = &j;
  for (const std::string& name : order) {
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    const UrdfXmlLink& at = xml.link(name);
    FrameDescription f;
    f.at = {at.line, 1};
    f.name = {name, {at.line, 1}, false};
    f.label = SourceText{upright(name), {at.line, 1}, false};
    f.joint.at = {at.line, 1};
    if (const auto pj = parent_joint.find(name); pj != parent_joint.end()) {
      const UrdfXmlJoint& jx = *pj->second;
      const urdf::JointConstSharedPtr j = model->getJoint(jx.name);
      const int line = jx.origin_line ? jx.origin_line : jx.line;
      f.parent = SourceText{jx.parent, {jx.line, 1}, false};
      f.position = vector(j->parent_to_joint_origin_transform.position, line);
      if (!isIdentity(j->parent_to_joint_origin_transform.rotation))
        f.rotation = rotation(j->parent_to_joint_origin_transform.rotation, line);
      addJoint(*j, jx, source, f, robot);
    }
    if (link->inertial) addInertia(*link, at, source, f);
    addVisuals(*link, at, path, source, search_paths, robot);
    robot.frames.push_back(f);
  }
  // Mimic joints follow the joint they name, through chains of mimics: q = k q_j + c.
  std::map<std::string, FrameDescription*> by_joint;
  for (FrameDescription& f : robot.frames)
    if (f.joint.coordinate) by_joint[f.joint.coordinate->text] = &f;
  for (FrameDescription& f : robot.frames) {
    if (!f.joint.coordinate) continue;
    const std::string& name = f.joint.coordinate->text;
    const UrdfXmlJoint& jx = xml.joint(name);
    double k = 1.0, c = 0.0;
    std::string target = name;
    std::vector<std::string> chain{name};
    for (;;) {
      const urdf::JointConstSharedPtr j = model->getJoint(target);
      if (!j->mimic) break;
      const std::string next = j->mimic->joint_name;
      const int line = xml.joint(target).mimic_line;
      if (!by_joint.count(next))
        fail(source, line,
             "joint '" + target + "' mimics '" + next +
                 "', which is not a revolute, continuous or prismatic joint of the robot");
      if (std::find(chain.begin(), chain.end(), next) != chain.end())
        fail(source, line, "joint '" + target + "' mimics '" + next + "', which mimics it back");
      c = k * j->mimic->offset + c;
      k = k * j->mimic->multiplier;
      target = next;
      chain.push_back(next);
    }
    if (target == name) continue;
    const int line = jx.mimic_line;
    MotionDescription& m = f.joint.motion;
    m.kind = MotionDescription::Kind::Follow;
    m.given = true;
    m.at = {line, 1};
    m.follow = {target, {line, 1}, false};
    m.scale = number(k, line);
    m.offset = number(c, line);
  }
  return robot;
}

}  // namespace kinviz
