// The scene file's `styles:` mapping: values read and resolved to element indices, and every
// bad value a SceneError at its place.

#include "kinematics/scene/scene_styles.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

constexpr const char* kBase = R"(name: styled
frames:
  - name: F1
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "t"}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [1, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
bodies:
  - {frame: F1, shape: link, to: [1, 0, 0], width: 0.1}
show:
  frames: [I, F1]
  points: [P]
  traces: [P]
)";

Scene withStyles(const std::string& styles) {
  return parseScene(std::string(kBase) + "styles:\n" + styles, "styled.yaml");
}

std::string errorOf(const std::string& styles) {
  try {
    withStyles(styles);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneStyles, ReadsAndResolvesEveryKindOfElement) {
  const Scene s = withStyles(
      R"(  frames: {F1: {color: teal, triad: single, width: 2, dash: [6, 4], opacity: 0.5}, I: {ghost: true}}
  points: {P: {color: "#ff0000", width: 12}}
  vectors: {r_OP: {color: [0, 0, 1], dash: [8, 4]}}
  traces: {P: {width: 3.5, opacity: 0.25}}
  bodies: {F1: {ghost: true, opacity: 0.8}}
  ghost: {opacity: 0.2, dash: [3, 3], color: grey, times: true}
)");
  const Model& m = s.model;
  const ElementStyle& f1 = s.styles.frames.at(m.frameIndex("F1"));
  ASSERT_TRUE(f1.color);
  EXPECT_FLOAT_EQ((*f1.color)[1], 0.60f);
  EXPECT_TRUE(f1.single_colour_triad);
  EXPECT_FALSE(f1.ghost);
  EXPECT_FLOAT_EQ(*f1.width_px, 2.0f);
  EXPECT_EQ(*f1.dash_px, (std::vector<float>{6, 4}));
  EXPECT_FLOAT_EQ(*f1.opacity, 0.5f);
  EXPECT_TRUE(s.styles.frames.at(0).ghost);
  EXPECT_FLOAT_EQ((*s.styles.points.at(m.pointIndex("P")).color)[0], 1.0f);
  EXPECT_FLOAT_EQ(*s.styles.points.at(m.pointIndex("P")).width_px, 12.0f);
  EXPECT_FLOAT_EQ((*s.styles.vectors.at(0).color)[2], 1.0f);
  EXPECT_FLOAT_EQ(*s.styles.traces.at(m.pointIndex("P")).width_px, 3.5f);
  EXPECT_TRUE(s.styles.bodies.at(0).ghost);
  EXPECT_FLOAT_EQ(s.styles.ghost.opacity, 0.2f);
  EXPECT_EQ(s.styles.ghost.dash_px, (std::vector<float>{3, 3}));
  EXPECT_TRUE(s.styles.ghost.color);
  EXPECT_TRUE(s.styles.ghost.time_labels);
}

TEST(SceneStyles, NoStylesMeansDefaults) {
  const Scene s = parseScene(kBase, "styled.yaml");
  EXPECT_TRUE(s.styles.frames.empty());
  EXPECT_TRUE(s.styles.bodies.empty());
  EXPECT_FALSE(s.styles.ghost.time_labels);
}

TEST(SceneStyles, BadValuesAreErrorsAtTheirPlace) {
  // Line 17 is the first line after "styles:".
  EXPECT_EQ(errorOf("  frames: {F1: {color: tealish}}\n"),
            "styled.yaml:17:24: styles frames F1 color 'tealish' is not a colour; "
            "expected '#rrggbb', [r, g, b] or a name (blue, red, green, ...)");
  EXPECT_NE(
      errorOf("  traces: {P: {width: -2}}\n").find("styled.yaml:17:23: styles traces P width"),
      std::string::npos);
  EXPECT_NE(errorOf("  bodies: {F1: {opacity: 1.5}}\n")
                .find("17:26: styles bodies F1 opacity must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf("  vectors: {r_OP: {dash: [6, 0]}}\n")
                .find("17:30: styles vectors r_OP dash lengths must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf("  vectors: {r_OP: {dash: [6, 4, 2]}}\n").find("even number"),
            std::string::npos);
  EXPECT_NE(errorOf("  vectors: {r_OP: {dash: 6}}\n").find("must be a list"), std::string::npos);
  EXPECT_NE(errorOf("  frames: {F2: {triad: single}}\n")
                .find("17:12: styles frames: no frame named 'F2' (did you mean 'F1'?)"),
            std::string::npos);
  EXPECT_NE(errorOf("  points: {P: {colour: red}}\n")
                .find("unknown key 'colour' (did you mean 'color'?)"),
            std::string::npos);
  EXPECT_NE(errorOf("  frames: {F1: {triad: rgb}}\n").find("triad must be 'single'"),
            std::string::npos);
  EXPECT_NE(errorOf("  points: {P: {ghost: true}}\n").find("unknown key 'ghost'"),
            std::string::npos);
  EXPECT_NE(errorOf("  ghost: {opacity: -0.1}\n").find("styles ghost opacity must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf("  traces: {P: {tail: -1}}\n")
                .find("17:22: styles traces P tail must be a positive time in seconds"),
            std::string::npos);
  EXPECT_NE(errorOf("  points: {P: {tail: 1}}\n").find("unknown key 'tail'"), std::string::npos);
  EXPECT_NE(errorOf("  shadows: {}\n").find("unknown key 'shadows'"), std::string::npos);
}

}  // namespace
}  // namespace kinviz
