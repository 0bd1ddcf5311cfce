#include "tests/fuzz/option_generator.hpp"

#include <cstdio>

namespace kinviz::fuzz {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A time in the scene's span, now and then outside it.
std::string time(Rng& rng, const GeneratedScene& s) {
  if (rng.chance(4)) return rng.chance(50) ? num(s.end + 5) : "1e300";
  return num(rng.uniform(s.start, s.end));
}

// A small picture (the cost of an input is its drawing, not its pixels), now and then a size a
// user gets wrong.
std::string size(Rng& rng) {
  if (rng.chance(3)) {
    static const std::vector<std::string> bad = {"0x10", "10000x10", "12", "-5x5", "1x1"};
    return rng.pick(bad);
  }
  return std::to_string(80 + rng.below(240)) + "x" + std::to_string(60 + rng.below(160));
}

void pictureOptions(Rng& rng, std::vector<std::string>& w) {
  w.insert(w.end(), {"--size", size(rng)});
  if (rng.chance(20)) w.push_back("--transparent");
  if (rng.chance(25)) w.insert(w.end(), {"--theme", rng.chance(90) ? "dark" : "sepia"});
  if (rng.chance(20)) {
    static const std::vector<std::string> layers = {
        "labels",        "grid",     "legend",
        "traces",        "bodies",   "frames,points",
        "annotations",   "dynamics", "velocity,acceleration",
        "icr,centrodes", "framez"};
    w.insert(w.end(), {"--hide", rng.pick(layers)});
  }
  if (rng.chance(10)) w.insert(w.end(), {"--velocity-scale", num(rng.uniform(0.1, 3))});
  if (rng.chance(10)) w.insert(w.end(), {"--orbit", num(rng.uniform(-60, 60)) + ",20"});
  if (rng.chance(10)) w.insert(w.end(), {"--zoom", num(rng.uniform(0.5, 3))});
}

}  // namespace

std::vector<std::string> generateOptions(Rng& rng, const GeneratedScene& s,
                                         const std::filesystem::path& scene_path,
                                         const std::filesystem::path& out_dir) {
  std::vector<std::string> w;
  const std::size_t kind = rng.below(100);
  const std::string scene = scene_path.string();
  if (kind < 10) {
    w = {"check", scene};
  } else if (kind < 25) {
    w = {"eval", scene};
    if (rng.chance(60)) {
      w.insert(w.end(), {"--time", time(rng, s)});
      if (rng.chance(60)) w.push_back("--json");
    } else {
      w.insert(w.end(), {"--times", num(s.start) + ":" + num(s.end) + ":" +
                                        num((s.end - s.start) / double(2 + rng.below(10)))});
      w.push_back(rng.chance(50) ? "--json" : "--csv");
    }
    if (rng.chance(15) && !s.frames.empty()) w.insert(w.end(), {"--in", rng.pick(s.frames)});
  } else if (kind < 75) {
    static const std::vector<std::string> formats = {".png", ".png", ".png", ".svg", ".pdf"};
    w = {"figure", scene, "-o", (out_dir / ("figure" + rng.pick(formats))).string()};
    pictureOptions(rng, w);
    const std::size_t when = rng.below(100);
    if (when < 40) {
      w.insert(w.end(), {"--time", time(rng, s)});
    } else if (when < 55) {
      w.insert(w.end(), {"--times", time(rng, s) + "," + time(rng, s)});
    } else if (when < 62 && !s.panels) {
      w.insert(w.end(), {"--panels", num(s.start) + "," + num((s.start + s.end) / 2)});
    }
    if (rng.chance(15)) w.insert(w.end(), {"--scale", rng.chance(90) ? "2" : "100"});
    if (rng.chance(10)) w.insert(w.end(), {"--dpi", "300"});
    if (rng.chance(8)) w.push_back("--crop");
    if (rng.chance(8) && !s.coordinates.empty())
      w.insert(w.end(), {"--plot", "coordinates." + rng.pick(s.coordinates) + ".q"});
  } else if (kind < 87) {
    w = {"render",   scene,
         "-o",       (out_dir / "frames").string(),
         "--frames", rng.chance(90) ? "0:2" : "3:1",
         "--quiet"};
    pictureOptions(rng, w);
    if (rng.chance(15)) w.insert(w.end(), {"--fps", rng.chance(90) ? "7" : "0"});
  } else {
    w = {"plot", scene, "-o", (out_dir / (rng.chance(80) ? "plot.png" : "plot.svg")).string()};
    std::string y;
    if (!s.coordinates.empty()) y = "coordinates." + rng.pick(s.coordinates) + ".qd";
    if (!s.points.empty() && (y.empty() || rng.chance(50)))
      y += (y.empty() ? "" : ",") + std::string("points.") + rng.pick(s.points) + ".velocity.x";
    w.insert(w.end(), {"--y", y.empty() ? "coordinates.none.q" : y, "--samples",
                       std::to_string(2 + rng.below(60)), "--size", "320x200"});
  }
  if (rng.chance(5) && !s.coordinates.empty())
    w.insert(w.end(), {"--set", rng.pick(s.coordinates) + "=0.5*t"});
  return w;
}

}  // namespace kinviz::fuzz
