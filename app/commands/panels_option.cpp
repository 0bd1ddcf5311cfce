#include "app/commands/panels_option.hpp"

#include <cmath>

#include "app/cli/args.hpp"
#include "app/cli/message_number.hpp"
#include "app/cli/time_list.hpp"
#include "kinematics/scene/scene_panels.hpp"

namespace kinviz {

int timeDecimals(const std::vector<double>& times) {
  for (int d = 0; d < 3; ++d) {
    const double k = std::pow(10.0, d);
    bool exact = true;
    for (const double t : times) exact &= std::abs(t * k - std::round(t * k)) < 1e-9 * k;
    if (exact) return d;
  }
  return 3;
}

ScenePanels panelsAtTimes(const Scene& scene, const std::string& list, std::optional<int> columns) {
  const std::vector<double> times = parseTimeList(list, "panels");
  if (times.size() > std::size_t(kMaxPanels))
    throw UsageError("option --panels: '" + list + "' is " + std::to_string(times.size()) +
                     " instants, expected at most " + std::to_string(kMaxPanels) +
                     " panels (docs/limits.md)");
  const Model& m = scene.model;
  for (const double t : times)
    if (t < m.start_time || t > m.end_time)
      throw UsageError("option --panels: time " + messageNumber(t) +
                       " is outside the scene's time span, expected times from " +
                       messageNumber(m.start_time) + " to " + messageNumber(m.end_time) + " s");
  if (columns && (*columns < 1 || *columns > kMaxPanels))
    throw UsageError("option --columns: " + std::to_string(*columns) +
                     " panels per row, expected 1.." + std::to_string(kMaxPanels));
  ScenePanels out;
  const int n = int(times.size());
  const int rows = (n + kPanelsPerRow - 1) / kPanelsPerRow;
  out.columns = columns ? *columns : (n + rows - 1) / rows;
  const int decimals = timeDecimals(times);
  for (const double t : times) {
    ScenePanel p;
    p.time = t;
    p.time_caption = decimals;
    out.panels.push_back(std::move(p));
  }
  return out;
}

void applyPanelsOptions(const Args& args, Scene& scene) {
  const std::optional<int> columns = args.integer("columns");
  if (const auto list = args.get("panels")) {
    if (args.get("time") || args.get("times"))
      throw UsageError(std::string("option --panels: not with --") +
                       (args.get("time") ? "time" : "times") +
                       ", expected the instants of the panels in --panels alone");
    scene.panels = panelsAtTimes(scene, *list, columns);
    return;
  }
  if (!columns) return;
  if (scene.panels.panels.empty())
    throw UsageError(
        "option --columns: the scene has no panels, expected --panels T1,T2,... with it");
  if (*columns < 1 || *columns > kMaxPanels)
    throw UsageError("option --columns: " + std::to_string(*columns) +
                     " panels per row, expected 1.." + std::to_string(kMaxPanels));
  scene.panels.columns = *columns;
}

}  // namespace kinviz
