#pragma once
// --q NAME=VALUE[,NAME=VALUE...], --qd and --qdd: a configuration from the command line. Each
// named coordinate (a name `kinviz check` lists) gets, at the evaluated instant T, the value,
// rate and acceleration given; what is not given keeps the value of the scene's own motion at T.
// It is done as a --set of the coordinate's motion to the Taylor polynomial
//   q(t) = q0 + qd0 (t - T) + qdd0 (t - T)^2 / 2,
// so the loops, the coordinates that follow it, the dynamics and the pictures all see the same
// state. Values are expressions of parameters with units: "40deg", "pi/4", "0.6" (a rate in
// deg means deg/s).

#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// One coordinate's given parts (empty text: not given).
struct CoordinateSetting {
  std::string name;
  std::string q, qd, qdd;
};

/// The settings of the three options' values (each a comma-separated list of NAME=VALUE;
/// commas inside parentheses belong to the value), one per name, in order of first mention.
/// Throws UsageError naming the option for a malformed item or a part given twice.
std::vector<CoordinateSetting> parseConfiguration(const std::vector<std::string>& q,
                                                  const std::vector<std::string>& qd,
                                                  const std::vector<std::string>& qdd);

/// The --set overrides that give `scene` (loaded with `sets`) the settings at time T. Throws
/// UsageError for a name that is not a coordinate (with a suggestion), for a coordinate
/// without a motion of its own (solved by the loops, following another, a mobile base's,
/// simulated or flown), and for one that `sets` already changes.
std::vector<Override> configurationOverrides(const Scene& scene,
                                             const std::vector<CoordinateSetting>& settings,
                                             double T, const std::vector<Override>& sets);

/// loadScene(name, sets), then with the settings at `time` (default: the scene's start time)
/// when there are any. An error in a setting's value is a UsageError naming its option.
Scene loadConfiguredScene(const std::string& name, const std::vector<Override>& sets,
                          const std::vector<CoordinateSetting>& settings,
                          std::optional<double> time);

}  // namespace kinviz
