#include "kinematics/scene/scene_dynamics.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/loop_closure.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "kinematics/scene/shape_inertia.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"
#include "kinematics/spatial/spatial_inertia.hpp"

namespace kinviz {

// ---------------------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------------------

namespace {

// Exactly three numbers [x, y, z] (a gravity or a centre of mass has no 2-d form).
SourceVector vec3(const YamlReader& r, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3)
    r.fail(node, what + " must be a list of 3 numbers [x, y, z]");
  SourceVector v;
  v.at = yamlLocation(node);
  for (std::size_t i = 0; i < 3; ++i)
    v.components.push_back(r.scalar(node[i], what + " component " + std::to_string(i + 1)));
  return v;
}

}  // namespace

void readFrameInertia(const YAML::Node& frame, FrameDescription& d, const YamlReader& r) {
  const YAML::Node node = frame[kFrameDynamicsKey];
  if (!node) return;
  const std::string what = "inertia of frame '" + d.name.text + "'";
  if (!node.IsMap()) r.fail(node, what + " must be a mapping {mass, com, tensor}");
  const std::vector<std::string> keys = {"mass", "com", "tensor"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      r.fail(kv.first, "unknown key '" + key + "' in " + what + didYouMean(key, keys) +
                           "; expected one of: mass, com, tensor");
  }
  InertiaDescription in;
  in.at = yamlLocation(node);
  if (!node["mass"]) r.fail(node, what + " needs the key 'mass'");
  in.mass = r.scalar(node["mass"], what + " mass");
  if (node["com"]) in.com = vec3(r, node["com"], what + " centre of mass");
  if (const YAML::Node t = node["tensor"]) {
    in.tensor_at = yamlLocation(t);
    const std::string tw = what + " tensor";
    const bool rows = t.IsSequence() && t.size() == 3 && t[0].IsSequence();
    if (rows) {
      for (std::size_t row = 0; row < 3; ++row) {
        if (!t[row].IsSequence() || t[row].size() != 3)
          r.fail(t[row], tw + " row " + std::to_string(row + 1) + " must be 3 numbers");
        for (std::size_t c = 0; c < 3; ++c) in.tensor.push_back(r.scalar(t[row][c], tw + " entry"));
      }
    } else if (t.IsSequence() && (t.size() == 3 || t.size() == 6)) {
      for (std::size_t i = 0; i < t.size(); ++i) in.tensor.push_back(r.scalar(t[i], tw));
    } else {
      r.fail(t, tw + " must be [Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or three rows of 3");
    }
  }
  d.inertia = in;
}

void readBodyMass(const YAML::Node& body, BodyDescription& d, const YamlReader& r) {
  if (body["mass"] && body["density"])
    r.fail(body["density"], "a body has a mass or a density, not both");
  if (body["mass"]) d.mass = r.scalar(body["mass"], "body mass");
  if (body["density"]) d.density = r.scalar(body["density"], "body density");
}

void readJointDamping(const YAML::Node& joint, JointDescription& d, const YamlReader& r) {
  if (const YAML::Node n = joint[kJointDynamicsKey]) d.damping = r.scalar(n, "joint damping");
}

void readGravity(const YAML::Node& root, SceneDescription& d, const YamlReader& r) {
  if (const YAML::Node n = root[kSceneDynamicsKey]) d.gravity = vec3(r, n, "gravity");
}

void readSimulatedMotion(const YAML::Node& motion, MotionDescription& m, const YamlReader& r) {
  m.kind = MotionDescription::Kind::Simulate;
  m.expression = r.scalar(motion["simulate"], "simulated motion initial value");
  if (motion["rate"]) m.rate = r.scalar(motion["rate"], "simulated motion rate");
  if (motion["force"]) m.force = r.scalar(motion["force"], "simulated motion force");
}

namespace {

// A list of names (each a plain scalar) or 'all'.
NameList names(const YamlReader& r, const YAML::Node& node, const std::string& what,
               const char* kind) {
  NameList out;
  if (node.IsScalar() && node.Scalar() == "all") {
    out.all = true;
    return out;
  }
  if (!node.IsSequence())
    r.fail(node, what + " must be a list of " + std::string(kind) + " names (or 'all')");
  for (const auto& n : node) {
    if (!n.IsScalar()) r.fail(n, what + " entries must be " + std::string(kind) + " names");
    out.names.push_back({n.Scalar(), yamlLocation(n), false});
  }
  return out;
}

}  // namespace

