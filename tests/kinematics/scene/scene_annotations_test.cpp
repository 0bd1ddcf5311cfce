// The annotations list: read and built (scene_annotations) into Scene::annotations with names
// resolved; bad input is a SceneError at its place with a "did you mean".
#include "kinematics/scene/scene_annotations.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"

namespace kinviz {
namespace {

const std::string kHead = R"(name: arm
parameters: {a1: 1.0}
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "0.3*t"}}
  - {name: F2, parent: F1, position: [a1, 0, 0], joint: {type: revolute, axis: z, coordinate: theta2}}
  - {name: S, joint: {type: prismatic, axis: x, coordinate: s}}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0]}
  - {name: Q, frame: F2, position: [0.5, 0, 0], label: "Q'"}
vectors:
  - {name: r_PQ, from: P, to: Q}
annotations:
)";

Scene build(const std::string& annotations) {
  return buildScene(readSceneYaml(kHead + annotations, "arm.yaml"));
}

// Expects a SceneError at line:column (of the annotation lines, 1 = the first) containing part.
void expectError(const std::string& annotations, int line, int column, const std::string& part) {
  const int head_lines = int(std::count(kHead.begin(), kHead.end(), '\n'));
  try {
    build(annotations);
    ADD_FAILURE() << "no SceneError for\n" << annotations;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "arm.yaml");
    EXPECT_EQ(e.line(), head_lines + line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << "'" << part << "' not in " << e.what();
  }
}

TEST(SceneAnnotations, ResolvesDirectionsPlacesAndCoordinates) {
  const Scene s =
      build(R"(  - {type: angle, from: I.x, to: -F1.y, at: O, radius: a1/4, label: alpha}
  - {type: angle, from: [P, O], to: r_PQ, arrow: yes}
  - {type: angle, coordinate: theta2}
  - {type: right_angle, from: v(Q), to: a(P), at: [1, 2]}
  - {type: dimension, from: O, to: F2, label: l_1, offset: -0.2}
  - {type: text, text: hello, image: bottom_left, offset: [3, -4]}
  - {type: text, text: there, image: [0.25, 0.5]}
  - {type: point_label, point: Q}
  - {type: ground, from: [0, 0], to: P, side: left}
  - {type: pin, at: O, towards: up}
  - {type: slider_guide, frame: S, width: 0.2, hatched: true}
  - {type: title, text: "A title"}
)");
  ASSERT_EQ(s.annotations.size(), 12u);
  const Annotation& a = s.annotations[0];
  EXPECT_EQ(a.type, AnnotationType::Angle);
  EXPECT_EQ(a.from_dir.kind, AnnotationDirection::Kind::FrameAxis);
  EXPECT_EQ(a.from_dir.frame, 0);
  EXPECT_EQ(a.to_dir.frame, s.model.frameIndex("F1"));
  EXPECT_EQ(a.to_dir.axis, 1);
  EXPECT_EQ(a.to_dir.sign, -1.0);
  EXPECT_EQ(a.at.kind, AnnotationPlace::Kind::Point);
  EXPECT_DOUBLE_EQ(a.size, 0.25);
  EXPECT_EQ(a.label, "alpha");
  EXPECT_FALSE(a.arrow);
  const Annotation& b = s.annotations[1];
  EXPECT_EQ(b.from_dir.kind, AnnotationDirection::Kind::Line);
  EXPECT_EQ(b.from_dir.from, s.model.pointIndex("P"));
  EXPECT_EQ(b.to_dir.kind, AnnotationDirection::Kind::Vector);
  EXPECT_TRUE(b.arrow);
  EXPECT_FALSE(b.has_at);
  const Annotation& j = s.annotations[2];
  EXPECT_EQ(j.type, AnnotationType::JointAngle);
  EXPECT_EQ(j.coordinate, s.model.coordinateIndex("theta2"));
  EXPECT_EQ(s.model.nodes[std::size_t(j.node)].coordinate, j.coordinate);
  EXPECT_EQ(j.label, "theta_2");  // the coordinate's name, digits as a subscript
  EXPECT_TRUE(j.arrow);
  EXPECT_TRUE(j.reference);
  const Annotation& r = s.annotations[3];
  EXPECT_EQ(r.from_dir.kind, AnnotationDirection::Kind::Velocity);
  EXPECT_EQ(r.to_dir.kind, AnnotationDirection::Kind::Acceleration);
  EXPECT_EQ(r.at.kind, AnnotationPlace::Kind::Fixed);
  EXPECT_EQ(r.at.position, Eigen::Vector3d(1, 2, 0));
  const Annotation& d = s.annotations[4];
  EXPECT_EQ(d.to.kind, AnnotationPlace::Kind::Frame);
  EXPECT_DOUBLE_EQ(d.size, -0.2);
  EXPECT_FALSE(d.value);  // a symbol, no value unless asked for
  EXPECT_EQ(s.annotations[5].corner, ImageCorner::BottomLeft);
  EXPECT_EQ(s.annotations[5].offset_px, Eigen::Vector2d(3, -4));
  EXPECT_EQ(*s.annotations[6].image, Eigen::Vector2d(0.25, 0.5));
  EXPECT_EQ(s.annotations[7].label, "Q'");
  EXPECT_TRUE(s.annotations[8].hatch_left);
  EXPECT_EQ(s.annotations[9].towards, Towards::Up);
  EXPECT_EQ(s.annotations[10].frame, s.model.frameIndex("S"));
  EXPECT_EQ(s.annotations[10].coordinate, s.model.coordinateIndex("s"));
  EXPECT_TRUE(s.annotations[10].hatched);
  EXPECT_EQ(s.annotations[11].type, AnnotationType::Title);
}

