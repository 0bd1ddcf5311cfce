#include "kinematics/scene/urdf/urdf_xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <iterator>
#include <set>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/multibody/scene_error.hpp"

namespace kinviz {

namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& message) {
  throw SceneError(source, std::max(line, 1), 1, message);
}

std::string attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? std::string(v) : std::string();
}

int childLine(const tinyxml2::XMLElement* e, const char* name) {
  const tinyxml2::XMLElement* c = e->FirstChildElement(name);
  return c ? c->GetLineNum() : 0;
}

// What kinviz does not read, by element name, and why (the note's words).
struct Ignored {
  const char* element;
  const char* what;
};
constexpr Ignored kIgnored[] = {
    {"collision", "collision geometry is not drawn and not used (kinviz draws <visual>)"},
    {"transmission", "transmissions (actuators, gear ratios) are ignored"},
    {"gazebo", "gazebo extensions are ignored"},
    {"safety_controller", "safety controllers are ignored (the <limit> is read)"},
    {"dynamics", "joint damping and friction are ignored (give a joint damping in a kinviz scene)"},
    {"calibration", "joint calibration is ignored"},
    {"texture", "textures are ignored (the material's colour is drawn)"},
    {"sensor", "sensors are ignored"},
};

// Adds one note per kind of ignored element, at its first use; `counts` how many there are.
void collectIgnored(const tinyxml2::XMLElement* e,
                    std::map<std::string, std::pair<int, int>>& seen) {
  for (; e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    for (const Ignored& i : kIgnored) {
      if (name != i.element) continue;
      auto [it, fresh] = seen.try_emplace(name, e->GetLineNum(), 0);
      ++it->second.second;
      (void)fresh;
    }
    collectIgnored(e->FirstChildElement(), seen);
  }
}

}  // namespace

const UrdfXmlLink& UrdfXml::link(const std::string& name) const {
  return links.at(link_index.at(name));
}

const UrdfXmlJoint& UrdfXml::joint(const std::string& name) const {
  return joints.at(joint_index.at(name));
}

