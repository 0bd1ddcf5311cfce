#include "app/cli/stage_times.hpp"

#include <cstdio>

#include "render/text/font_loading.hpp"

namespace kinviz {

StageTimes::StageTimes(bool on) : on_(on), start_(std::chrono::steady_clock::now()), last_(start_) {
  if (on_) fonts_at_last_ = render::fontLoadingMs();
}

void StageTimes::mark(const std::string& name) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  const double fonts = render::fontLoadingMs();
  const double font_ms = fonts - fonts_at_last_;
  stages_.emplace_back(name,
                       std::chrono::duration<double, std::milli>(now - last_).count() - font_ms);
  if (font_ms > 0.0) stages_.emplace_back("fonts", font_ms);
  last_ = now;
  fonts_at_last_ = fonts;
}

void StageTimes::print() const {
  if (!on_) return;
  std::string line = "kinviz: stages:";
  char buf[96];
  // Stages of the same name (fonts loaded in two stages) are reported once, summed, in the
  // place of their first appearance.
  std::vector<std::pair<std::string, double>> merged;
  for (const auto& [name, ms] : stages_) {
    bool found = false;
    for (auto& m : merged)
      if (m.first == name) m.second += ms, found = true;
    if (!found) merged.emplace_back(name, ms);
  }
  for (const auto& [name, ms] : merged) {
    std::snprintf(buf, sizeof buf, " %s %.1f ms,", name.c_str(), ms);
    line += buf;
  }
  std::snprintf(
      buf, sizeof buf, " total %.1f ms\n",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
  line += buf;
  std::fputs(line.c_str(), stderr);
}

}  // namespace kinviz
