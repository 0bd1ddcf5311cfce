#include "kinematics/scene/scene_quadrotor.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/quadrotor/quadrotor_law.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

namespace {

[[noreturn]] void fail(const std::string& source, const SourceLocation& at,
                       const std::string& message) {
  failAt(source, at, message);
}

// The scalar keys, the lists (with their lengths) and the nested mappings of a quadrotor; `let`
// is a mapping of the scene's own names.
const std::set<std::string> kScalars = {"frame",  "mass",       "arm",      "drag",
                                        "thrust", "max_thrust", "start.yaw"};
const std::map<std::string, std::size_t> kVectors = {
    {"inertia", 3}, {"start.position", 3}, {"start.velocity", 3}, {"torque", 3}, {"rotors", 4}};
const std::set<std::string> kMaps = {"start"};
constexpr const char* kLetKey = "let";

void flatten(const YamlReader& r, const YAML::Node& node, const std::string& prefix,
             std::map<std::string, SourceText>& out) {
  std::vector<std::string> keys;
  for (const std::string& k : kScalars)
    if (k.rfind(prefix, 0) == 0 && k.find('.', prefix.size()) == std::string::npos)
      keys.push_back(k.substr(prefix.size()));
  std::vector<std::string> nested(kMaps.begin(), kMaps.end());
  for (const auto& [k, n] : kVectors) nested.push_back(k);
  if (prefix.empty()) nested.emplace_back(kLetKey);
  for (const std::string& k : nested)
    if (k.rfind(prefix, 0) == 0 && k.find('.', prefix.size()) == std::string::npos)
      keys.push_back(k.substr(prefix.size()));
  std::sort(keys.begin(), keys.end());
  const std::string where =
      prefix.empty() ? "a quadrotor" : "quadrotor " + prefix.substr(0, prefix.size() - 1);
  if (!node.IsMap()) r.fail(yamlLocation(node), where + " must be a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string path = prefix + key;
    if (prefix.empty() && key == "control")
      r.fail(yamlLocation(kv.first),
             "unknown key 'control' in a quadrotor: the controller is written in the scene as the "
             "inputs 'thrust' and 'torque' (or 'rotors'), expressions of the state "
             "(docs/scene-format.md, \"Quadrotors\")");
    if (!std::count(keys.begin(), keys.end(), key)) {
      std::string list;
      for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
      r.fail(yamlLocation(kv.first), "unknown key '" + key + "' in " + where +
                                         didYouMean(key, keys) + "; expected one of: " + list);
    }
    const YAML::Node v = kv.second;
    if (path == kLetKey) {
      if (!v.IsMap())
        r.fail(yamlLocation(v),
               "quadrotor let must be a mapping of names to expressions {NAME: \"expression\"}");
      for (const auto& def : v) {
        const std::string name = def.first.as<std::string>();
        if (!def.second.IsScalar())
          r.fail(yamlLocation(def.second), "quadrotor let " + name + " must be an expression");
        out["let." + name] = {def.second.Scalar(), yamlLocation(def.second),
                              def.second.Tag() == "!"};
        out["let:" + name] = {name, yamlLocation(def.first), false};
      }
    } else if (kMaps.count(path)) {
      flatten(r, v, path + ".", out);
    } else if (kVectors.count(path)) {
      const std::size_t n = kVectors.at(path);
      const std::string list =
          "quadrotor " + path + " must be a list of " + std::to_string(n) + " values";
      if (!v.IsSequence() || v.size() != n) r.fail(yamlLocation(v), list);
      for (std::size_t i = 0; i < n; ++i) {
        if (!v[i].IsScalar()) r.fail(yamlLocation(v[i]), list);
        out[path + "." + std::to_string(i + 1)] = {v[i].Scalar(), yamlLocation(v[i]),
                                                   v[i].Tag() == "!"};
      }
    } else {
      if (!v.IsScalar())
        r.fail(yamlLocation(v), "quadrotor " + path + " must be a number or an expression");
      out[path] = {v.Scalar(), yamlLocation(v), v.Tag() == "!"};
    }
  }
}

}  // namespace

void readQuadrotors(const YAML::Node& root, SceneDescription& d, const YamlReader& r) {
  const YAML::Node list = root[kQuadrotorsKey];
  if (!list) return;
  if (!list.IsSequence())
    r.fail(yamlLocation(list), "quadrotors must be a list of mappings {frame, mass, ...}");
  for (const YAML::Node& q : list) {
    std::map<std::string, SourceText> keys;
    keys[""] = {"", yamlLocation(q), false};
    flatten(r, q, "", keys);
    if (!keys.count("frame"))
      r.fail(yamlLocation(q), "a quadrotor needs the key 'frame' (a frame with a free joint)");
    d.quadrotors.push_back(keys);
  }
}

