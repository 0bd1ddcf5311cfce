// The annotations' draw-list items, computed on the CPU from the evaluated Data: arcs that end
// on their two directions at their radius, joint-coordinate arcs that span exactly q (and
// follow it over time), right-angle marks along both directions, dimension lines offset to one
// side with their value, hatching on the side asked for, pin supports under the pin, slider
// guides over the slider's travel, text on the image, and degenerate input drawing nothing.
#include "render/view/annotations/annotation_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/annotations/annotation_parts.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

const std::string kArm = R"(name: arm
parameters: {a1: 1.0}
time: {start: 0, end: 2}
frames:
  - {name: F1, joint: {type: revolute, axis: z, coordinate: theta1, motion: "0.7"}}
  - {name: F2, parent: F1, position: [a1, 0, 0], joint: {type: revolute, axis: z, coordinate: theta2, motion: "-0.9 + 0.2*t"}}
  - {name: S, position: [0, -1, 0], joint: {type: prismatic, axis: x, coordinate: s, motion: "0.5 + 0.25*t"}}
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [a1, 0, 0]}
  - {name: Q, frame: F2, position: [0.5, 0, 0]}
  - {name: B, frame: S}
bodies:
  - {frame: S, shape: box, size: [0.4, 0.2, 0.1]}
show: {frames: [], grid: false}
annotations:
)";

// The annotation items alone: a draw list with the scene view's camera at time t.
struct Drawn {
  Scene scene;
  DrawList list;
  Eigen::Vector3f lift;
};

Drawn draw(const std::string& annotations, double t = 0.0) {
  Drawn d{parseScene(kArm + annotations, "arm.yaml"), {}, {}};
  ViewOptions options;
  options.width = 640;
  options.height = 400;
  const SceneView view(d.scene, options);
  Data data(d.scene.model);
  evaluate(d.scene.model, data, t);
  d.list.width = options.width;
  d.list.height = options.height;
  d.list.camera = view.camera();
  addAnnotations(d.list, d.scene, data, view.motion(), palette(Theme::Light));
  d.lift = Eigen::Vector3f(0, 0, float(0.05 * view.motion().characteristic));
  return d;
}

Eigen::Vector2f xy(const Eigen::Vector3f& p) {
  return p.head<2>();
}

// The signed angle turned from a to b about +z.
double turn(const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return std::atan2(double(a.x() * b.y() - a.y() * b.x()), double(a.dot(b)));
}

TEST(AnnotationView, AngleArcEndsOnBothDirectionsAtItsRadius) {
  const Drawn d =
      draw("  - {type: angle, from: I.x, to: F1.x, at: O, radius: 0.5, label: alpha}\n");
  ASSERT_EQ(d.list.polylines.size(), 1u);
  const auto& pts = d.list.polylines[0].points;
  EXPECT_NEAR((xy(pts.front()) - Eigen::Vector2f(0.5f, 0)).norm(), 0, 1e-6);
  EXPECT_NEAR((xy(pts.back()) - 0.5f * Eigen::Vector2f(std::cos(0.7f), std::sin(0.7f))).norm(), 0,
              1e-6);
  for (const auto& p : pts) EXPECT_NEAR(xy(p).norm(), 0.5, 1e-6);
  EXPECT_TRUE(d.list.polylines[0].on_top);
  EXPECT_EQ(pts.front().z(), d.lift.z());  // over the bodies
  // The label names the arc and sits beyond its middle, upright (not bold).
  ASSERT_EQ(d.list.texts.size(), 1u);
  const Text& t = d.list.texts[0];
  EXPECT_EQ((t.names), (ItemRef{ItemKind::Polyline, 0}));
  EXPECT_EQ(plainText(t.spans), "\u03b1");
  EXPECT_FALSE(t.spans[0].bold);
  EXPECT_NEAR(turn(Eigen::Vector2f(1, 0), xy(t.anchor)), 0.35, 1e-5);
  EXPECT_GT(xy(t.anchor).norm(), 0.5f);
  EXPECT_TRUE(d.list.arrows.empty());  // no arrowhead unless asked for
}

