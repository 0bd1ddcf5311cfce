// A vector vanishing on screen loses its label, and in an animation gets it back only once it
// is clearly longer again (label_vanishing_vector.hpp). On the CPU: the finished picture.

#include "render/finish/labels/label_vanishing_vector.hpp"

#include <gtest/gtest.h>

#include "render/finish/picture.hpp"
#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

// A 400 x 300 orthographic picture, 100 px per world unit, with one arrow `px` pixels long to
// the right of the centre and a label at its head naming it.
DrawList oneArrow(float px, Quantity quantity) {
  DrawList list = orthographicPicture(400, 300);
  Arrow a;
  a.tail = {0, 0, 0};
  a.head = {px / 100.0f, 0, 0};
  a.quantity = quantity;
  list.arrows.push_back(a);
  Text t;
  t.spans = {{"v", Script::Normal, false, false}};
  t.anchor = a.head;
  t.offset_px = {8, -8};
  t.names = {ItemKind::Arrow, 0};
  list.texts.push_back(t);
  return list;
}

std::size_t labels(float px, LabelHistory* history, Quantity q = Quantity::Velocity) {
  DrawList list = oneArrow(px, q);
  finishPicture(list, history);
  return list.finished.labels.size();
}

TEST(VanishingVector, AShortVectorIsNotLabelledAndComesBackOnlyClearlyLonger) {
  EXPECT_EQ(labels(20.0f, nullptr), 1u);
  EXPECT_EQ(labels(kUnlabelledVectorPx - 1.0f, nullptr), 0u);
  EXPECT_EQ(labels(kUnlabelledVectorPx + 1.0f, nullptr), 1u);  // a still: the one threshold
  // An animation: it shrinks and grows again.
  LabelHistory h;
  EXPECT_EQ(labels(20.0f, &h), 1u);
  EXPECT_EQ(labels(kUnlabelledVectorPx + 1.0f, &h), 1u);
  EXPECT_EQ(labels(kUnlabelledVectorPx - 1.0f, &h), 0u);
  EXPECT_EQ(labels(kUnlabelledVectorPx + 1.0f, &h), 0u);  // not back yet: no blinking
  EXPECT_EQ(labels(kRelabelledVectorPx - 0.5f, &h), 0u);
  EXPECT_EQ(labels(kRelabelledVectorPx + 0.5f, &h), 1u);
  EXPECT_EQ(labels(kUnlabelledVectorPx + 1.0f, &h), 1u);
}

TEST(VanishingVector, FrameAxesAndPositionsKeepTheirLabels) {
  EXPECT_EQ(labels(4.0f, nullptr, Quantity::FrameAxis), 1u);
  EXPECT_EQ(labels(4.0f, nullptr, Quantity::Position), 1u);
  EXPECT_EQ(labels(4.0f, nullptr, Quantity::AngularVelocity), 0u);
  EXPECT_EQ(labels(4.0f, nullptr, Quantity::Acceleration), 0u);
}

}  // namespace
}  // namespace kinviz::render