void readShowDynamics(const YAML::Node& show, ShowDynamicsDescription& s, const YamlReader& r) {
  if (const YAML::Node n = show["torques"]) s.torques = names(r, n, "show torques", "coordinate");
  if (const YAML::Node n = show["gravity_forces"])
    s.gravity_forces = names(r, n, "show gravity_forces", "frame");
  if (const YAML::Node n = show["centre_of_mass"]) {
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v == "true" || v == "yes" || v == "on")
      s.centre_of_mass = true;
    else if (v == "false" || v == "no" || v == "off")
      s.centre_of_mass = false;
    else
      r.fail(n, "show centre_of_mass must be true or false (got '" + v + "')");
  }
  if (const YAML::Node n = show["constraint_reactions"]) {
    s.constraint_reactions_at = yamlLocation(n);
    const std::string v = n.IsScalar() ? n.Scalar() : "";
    if (v == "true" || v == "yes" || v == "on")
      s.constraint_reactions = NameList{true, {}};
    else if (v == "false" || v == "no" || v == "off")
      s.constraint_reactions = NameList{};
    else if (n.IsSequence())
      s.constraint_reactions = names(r, n, "show constraint_reactions", "frame");
    else
      r.fail(n,
             "show constraint_reactions must be true, false or a list of the frames the loops "
             "close on (got '" +
                 v + "')");
  }
  if (const YAML::Node n = show["torque_scale"]) s.torque_scale = r.scalar(n, "show torque_scale");
  if (const YAML::Node n = show["force_scale"]) s.force_scale = r.scalar(n, "show force_scale");
}

void readSimulation(const YAML::Node& root, SceneDescription& d, const YamlReader& r) {
  const YAML::Node n = root[kSimulationKey];
  if (!n) return;
  if (!n.IsMap()) r.fail(n, "simulation must be a mapping {integrator, step}");
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (key != "integrator" && key != "step")
      r.fail(kv.first, "unknown key '" + key + "' in simulation" +
                           didYouMean(key, {"integrator", "step"}) +
                           "; expected one of: integrator, step");
  }
  if (n["integrator"]) d.integrator = r.scalar(n["integrator"], "simulation integrator");
  if (n["step"]) d.simulation_step = r.scalar(n["step"], "simulation step");
}

// ---------------------------------------------------------------------------------------------
// Building
// ---------------------------------------------------------------------------------------------

namespace {

[[noreturn]] void fail(const SceneDescription& d, const SourceLocation& at,
                       const std::string& message) {
  throw SceneError(d.source, at.line, at.column, message);
}

double nonNegative(const SceneDescription& d, const NumberCompiler& number, const SourceText& text,
                   const std::string& what, const char* unit) {
  const double v = number(text, what);
  if (v < 0.0) {
    std::ostringstream os;
    os << what << " " << v << " is negative; expected a value >= 0 " << unit;
    fail(d, text.at, os.str());
  }
  return v;
}

// The rotational inertia about the centre of mass as written: principal moments, the six
// entries Ixx Iyy Izz Ixy Ixz Iyz, or nine entries row by row.
Eigen::Matrix3d tensor(const InertiaDescription& in, const NumberCompiler& number,
                       const std::string& what) {
  std::vector<double> v;
  for (const SourceText& t : in.tensor) v.push_back(number(t, what + " tensor"));
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (v.size() == 3) {
    I.diagonal() << v[0], v[1], v[2];
  } else if (v.size() == 6) {
    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  } else if (v.size() == 9) {
    I << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  }
  return I;
}

void addInertia(Model& m, int frame, const SpatialInertia& I) {
  const int node = m.frames[frame].node;
  if (node >= 0) m.nodes[node].inertia += I;  // mass on the inertial frame never moves
}

// Simulated coordinates need mass, no loops, no linked coordinates, and forward dynamics that
// work at the start.
void checkSimulation(const SceneDescription& d, Scene& scene,
                     const std::vector<SourceLocation>& coordinate_at) {
  const Model& m = scene.model;
  int first = -1;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i)
    if (m.coordinates[i].kind == MotionKind::Simulated && first < 0) first = int(i);
  if (first < 0) return;
  const std::string what = "coordinate '" + m.coordinates[first].name + "' is simulated, but ";
  if (!m.hasInertia())
    fail(d, coordinate_at[first],
         what + "nothing in the scene has mass (give frames an inertia or bodies a mass)");
  for (const Coordinate& c : m.coordinates)
    if (c.kind == MotionKind::Linked)
      fail(d, coordinate_at[first],
           what + "'" + c.name + "' is linked; simulated scenes have only scripted, " +
               "simulated and (with loops) solved coordinates");
  try {
    // The builder names the source and the coordinates' places only at its end: evaluate a copy
    // that has them, so errors found while evaluating point at the scene file.
    Model named = m;
    named.source = d.source;
    for (std::size_t i = 0; i < named.coordinates.size() && i < coordinate_at.size(); ++i)
      named.coordinates[i].where = coordinate_at[i];
    Data data(named);
    evaluate(named, data, named.start_time);
  } catch (const std::domain_error& e) {
    fail(d, coordinate_at[first], e.what());
  } catch (const EvaluationError& e) {
    // Thrown before the model knows its file and where its motions are (a mass of 1e308 gives
    // an infinite acceleration): the message goes to the simulated coordinate's motion.
    // The simulation's own message may already say what was expected: said once.
    const std::string expected =
        "; expected masses, inertias and forces that give finite accelerations";
    const std::string& m = e.message();
    fail(d, coordinate_at[first], m.find(expected) == std::string::npos ? m + expected : m);
  } catch (const LoopError& e) {
    fail(d, d.loops_at, e.what());
  }
}

