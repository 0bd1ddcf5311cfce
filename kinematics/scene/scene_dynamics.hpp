#pragma once
// The model builder's part for the scene format's dynamics keys (read by
// scene_dynamics_yaml.hpp): frame inertias and body masses or densities become the nodes'
// SpatialInertia (summed per frame, in the frame's coordinates), joint damping the
// coordinates' damping, and `gravity` the model's I_g, by default (0, -9.81, 0) for planar
// scenes (motion in the xy plane) and (0, 0, -9.81) for spatial ones; `simulation` the
// integrator and step of the coordinates driven by the dynamics (simulation.hpp). Non-physical
// input (negative mass or density, an inertia tensor that is not symmetric, not positive definite
// or violates the triangle inequality, negative damping) is a SceneError at its place.

#include <functional>
#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_description.hpp"

namespace kinviz {

/// Compiles a number as the model builder does (parameters, `deg`); throws SceneError.
using NumberCompiler = std::function<double(const SourceText& text, const std::string& what)>;

/// Standard gravity (m/s^2).
inline constexpr double kStandardGravity = 9.81;

/// Adds the dynamics keys of `d` to scene.model; call once the frames, bodies and `show` are
/// built (bodies in the order of d.bodies). `coordinate_at` is where each coordinate's motion is
/// written: simulated coordinates need mass, a scene without loops and without linked
/// coordinates, and mass beyond their joints, or their motion is an error.
void buildSceneDynamics(const SceneDescription& d, Scene& scene, const NumberCompiler& number,
                        const std::vector<SourceLocation>& coordinate_at);

}  // namespace kinviz