TEST(SceneAnnotations, UnknownNamesAreErrorsWithDidYouMean) {
  expectError("  - {type: angle, from: I.x, to: F3.x}\n", 1, 34,
              "angle annotation to frame 'F3' is not a frame (did you mean 'F1'?)");
  expectError("  - {type: angle, from: I.x, to: [P, Pp]}\n", 1, 38,
              "line end 'Pp' is not a point (did you mean 'P'?)");
  expectError("  - {type: angle, coordinate: theta3}\n", 1, 31,
              "coordinate 'theta3' is not a coordinate (did you mean 'theta1'?)");
  expectError("  - {type: pin, at: Pp}\n", 1, 21,
              "pin annotation at 'Pp' is neither a point nor a frame (did you mean 'P'?)");
  expectError("  - {type: angle, from: I.x, to: r_PQQ}\n", 1, 34,
              "'r_PQQ' is not a direction (did you mean 'r_PQ'?)");
  expectError("  - {type: angel, from: I.x}\n", 1, 12,
              "unknown annotation type 'angel' (did you mean 'angle'?)");
  expectError("  - {type: dimension, from: O, too: P}\n", 1, 32,
              "unknown key 'too' in dimension annotation (did you mean 'to'?)");
  expectError("  - {type: text, text: hi, image: top_lef}\n", 1, 35,
              "image 'top_lef' is not a corner (did you mean 'top_left'?)");
}

TEST(SceneAnnotations, WhatEachTypeNeeds) {
  expectError("  - {type: angle, coordinate: s}\n", 1, 31,
              "coordinate 's' moves a prismatic joint; an angle arc needs a revolute coordinate");
  expectError("  - {type: angle, coordinate: theta1, at: O}\n", 1, 43, "takes no 'at'");
  expectError("  - {type: angle, from: I.x}\n", 1, 5, "angle annotation needs the key 'to'");
  expectError("  - {type: angle, from: I.w, to: I.x}\n", 1, 25,
              "the axis after '.' must be x, y or z");
  expectError("  - {type: slider_guide, frame: F1}\n", 1, 33,
              "frame 'F1' does not slide on a prismatic joint");
  expectError("  - {type: text, text: hi}\n", 1, 5, "needs 'at'");
  expectError("  - {type: text, text: hi, image: [0.5, 1.5]}\n", 1, 41,
              "image position must be between 0 and 1");
  expectError("  - {type: dimension, from: O, to: P, offset: 0}\n", 1, 47, "offset must not be 0");
  expectError("  - {type: ground, from: O, to: P, side: under}\n", 1, 42,
              "side must be left or right");
  expectError("  - {type: angle, from: I.x, to: F1.x, radius: -1}\n", 1, 48,
              "angle annotation radius must be greater than 0");
  expectError("  - just text\n", 1, 5, "an annotation must be a mapping with a type");
}

}  // namespace
}  // namespace kinviz
