#include "app/io/png.hpp"
#include "app/io/input_files.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>
#include <unistd.h>
#include <zlib.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "app/io/atomic_file.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

render::Image makeTestImage(int w, int h, bool opaque, unsigned seed) {
  render::Image img(w, h);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      // Smooth gradients with a noisy band, so every filter gets exercised.
      p[0] = static_cast<std::uint8_t>(x * 255 / std::max(1, w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / std::max(1, h - 1));
      p[2] = (y % 7 < 2) ? static_cast<std::uint8_t>(rng()) : 200;
      p[3] = opaque ? 255 : static_cast<std::uint8_t>((x + 3 * y) % 256);
    }
  }
  return img;
}

// Decodes with libpng's simplified API (independent of our decoder) into RGBA8.
render::Image decodeWithLibpng(const std::vector<std::uint8_t>& bytes) {
  png_image pimg{};
  pimg.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_memory(&pimg, bytes.data(), bytes.size())) << pimg.message;
  pimg.format = PNG_FORMAT_RGBA;
  render::Image out(static_cast<int>(pimg.width), static_cast<int>(pimg.height));
  EXPECT_TRUE(png_image_finish_read(&pimg, nullptr, out.rgba.data(), 0, nullptr)) << pimg.message;
  return out;
}

using kinviz::test_support::TempDir;

struct SizeCase {
  int w, h;
  bool opaque;
};

class PngRoundTrip : public testing::TestWithParam<SizeCase> {};