// The show keys of the dynamics layer: names resolved to indices, scales positive.
void buildShowDynamics(const SceneDescription& d, Scene& scene, const NumberCompiler& number) {
  const ShowDynamicsDescription& s = d.show.dynamics;
  DynamicsDisplay& out = scene.show.dynamics;
  const Model& m = scene.model;
  if (s.torques) {
    std::vector<std::string> known;
    for (const Coordinate& c : m.coordinates) known.push_back(c.name);
    if (s.torques->all)
      for (std::size_t i = 0; i < m.coordinates.size(); ++i) out.torques.push_back(int(i));
    for (const SourceText& n : s.torques->names) {
      const int c = m.coordinateIndex(n.text);
      if (c < 0)
        fail(d, n.at,
             "show torques '" + n.text + "' is not a coordinate" + didYouMean(n.text, known));
      out.torques.push_back(c);
    }
  }
  if (s.gravity_forces) {
    std::vector<std::string> known;
    for (const Frame& f : m.frames) known.push_back(f.name);
    if (s.gravity_forces->all)
      for (std::size_t i = 1; i < m.frames.size(); ++i)
        if (m.frames[i].node >= 0 && m.nodes[m.frames[i].node].inertia.mass() > 0.0)
          out.gravity_forces.push_back(int(i));
    for (const SourceText& n : s.gravity_forces->names) {
      const int f = m.frameIndex(n.text);
      if (f < 0)
        fail(d, n.at,
             "show gravity_forces '" + n.text + "' is not a frame" + didYouMean(n.text, known));
      out.gravity_forces.push_back(f);
    }
  }
  if (s.centre_of_mass) out.centre_of_mass = *s.centre_of_mass;
  if (s.constraint_reactions &&
      (s.constraint_reactions->all || !s.constraint_reactions->names.empty())) {
    if (m.loops.empty())
      fail(d, s.constraint_reactions_at,
           "show constraint_reactions needs loops (their closing joints carry the reactions); "
           "expected a scene with a loops: list");
    std::vector<std::string> ends;
    for (const LoopConstraint& l : m.loops)
      for (const int f : {l.frame_a, l.frame_b})
        if (std::find(ends.begin(), ends.end(), m.frames[std::size_t(f)].name) == ends.end())
          ends.push_back(m.frames[std::size_t(f)].name);
    out.constraint_reactions = true;
    for (const SourceText& n : s.constraint_reactions->names) {
      if (std::find(ends.begin(), ends.end(), n.text) == ends.end()) {
        std::string list;
        for (const std::string& e : ends) list += (list.empty() ? "" : ", ") + e;
        fail(d, n.at,
             "show constraint_reactions '" + n.text + "' is not a frame a loop closes on" +
                 didYouMean(n.text, ends) + "; expected one of: " + list);
      }
      out.reaction_frames.push_back(m.frameIndex(n.text));
    }
  }
  const auto positive = [&](const SourceText& text, const std::string& what) {
    const double v = number(text, what);
    if (!(v > 0.0)) fail(d, text.at, what + " must be greater than 0");
    return v;
  };
  if (s.torque_scale) out.torque_scale = positive(*s.torque_scale, "show torque_scale");
  if (s.force_scale) out.force_scale = positive(*s.force_scale, "show force_scale");
  // The evaluation at t computes what the pictures show of the dynamics (dynamics_state.hpp).
  scene.model.evaluate_dynamics = !out.torques.empty() || out.constraint_reactions;
}

}  // namespace

