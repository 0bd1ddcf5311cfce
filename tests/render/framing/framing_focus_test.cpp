// A still framed on one part of the mechanism (`camera: {focus: FRAME}`,
// render/framing/framing_focus.hpp): the part and its ICR fill the figure, the path runs out of it
// as context, and nothing of the context is labelled at the border. On the bicycle example, whose
// car is framed this way, and the quadrotors, framed on their body; their animations keep the whole
// motion in view.

#include "render/framing/framing_focus.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/finish/picture.hpp"
#include "render/framing/crop.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"
#include "tests/render/finished_still.hpp"

namespace kinviz::render {
namespace {

namespace fs = std::filesystem;

Scene example(const std::string& name) {
  return loadSceneFile(
      (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml")).string());
}

Scene bicycle() {
  return example("bicycle");
}

ViewOptions slide() {
  ViewOptions o;
  o.width = 960;
  o.height = 600;
  return o;
}

// The still figure of `scene` at its figure time, finished.
DrawList figure(const Scene& scene, const ViewOptions& o) {
  return finishedStill(scene, o);
}

// The distance in pixels between two points of the scene in the picture.
float pixelsBetween(const Scene& scene, const DrawList& list, const std::string& a,
                    const std::string& b) {
  Data now(scene.model);
  evaluate(scene.model, now, scene.figure_times.back());
  const auto at = [&](const std::string& name) {
    for (std::size_t p = 0; p < scene.model.points.size(); ++p)
      if (scene.model.points[p].name == name)
        return list.camera.project(pointState(scene.model, now, int(p)).I_r_OP.cast<float>(),
                                   list.width, list.height);
    ADD_FAILURE() << "no point " << name;
    return Eigen::Vector3f(0, 0, 0);
  };
  return (at(a) - at(b)).head<2>().norm();
}

bool offImage(const Eigen::Vector2f& p, const DrawList& list) {
  return p.x() < 0 || p.y() < 0 || p.x() > float(list.width) || p.y() > float(list.height);
}

TEST(FramingFocus, TheFocusIsAFrameAndWhatItCarries) {
  const Scene s = bicycle();
  ASSERT_TRUE(s.camera.focus);
  const int car = *s.camera.focus;
  EXPECT_EQ(s.model.frames[std::size_t(car)].name, "car");
  for (const char* name : {"car", "rear", "fork", "front"})
    EXPECT_TRUE(inFocus(s.model, car, s.model.frameIndex(name))) << name;
  EXPECT_FALSE(inFocus(s.model, car, 0));
  EXPECT_TRUE(inFocus(s.model, 0, s.model.frameIndex("front")));  // I carries everything

  const Scene f = focusedScene(s, car);
  ASSERT_EQ(f.show.frames.size(), 2u);  // car and fork; not I
  EXPECT_EQ(f.show.frames[0], car);
  EXPECT_EQ(f.show.velocity.size(), 2u);
  EXPECT_EQ(f.show.icr.size(), 1u);
  EXPECT_TRUE(f.show.traces.empty());  // the path is context
  EXPECT_EQ(f.bodies.size(), s.bodies.size());
}

TEST(FramingFocus, TheVehicleAndItsIcrFillTheStillAndThePathRunsOut) {
  const Scene focused = bicycle();
  Scene whole = focused;
  whole.camera.focus.reset();
  const DrawList near = figure(focused, slide());
  const DrawList far = figure(whole, slide());

  // The wheelbase reads at slide size: over a third of the image height, three times larger
  // than with the whole path framed.
  const float wheelbase = pixelsBetween(focused, near, "R", "F");
  EXPECT_GT(wheelbase, 0.33f * float(near.height));
  EXPECT_GT(wheelbase, 3.0f * pixelsBetween(whole, far, "R", "F"));

  // The car's solids, its velocity arrows and its ICR are inside the image (with the margin).
  const float margin = float(focused.camera.margin) * float(std::min(near.width, near.height));
  const Box2 inner{margin - 1, margin - 1, float(near.width) - margin + 1,
                   float(near.height) - margin + 1};
  const auto inside = [&](const Eigen::Vector2f& p) {
    return p.x() >= inner.x0 && p.y() >= inner.y0 && p.x() <= inner.x1 && p.y() <= inner.y1;
  };
  // (A solid's hull here is its projected bounding box, larger than what it draws.)
  for (const ScreenSolid& s : near.finished.solids)
    for (const Eigen::Vector2f& p : s.hull) EXPECT_FALSE(offImage(p, near)) << p.transpose();
  int icrs = 0;
  for (std::size_t k = 0; k < near.markers.size(); ++k) {
    if (near.markers[k].shape != MarkerShape::Icr) continue;
    ++icrs;
    EXPECT_TRUE(inside(near.finished.markers[k].centre));
  }
  EXPECT_EQ(icrs, 1);
  bool icr_label = false;
  for (const FinishedLabel& l : near.finished.labels) {
    const std::string text = plainText(near.texts[std::size_t(l.text)].spans);
    icr_label |= text == "ICR";
    // The inertial triad is off the picture: none of its labels is kept inside at the border.
    EXPECT_TRUE(text != "x_I" && text != "y_I" && text != "I") << text;
  }
  EXPECT_TRUE(icr_label);
  // The velocity arrows, with their heads, are on the picture.
  for (const FinishedLabel& l : near.finished.labels) {
    const Text& t = near.texts[std::size_t(l.text)];
    if (t.names.kind != ItemKind::Arrow || plainText(t.spans).rfind("v_", 0) != 0) continue;
    const ScreenArrow& a = near.finished.arrows[std::size_t(t.names.index)];
    EXPECT_TRUE(inside(a.tail) && inside(a.tip)) << plainText(t.spans);
  }

  // The path is context: drawn, and it runs out of the image (the whole path fits without
  // focus).
  const auto runsOut = [](const DrawList& list) {
    int out = 0;
    for (const ScreenPolyline& l : list.finished.polylines)
      for (const auto& run : l.runs)
        for (const Eigen::Vector2f& p : run.px) out += offImage(p, list) ? 1 : 0;
    return out;
  };
  EXPECT_GT(runsOut(near), 0);
  const std::optional<Box2> content = contentBox(far);
  ASSERT_TRUE(content);
  EXPECT_GT(content->x0, 1.0f);
  EXPECT_LT(content->x1, float(far.width) - 1.0f);
}

TEST(FramingFocus, AnAnimationKeepsTheWholeMotionInView) {
  for (const char* name : {"bicycle", "quadrotor_step", "quadrotor_flip"}) {
    SCOPED_TRACE(name);
    const Scene focused = example(name);
    Scene whole = focused;
    whole.camera.focus.reset();
    const SceneView a(focused, slide()), b(whole, slide());
    EXPECT_EQ(a.camera().half_height, b.camera().half_height);
    EXPECT_EQ(a.camera().target, b.camera().target);
    EXPECT_EQ(a.camera().eye, b.camera().eye);
    // The vehicle's origin is in the picture over the whole motion.
    const int body = focused.model.frameIndex(name == std::string("bicycle") ? "car" : "body");
    Data d(focused.model);
    for (double t = focused.model.start_time; t <= focused.model.end_time; t += 0.25) {
      evaluate(focused.model, d, t);
      const Eigen::Vector3f p = a.camera().project(
          frameState(focused.model, d, body).I_r_ON.cast<float>(), slide().width, slide().height);
      EXPECT_TRUE(p.x() > 0 && p.y() > 0 && p.x() < float(slide().width) &&
                  p.y() < float(slide().height))
          << "t = " << t;
    }
  }
}

TEST(FramingFocus, AFocusThatIsNotAFrameIsASceneError) {
  const std::string yaml =
      "frames:\n"
      "  - {name: F1, joint: {type: revolute, axis: z, motion: t}}\n"
      "camera: {focus: F2}\n";
  try {
    parseScene(yaml, "focus.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 17);
    EXPECT_NE(e.message().find("camera focus 'F2' is not a frame"), std::string::npos)
        << e.message();
  }
}

TEST(FramingFocus, QuadrotorStillsAreFramedOnTheVehicle) {
  // Every quadrotor example frames its still on the body (the thrust arrows f_1 ... f_4 of the
  // dynamics ones with it): the rotor arms read at slide size, and no two labels of the
  // picture overlap (they had room to spread over the vehicle).
  for (const char* name : {"quadrotor", "quadrotor_hover", "quadrotor_step", "quadrotor_flip"}) {
    SCOPED_TRACE(name);
    const Scene s = example(name);
    ASSERT_TRUE(s.camera.focus);
    EXPECT_EQ(s.model.frames[std::size_t(*s.camera.focus)].name, "body");
    const DrawList list = figure(s, slide());
    Data now(s.model);
    evaluate(s.model, now, s.figure_times.back());
    const auto at = [&](const char* frame) {
      const Eigen::Vector3d p = frameState(s.model, now, s.model.frameIndex(frame)).I_r_ON;
      return list.camera.project(p.cast<float>(), list.width, list.height);
    };
    // Rotors 1 and 3 are two arms (0.6 m) apart; 2 and 4 too, across the other arm.
    const float span = std::max((at("rotor1") - at("rotor3")).head<2>().norm(),
                                (at("rotor2") - at("rotor4")).head<2>().norm());
    EXPECT_GT(span, 0.4f * float(list.height));
    int thrusts = 0;
    for (std::size_t i = 0; i < list.finished.labels.size(); ++i) {
      const FinishedLabel& a = list.finished.labels[i];
      const std::string text = plainText(list.texts[std::size_t(a.text)].spans);
      thrusts += text.rfind("f_", 0) == 0 ? 1 : 0;
      for (std::size_t j = i + 1; j < list.finished.labels.size(); ++j) {
        const Box2& b = list.finished.labels[j].ink;
        EXPECT_FALSE(a.ink.x0 < b.x1 && b.x0 < a.ink.x1 && a.ink.y0 < b.y1 && b.y0 < a.ink.y1)
            << text << " / "
            << plainText(list.texts[std::size_t(list.finished.labels[j].text)].spans);
      }
    }
    EXPECT_EQ(thrusts, s.model.quadrotors.empty() ? 0 : 4);
  }
}

TEST(FramingFocus, AFocusWithAFixedEyeIsASceneError) {
  // The focused still is fitted to its part; a fixed eye or size would leave nothing to fit.
  for (const char* fixed : {"eye: [2, -2, 2]", "half_height: 1"}) {
    const std::string yaml = std::string("frames:\n") +
                             "  - {name: F1, joint: {type: revolute, axis: z, motion: t}}\n" +
                             "camera: {focus: F1, " + fixed + "}\n";
    try {
      parseScene(yaml, "focus.yaml");
      FAIL() << "no error: " << fixed;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.line(), 3);
      EXPECT_EQ(e.column(), 17);
      EXPECT_NE(e.message().find("not a fixed eye or half_height"), std::string::npos)
          << e.message();
    }
  }
}

}  // namespace
}  // namespace kinviz::render
