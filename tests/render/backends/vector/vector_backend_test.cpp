#include "render/backends/vector/vector_backend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace kinviz::render {
namespace {

DrawList figure() {
  DrawList list;
  list.width = 320;
  list.height = 200;
  list.background = {1, 0, 0, 1};
  Mesh box;
  box.size = {1, 1, 1};
  box.color = {0.2f, 0.4f, 0.8f, 1};
  list.meshes.push_back(box);
  Arrow a;
  a.head = {1.5f, 0.5f, 0};
  list.arrows.push_back(a);
  Marker m;
  m.shape = MarkerShape::Icr;
  list.markers.push_back(m);
  Text t;
  t.spans = {{"v", Script::Normal, true, false}, {"P", Script::Subscript, false, false}};
  t.anchor = {1.5f, 0.5f, 0};
  list.texts.push_back(t);
  return list;
}

std::string svg(const DrawList& list, double dpi = 96, SvgText text = SvgText::Text) {
  VectorOptions options{VectorFormat::Svg, dpi};
  options.svg_text = text;
  const std::vector<std::uint8_t> bytes = renderVector(list, options);
  return {bytes.begin(), bytes.end()};
}

TEST(VectorBackend, SvgHasThePageSizeBackgroundAndText) {
  const std::string doc = svg(figure());
  EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
  EXPECT_NE(doc.find("width=\"240pt\" height=\"150pt\""), std::string::npos) << doc.substr(0, 300);
  EXPECT_NE(doc.find("fill:rgb(100%,0%,0%)"), std::string::npos) << "no red background";
  EXPECT_NE(doc.find("<text"), std::string::npos) << "no text";
  EXPECT_EQ(doc.find("xlink:href=\"#glyph"), std::string::npos) << "glyph outlines";
  EXPECT_EQ(doc.find("<image"), std::string::npos) << "a raster fallback in the SVG";
  // The glyphs' outlines instead when asked for.
  const std::string outlines = svg(figure(), 96, SvgText::Outlines);
  EXPECT_NE(outlines.find("xlink:href=\"#glyph"), std::string::npos) << "no glyphs";
  EXPECT_EQ(outlines.find("<text"), std::string::npos);
  // Another dpi changes the page, not the drawing.
  EXPECT_NE(svg(figure(), 192).find("width=\"120pt\" height=\"75pt\""), std::string::npos);
}

TEST(VectorBackend, TransparentHasNoBackground) {
  DrawList list = figure();
  list.transparent = true;
  EXPECT_EQ(svg(list).find("fill:rgb(100%,0%,0%)"), std::string::npos);
}

TEST(VectorBackend, PdfIsAPdfWithEmbeddedFonts) {
  const std::vector<std::uint8_t> bytes = renderVector(figure(), {VectorFormat::Pdf, 72});
  const std::string doc(bytes.begin(), bytes.end());
  EXPECT_EQ(doc.rfind("%PDF", 0), 0u);
  EXPECT_NE(doc.find("/MediaBox [ 0 0 320 200 ]"), std::string::npos);
  EXPECT_NE(doc.find("DejaVuSans"), std::string::npos);
  EXPECT_NE(doc.find("/FontFile2"), std::string::npos) << "the TrueType font is not embedded";
  EXPECT_NE(doc.find("/ToUnicode"), std::string::npos) << "text cannot be extracted";
}

TEST(VectorBackend, RejectsBadSizesScalesAndDpi) {
  DrawList list = figure();
  EXPECT_THROW(renderVector(list, {VectorFormat::Svg, 0}), std::invalid_argument);
  list.scale = 0;
  EXPECT_THROW(renderVector(list, {}), std::invalid_argument);
  list = figure();
  list.width = 9000;
  EXPECT_THROW(renderVector(list, {}), std::invalid_argument);
  EXPECT_STREQ(vectorFormatName(VectorFormat::Pdf), "pdf");
  EXPECT_THROW(renderRaster(list), std::invalid_argument);
}

// Counts the pixels of `image` that are not `rgba`.
int pixelsOtherThan(const Image& image, std::array<std::uint8_t, 4> rgba) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      n += !std::equal(rgba.begin(), rgba.end(), p);
    }
  }
  return n;
}

TEST(VectorBackend, RasterHasTheListsSizeBackgroundAndDrawing) {
  const Image image = renderRaster(figure());
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 200);
  ASSERT_EQ(image.rgba.size(), 320u * 200u * 4u);
  const std::uint8_t* corner = image.pixel(0, 0);
  EXPECT_EQ(std::vector<int>(corner, corner + 4), (std::vector<int>{255, 0, 0, 255}));
  // The box, arrow, marker and label cover a good part of the picture.
  EXPECT_GT(pixelsOtherThan(image, {255, 0, 0, 255}), 320 * 200 / 50);
}

TEST(VectorBackend, RasterIsStraightAlpha) {
  DrawList list = figure();
  list.transparent = true;
  const Image clear = renderRaster(list);
  const std::uint8_t* corner = clear.pixel(0, 0);
  EXPECT_EQ(std::vector<int>(corner, corner + 4), (std::vector<int>{0, 0, 0, 0}));
  int opaque = 0;
  for (std::size_t i = 3; i < clear.rgba.size(); i += 4) opaque += clear.rgba[i] == 255;
  EXPECT_GT(opaque, 320 * 200 / 50) << "the opaque box is not opaque";
  // A half-transparent background keeps its colour, not the colour times its alpha.
  list.transparent = false;
  list.background = {1, 0.5f, 0, 0.5f};
  const Image half = renderRaster(list);
  const std::uint8_t* p = half.pixel(0, 0);
  EXPECT_EQ(p[0], 255);
  EXPECT_NEAR(p[1], 128, 2);
  EXPECT_EQ(p[2], 0);
  EXPECT_NEAR(p[3], 128, 1);
}

TEST(VectorBackend, ACropIsThePageAndTheRasterOfThatRectangle) {
  VectorOptions o{VectorFormat::Svg, 96};
  o.crop = CropRect{40, 20, 100, 60};
  const std::vector<std::uint8_t> doc = renderVector(figure(), o);
  EXPECT_NE(std::string(doc.begin(), doc.end()).find("width=\"75pt\" height=\"45pt\""),
            std::string::npos);
  o.format = VectorFormat::Pdf;
  o.dpi = 72;
  const std::vector<std::uint8_t> pdf = renderVector(figure(), o);
  EXPECT_NE(std::string(pdf.begin(), pdf.end()).find("/MediaBox [ 0 0 100 60 ]"),
            std::string::npos);
  // The cropped raster is that rectangle of the whole one, pixel for pixel.
  const Image whole = renderRaster(figure());
  const Image part = renderRaster(figure(), {40, 20, 100, 60});
  ASSERT_EQ(part.width, 100);
  ASSERT_EQ(part.height, 60);
  int different = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 100; ++x)
      different += !std::equal(part.pixel(x, y), part.pixel(x, y) + 4, whole.pixel(x + 40, y + 20));
  EXPECT_EQ(different, 0);
  // Beyond the picture: background, nothing drawn there.
  const Image beyond = renderRaster(figure(), {300, 180, 40, 40});
  const std::uint8_t* outside = beyond.pixel(39, 39);
  EXPECT_EQ(std::vector<int>(outside, outside + 4), (std::vector<int>{255, 0, 0, 255}));
  EXPECT_THROW(renderRaster(figure(), {0, 0, 0, 10}), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