namespace {

bool isIdentifier(const std::string& name) {
  if (name.empty() || !(std::isalpha((unsigned char)name[0]) || name[0] == '_')) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum((unsigned char)c) || c == '_'; });
}

// The `let` definitions in the order written, then the inputs, compiled into q.law.
void buildLaw(const SceneDescription& d, const Scene& scene,
              const std::map<std::string, SourceText>& keys, QuadrotorSpec& q,
              const QuadrotorExpression& expression) {
  const Model& m = scene.model;
  std::array<std::string, 6> names;
  for (int k = 0; k < 6; ++k)
    names[std::size_t(k)] = m.coordinates[std::size_t(q.coordinates[std::size_t(k)])].name;
  QuadrotorLaw& law = q.law;

  std::vector<const SourceText*> lets;
  for (auto it = keys.lower_bound("let:"); it != keys.end() && it->first.rfind("let:", 0) == 0;
       ++it)
    lets.push_back(&it->second);
  std::sort(lets.begin(), lets.end(), [](const SourceText* a, const SourceText* b) {
    return std::pair(a->at.line, a->at.column) < std::pair(b->at.line, b->at.column);
  });
  const ParameterLookup lookup = [&scene](std::string_view name) -> std::optional<double> {
    const auto it = scene.parameters.find(name);
    if (it == scene.parameters.end()) return std::nullopt;
    return it->second;
  };
  for (const SourceText* key : lets) {
    const std::string& name = key->text;
    const ExpressionSymbols symbols = quadrotorSymbols(names, law.let);
    const bool function = std::any_of(symbols.functions.begin(), symbols.functions.end(),
                                      [&](const ExpressionFunction& f) { return f.name == name; });
    std::string clash;
    if (!isIdentifier(name))
      clash = "is not a name (letters, digits and '_', not starting with a digit)";
    else if (name == "t" || name == "pi" || name == "e" || name == "deg")
      clash = "is reserved (t is time, pi, e and deg are constants)";
    else if (scene.parameters.count(name))
      clash = "is a scene parameter";
    else if (function)
      clash = "is a function of quadrotor inputs";
    else if (symbols.variable(name))
      clash = "is already a name of quadrotor inputs (the state, the body or an earlier let)";
    if (!clash.empty())
      fail(d.source, key->at,
           "quadrotor let name '" + name + "' " + clash + "; choose another name");
    QuadrotorLaw::Definition def;
    def.name = name;
    def.value = expression(keys.at("let." + name), "quadrotor let " + name, &symbols);
    // Time-only when it also compiles without the state, the functions and the definitions
    // that read the state: then its Jet carries exact time derivatives (dot, ddot).
    def.time_only = !def.value.dependsOnState();
    if (!def.time_only) {
      ExpressionSymbols timeOnly = symbols;
      timeOnly.functions.clear();
      const auto all = symbols.variable;
      const auto only = symbols.timeOnly;
      timeOnly.variable = [all, only](std::string_view n) -> std::optional<int> {
        const std::optional<int> slot = all(n);
        if (slot && only(*slot)) return slot;
        return std::nullopt;
      };
      try {
        Expression::parseWith(def.value.text(), lookup, {}, timeOnly);
        def.time_only = true;
      } catch (const ExpressionError&) {
      }
    }
    law.let.push_back(def);
  }

  const auto has = [&](const std::string& k) { return keys.count(k) > 0; };
  const ExpressionSymbols symbols = quadrotorSymbols(names, law.let);
  const auto input = [&](int i, const std::string& key, const std::string& what) {
    const SourceText& text = keys.at(key);
    law.inputs[std::size_t(i)] = expression(text, what, &symbols);
    law.line[std::size_t(i)] = text.at.line;
    law.column[std::size_t(i)] = text.at.column + (text.quoted ? 1 : 0);
  };
  if (has("rotors.1")) {
    if (has("thrust") || has("torque.1"))
      fail(d.source, keys.at(has("thrust") ? "thrust" : "torque.1").at,
           "a quadrotor's inputs are either 'thrust' and 'torque' or 'rotors', not both");
    law.rotors = true;
    for (int i = 0; i < 4; ++i)
      input(i, "rotors." + std::to_string(i + 1),
            "quadrotor rotors thrust f" + std::to_string(i + 1));
    return;
  }
  if (!has("thrust"))
    fail(d.source, has("torque.1") ? keys.at("torque.1").at : keys.at("").at,
         "a quadrotor needs its inputs: 'thrust' (u1, N) and 'torque' (u2 in B, N m), or "
         "'rotors' (f1 ... f4, N), as expressions of the state (docs/scene-format.md)");
  input(0, "thrust", "quadrotor thrust");
  static const char* const axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (has("torque." + std::to_string(i + 1)))
      input(1 + i, "torque." + std::to_string(i + 1), std::string("quadrotor torque ") + axes[i]);
}

}  // namespace