TEST(AnnotationView, AngleBetweenLinesDefaultsToTheLinesStartWithAnArrowhead) {
  const Drawn d = draw("  - {type: angle, from: [P, O], to: [P, Q], radius: 0.2, arrow: true}\n");
  ASSERT_EQ(d.list.polylines.size(), 1u);
  ASSERT_EQ(d.list.arrows.size(), 1u);
  const Eigen::Vector2f P(std::cos(0.7f), std::sin(0.7f));
  const auto& pts = d.list.polylines[0].points;
  for (const auto& p : pts) EXPECT_NEAR((xy(p) - P).norm(), 0.2, 1e-6);
  // Starts towards O, ends towards Q (on F1.x turned by theta2 = -0.9).
  EXPECT_NEAR(turn(-P, xy(pts.front()) - P), 0.0, 1e-5);
  const Eigen::Vector2f toQ(std::cos(0.7f - 0.9f), std::sin(0.7f - 0.9f));
  EXPECT_NEAR(turn(toQ, xy(pts.back()) - P), 0.0, 1e-5);
  EXPECT_EQ(d.list.arrows[0].head, pts.back());
  EXPECT_TRUE(d.list.texts.empty());  // no label given
}

TEST(AnnotationView, JointCoordinateArcSpansExactlyQAndFollowsIt) {
  for (const double t : {0.0, 1.5}) {
    const Drawn d = draw("  - {type: angle, coordinate: theta2, radius: 0.3}\n", t);
    const double q = -0.9 + 0.2 * t;
    ASSERT_EQ(d.list.polylines.size(), 2u);  // the arc and the dashed reference (F1.x)
    const auto& pts = d.list.polylines[0].points;
    const Eigen::Vector2f P(std::cos(0.7f), std::sin(0.7f));
    // From the parent's axis (F1.x) to the child's (F2.x), turning by q (negative: clockwise).
    EXPECT_NEAR(turn(P, xy(pts.front()) - P), 0.0, 1e-5);
    double swept = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) swept += turn(xy(pts[i - 1]) - P, xy(pts[i]) - P);
    EXPECT_NEAR(swept, q, 1e-5) << "t = " << t;
    for (const auto& p : pts) EXPECT_NEAR((xy(p) - P).norm(), 0.3, 1e-6);
    // The arrowhead at the child's end shows the sign.
    ASSERT_EQ(d.list.arrows.size(), 1u);
    EXPECT_EQ(d.list.arrows[0].head, pts.back());
    const Eigen::Vector2f along = xy(d.list.arrows[0].head) - xy(d.list.arrows[0].tail);
    EXPECT_LT(turn(xy(d.list.arrows[0].tail) - P, along), 0.0);  // clockwise, as q < 0
    EXPECT_TRUE(d.list.polylines[1].dashed);
    EXPECT_NEAR(turn(P, xy(d.list.polylines[1].points.back()) - P), 0.0, 1e-5);
    ASSERT_EQ(d.list.texts.size(), 1u);
    EXPECT_EQ(plainText(d.list.texts[0].spans), "\u03b8_2");
  }
}

TEST(AnnotationView, RightAngleMarkRunsAlongBothDirections) {
  const Drawn d = draw("  - {type: right_angle, from: F1.x, to: F1.y, at: O, size: 0.1}\n");
  ASSERT_EQ(d.list.polylines.size(), 1u);
  const auto& pts = d.list.polylines[0].points;
  ASSERT_EQ(pts.size(), 3u);
  const Eigen::Vector2f x(std::cos(0.7f), std::sin(0.7f)), y(-std::sin(0.7f), std::cos(0.7f));
  EXPECT_NEAR((xy(pts[0]) - 0.1f * x).norm(), 0, 1e-6);
  EXPECT_NEAR((xy(pts[1]) - 0.1f * (x + y)).norm(), 0, 1e-6);
  EXPECT_NEAR((xy(pts[2]) - 0.1f * y).norm(), 0, 1e-6);
}

