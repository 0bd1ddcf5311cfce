#pragma once
// The scene format's dynamics keys (docs/scene-format.md, "Dynamics"):
//   frame:  inertia: {mass: m, com: [x, y, z], tensor: [Ixx, Iyy, Izz(, Ixy, Ixz, Iyz)] or rows}
//   body:   mass: m  or  density: rho          (the inertia of the body's shape)
//   joint:  damping: d                          (revolute and prismatic joints)
//   scene:  gravity: [gx, gy, gz]
//   motion: {simulate: q0, rate: qd0, force: "tau(t)"}   (a coordinate driven by the dynamics)
//   scene:  simulation: {integrator: rk4 | semi_implicit_euler, step: h}
//   show:   torques, gravity_forces, centre_of_mass, constraint_reactions, torque_scale,
//           force_scale
// The readers check only the structure into the scene description (called by the readers of
// frames, bodies, joints, motions, show and by scene_yaml.cpp). The builder gives the numbers
// meaning: frame inertias and body masses or densities become the nodes' SpatialInertia
// (summed per frame, in the frame's coordinates), joint damping the coordinates' damping, and
// `gravity` the model's I_g, by default (0, -9.81, 0) for planar scenes (motion in the xy
// plane) and (0, 0, -9.81) for spatial ones; `simulation` the integrator and step of the
// coordinates driven by the dynamics (simulation.hpp). Non-physical input (negative mass or
// density, an inertia tensor that is not symmetric, not positive definite or violates the
// triangle inequality, negative damping) is a SceneError at its place.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct FrameDescription;
struct BodyDescription;
struct JointDescription;
struct MotionDescription;
struct SceneDescription;

/// The keys a frame, a body, a revolute/prismatic joint and the scene gain for dynamics.
inline constexpr const char* kFrameDynamicsKey = "inertia";
inline constexpr const char* kBodyDynamicsKeys[] = {"mass", "density"};
inline constexpr const char* kJointDynamicsKey = "damping";
inline constexpr const char* kSceneDynamicsKey = "gravity";
inline constexpr const char* kSimulationKey = "simulation";
/// The keys `show` gains: torques: [coordinates] | all, gravity_forces: [frames] | all,
/// centre_of_mass: true, torque_scale (rad of arc per N m), force_scale (world units per N).
inline constexpr const char* kShowDynamicsKeys[] = {"torques",        "gravity_forces",
                                                    "centre_of_mass", "torque_scale",
                                                    "force_scale",    "constraint_reactions"};

/// Standard gravity (m/s^2).
inline constexpr double kStandardGravity = 9.81;

// ---------------------------------------------------------------------------------------------
// As written
// ---------------------------------------------------------------------------------------------

/// A frame's own mass: inertia: {mass: m, com: [x, y, z], tensor: [...]}.
struct InertiaDescription {
  SourceText mass;
  std::optional<SourceVector> com;
  std::vector<SourceText> tensor;  ///< 3 (principal Ixx Iyy Izz), 6 (+ Ixy Ixz Iyz) or 9 (rows)
  SourceLocation tensor_at;
  SourceLocation at;
};

/// The dynamics keys of `show`: torques, gravity forces, centre of mass.
struct ShowDynamicsDescription {
  std::optional<NameList> torques, gravity_forces;  ///< coordinates; frames
  std::optional<NameList> constraint_reactions;     ///< true (all), false (none) or frames
  SourceLocation constraint_reactions_at;
  std::optional<bool> centre_of_mass;
  std::optional<SourceText> torque_scale, force_scale;
};

// ---------------------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------------------

/// Reads frame["inertia"] into d.inertia.
void readFrameInertia(const YAML::Node& frame, FrameDescription& d, const YamlReader& r);
/// Reads body["mass"] or body["density"] (not both).
void readBodyMass(const YAML::Node& body, BodyDescription& d, const YamlReader& r);
/// Reads joint["damping"].
void readJointDamping(const YAML::Node& joint, JointDescription& d, const YamlReader& r);
/// Reads root["gravity"].
void readGravity(const YAML::Node& root, SceneDescription& d, const YamlReader& r);
/// Reads a motion mapping {simulate, rate, force} (keys already checked).
void readSimulatedMotion(const YAML::Node& motion, MotionDescription& m, const YamlReader& r);
/// Reads the dynamics keys of a `show` mapping (the other keys are scene_show's).
void readShowDynamics(const YAML::Node& show, ShowDynamicsDescription& s, const YamlReader& r);
/// Reads root["simulation"].
void readSimulation(const YAML::Node& root, SceneDescription& d, const YamlReader& r);

// ---------------------------------------------------------------------------------------------
// Building
// ---------------------------------------------------------------------------------------------

/// Adds the dynamics keys of `d` to scene.model; call once the frames, bodies and `show` are
/// built (bodies in the order of d.bodies). `coordinate_at` is where each coordinate's motion is
/// written: simulated coordinates need mass, a scene without loops and without linked
/// coordinates, and mass beyond their joints, or their motion is an error.
void buildSceneDynamics(const SceneDescription& d, Scene& scene, const NumberCompiler& number,
                        const std::vector<SourceLocation>& coordinate_at);

}  // namespace kinviz
