// Cropping a finished picture (render/framing/crop.hpp): the content box is the ink of every item
// and label (the ground grid left out), the crop rectangle whole pixels around it, and a cropped
// image the picture's pixels with background beyond the picture.

#include "render/framing/crop.hpp"

#include <gtest/gtest.h>

#include "render/finish/picture.hpp"

namespace kinviz::render {
namespace {

DrawList picture() {
  DrawList list;
  list.width = 400;
  list.height = 300;
  list.camera.half_height = 5.0f;  // 30 px per unit, the origin at (200, 150)
  Marker m;
  m.position = {-2, 1, 0};  // (140, 120)
  m.size_px = 10;           // radius 5, outline 1
  list.markers.push_back(m);
  Polyline grid;
  grid.points = {{-100, 0, 0}, {100, 0, 0}};
  grid.backdrop = true;
  list.polylines.push_back(grid);
  Polyline line;
  line.points = {{0, -1, 0}, {3, -1, 0}};  // (200, 180) to (290, 180)
  line.width_px = 4;
  list.polylines.push_back(line);
  finishPicture(list);
  return list;
}

TEST(Crop, TheContentBoxIsTheInkOfTheItemsWithoutTheBackdrop) {
  const std::optional<Box2> box = contentBox(picture());
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->x0, 134.0f, 1e-3f);
  EXPECT_NEAR(box->y0, 114.0f, 1e-3f);
  EXPECT_NEAR(box->x1, 292.0f, 1e-3f);
  EXPECT_NEAR(box->y1, 182.0f, 1e-3f);
}

TEST(Crop, ALabelCountsWithItsHaloAndThePictureClipsTheBox) {
  DrawList list = picture();
  Text t;
  t.spans = {{"far right", Script::Normal, false, false}};
  t.anchor = {20, 0, 0};  // beyond the right edge: kept inside the image
  t.size_px = 20;
  list.texts.push_back(t);
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 1u);
  const FinishedLabel& label = list.finished.labels[0];
  const std::optional<Box2> box = contentBox(list);
  ASSERT_TRUE(box);
  EXPECT_FLOAT_EQ(box->x1, std::min(400.0f, label.ink.x1 + label.halo_px));
  EXPECT_LE(box->y0, label.ink.y0 - label.halo_px + 1e-3f);
  // Nothing but the backdrop: no content.
  DrawList empty;
  empty.polylines = {list.polylines[0]};
  finishPicture(empty);
  EXPECT_FALSE(contentBox(empty));
  EXPECT_EQ(cropRectOf(empty, 10), (CropRect{0, 0, empty.width, empty.height}));
}

TEST(Crop, TheRectangleIsWholePixelsAroundTheContentWithTheMargin) {
  EXPECT_EQ(cropRect({134.0f, 114.0f, 292.0f, 182.0f}, 12), (CropRect{122, 102, 182, 92}));
  EXPECT_EQ(cropRect({10.4f, 20.6f, 30.2f, 40.9f}, 0), (CropRect{10, 20, 21, 21}));
  EXPECT_EQ(cropRect({5, 5, 5, 5}, 0).width, 1);
  EXPECT_EQ(cropRectOf(picture(), 12), (CropRect{122, 102, 182, 92}));
}

TEST(Crop, ACroppedImageKeepsItsPixelsAndPadsWithTheBackground) {
  Image image(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = std::uint8_t(10 * x), p[1] = std::uint8_t(10 * y), p[2] = 7, p[3] = 255;
    }
  const Image inner = cropImage(image, {1, 1, 2, 2}, {}, false);
  ASSERT_EQ(inner.width, 2);
  ASSERT_EQ(inner.height, 2);
  EXPECT_EQ(inner.pixel(0, 0)[0], 10);
  EXPECT_EQ(inner.pixel(1, 1)[1], 20);
  const Image padded = cropImage(image, {-1, 0, 6, 3}, {1, 0.5f, 0, 1}, false);
  EXPECT_EQ(std::vector<int>(padded.pixel(0, 0), padded.pixel(0, 0) + 4),
            (std::vector<int>{255, 128, 0, 255}));
  EXPECT_EQ(padded.pixel(1, 0)[0], 0);  // the image's first column
  EXPECT_EQ(padded.pixel(5, 2)[3], 255);
  const Image clear = cropImage(image, {-1, 0, 6, 3}, {1, 0.5f, 0, 1}, true);
  EXPECT_EQ(std::vector<int>(clear.pixel(0, 0), clear.pixel(0, 0) + 4),
            (std::vector<int>{0, 0, 0, 0}));
}

}  // namespace
}  // namespace kinviz::render