TEST(AnnotationView, DimensionLineIsOffsetWithArrowheadsAndItsValue) {
  const Drawn d = draw("  - {type: dimension, from: O, to: B, value: true, offset: 0.2}\n");
  // B = (0.5, -1): the line O -> B, offset 0.2 to its left on the picture.
  const Eigen::Vector2f B(0.5f, -1.0f), n = Eigen::Vector2f(1.0f, 0.5f).normalized();
  ASSERT_EQ(d.list.arrows.size(), 2u);
  EXPECT_NEAR((xy(d.list.arrows[0].head) - 0.2f * n).norm(), 0, 1e-6);
  EXPECT_NEAR((xy(d.list.arrows[1].head) - (B + 0.2f * n)).norm(), 0, 1e-6);
  EXPECT_EQ(d.list.arrows[0].tail, d.list.arrows[1].tail);  // both from the middle
  ASSERT_EQ(d.list.polylines.size(), 2u);                   // the extension lines
  for (const Polyline& ext : d.list.polylines) {
    const Eigen::Vector2f dir = xy(ext.points[1]) - xy(ext.points[0]);
    EXPECT_NEAR(std::abs(dir.normalized().dot(n)), 1.0, 1e-5);
    EXPECT_GT(dir.dot(n), 0.2f);  // past the dimension line
  }
  ASSERT_EQ(d.list.texts.size(), 1u);
  EXPECT_EQ(plainText(d.list.texts[0].spans), "1.12\u2009m");  // |OB| = sqrt(1.25)
  EXPECT_EQ((d.list.texts[0].names), (ItemRef{ItemKind::Arrow, 0}));
  EXPECT_GT((xy(d.list.texts[0].anchor) - 0.5f * B).dot(n), 0.2f);
}

TEST(AnnotationView, DimensionSymbolAndValue) {
  Annotation a;
  a.label = "l_1";
  a.has_label = true;
  EXPECT_EQ(plainText(dimensionText(a, 0.754)), "l_1");
  a.value = true;
  EXPECT_EQ(plainText(dimensionText(a, 0.754)), "l_1 = 0.75\u2009m");
  a.units = "";
  a.has_label = false;
  EXPECT_EQ(plainText(dimensionText(a, 2.0)), "2.00");
}

TEST(AnnotationView, ADimensionSetsTheSymbolItalicAndTheValueAndUnitUpright) {
  // ISO 80000: only the variable is italic; "0.75 m" is upright, number and unit alike.
  Annotation a;
  a.label = "l_1";
  a.has_label = true;
  a.value = true;
  const std::vector<TextSpan> s = dimensionText(a, 0.754);
  ASSERT_EQ(s.size(), 3u) << plainText(s);
  EXPECT_EQ(s[0].text, "l");
  EXPECT_TRUE(s[0].italic);
  EXPECT_EQ(s[1].text, "1");
  EXPECT_EQ(s[1].script, Script::Subscript);
  EXPECT_FALSE(s[1].italic);
  EXPECT_EQ(s[2].text, " = 0.75\u2009m");
  EXPECT_FALSE(s[2].italic);
  EXPECT_EQ(s[2].script, Script::Normal);
  for (const TextSpan& span : s) EXPECT_TRUE(span.serif);
  // The value alone, in millimetres: one upright span.
  a.has_label = false;
  a.units = "mm";
  const std::vector<TextSpan> mm = dimensionText(a, 0.5);
  ASSERT_EQ(mm.size(), 1u);
  EXPECT_EQ(mm[0].text, "0.50\u2009mm");
  EXPECT_FALSE(mm[0].italic);
  // As drawn: the dimension's label in the draw list has no italic span but its symbol's.
  const Drawn d = draw("  - {type: dimension, from: [0, 0], to: [1, 0], label: l, value: true}\n");
  ASSERT_EQ(d.list.texts.size(), 1u);
  const std::vector<TextSpan>& drawn = d.list.texts[0].spans;
  EXPECT_EQ(plainText(drawn), "l = 1.00\u2009m");
  ASSERT_EQ(drawn.size(), 2u);
  EXPECT_TRUE(drawn[0].italic);
  EXPECT_FALSE(drawn[1].italic);
}