TEST_P(PngRoundTrip, LibpngDecodesByteExactPixels) {
  const SizeCase c = GetParam();
  const render::Image img = makeTestImage(c.w, c.h, c.opaque, 42);
  for (PngFilter f :
       {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Paeth, PngFilter::Adaptive}) {
    for (int level : {0, 1, 2, 6}) {
      PngOptions opt;
      opt.filter = f;
      opt.level = level;
      const std::vector<std::uint8_t> bytes = encodePng(img, opt);
      // Colour type byte in IHDR: 2 = RGB for opaque images, 6 = RGBA otherwise.
      ASSERT_GT(bytes.size(), 26u);
      EXPECT_EQ(bytes[25], c.opaque ? 2 : 6);
      const render::Image back = decodeWithLibpng(bytes);
      ASSERT_EQ(back.width, c.w);
      ASSERT_EQ(back.height, c.h);
      ASSERT_EQ(back.rgba, img.rgba) << "filter " << static_cast<int>(f) << " level " << level;
      // Our own decoder agrees.
      EXPECT_EQ(decodePng(bytes).rgba, img.rgba);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, PngRoundTrip,
                         testing::Values(SizeCase{1, 1, true}, SizeCase{1, 1, false},
                                         SizeCase{3, 5, true}, SizeCase{17, 9, false},
                                         SizeCase{101, 33, true}, SizeCase{640, 480, false}),
                         [](const testing::TestParamInfo<SizeCase>& info) {
                           return std::to_string(info.param.w) + "x" +
                                  std::to_string(info.param.h) +
                                  (info.param.opaque ? "_opaque" : "_transparent");
                         });

// zlib's stream in pieces (each filtered and deflated on its own thread, joined with sync
// flushes and a combined checksum) decodes to the same pixels, for every filter, with more
// pieces than the dictionary's reach and more pieces than rows.
TEST_P(PngRoundTrip, ZlibInPiecesDecodesByteExactPixels) {
  const SizeCase c = GetParam();
  const render::Image img = makeTestImage(c.w, c.h, c.opaque, 7);
  PngEncoder encoder;  // reused: buffers from a larger call are kept
  for (PngFilter f : {PngFilter::Sub, PngFilter::Paeth, PngFilter::Adaptive}) {
    for (int level : {0, 1, 6, 9}) {
      for (int pieces : {1, 2, 3, 7, 64}) {
        PngOptions opt;
        opt.deflater = PngDeflater::Zlib;
        opt.filter = f;
        opt.level = level;
        opt.pieces = pieces;
        const std::span<const std::uint8_t> out = encoder.encode(img, opt);
        const std::vector<std::uint8_t> bytes(out.begin(), out.end());
        const std::string what = "filter " + std::to_string(static_cast<int>(f)) + " level " +
                                 std::to_string(level) + " pieces " + std::to_string(pieces);
        ASSERT_EQ(decodeWithLibpng(bytes).rgba, img.rgba) << what;
        EXPECT_EQ(decodePng(bytes).rgba, img.rgba) << what;
      }
    }
  }
}

TEST(Png, ZlibLevelsAndPiecesOutsideTheirRangesAreRejected) {
  const render::Image img = makeTestImage(8, 8, true, 3);
  PngOptions opt;
  opt.deflater = PngDeflater::Zlib;
  opt.level = 10;
  EXPECT_THROW(encodePng(img, opt), std::invalid_argument);
  opt.level = 1;
  opt.pieces = 0;
  EXPECT_THROW(encodePng(img, opt), std::invalid_argument);
  opt.pieces = 65;
  EXPECT_THROW(encodePng(img, opt), std::invalid_argument);
}

TEST(Png, FullHdRoundTripOpaqueAndTransparent) {
  for (bool opaque : {true, false}) {
    const render::Image img = makeTestImage(1920, 1080, opaque, 7);
    const std::vector<std::uint8_t> bytes = encodePng(img);
    const render::Image back = decodeWithLibpng(bytes);
    ASSERT_EQ(back.width, 1920);
    ASSERT_EQ(back.height, 1080);
    EXPECT_EQ(back.rgba, img.rgba);
  }
}

// One encoder reused across sizes, colour types and filters (its buffers keep their capacity)
// gives the same bytes as a fresh one each time.
TEST(Png, ReusedEncoderGivesTheBytesOfAFreshOne) {
  PngEncoder encoder;
  PngOptions adaptive;
  adaptive.filter = PngFilter::Adaptive;
  const struct {
    int w, h;
    bool opaque;
    PngOptions options;
  } cases[] = {{640, 360, true, {}},  {640, 360, false, {}},   {17, 300, true, adaptive},
               {1280, 720, true, {}}, {3, 2, false, adaptive}, {640, 360, true, {}}};
  unsigned seed = 0;
  for (const auto& c : cases) {
    const render::Image img = makeTestImage(c.w, c.h, c.opaque, ++seed);
    const std::span<const std::uint8_t> reused = encoder.encode(img, c.options);
    const std::vector<std::uint8_t> fresh = encodePng(img, c.options);
    ASSERT_EQ(std::vector<std::uint8_t>(reused.begin(), reused.end()), fresh)
        << c.w << "x" << c.h << (c.opaque ? " opaque" : " transparent");
    EXPECT_EQ(decodeWithLibpng(fresh).rgba, img.rgba);
  }
}

TEST(Png, RgbKeptAsRgbaWhenDropOpaqueAlphaIsOff) {
  const render::Image img = makeTestImage(8, 8, true, 1);
  PngOptions opt;
  opt.dropOpaqueAlpha = false;
  const std::vector<std::uint8_t> bytes = encodePng(img, opt);
  EXPECT_EQ(bytes[25], 6);
  EXPECT_EQ(decodeWithLibpng(bytes).rgba, img.rgba);
}

TEST(Png, RejectsBadImages) {
  render::Image empty;
  EXPECT_THROW(encodePng(empty), std::invalid_argument);
  render::Image bad(4, 4);
  bad.rgba.pop_back();
  EXPECT_THROW(encodePng(bad), std::invalid_argument);
  PngOptions opt;
  opt.level = 13;
  EXPECT_THROW(encodePng(render::Image(2, 2), opt), std::invalid_argument);
}

// libpng reads the pHYs chunk back: pixels per metre and the unit.
TEST(Png, DpiIsWrittenAsPhysChunk) {
  const render::Image img = makeTestImage(9, 5, true, 4);
  PngOptions opt;
  opt.dpi = 300;
  const std::vector<std::uint8_t> bytes = encodePng(img, opt);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  struct Reader {
    const std::vector<std::uint8_t>* bytes;
    std::size_t pos = 0;
  } reader{&bytes};
  png_set_read_fn(png, &reader, [](png_structp p, png_bytep out, png_size_t n) {
    auto* r = static_cast<Reader*>(png_get_io_ptr(p));
    std::memcpy(out, r->bytes->data() + r->pos, n);
    r->pos += n;
  });
  png_read_info(png, info);
  png_uint_32 x = 0, y = 0;
  int unit = -1;
  ASSERT_TRUE(png_get_pHYs(png, info, &x, &y, &unit));
  EXPECT_EQ(x, 11811u);  // 300 / 0.0254, rounded
  EXPECT_EQ(y, 11811u);
  EXPECT_EQ(unit, PNG_RESOLUTION_METER);
  png_destroy_read_struct(&png, &info, nullptr);
  // The pixels are unchanged, and without a dpi there is no pHYs chunk at all.
  EXPECT_EQ(decodeWithLibpng(bytes).rgba, img.rgba);
  const std::vector<std::uint8_t> plain = encodePng(img);
  const std::string text(plain.begin(), plain.end());
  EXPECT_EQ(text.find("pHYs"), std::string::npos);
  EXPECT_NE(std::string(bytes.begin(), bytes.end()).find("pHYs"), std::string::npos);
  opt.dpi = -1;
  EXPECT_THROW(encodePng(img, opt), std::invalid_argument);
}

// Writes a PNG with libpng itself in the given colour type / bit depth.
std::vector<std::uint8_t> encodeWithLibpng(int w, int h, int colorType, int bitDepth,
                                           const std::vector<std::uint8_t>& raw,
                                           const std::vector<png_color>& palette = {},
                                           const std::vector<png_byte>& trns = {}) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t n) {
        auto* v = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(p));
        v->insert(v->end(), data, data + n);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), bitDepth,
               colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) {
    png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  }
  if (!trns.empty()) {
    png_set_tRNS(png, info, trns.data(), static_cast<int>(trns.size()), nullptr);
  }
  png_write_info(png, info);
  const std::size_t rowBytes = raw.size() / static_cast<std::size_t>(h);
  for (int y = 0; y < h; ++y) {
    png_write_row(png, const_cast<png_bytep>(raw.data() + static_cast<std::size_t>(y) * rowBytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

TEST(PngDecode, GrayPaletteAndSixteenBit) {
  // 2x1 gray 8-bit
  {
    const auto bytes = encodeWithLibpng(2, 1, PNG_COLOR_TYPE_GRAY, 8, {10, 250});
    const render::Image img = decodePng(bytes);
    EXPECT_EQ(img.rgba, (std::vector<std::uint8_t>{10, 10, 10, 255, 250, 250, 250, 255}));
  }
  // 2x1 gray+alpha 16-bit (big-endian samples): 0x1234 -> 0x12, 0xff00 alpha -> 0xfe or 0xff
  {
    const auto bytes =
        encodeWithLibpng(1, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 16, {0x80, 0x00, 0xff, 0xff});
    const render::Image img = decodePng(bytes);
    EXPECT_EQ(img.rgba, (std::vector<std::uint8_t>{128, 128, 128, 255}));
  }
  // RGB 16-bit
  {
    const auto bytes =
        encodeWithLibpng(1, 1, PNG_COLOR_TYPE_RGB, 16, {0xff, 0xff, 0x00, 0x00, 0x40, 0x40});
    const render::Image img = decodePng(bytes);
    EXPECT_EQ(img.rgba, (std::vector<std::uint8_t>{255, 0, 64, 255}));
  }
  // Palette 2-bit with tRNS: pixels 0,1,2,1
  {
    const std::vector<png_color> pal = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    const std::vector<png_byte> trns = {0, 128};
    const auto bytes = encodeWithLibpng(4, 1, PNG_COLOR_TYPE_PALETTE, 2, {0b00011001}, pal, trns);
    const render::Image img = decodePng(bytes);
    EXPECT_EQ(img.rgba, (std::vector<std::uint8_t>{255, 0, 0, 0, 0, 255, 0, 128, 0, 0, 255, 255, 0,
                                                   255, 0, 128}));
  }
  // Gray 1-bit
  {
    const auto bytes = encodeWithLibpng(3, 1, PNG_COLOR_TYPE_GRAY, 1, {0b10100000});
    const render::Image img = decodePng(bytes);
    EXPECT_EQ(img.rgba,
              (std::vector<std::uint8_t>{255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255}));
  }
}

TEST(PngDecode, RejectsNonPngAndTruncated) {
  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'};
  try {
    decodePng(text, "a.png");
    FAIL() << "no exception";
  } catch (const PngFormatError& e) {
    EXPECT_STREQ(e.what(), "a.png: not a PNG file");
  }
  std::vector<std::uint8_t> bytes = encodePng(makeTestImage(30, 30, true, 3));
  bytes.resize(bytes.size() / 2);
  try {
    decodePng(bytes, "b.png");
    FAIL() << "no exception";
  } catch (const PngFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("b.png: invalid PNG"), std::string::npos) << e.what();
  }
}

// A PNG chunk: length, type, data, CRC (the length may lie).
void appendChunk(std::vector<std::uint8_t>& out, const char* type,
                 const std::vector<std::uint8_t>& data, std::uint32_t length) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(length >> s));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  const std::uint32_t crc = std::uint32_t(::crc32(0, body.data(), unsigned(body.size())));
  for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(crc >> s));
}

