#pragma once
// The scene file's `show:` mapping (docs/scene-format.md, "What the pictures show"): which
// frames, points, velocities, accelerations, angular velocities, velocity sums, traces, instant
// centres, centrodes and screw axes the pictures draw, with the frame size, labels, grid,
// planar view and arrow scales; its dynamics keys are scene_dynamics.hpp's. Read with the names
// as written; built into Scene::show (figure/display_spec.hpp), names resolved (every frame when
// `show` is missing).

#include <yaml-cpp/yaml.h>

#include <optional>
#include <vector>

#include "kinematics/scene/scene_dynamics.hpp"
#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

class YamlReader;
struct BuildContext;

/// The top-level key of the show mapping.
inline constexpr const char* kShowKey = "show";

/// `show:` as written.
struct ShowDescription {
  bool present = false;
  ShowDynamicsDescription dynamics;
  std::optional<NameList> frames, points, velocity, acceleration, angular_velocity, traces, icr,
      instant_centres, screw_axis;
  struct VelocitySum {
    SourceText point, base, frame;
  };
  std::optional<std::vector<VelocitySum>> velocity_sum;
  struct Centrode {
    SourceText frame;
    std::optional<SourceText> relative_to;
  };
  std::optional<std::vector<Centrode>> centrodes;
  std::optional<SourceText> frame_size;
  std::optional<bool> labels, vectors, grid, planar, scale_in_pixels;
  std::optional<SourceText> velocity_scale, acceleration_scale, angular_velocity_scale;
};

/// Reads root["show"] (if present) into `out`.
void readShow(const YAML::Node& root, ShowDescription& out, const YamlReader& r);

/// Builds `show` into b.scene.show; call once the frames and points are built.
void buildShow(const ShowDescription& show, BuildContext& b);

}  // namespace kinviz