void buildSceneDynamics(const SceneDescription& d, Scene& scene, const NumberCompiler& number,
                        const std::vector<SourceLocation>& coordinate_at) {
  Model& m = scene.model;
  m.gravity = scene.show.planar ? Eigen::Vector3d(0, -kStandardGravity, 0)
                                : Eigen::Vector3d(0, 0, -kStandardGravity);
  if (d.gravity) {
    for (int i = 0; i < 3; ++i)
      m.gravity(i) = number(d.gravity->components[i], "gravity component " + std::to_string(i + 1));
  }

  for (const FrameDescription& f : d.frames) {
    const int frame = m.frameIndex(f.name.text);
    if (frame < 0) continue;
    const std::string what = "frame '" + f.name.text + "'";
    if (f.joint.damping) {
      const int node = m.frames[frame].node;
      const int c = node >= 0 ? m.nodes[node].coordinate : -1;
      const double damping = nonNegative(d, number, *f.joint.damping, "joint damping of " + what,
                                         "(N m s/rad or N s/m)");
      if (c >= 0) m.coordinates[c].damping = damping;
    }
    if (!f.inertia) continue;
    const InertiaDescription& in = *f.inertia;
    const double mass = nonNegative(d, number, in.mass, "mass of " + what, "kg");
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (in.com) {
      for (int i = 0; i < 3; ++i) c(i) = number(in.com->components[i], "centre of mass of " + what);
    }
    const Eigen::Matrix3d I = tensor(in, number, "inertia of " + what);
    if (const auto problem = inertiaProblem(mass, I))
      fail(d, in.tensor.empty() ? in.at : in.tensor_at, "inertia of " + what + ": " + *problem);
    try {
      addInertia(m, frame, SpatialInertia(mass, c, I));
    } catch (const std::invalid_argument& e) {
      fail(d, in.at, "inertia of " + what + ": " + e.what());
    }
  }

  for (std::size_t i = 0; i < d.bodies.size() && i < scene.bodies.size(); ++i) {
    const BodyDescription& b = d.bodies[i];
    const BodySpec& body = scene.bodies[i];
    const std::string what = "body '" + body.name + "'";
    double mass = 0.0;
    SourceLocation at;
    if (b.mass) {
      mass = nonNegative(d, number, *b.mass, "mass of " + what, "kg");
      at = b.mass->at;
    } else if (b.density) {
      mass = nonNegative(d, number, *b.density, "density of " + what, "kg/m^3") * shapeVolume(body);
      at = b.density->at;
    } else {
      continue;
    }
    // Huge dimensions (a link 1e308 long) overflow the inertia computed from the shape.
    try {
      addInertia(m, body.frame, shapeInertia(body, mass));
    } catch (const std::invalid_argument& e) {
      fail(d, at,
           "inertia of " + what + " from its shape and mass: " + e.what() +
               ", expected a mass and dimensions whose inertia is finite");
    }
  }

  if (d.integrator) {
    if (d.integrator->text == "rk4") {
      m.integrator = Integrator::Rk4;
    } else if (d.integrator->text == "semi_implicit_euler") {
      m.integrator = Integrator::SemiImplicitEuler;
    } else {
      fail(d, d.integrator->at,
           "simulation integrator '" + d.integrator->text +
               "' is unknown; expected rk4 or semi_implicit_euler");
    }
  }
  if (d.simulation_step) {
    m.simulation_step = number(*d.simulation_step, "simulation step");
    if (!(m.simulation_step > 0.0)) fail(d, d.simulation_step->at, "simulation step must be > 0");
  }
  buildShowDynamics(d, scene, number);
  checkSimulation(d, scene, coordinate_at);
}

}  // namespace kinviz
