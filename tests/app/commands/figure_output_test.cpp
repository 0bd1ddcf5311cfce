#include "app/commands/figure_output.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "app/io/atomic_file.hpp"

namespace kinviz {
namespace {

using kinviz::test_support::TempDir;

TEST(FigureOutput, FormatByExtensionInAnyCase) {
  EXPECT_EQ(figureFormatForPath("a/b.png"), FigureFormat::Png);
  EXPECT_EQ(figureFormatForPath("fig.SVG"), FigureFormat::Svg);
  EXPECT_EQ(figureFormatForPath("x.Pdf"), FigureFormat::Pdf);
}

TEST(FigureOutput, OtherExtensionsAreRejectedNamingTheAcceptedOnes) {
  for (const char* path : {"x.jpg", "x.bmp", "x", "x.png.gz", "dir.svg/x"}) {
    try {
      figureFormatForPath(path);
      ADD_FAILURE() << path << " accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(".png, .svg or .pdf"), std::string::npos) << what;
    }
  }
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FigureOutput, WritesSvgAndPdfAtomically) {
  TempDir dir;
  render::DrawList list;
  list.width = 64;
  list.height = 32;
  render::Polyline line;
  line.points = {{-1, 0, 0}, {1, 0, 0}};
  list.polylines.push_back(line);
  writeVectorFigure(dir.path() / "f.svg", list, FigureFormat::Svg, 96);
  writeVectorFigure(dir.path() / "f.pdf", list, FigureFormat::Pdf, 72);
  EXPECT_EQ(dir.fileCount(), 2u);  // no temporary left
  const std::string svg = slurp(dir.path() / "f.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"48pt\" height=\"24pt\""), std::string::npos) << svg.substr(0, 300);
  const std::string pdf = slurp(dir.path() / "f.pdf");
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 64 32 ]"), std::string::npos);
  EXPECT_THROW(writeVectorFigure(dir.path() / "f.png", list, FigureFormat::Png, 96),
               std::invalid_argument);
  EXPECT_THROW(writeVectorFigure(dir.path() / "missing" / "f.svg", list, FigureFormat::Svg, 96),
               IoError);
  EXPECT_EQ(dir.fileCount(), 2u);
}

}  // namespace
}  // namespace kinviz