// The signature and an RGBA8 IHDR of the given size, then a small IDAT and IEND.
std::vector<std::uint8_t> headerClaiming(std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  for (std::uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) ihdr.push_back(std::uint8_t(v >> s));
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});
  appendChunk(out, "IHDR", ihdr, 13);
  const std::vector<std::uint8_t> idat = {0x78, 0x9c, 0x63, 0x60, 0, 0, 0, 2, 0, 1};
  appendChunk(out, "IDAT", idat, std::uint32_t(idat.size()));
  appendChunk(out, "IEND", {}, 0);
  return out;
}

std::string decodeError(const std::vector<std::uint8_t>& bytes) {
  try {
    decodePng(bytes, "x.png");
  } catch (const PngFormatError& e) {
    return e.what();
  }
  return "(decoded)";
}

TEST(PngDecode, HugeClaimedSizesAreRejectedBeforeAllocating) {
  // 30000x30000 would need 3.6 GB of pixels; 65536x65536 is past libpng's user limit.
  EXPECT_EQ(decodeError(headerClaiming(30000, 30000)),
            "x.png: invalid PNG: the image is 30000x30000 pixels, more than the limit of "
            "67108864 pixels (8192x8192)");
  EXPECT_NE(decodeError(headerClaiming(65536, 65536)).find("x.png: invalid PNG: "),
            std::string::npos);
  EXPECT_NE(decodeError(headerClaiming(100000, 1)).find("x.png: invalid PNG: "), std::string::npos);
  // 8192x8192 is allowed, but not from 10 bytes of image data (deflate expands at most 1032x).
  EXPECT_EQ(decodeError(headerClaiming(8192, 8192)),
            "x.png: invalid PNG: 10 bytes of image data cannot hold the 268443648 bytes the "
            "header asks for (truncated or corrupt file)");
  // A chunk that claims 2 GB in a 45-byte file.
  std::vector<std::uint8_t> bytes = headerClaiming(1, 1);
  bytes.resize(33);
  appendChunk(bytes, "tEXt", {'a', 'b', 'c', 'd'}, 0x7ffffff0u);
  EXPECT_EQ(decodeError(bytes),
            "x.png: invalid PNG: chunk 'tEXt' at byte 33 claims 2147483632 bytes but only 8 "
            "follow (truncated or corrupt file)");
}

