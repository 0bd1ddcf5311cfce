// View options on the command line: every value the panel can set survives the round trip
// through viewOptionWords() and applyViewOptions() exactly; bad values are named.

#include "app/viewer/view_args.hpp"

#include <gtest/gtest.h>

#include <random>

namespace kinviz {
namespace {

render::ViewOptions parse(const std::vector<std::string>& words) {
  Args args("test");
  declareViewOptions(args);
  args.parse(words);
  render::ViewOptions v;
  applyViewOptions(args, v);
  return v;
}

std::string errorOf(const std::vector<std::string>& words) {
  try {
    parse(words);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(ViewArgs, DefaultsNeedNoWords) {
  EXPECT_TRUE(viewOptionWords(render::ViewOptions{}).empty());
}

TEST(ViewArgs, RandomOptionsRoundTripExactly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180, 180), scale(0.05, 20), pan(-3, 3);
  for (int k = 0; k < 200; ++k) {
    render::ViewOptions v;
    v.layers.velocity = rng() % 2;
    v.layers.grid = rng() % 2;
    v.layers.icr = rng() % 2;
    v.layers.labels = rng() % 2;
    v.velocity_scale = scale(rng);
    v.acceleration_scale = k % 3 ? 1.0 : scale(rng);
    v.angular_velocity_scale = scale(rng);
    v.orbit_azimuth_deg = angle(rng);
    v.orbit_elevation_deg = k % 5 ? angle(rng) : 0.0;
    v.zoom = scale(rng);
    v.pan = Eigen::Vector2d(pan(rng), k % 4 ? pan(rng) : 0.0);
    const render::ViewOptions r = parse(viewOptionWords(v));
    EXPECT_EQ(r.layers.velocity, v.layers.velocity);
    EXPECT_EQ(r.layers.grid, v.layers.grid);
    EXPECT_EQ(r.layers.icr, v.layers.icr);
    EXPECT_EQ(r.layers.labels, v.layers.labels);
    EXPECT_TRUE(r.layers.frames);
    EXPECT_EQ(r.velocity_scale, v.velocity_scale);
    EXPECT_EQ(r.acceleration_scale, v.acceleration_scale);
    EXPECT_EQ(r.angular_velocity_scale, v.angular_velocity_scale);
    EXPECT_EQ(r.orbit_azimuth_deg, v.orbit_azimuth_deg);
    EXPECT_EQ(r.orbit_elevation_deg, v.orbit_elevation_deg);
    EXPECT_EQ(r.zoom, v.zoom);
    EXPECT_EQ(r.pan, v.pan);
  }
}

TEST(ViewArgs, HideTakesEveryLayerName) {
  std::string all;
  for (const std::string& n : layerNames()) all += (all.empty() ? "" : ",") + n;
  const render::ViewOptions v = parse({"--hide", all});
  EXPECT_FALSE(v.layers.bodies || v.layers.frames || v.layers.labels || v.layers.points ||
               v.layers.vectors || v.layers.velocity || v.layers.acceleration ||
               v.layers.angular_velocity || v.layers.traces || v.layers.icr || v.layers.centrodes ||
               v.layers.grid || v.layers.legend);
}

TEST(ViewArgs, BadValuesSayWhichOptionAndWhatItExpects) {
  EXPECT_NE(errorOf({"--hide", "velocity,speed"}).find("--hide: unknown layer 'speed' (layers: "),
            std::string::npos);
  EXPECT_NE(errorOf({"--zoom", "0"}).find("--zoom must be greater than 0"), std::string::npos);
  EXPECT_NE(errorOf({"--zoom", "x"}).find("--zoom needs a number"), std::string::npos);
  EXPECT_NE(errorOf({"--orbit", "30"}).find("--orbit needs two numbers AZ,EL"), std::string::npos);
  EXPECT_NE(errorOf({"--pan", "1,2,3"}).find("--pan needs two numbers X,Y"), std::string::npos);
  EXPECT_NE(errorOf({"--velocity-scale", "-1"}).find("--velocity-scale must be greater than 0"),
            std::string::npos);
  EXPECT_EQ(errorOf({"--orbit", "-30,12.5", "--pan", "-0.25,0"}), "");
}

TEST(ViewArgs, ShellCommandQuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(shellCommand({"figure", "two_link", "-o", "out/a b.png", "--set", "q=it's"}),
            "figure two_link -o 'out/a b.png' --set 'q=it'\\''s'");
  EXPECT_EQ(exactNumber(0.1), "0.1");
  EXPECT_EQ(exactNumber(-30), "-30");
}

}  // namespace
}  // namespace kinviz