UrdfXml readUrdfXml(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(source, doc.ErrorLineNum(),
         std::string("not well-formed XML (") + doc.ErrorName() +
             "), expected a URDF file: <robot name=...> with <link> and <joint> elements");
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) {
    const tinyxml2::XMLElement* first = doc.FirstChildElement();
    fail(source, first ? first->GetLineNum() : 1,
         std::string("the root element is <") + (first ? first->Name() : "") +
             ">, expected <robot name=...> (a URDF file)");
  }
  UrdfXml x;
  x.robot_name = attribute(robot, "name");
  for (const auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    UrdfXmlLink link;
    link.name = attribute(l, "name");
    link.line = l->GetLineNum();
    if (link.name.empty())
      fail(source, link.line, "a <link> without a name, expected name=\"...\"");
    if (link.name == "I")
      fail(source, link.line,
           "link 'I' has the name of kinviz's inertial frame; rename the link (e.g. 'base')");
    link.inertial_line = childLine(l, "inertial");
    for (const auto* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      link.visual_lines.push_back(v->GetLineNum());
    if (!x.link_index.emplace(link.name, x.links.size()).second)
      fail(source, link.line,
           "a second link named '" + link.name + "' (the first is at line " +
               std::to_string(x.link(link.name).line) + "), expected unique link names");
    x.links.push_back(link);
  }
  if (x.links.empty())
    fail(source, robot->GetLineNum(), "the robot has no <link>, expected at least one");
  std::vector<std::string> link_names;
  for (const auto& l : x.links) link_names.push_back(l.name);
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    UrdfXmlJoint joint;
    joint.name = attribute(j, "name");
    joint.type = attribute(j, "type");
    joint.line = j->GetLineNum();
    if (joint.name.empty())
      fail(source, joint.line, "a <joint> without a name, expected name=\"...\"");
    const auto known = std::find_if(std::begin(kUrdfJointTypes), std::end(kUrdfJointTypes),
                                    [&](const char* t) { return joint.type == t; });
    if (known == std::end(kUrdfJointTypes))
      fail(source, joint.line,
           "joint '" + joint.name + "' has the unknown type '" + joint.type + "'" +
               didYouMean(joint.type, {std::begin(kUrdfJointTypes), std::end(kUrdfJointTypes)}) +
               "; expected revolute, continuous, prismatic, fixed, floating or planar");
    const auto* parent = j->FirstChildElement("parent");
    const auto* child = j->FirstChildElement("child");
    joint.parent = parent ? attribute(parent, "link") : "";
    joint.child = child ? attribute(child, "link") : "";
    for (const auto& [end, element] : {std::pair{&joint.parent, parent}, {&joint.child, child}}) {
      const char* which = end == &joint.parent ? "parent" : "child";
      const int line = element ? element->GetLineNum() : joint.line;
      if (end->empty())
        fail(source, line,
             "joint '" + joint.name + "' has no " + which + " link, expected <" + which +
                 " link=\"...\"/>");
      if (!x.link_index.count(*end))
        fail(source, line,
             "joint '" + joint.name + "' has the " + which + " link '" + *end +
                 "', which is not a link of the robot" + didYouMean(*end, link_names));
    }
    joint.origin_line = childLine(j, "origin");
    joint.axis_line = childLine(j, "axis");
    joint.limit_line = childLine(j, "limit");
    joint.mimic_line = childLine(j, "mimic");
    if (x.joint_index.count(joint.name))
      fail(source, joint.line,
           "a second joint named '" + joint.name + "' (the first is at line " +
               std::to_string(x.joint(joint.name).line) + "), expected unique joint names");
    x.joint_index.emplace(joint.name, x.joints.size());
    x.joints.push_back(joint);
  }
  // One tree: each link the child of at most one joint, one root, every link reached from it.
  std::map<std::string, const UrdfXmlJoint*> parent_joint;
  for (const auto& j : x.joints) {
    if (j.parent == j.child)
      fail(source, j.line,
           "joint '" + j.name + "' joins link '" + j.child +
               "' to itself, expected a joint between two links");
    const auto [it, fresh] = parent_joint.emplace(j.child, &j);
    if (!fresh)
      fail(source, j.line,
           "link '" + j.child + "' is the child of joint '" + j.name + "' and of joint '" +
               it->second->name + "' (line " + std::to_string(it->second->line) +
               "); a URDF robot is a tree, each link the child of at most one joint (close a "
               "loop in a kinviz scene's loops:)");
  }
  std::vector<const UrdfXmlLink*> roots;
  for (const auto& l : x.links)
    if (!parent_joint.count(l.name)) roots.push_back(&l);
  if (roots.size() > 1)
    fail(source, roots[1]->line,
         "link '" + roots[1]->name + "' is a second root (no joint has it as its child; '" +
             roots[0]->name + "' at line " + std::to_string(roots[0]->line) +
             " is the first); a URDF robot is one tree: join them with a joint");
  // A link not reached from the root lies on a cycle or below one.
  std::set<std::string> reached;
  if (!roots.empty()) {
    std::vector<std::string> todo{roots[0]->name};
    while (!todo.empty()) {
      const std::string l = todo.back();
      todo.pop_back();
      reached.insert(l);
      for (const auto& j : x.joints)
        if (j.parent == l && !reached.count(j.child)) todo.push_back(j.child);
    }
  }
  for (const auto& l : x.links) {
    if (reached.count(l.name)) continue;
    // Walk up the parents until a link repeats: that walk's end is the cycle.
    std::vector<std::string> walk{l.name};
    std::set<std::string> on_walk{l.name};
    for (;;) {
      const std::string up = parent_joint.at(walk.back())->parent;
      if (on_walk.count(up)) {
        const auto start = std::find(walk.begin(), walk.end(), up);
        std::string cycle;
        for (auto w = start; w != walk.end(); ++w) cycle += "'" + *w + "' <- ";
        cycle += "'" + up + "'";
        fail(source, parent_joint.at(up)->line,
             "the joints form a cycle of links " + cycle + " (joint '" + parent_joint.at(up)->name +
                 "' closes it); a URDF robot is a tree (close a loop in a kinviz scene's loops:)");
      }
      walk.push_back(up);
      on_walk.insert(up);
    }
  }
  x.root = roots[0]->name;
  std::map<std::string, std::pair<int, int>> seen;
  collectIgnored(robot->FirstChildElement(), seen);
  for (const Ignored& i : kIgnored) {
    const auto it = seen.find(i.element);
    if (it == seen.end()) continue;
    const int n = it->second.second;
    x.notes.push_back(source + ":" + std::to_string(it->second.first) + ": note: <" + i.element +
                      "> " + (n > 1 ? "(" + std::to_string(n) + " in the file) " : "") + i.what);
  }
  return x;
}

}  // namespace kinviz