TEST(PngFile, NonRegularFilesAreNotRead) {
  try {
    readPng("/dev/zero");
    FAIL() << "no exception";
  } catch (const PngFormatError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: not a regular file, expected a PNG file");
  }
}

TEST(PngFile, WriteThenReadBackAndNoTemporaryLeft) {
  TempDir dir;
  const render::Image img = makeTestImage(50, 40, false, 5);
  const fs::path file = dir.path() / "frame_0001.png";
  writePng(file, img);
  EXPECT_EQ(readPng(file).rgba, img.rgba);
  EXPECT_EQ(dir.fileCount(), 1u);
  // Overwrite in place: still one file, new content. (A file read is an input of the command,
  // which no output may replace, app/io/input_files.hpp: a new command forgets them.)
  forgetInputFiles();
  const render::Image img2 = makeTestImage(50, 40, true, 6);
  writePng(file, img2);
  EXPECT_EQ(readPng(file).rgba, img2.rgba);
  EXPECT_EQ(dir.fileCount(), 1u);
}

TEST(PngFile, MissingFileAndNotPngFileAreReported) {
  TempDir dir;
  try {
    readPng(dir.path() / "nope.png");
    FAIL() << "no exception";
  } catch (const PngFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.png: cannot read: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  const fs::path txt = dir.path() / "text.png";
  std::ofstream(txt) << "not an image";
  try {
    readPng(txt);
    FAIL() << "no exception";
  } catch (const PngFormatError& e) {
    EXPECT_EQ(std::string(e.what()), txt.string() + ": not a PNG file");
  }
}

TEST(PngFile, UnwritableFolderThrowsNamingFileAndReason) {
  TempDir dir;
  // A "folder" that is a regular file, and a folder that does not exist: both unwritable even
  // for a privileged user.
  const fs::path notADir = dir.path() / "plain_file";
  std::ofstream(notADir) << "x";
  const render::Image img = makeTestImage(4, 4, true, 1);
  try {
    writePng(notADir / "frame.png", img);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("frame.png"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Not a directory"), std::string::npos) << msg;
  }
  try {
    writePng(dir.path() / "missing" / "frame.png", img);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos);
  }
  EXPECT_EQ(dir.fileCount(), 1u);  // only plain_file
}

TEST(PngFile, FullDiskLeavesNoFileAndNoTemporary) {
  // A file-size limit makes write() fail part-way with EFBIG, as a full disk fails with ENOSPC.
  TempDir dir;
  const render::Image img = makeTestImage(300, 300, false, 9);
  struct rlimit old {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit lim = old;
  lim.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &lim), 0);
  std::string message;
  try {
    writePng(dir.path() / "big.png", img);
  } catch (const IoError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, oldHandler);
  EXPECT_NE(message.find("big.png: cannot write: File too large"), std::string::npos) << message;
  EXPECT_EQ(dir.fileCount(), 0u);
}

}  // namespace
}  // namespace kinviz
