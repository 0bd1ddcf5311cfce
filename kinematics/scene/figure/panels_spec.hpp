#pragma once
// A figure made of panels (`panels:` in the scene file, kinematics/scene/scene_panels.hpp).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/multibody/model.hpp"
#include "kinematics/scene/figure/annotation.hpp"

namespace kinviz {

/// One panel of a figure made of panels (`panels:` in the scene file, scene_panels.hpp): the
/// picture at `time` with its own triads, faded triads, layers, camera orbit and caption.
struct ScenePanel {
  double time = 0.0;
  std::optional<std::vector<int>> frames;  ///< triads drawn (default: the scene's show.frames)
  std::vector<int> ghosts;                 ///< triads drawn faded (e.g. the previous frame)
  std::string caption;                     ///< label markup under the panel ("" none)
  /// Instead of `caption`: the panel's time, "t = 0.50 s" with this many decimals (the panels
  /// of `figure --panels`).
  std::optional<int> time_caption;
  std::optional<std::string> arrow;  ///< an arrow from the previous panel, this label
  /// Layers to leave out (names of --hide, checked by the figure), with their place in the file.
  std::vector<std::pair<std::string, SourceLocation>> hide;
  std::optional<double> azimuth_deg, elevation_deg;  ///< camera orbit (default the scene's)
  /// Drawn in this panel only, after the scene's own annotations (drawn in every panel).
  std::vector<Annotation> annotations;
};

/// The panels of a figure: a title over them and the panels in rows of `columns` (0: one row).
struct ScenePanels {
  std::string title;
  int columns = 0;
  std::vector<ScenePanel> panels;  ///< empty: the scene's figure is one picture
};

}  // namespace kinviz
