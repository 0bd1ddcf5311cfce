// Scene styles on the draw list: each styled element's items carry the style's colour, width,
// dash pattern and opacity; ghost frames are one-colour, faded and dashed; strobe ghosts can
// carry their time.

#include "render/view/element_style.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/finish/screen_geometry.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

constexpr const char* kScene = R"(name: styled
frames:
  - name: F1
    joint: {type: revolute, axis: z, coordinate: theta1, motion: "0.4 + t"}
  - name: G
    parent: F1
    position: [1, 0, 0]
points:
  - {name: O, frame: I}
  - {name: P, frame: F1, position: [1, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
bodies:
  - {frame: F1, shape: link, to: [1, 0, 0], width: 0.1}
show:
  frames: [I, F1, G]
  points: [P]
  traces: [P]
  planar: true
)";

Scene scene(const std::string& styles) {
  return parseScene(std::string(kScene) + "styles:\n" + styles, "styled.yaml");
}

DrawList figure(const Scene& s, const std::vector<double>& ghost_times = {}) {
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  const SceneView view(s, o);
  Data now(s.model);
  evaluate(s.model, now, 1.0);
  std::vector<Data> ghosts(ghost_times.size(), Data(s.model));
  std::vector<const Data*> ptrs;
  for (std::size_t i = 0; i < ghost_times.size(); ++i) {
    evaluate(s.model, ghosts[i], ghost_times[i]);
    ptrs.push_back(&ghosts[i]);
  }
  return view.buildFigure(now, ptrs);
}

bool near(const Color& c, float r, float g, float b, float a) {
  return std::abs(c.r - r) < 1e-3f && std::abs(c.g - g) < 1e-3f && std::abs(c.b - b) < 1e-3f &&
         std::abs(c.a - a) < 1e-3f;
}

std::vector<const Arrow*> axes(const DrawList& list) {
  std::vector<const Arrow*> out;
  for (const Arrow& a : list.arrows)
    if (a.quantity == Quantity::FrameAxis) out.push_back(&a);
  return out;
}

TEST(ElementStyle, SingleColourTriadDrawsEveryAxisOfTheFrameInItsColour) {
  const DrawList plain = figure(scene("  points: {}\n"));
  const DrawList list =
      figure(scene("  frames: {F1: {color: \"#008080\", triad: single, width: 4}}\n"));
  // I and G keep their red/green axes; F1's two in-plane axes are teal, 4 px wide.
  int teal = 0;
  for (const Arrow* a : axes(list)) {
    if (near(a->color, 0, 128 / 255.f, 128 / 255.f, 1)) {
      ++teal;
      EXPECT_FLOAT_EQ(a->width_px, 4.0f);
    }
  }
  EXPECT_EQ(teal, 2);
  EXPECT_EQ(axes(list).size(), axes(plain).size());
  // Its axis labels follow the colour.
  int teal_labels = 0;
  for (const Text& t : list.texts)
    teal_labels += near(t.color, 0, 128 / 255.f, 128 / 255.f, 1) && t.size_px < 20;
  EXPECT_EQ(teal_labels, 2);
}

TEST(ElementStyle, GhostFrameIsFadedDashedAndOneColour) {
  const DrawList plain = figure(scene("  points: {}\n"));
  const DrawList list = figure(scene("  frames: {G: {ghost: true}}\n  ghost: {opacity: 0.3}\n"));
  // G's axes: dashed shafts (polylines with a pattern) and heads only, faded, all one colour.
  std::vector<const Polyline*> dashed;
  for (const Polyline& l : list.polylines)
    if (!l.dash_pattern_px.empty()) dashed.push_back(&l);
  ASSERT_EQ(dashed.size(), 2u);
  for (const Polyline* l : dashed) {
    EXPECT_EQ(l->dash_pattern_px, (std::vector<float>{6, 4}));
    EXPECT_NEAR(l->color.a, 0.3f, 1e-5f);
    EXPECT_TRUE(near(l->color, dashed[0]->color.r, dashed[0]->color.g, dashed[0]->color.b, 0.3f));
  }
  const std::size_t extra = list.polylines.size() - plain.polylines.size();
  EXPECT_EQ(extra, 2u);
  int faded_heads = 0;
  for (const Arrow* a : axes(list)) faded_heads += std::abs(a->color.a - 0.3f) < 1e-5f;
  EXPECT_EQ(faded_heads, 2);
}

TEST(ElementStyle, PointsVectorsTracesAndBodiesTakeTheirStyles) {
  const DrawList list = figure(scene(R"(  points: {P: {color: red, width: 14}}
  vectors: {r_OP: {color: [0, 0, 1], opacity: 0.5, width: 5}}
  traces: {P: {color: black, width: 3, dash: [8, 3], opacity: 0.6}}
  bodies: {F1: {color: "#ffffff", opacity: 0.5}}
)"));
  const auto marker = std::find_if(list.markers.begin(), list.markers.end(), [](const Marker& m) {
    return m.shape == MarkerShape::Dot && m.size_px == 14.0f;
  });
  ASSERT_NE(marker, list.markers.end());
  EXPECT_TRUE(near(marker->color, 0.85f, 0.22f, 0.20f, 1));
  const auto vec = std::find_if(list.arrows.begin(), list.arrows.end(),
                                [](const Arrow& a) { return a.quantity == Quantity::Position; });
  ASSERT_NE(vec, list.arrows.end());
  EXPECT_TRUE(near(vec->color, 0, 0, 1, 0.5f));
  EXPECT_FLOAT_EQ(vec->width_px, 5.0f);
  const auto trace = std::find_if(list.polylines.begin(), list.polylines.end(),
                                  [](const Polyline& l) { return l.width_px == 3.0f; });
  ASSERT_NE(trace, list.polylines.end());
  EXPECT_EQ(trace->dash_pattern_px, (std::vector<float>{8, 3}));
  EXPECT_TRUE(near(trace->color, 0.10f, 0.10f, 0.12f, trace->color.a));
  ASSERT_FALSE(list.meshes.empty());
  EXPECT_TRUE(near(list.meshes[0].color, 1, 1, 1, 0.5f));
}

// A trace with a tail draws only the last seconds of the path up to the time drawn, fading out,
// in a still figure too (else a still draws the whole path).
TEST(ElementStyle, ATraceTailDrawsOnlyTheLastSecondsFadingOut) {
  const auto trace = [](const DrawList& list) -> const Polyline* {
    for (const Polyline& l : list.polylines)
      if (l.width_px == 3.0f) return &l;
    return nullptr;
  };
  const DrawList whole = figure(scene("  traces: {P: {width: 3}}\n"));
  const DrawList tail = figure(scene("  traces: {P: {width: 3, tail: 0.5}}\n"));
  ASSERT_NE(trace(whole), nullptr);
  ASSERT_NE(trace(tail), nullptr);
  EXPECT_FALSE(trace(whole)->fade);
  EXPECT_TRUE(trace(tail)->fade);
  // P is on the unit circle at angle 0.4 + t; the figure is at t = 1: the tail spans angles
  // 0.9 .. 1.4 (up to one sample), the whole path more.
  const auto angle = [](const Eigen::Vector3f& p) { return std::atan2(p.y(), p.x()); };
  for (const Eigen::Vector3f& p : trace(tail)->points) {
    EXPECT_GE(angle(p), 0.9f - 0.05f);
    EXPECT_LE(angle(p), 1.4f + 1e-4f);
  }
  EXPECT_NEAR(angle(trace(tail)->points.back()), 1.4f, 1e-4f);
  EXPECT_GT(trace(whole)->points.size(), trace(tail)->points.size());
}

TEST(ElementStyle, GhostBodyIsFadedWithoutOutline) {
  const DrawList list = figure(scene("  bodies: {F1: {ghost: true}}\n  ghost: {opacity: 0.25}\n"));
  ASSERT_FALSE(list.meshes.empty());
  EXPECT_NEAR(list.meshes[0].color.a, 0.25f, 1e-5f);
  EXPECT_FALSE(list.meshes[0].outline);
}

TEST(ElementStyle, StroboscopeGhostsCarryTheirTimeOnlyWhenAsked) {
  const auto times = [](const DrawList& list) {
    std::vector<std::string> out;
    for (const Text& t : list.texts) {
      std::string s;
      for (const TextSpan& sp : t.spans) s += sp.text;
      if (s.rfind("t = ", 0) == 0) {
        out.push_back(s);
        EXPECT_EQ(t.names.kind, ItemKind::Mesh);
      }
    }
    return out;
  };
  EXPECT_TRUE(times(figure(scene("  points: {}\n"), {0.0, 0.5})).empty());
  const DrawList list = figure(scene("  ghost: {times: true}\n"), {0.0, 0.5});
  EXPECT_EQ(times(list), (std::vector<std::string>{"t = 0.00 s", "t = 0.50 s", "t = 1.00 s"}));
  EXPECT_EQ(ghostTimeLabel(0.25)[0].italic, true);
}

// `ghost: {label: theta1}`: each instant carries the coordinate's value, theta1 = 0.4 + t in
// degrees (0.4 rad = 22.92 deg, 0.9 rad = 51.57 deg, 1.4 rad = 80.21 deg), naming its bodies.
TEST(ElementStyle, StroboscopeInstantsCarryACoordinatesValueWhenAsked) {
  const DrawList list = figure(scene("  ghost: {label: theta1}\n"), {0.0, 0.5});
  std::vector<std::string> labels;
  for (const Text& t : list.texts) {
    if (t.names.kind != ItemKind::Mesh) continue;
    std::string s;
    for (const TextSpan& sp : t.spans) s += sp.text;
    labels.push_back(s);
    EXPECT_TRUE(t.spans[0].italic);
    EXPECT_EQ(t.spans[1].script, Script::Subscript);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"\u03b81 = 22.9\u00b0", "\u03b81 = 51.6\u00b0",
                                              "\u03b81 = 80.2\u00b0"}));
  GhostStyle metres;
  metres.label_markup = "s";
  EXPECT_EQ(plainText(ghostValueLabel(metres, -0.001)), "s = 0.00\u2009m");
  GhostStyle whole;
  whole.label_markup = "phi";
  whole.label_in_degrees = true;
  EXPECT_EQ(plainText(ghostValueLabel(whole, -15.0 * std::acos(-1.0) / 180.0)),
            "\u03c6 = -15\u00b0");
}

TEST(ElementStyle, DashPatternsCutLinesIntoTheirPieces) {
  // A 30 px line with the pattern [6, 4]: dashes at 0-6, 10-16, 20-26.
  ScreenPolyline line;
  line.half_width = 1;
  line.length = 30;
  line.dash_pattern = {6, 4};
  line.runs.push_back({{{0.0f, 0.0f}, {30.0f, 0.0f}}, {0.0f, 0.0f}, {0.0f, 30.0f}});
  const auto pieces = dashes(line);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_NEAR(pieces[1].px.front().x(), 10.0f, 1e-4f);
  EXPECT_NEAR(pieces[1].px.back().x(), 16.0f, 1e-4f);
  EXPECT_NEAR(pieces[2].px.back().x(), 26.0f, 1e-4f);
}

}  // namespace
}  // namespace kinviz::render