void buildQuadrotors(const SceneDescription& d, Scene& scene, const QuadrotorNumber& number,
                     const QuadrotorExpression& expression) {
  Model& m = scene.model;
  for (const auto& keys : d.quadrotors) {
    const auto has = [&](const std::string& k) { return keys.count(k) > 0; };
    const auto num = [&](const std::string& k, double fallback) {
      return has(k) ? number(keys.at(k), "quadrotor " + k) : fallback;
    };
    const auto positive = [&](const std::string& k, double fallback) {
      const double v = num(k, fallback);
      if (!(v > 0.0) || !std::isfinite(v)) {
        std::ostringstream os;
        os << "quadrotor " << k << " " << v << " must be positive";
        fail(d.source, keys.at(k).at, os.str());
      }
      return v;
    };
    const auto vec = [&](const std::string& k, const Eigen::Vector3d& fallback) {
      Eigen::Vector3d v = fallback;
      for (int i = 0; i < 3; ++i) {
        const std::string c = k + "." + std::to_string(i + 1);
        if (has(c)) v(i) = number(keys.at(c), "quadrotor " + k);
      }
      return v;
    };
    QuadrotorSpec q;
    const SourceText& frame = keys.at("frame");
    q.frame_name = frame.text;
    q.line = keys.at("").at.line;
    q.column = keys.at("").at.column;
    q.frame = m.frameIndex(frame.text);
    const auto desc =
        std::find_if(d.frames.begin(), d.frames.end(),
                     [&](const FrameDescription& f) { return f.name.text == frame.text; });
    if (q.frame < 0 || desc == d.frames.end() || desc->joint.type != JointType::Free)
      fail(d.source, frame.at,
           "quadrotor frame '" + frame.text + "' must be a frame of the scene with a free joint");
    q.sequence = desc->joint.sequence.name();
    // The free joint's nodes from the frame up: the three rotations, then z, y, x.
    int node = m.frames[std::size_t(q.frame)].node;
    std::array<int, 6> chain{};
    for (int k = 5; k >= 0; --k) {
      chain[std::size_t(k)] = m.nodes[std::size_t(node)].coordinate;
      node = m.nodes[std::size_t(node)].parent;
    }
    for (int k = 0; k < 3; ++k) q.coordinates[std::size_t(k)] = chain[std::size_t(k)];
    for (int k = 0; k < 3; ++k)  // angle k on rotation node k (intrinsic) or 2 - k (extrinsic)
      q.coordinates[std::size_t(3 + k)] =
          chain[std::size_t(3 + (desc->joint.sequence.intrinsic ? k : 2 - k))];
    for (const int c : q.coordinates) m.coordinates[std::size_t(c)].kind = MotionKind::Flown;

    QuadrotorBody& b = q.body;
    b.mass = positive("mass", b.mass);
    const Eigen::Vector3d I = vec("inertia", b.inertia.diagonal());
    if (!(I.minCoeff() > 0.0) || I(0) + I(1) < I(2) || I(1) + I(2) < I(0) || I(0) + I(2) < I(1))
      fail(d.source, has("inertia.1") ? keys.at("inertia.1").at : keys.at("").at,
           "quadrotor inertia must be three positive principal moments satisfying the triangle "
           "inequality");
    b.inertia = I.asDiagonal();
    b.arm = positive("arm", b.arm);
    b.drag = positive("drag", b.drag);
    b.gravity = m.gravity;
    q.initial.position = vec("start.position", Eigen::Vector3d::Zero());
    q.initial.velocity = vec("start.velocity", Eigen::Vector3d::Zero());
    q.initial.attitude = Eigen::AngleAxisd(num("start.yaw", 0.0), Eigen::Vector3d::UnitZ());

    if (has("max_thrust")) b.max_thrust = positive("max_thrust", 0.0);
    buildLaw(d, scene, keys, q, expression);
    // A planar scene's default gravity is along -y (the plane's "down"): the flight would fall
    // sideways. Checked last, so the quadrotor's own errors come first.
    if (scene.show.planar)
      fail(d.source, keys.at("").at,
           "a quadrotor needs a spatial scene (show: {planar: false}); in a planar scene gravity "
           "points along -y");
    m.quadrotors.push_back(q);
  }
}

}  // namespace kinviz
