// The label ink census (render/finish/labels/label_census.hpp) over every built-in example
// (assets/scenes) and the crowded scenes of tests/scenes, at 640x400 and 1280x800 (scale 1):
// the still figure as `kinviz figure` draws it (its figure times, the earlier ones as ghosts) and
// every frame of the animation as `kinviz render` finishes it (one LabelHistory). Per scene and
// size it prints the labels over their own item's ink and over other ink (another item, label
// or leader line), the labels beyond the set distance without a leader line, the leader lines
// and the label jumps between frames (a label moving more than 4 px farther than its anchor).
//
// usage: label_ink_census [--jumps] [--scale K] [NAME...]
//   NAME: a scene's file name without .yaml (default: every scene); --jumps also lists every
//   jump (size, scene, frame, label) and every picture with a label over ink; --scale K draws
//   every picture at K times the size, lines and text (print scale; default 1).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/finish/labels/label_census.hpp"
#include "render/finish/picture.hpp"
#include "render/view/scene_view.hpp"
#include "tests/render/finished_still.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinviz;

struct Counts {
  render::LabelCensus census;
  int frames = 0, leader_frames = 0, jumps = 0;
  float largest_jump = 0;
};

bool verbose = false;      // --jumps
float print_scale = 1.0f;  // --scale K: the pictures at K times the pixels, lines and text

render::ViewOptions sized(int width, int height) {
  render::ViewOptions o;
  o.width = int(std::lround(float(width) * print_scale));
  o.height = int(std::lround(float(height) * print_scale));
  o.scale = print_scale;
  return o;
}

Counts still(const Scene& scene, const render::ViewOptions& options) {
  const render::DrawList list = render::finishedFigure(scene, options);
  if (verbose && render::labelCensus(list).over_own + render::labelCensus(list).over_other > 0)
    std::printf("  ink  still %dx%d: %s", options.width, options.height,
                render::labelsOverInk(list).c_str());
  Counts c;
  c.census = render::labelCensus(list);
  c.frames = 1;
  c.leader_frames = list.finished.leaders.empty() ? 0 : 1;
  return c;
}

Counts animation(const std::string& name, const Scene& scene, const render::ViewOptions& options) {
  const render::SceneView view(scene, options);
  const int total = std::max(
      1, int(std::floor((scene.model.end_time - scene.model.start_time) * scene.fps + 1e-9)));
  Data data(scene.model);
  render::LabelHistory history;
  render::DrawList before;
  Counts c;
  for (int k = 0; k < total; ++k) {
    evaluate(scene.model, data, scene.model.start_time + double(k) / scene.fps);
    render::DrawList list = view.build(data);
    render::finishPicture(list, &history);
    const render::LabelCensus census = render::labelCensus(list);
    c.census += census;
    ++c.frames;
    c.leader_frames += list.finished.leaders.empty() ? 0 : 1;
    std::vector<render::LabelJump> jumps;
    if (k > 0) c.jumps += render::labelJumps(before, list, &c.largest_jump, &jumps);
    if (verbose) {
      for (const render::LabelJump& j : jumps)
        std::printf("  jump %6.1f px (shift %5.1f px)  %s %dx%d frame %d  %s\n", double(j.beyond),
                    double(j.shift_change), name.c_str(), options.width, options.height, k,
                    j.label.c_str());
      if (census.over_own + census.over_other > 0)
        std::printf("  ink  %s %dx%d frame %d: %s", name.c_str(), options.width, options.height, k,
                    render::labelsOverInk(list).c_str());
    }
    before = std::move(list);
  }
  return c;
}

void print(const char* what, const std::string& name, const Counts& c) {
  std::printf("%-7s %-24s %6d %7d %6d %6d %6d %7d %7d %6d %8.1f\n", what, name.c_str(), c.frames,
              c.census.labels, c.census.over_own, c.census.over_other, c.census.beyond,
              c.census.leaders, c.leader_frames, c.jumps, double(c.largest_jump));
}

void add(Counts& sum, const Counts& c) {
  sum.census += c.census;
  sum.frames += c.frames;
  sum.leader_frames += c.leader_frames;
  sum.jumps += c.jumps;
  sum.largest_jump = std::max(sum.largest_jump, c.largest_jump);
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path root(KINVIZ_SOURCE_DIR);
  struct Entry {
    std::string name;
    fs::path path;
    bool crowded;
  };
  std::vector<Entry> scenes;
  for (const auto& [dir, crowded] :
       {std::pair{root / "assets" / "scenes", false}, std::pair{root / "tests" / "scenes", true}})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml")
        scenes.push_back({e.path().stem().string(), e.path(), crowded});
  std::sort(scenes.begin(), scenes.end(), [](const Entry& a, const Entry& b) {
    return a.crowded != b.crowded ? b.crowded : a.name < b.name;
  });
  std::vector<std::string> only(argv + 1, argv + argc);
  while (!only.empty() && (only.front() == "--jumps" || only.front() == "--scale")) {
    if (only.front() == "--jumps") {
      verbose = true;
      only.erase(only.begin());
    } else if (only.size() >= 2) {
      print_scale = std::stof(only[1]);
      only.erase(only.begin(), only.begin() + 2);
    } else {
      std::fprintf(stderr, "label_ink_census: --scale needs a value\n");
      return 2;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  for (const auto& [w, h] : {std::pair{640, 400}, std::pair{1280, 800}}) {
    std::printf(
        "\n%dx%d  (own: labels over their own item; other: over another item, label or "
        "leader; beyond: far without a leader)\n",
        w, h);
    std::printf("%-7s %-24s %6s %7s %6s %6s %6s %7s %7s %6s %8s\n", "", "scene", "frames", "labels",
                "own", "other", "beyond", "leaders", "ldr fr.", "jumps", "largest");
    Counts stills[2], animations[2];
    for (const Entry& e : scenes) {
      if (!only.empty() && std::find(only.begin(), only.end(), e.name) == only.end()) continue;
      const Scene scene = loadSceneFile(e.path.string());
      const Counts s = still(scene, sized(w, h));
      const Counts a = animation(e.name, scene, sized(w, h));
      print("still", e.name, s);
      print("frames", e.name, a);
      add(stills[e.crowded], s);
      add(animations[e.crowded], a);
    }
    print("still", "all examples", stills[0]);
    print("frames", "all examples", animations[0]);
    print("still", "all crowded scenes", stills[1]);
    print("frames", "all crowded scenes", animations[1]);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("\n%.1f s\n", seconds);
  return 0;
}