TEST(AnnotationView, GroundIsALineWithHatchesOnTheSideAskedFor) {
  for (const char* side : {"right", "left"}) {
    const Drawn d =
        draw(std::string("  - {type: ground, from: [0, 0], to: [2, 0], side: ") + side + "}\n");
    ASSERT_GT(d.list.polylines.size(), 10u);
    EXPECT_EQ(xy(d.list.polylines[0].points[0]), Eigen::Vector2f(0, 0));
    EXPECT_EQ(xy(d.list.polylines[0].points[1]), Eigen::Vector2f(2, 0));
    for (std::size_t i = 1; i < d.list.polylines.size(); ++i) {
      const auto& h = d.list.polylines[i].points;
      ASSERT_EQ(h.size(), 2u);
      EXPECT_NEAR(h[0].y(), 0.0f, 1e-6);
      // Right of +x is below, left above; every hatch leans back along the line (/ / /).
      EXPECT_EQ(h[1].y() < 0.0f, std::string(side) == "right");
      EXPECT_LT(h[1].x(), h[0].x());
      EXPECT_GE(h[0].x(), 0.0f);
      EXPECT_LE(h[0].x(), 2.0f);
    }
  }
}

TEST(AnnotationView, PinSupportIsATriangleOnHatchedGroundUnderThePin) {
  const Drawn d = draw("  - {type: pin, at: P}\n");
  const Eigen::Vector2f P(std::cos(0.7f), std::sin(0.7f));
  ASSERT_GT(d.list.polylines.size(), 3u);
  const auto& tri = d.list.polylines[0].points;
  ASSERT_EQ(tri.size(), 4u);
  EXPECT_LT(tri[1].y(), P.y());
  EXPECT_FLOAT_EQ(tri[1].y(), tri[2].y());  // the base is level
  EXPECT_NEAR(0.5f * (tri[1].x() + tri[2].x()), P.x(), 1e-5);
  const auto& ground = d.list.polylines[1].points;
  EXPECT_FLOAT_EQ(ground[0].y(), tri[1].y());
  for (std::size_t i = 2; i < d.list.polylines.size(); ++i)
    EXPECT_LT(d.list.polylines[i].points[1].y(), ground[0].y());  // hatches below the ground
  ASSERT_EQ(d.list.markers.size(), 1u);
  EXPECT_EQ(d.list.markers[0].shape, MarkerShape::Circle);
  EXPECT_NEAR((xy(d.list.markers[0].position) - P).norm(), 0, 1e-6);
}

TEST(AnnotationView, SliderGuideSpansTheSlidersTravelOnBothSides) {
  const Drawn d = draw("  - {type: slider_guide, frame: S}\n", 1.0);
  ASSERT_EQ(d.list.polylines.size(), 2u);
  // s runs from 0.5 to 1.0 over the motion; the box is 0.4 long and 0.2 high at y = -1.
  for (const Polyline& line : d.list.polylines) {
    ASSERT_EQ(line.points.size(), 2u);
    EXPECT_FLOAT_EQ(line.points[0].y(), line.points[1].y());
    EXPECT_LT(line.points[0].x(), 0.5f - 0.2f);
    EXPECT_GT(line.points[1].x(), 1.0f + 0.2f);
    EXPECT_GT(std::abs(line.points[0].y() + 1.0f), 0.1f);  // outside the box
    EXPECT_LT(std::abs(line.points[0].y() + 1.0f), 0.13f);
  }
  EXPECT_GT(d.list.polylines[0].points[0].y(), -1.0f);
  EXPECT_LT(d.list.polylines[1].points[0].y(), -1.0f);
  const Drawn hatched = draw("  - {type: slider_guide, frame: S, width: 0.3, hatched: true}\n");
  ASSERT_GT(hatched.list.polylines.size(), 4u);
  EXPECT_NEAR(hatched.list.polylines[0].points[0].y(), -0.85f, 1e-5);
}

