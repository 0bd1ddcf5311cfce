#pragma once
// The YAML reader of the scene format's dynamics keys (docs/scene-format.md, "Dynamics"):
//   frame:  inertia: {mass: m, com: [x, y, z], tensor: [Ixx, Iyy, Izz(, Ixy, Ixz, Iyz)] or rows}
//   body:   mass: m  or  density: rho          (the inertia of the body's shape)
//   joint:  damping: d                          (revolute and prismatic joints)
//   scene:  gravity: [gx, gy, gz]
//   motion: {simulate: q0, rate: qd0, force: "tau(t)"}   (a coordinate driven by the dynamics)
//   scene:  simulation: {integrator: rk4 | semi_implicit_euler, step: h}
// into the scene description, checking only the structure (the builder gives the numbers
// meaning, scene_dynamics.hpp). Called by the scene reader (scene_yaml.cpp); errors are
// SceneError at the offending node.

#include <yaml-cpp/yaml.h>

#include <string>

#include "kinematics/scene/scene_description.hpp"

namespace kinviz {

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

/// Reads frame["inertia"] into d.inertia.
void readFrameInertia(const YAML::Node& frame, FrameDescription& d, const std::string& source);
/// Reads body["mass"] or body["density"] (not both).
void readBodyMass(const YAML::Node& body, BodyDescription& d, const std::string& source);
/// Reads joint["damping"].
void readJointDamping(const YAML::Node& joint, JointDescription& d, const std::string& source);
/// Reads root["gravity"].
void readGravity(const YAML::Node& root, SceneDescription& d, const std::string& source);
/// Reads a motion mapping {simulate, rate, force} (keys already checked).
void readSimulatedMotion(const YAML::Node& motion, MotionDescription& m, const std::string& source);
/// Reads the dynamics keys of a `show` mapping (the other keys are the scene reader's).
void readShowDynamics(const YAML::Node& show, ShowDescription& d, const std::string& source);
/// Reads root["simulation"].
void readSimulation(const YAML::Node& root, SceneDescription& d, const std::string& source);

}  // namespace kinviz
