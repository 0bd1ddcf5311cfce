#include "kinematics/scene/scene_panels.hpp"

#include <gtest/gtest.h>

#include <string>

namespace kinviz {
namespace {

const char* kScene = R"yaml(frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
  - name: B
    parent: A
    joint: {type: revolute, axis: z, coordinate: r, motion: "t"}
time: {start: 0, end: 2}
parameters: {half: 0.5}
panels:
  title: "Two turns"
  columns: 2
  hide: [grid]
  list:
    - {time: 0, frames: [I], caption: "I"}
    - {time: half, frames: [A], ghost: [I], arrow: "R_z(q)", hide: [labels], azimuth: 10}
    - {time: 2, ghost: [A, B], elevation: -30}
)yaml";

TEST(ScenePanels, AreResolvedIntoTheScene) {
  const Scene scene = parseScene(kScene, "panels.yaml");
  const ScenePanels& p = scene.panels;
  EXPECT_EQ(p.title, "Two turns");
  EXPECT_EQ(p.columns, 2);
  ASSERT_EQ(p.panels.size(), 3u);
  EXPECT_EQ(p.panels[0].time, 0.0);
  ASSERT_TRUE(p.panels[0].frames);
  EXPECT_EQ(*p.panels[0].frames, std::vector<int>{0});
  EXPECT_EQ(p.panels[0].caption, "I");
  EXPECT_FALSE(p.panels[0].arrow);
  EXPECT_EQ(p.panels[1].time, 0.5);  // an expression of the parameters
  EXPECT_EQ(*p.panels[1].frames, std::vector<int>{scene.model.frameIndex("A")});
  EXPECT_EQ(p.panels[1].ghosts, std::vector<int>{0});
  EXPECT_EQ(p.panels[1].arrow, std::optional<std::string>("R_z(q)"));
  EXPECT_EQ(p.panels[1].azimuth_deg, std::optional<double>(10));
  // The figure's hide, then the panel's own, each with its place in the file.
  ASSERT_EQ(p.panels[1].hide.size(), 2u);
  EXPECT_EQ(p.panels[1].hide[0].first, "grid");
  EXPECT_EQ(p.panels[1].hide[0].second.line, 12);
  EXPECT_EQ(p.panels[1].hide[1].first, "labels");
  EXPECT_FALSE(p.panels[2].frames);  // the scene's show.frames
  EXPECT_EQ(p.panels[2].ghosts.size(), 2u);
  EXPECT_EQ(p.panels[2].elevation_deg, std::optional<double>(-30));
}

TEST(ScenePanels, APanelHasAnnotationsOfItsOwn) {
  const Scene scene = parseScene(R"yaml(frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: q, motion: "t"}
time: {start: 0, end: 1}
annotations: [{type: text, text: "every panel", image: top_left}]
panels:
  list:
    - {time: 0}
    - time: 1
      annotations:
        - {type: angle, from: I.x, to: A.x, label: q, radius: 0.4}
        - {type: caption, text: "this panel"}
)yaml",
                                 "own.yaml");
  // The scene's annotations stay the scene's (drawn in every panel); each panel keeps its own.
  ASSERT_EQ(scene.annotations.size(), 1u);
  ASSERT_EQ(scene.panels.panels.size(), 2u);
  EXPECT_TRUE(scene.panels.panels[0].annotations.empty());
  const std::vector<Annotation>& own = scene.panels.panels[1].annotations;
  ASSERT_EQ(own.size(), 2u);
  EXPECT_EQ(own[0].type, AnnotationType::Angle);
  EXPECT_EQ(own[0].label, "q");
  EXPECT_EQ(own[0].size, 0.4);
  EXPECT_EQ(own[0].to_dir.frame, scene.model.frameIndex("A"));
  EXPECT_EQ(own[0].where.line, 11);
  EXPECT_EQ(own[1].type, AnnotationType::Caption);
}

TEST(ScenePanels, AreEmptyWithoutTheKey) {
  const Scene scene = parseScene("frames:\n  - name: A\n", "plain.yaml");
  EXPECT_TRUE(scene.panels.panels.empty());
}

void expectError(const std::string& yaml, const std::string& message) {
  try {
    parseScene(yaml, "s.yaml");
    FAIL() << "no error, expected " << message;
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(ScenePanels, BadInputIsASceneErrorAtItsPlace) {
  const std::string head = "frames:\n  - name: A\ntime: {start: 0, end: 1}\n";
  expectError(head + "panels:\n  list: []\n",
              "s.yaml:5:9: panels list must be a list of panels {time, frames, caption, ...}");
  expectError(head + "panels:\n  list:\n    - {time: 0, ghost: [X]}\n",
              "s.yaml:6:25: panel ghost frame 'X' is not a frame, expected one of: I, A");
  expectError(head + "panels:\n  list:\n    - {time: 0, elevation: 95}\n",
              "s.yaml:6:28: panel elevation must be between -90 and 90 degrees");
  expectError(head + "panels:\n  list:\n    - {time: t}\n",
              "s.yaml:6:14: panel time must not depend on time t");
  expectError(head + "panels:\n  list:\n    - {time: 0, frames: I}\n",
              "s.yaml:6:25: panel frames must be a list of names, e.g. [I, B]");
  // A panel's own annotations are checked as the scene's, at their place.
  expectError(head +
                  "panels:\n  list:\n    - {time: 0, annotations: [{type: angle, from: I.x, "
                  "to: Q.x}]}\n",
              "s.yaml:6:60: angle annotation to frame 'Q' is not a frame");
  expectError(head + "panels:\n  list:\n    - {time: 0, annotations: {type: text}}\n",
              "s.yaml:6:30: annotations must be a list of {type: ..., ...} mappings");
}

}  // namespace
}  // namespace kinviz