TEST(AnnotationView, TextOnTheImageTitleAndCaptionAreScreenSpace) {
  const Drawn d = draw(R"(  - {type: title, text: "Title"}
  - {type: caption, text: "Fig. 1"}
  - {type: text, text: "corner", image: top_right}
  - {type: text, text: "here", image: [0.25, 0.5], offset: [4, 0]}
  - {type: text, text: "at P", at: P}
  - {type: point_label, point: Q}
)");
  ASSERT_EQ(d.list.texts.size(), 6u);
  const auto& t = d.list.texts;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(t[std::size_t(i)].screen_space) << i;
  EXPECT_FLOAT_EQ(t[0].anchor.x(), 320.0f);
  EXPECT_LT(t[0].anchor.y(), 50.0f);
  EXPECT_TRUE(t[0].spans[0].bold);
  EXPECT_FLOAT_EQ(t[1].anchor.x(), 320.0f);
  EXPECT_GT(t[1].anchor.y(), 350.0f);
  EXPECT_EQ(t[2].align, Align::Right);
  EXPECT_GT(t[2].anchor.x(), 600.0f);
  EXPECT_EQ(t[3].anchor, Eigen::Vector3f(160, 200, 0));
  EXPECT_EQ(t[3].offset_px, Eigen::Vector2f(4, 0));
  EXPECT_FALSE(t[4].screen_space);
  EXPECT_NEAR((xy(t[4].anchor) - Eigen::Vector2f(std::cos(0.7f), std::sin(0.7f))).norm(), 0, 1e-6);
  // A label-only point: its label at the point, no marker.
  EXPECT_EQ(plainText(t[5].spans), "Q");
  EXPECT_FALSE(t[5].screen_space);
  EXPECT_TRUE(d.list.markers.empty());
}

TEST(AnnotationView, DegenerateDirectionsDrawNothingOrAHalfTurn) {
  // Parallel directions, a point at rest (no velocity), a zero-length dimension: nothing.
  const Drawn none = draw(R"(  - {type: angle, from: F1.x, to: F1.x, label: zero}
  - {type: right_angle, from: v(O), to: F1.x, at: O}
  - {type: right_angle, from: F1.x, to: -F1.x, at: O}
  - {type: dimension, from: O, to: [0, 0, 0]}
  - {type: ground, from: P, to: P}
)");
  EXPECT_TRUE(none.list.polylines.empty());
  EXPECT_TRUE(none.list.arrows.empty());
  EXPECT_TRUE(none.list.texts.empty());
  // Opposite directions: a half turn in the picture's plane.
  const Drawn half = draw("  - {type: angle, from: I.x, to: -I.x, at: O, radius: 1}\n");
  ASSERT_EQ(half.list.polylines.size(), 1u);
  const auto& pts = half.list.polylines[0].points;
  EXPECT_NEAR(xy(pts.back()).x(), -1.0f, 1e-6);
  for (const auto& p : pts) {
    EXPECT_NEAR(xy(p).norm(), 1.0f, 1e-6);
    EXPECT_NEAR(p.z(), half.lift.z(), 1e-6);  // in the xy plane
  }
}

TEST(AnnotationView, HugeAndNonFiniteInputStaysBounded) {
  const Drawn wide = draw("  - {type: ground, from: [-1e6, 0], to: [1e6, 0]}\n");
  EXPECT_LE(wide.list.polylines.size(), std::size_t(kMaxHatches) + 1);
  // Auto-framing fits the whole 2e6 m line into the picture, so the hatches are at their pixel
  // spacing across the image: many, but bounded.
  EXPECT_GT(wide.list.polylines.size(), 40u);
  const Drawn endless = draw("  - {type: ground, from: [-1e308, 0], to: [1e308, 0]}\n");
  EXPECT_LE(endless.list.polylines.size(), 1u);  // a length beyond double: no hatches
  EXPECT_TRUE(arcPoints(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                        std::nan(""), 1.0)
                  .empty());
  EXPECT_EQ(arcPoints(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                      1e9, 1.0)
                .size(),
            4001u);
}

TEST(AnnotationView, MoreThanATurnIsASpiral) {
  const auto pts = arcPoints(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                             Eigen::Vector3d::UnitZ(), 3.0 * 3.141592653589793, 1.0);
  EXPECT_NEAR(pts.front().norm(), 1.0, 1e-12);
  EXPECT_NEAR(pts.back().norm(), 1.15, 1e-12);
  EXPECT_NEAR(pts.back().x(), -1.15, 1e-9);
}

}  // namespace
}  // namespace kinviz::render
