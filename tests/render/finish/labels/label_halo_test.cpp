#include "render/finish/labels/label_halo.hpp"

#include <gtest/gtest.h>

namespace kinviz::render {
namespace {

TEST(LabelHalo, OpaqueBackgroundGetsAWideHaloInTheThemesColour) {
  DrawList list;
  Text t;
  t.halo_color = {1, 1, 1, 0.9f};
  const LabelHalo h = labelHalo(t, list, 20.0f);
  EXPECT_FLOAT_EQ(h.px, kHaloPerSize * 20.0f);
  EXPECT_FLOAT_EQ(h.color.a, 0.9f);
}

TEST(LabelHalo, TransparentPictureGetsOnlyAThinOutline) {
  DrawList list;
  list.transparent = true;
  Text t;
  t.halo_color = {1, 1, 1, 0.9f};
  const LabelHalo h = labelHalo(t, list, 20.0f);
  EXPECT_FLOAT_EQ(h.px, kThinHaloPerSize * 20.0f);
  EXPECT_LT(h.px, 0.5f * kHaloPerSize * 20.0f);
  EXPECT_LE(h.color.a, kThinHaloAlpha);
  EXPECT_FLOAT_EQ(h.color.r, 1.0f);
}

TEST(LabelHalo, NoHaloWhenTheTextAsksForNone) {
  DrawList list;
  Text t;
  t.halo = false;
  EXPECT_EQ(labelHalo(t, list, 20.0f).px, 0.0f);
  list.transparent = true;
  EXPECT_EQ(labelHalo(t, list, 20.0f).px, 0.0f);
}

}  // namespace
}  // namespace kinviz::render
