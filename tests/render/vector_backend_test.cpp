#include "render/vector_backend.hpp"

#include <gtest/gtest.h>

#include <string>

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

std::string svg(const DrawList& list, double dpi = 96) {
  const std::vector<std::uint8_t> bytes = renderVector(list, {VectorFormat::Svg, dpi});
  return {bytes.begin(), bytes.end()};
}

TEST(VectorBackend, SvgHasThePageSizeBackgroundAndGlyphs) {
  const std::string doc = svg(figure());
  EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
  EXPECT_NE(doc.find("width=\"240pt\" height=\"150pt\""), std::string::npos) << doc.substr(0, 300);
  EXPECT_NE(doc.find("fill:rgb(100%,0%,0%)"), std::string::npos) << "no red background";
  EXPECT_NE(doc.find("xlink:href=\"#glyph"), std::string::npos) << "no glyphs";
  EXPECT_EQ(doc.find("<image"), std::string::npos) << "a raster fallback in the SVG";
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
}

}  // namespace
}  // namespace kinviz::render
