// The circle diagram of the six-bar's Kennedy construction: six links as points on a circle,
// every known centre a chord between its two links (the 7 pins, then the 8 secondary centres in
// the order found, numbered), up to the step asked for.
#include "render/graphical/circle_diagram_picture.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "kinematics/multibody/evaluate.hpp"

namespace kinviz::render {
namespace {

/// The straight two-point lines of the list (the chords), and the numbers written on it.
struct Drawn {
  int chords = 0;
  std::set<std::string> words;
};

Drawn drawn(const DrawList& list) {
  Drawn d;
  for (const Polyline& p : list.polylines) d.chords += p.points.size() == 2;
  for (const Text& t : list.texts)
    for (const TextSpan& x : t.spans) d.words.insert(x.text);
  return d;
}

TEST(CircleDiagram, SixBarHasAChordPerCentreAndTheStepsNumbered) {
  const Scene s = loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/six_bar.yaml");
  Data d(s.model);
  evaluate(s.model, d, 0.4);
  const KennedyConstruction k = kennedyConstruction(s.model, d, s.graphical.instant_centres);
  ASSERT_EQ(k.order.size(), 8u);
  PolygonPictureStyle style;
  style.width = 600;
  style.height = 1000;
  const Drawn all = drawn(circleDiagramPicture(s, k, style));
  EXPECT_EQ(all.chords, 15);
  for (const char* w : {"1", "2", "3", "4", "5", "6", "8", "circle diagram", "7 primary, 8 found"})
    EXPECT_TRUE(all.words.count(w)) << w;
  // The primary centres alone: the 7 pins.
  const Drawn first = drawn(circleDiagramPicture(s, k, style, 0));
  EXPECT_EQ(first.chords, 7);
  EXPECT_TRUE(first.words.count("step 0 of 8"));
  // After step 3: 10 chords and the two Kennedy triangles of the last step (three-point lines).
  const DrawList third = circleDiagramPicture(s, k, style, 3);
  EXPECT_EQ(drawn(third).chords, 10);
  int triangles = 0;
  for (const Polyline& p : third.polylines) triangles += p.points.size() == 3;
  EXPECT_EQ(triangles, 2);
}

}  // namespace
}  // namespace kinviz::render
