#include "render/text/font.hpp"

#include "render/text/font_loading.hpp"

#include <fcntl.h>
#include <stb/stb_truetype.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace kinviz::render {

FontStyle fontStyle(bool bold, bool italic, bool serif) {
  const int base = serif ? static_cast<int>(FontStyle::SerifRegular) : 0;
  return static_cast<FontStyle>(base + (bold ? 1 : 0) + (italic ? 2 : 0));
}

bool isSerif(FontStyle style) {
  return static_cast<int>(style) >= static_cast<int>(FontStyle::SerifRegular);
}

// The file mapped read-only: its pages come from the page cache as stb_truetype touches
// them, nothing is copied or zero-filled.
struct Font::Impl {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  stbtt_fontinfo info{};
  int ascent = 0, descent = 0, line_gap = 0;
  float scale(float size_px) const { return stbtt_ScaleForPixelHeight(&info, size_px); }
  ~Impl() {
    if (data) munmap(const_cast<unsigned char*>(data), size);
  }
};

Font::Font(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("font: cannot open '" + path + "'");
  struct stat st {};
  void* map = MAP_FAILED;
  if (fstat(fd, &st) == 0 && st.st_size >= 12)
    map = mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) throw std::runtime_error("font: '" + path + "' is not a TrueType font");
  impl_->data = static_cast<const unsigned char*>(map);
  impl_->size = std::size_t(st.st_size);
  const int offset = stbtt_GetFontOffsetForIndex(impl_->data, 0);
  if (offset < 0 || !stbtt_InitFont(&impl_->info, impl_->data, offset)) {
    throw std::runtime_error("font: '" + path + "' is not a TrueType font");
  }
  stbtt_GetFontVMetrics(&impl_->info, &impl_->ascent, &impl_->descent, &impl_->line_gap);
}

Font::~Font() = default;

int Font::glyphIndex(char32_t codepoint) const {
  return stbtt_FindGlyphIndex(&impl_->info, static_cast<int>(codepoint));
}

GlyphMetrics Font::metrics(int glyph, float size_px) const {
  const float s = impl_->scale(size_px);
  int advance = 0, lsb = 0;
  stbtt_GetGlyphHMetrics(&impl_->info, glyph, &advance, &lsb);
  GlyphMetrics m;
  m.advance = float(advance) * s;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (stbtt_GetGlyphBox(&impl_->info, glyph, &x0, &y0, &x1, &y1)) {
    // Font units are y up; metrics are y down.
    m.x0 = float(x0) * s;
    m.x1 = float(x1) * s;
    m.y0 = -float(y1) * s;
    m.y1 = -float(y0) * s;
  }
  return m;
}

float Font::kerning(int left, int right, float size_px) const {
  return float(stbtt_GetGlyphKernAdvance(&impl_->info, left, right)) * impl_->scale(size_px);
}

float Font::ascent(float size_px) const {
  return float(impl_->ascent) * impl_->scale(size_px);
}

float Font::descent(float size_px) const {
  return -float(impl_->descent) * impl_->scale(size_px);
}

float Font::emSize(float size_px) const {
  return impl_->scale(size_px) / stbtt_ScaleForMappingEmToPixels(&impl_->info, 1.0f);
}

GlyphSdf Font::sdf(int glyph, float size_px, int padding) const {
  GlyphSdf out;
  out.sdf_per_pixel = 128.0f / float(padding);
  int w = 0, h = 0, xoff = 0, yoff = 0;
  unsigned char* bits = stbtt_GetGlyphSDF(&impl_->info, impl_->scale(size_px), glyph, padding, 128,
                                          out.sdf_per_pixel, &w, &h, &xoff, &yoff);
  if (bits) {
    out.width = w;
    out.height = h;
    out.x_offset = xoff;
    out.y_offset = yoff;
    out.values.assign(bits, bits + static_cast<std::size_t>(w) * h);
    stbtt_FreeSDF(bits, nullptr);
  }
  return out;
}

std::string findFontFile(const std::string& file_name) {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("KINVIZ_FONT_DIR")) dirs.emplace_back(env);
  for (const char* d :
       {"/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/dejavu", "/usr/share/fonts/TTF",
        "/usr/local/share/fonts", "/usr/share/fonts/truetype"}) {
    dirs.emplace_back(d);
  }
  std::string searched;
  for (const std::string& dir : dirs) {
    const fs::path p = fs::path(dir) / file_name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
    searched += (searched.empty() ? "" : ", ") + dir;
  }
  throw std::runtime_error("font: " + file_name + " not found in " + searched +
                           " (install the Debian packages fonts-dejavu-core and "
                           "fonts-dejavu-extra, or set KINVIZ_FONT_DIR to the folder holding it)");
}

FontSet::FontSet() {
  // In FontStyle's order.
  const char* files[kFontStyleCount] = {"DejaVuSans.ttf",         "DejaVuSans-Bold.ttf",
                                        "DejaVuSans-Oblique.ttf", "DejaVuSans-BoldOblique.ttf",
                                        "DejaVuSerif.ttf",        "DejaVuSerif-Bold.ttf",
                                        "DejaVuSerif-Italic.ttf", "DejaVuSerif-BoldItalic.ttf"};
  for (int i = 0; i < kFontStyleCount; ++i) paths_[i] = findFontFile(files[i]);
}

namespace {

std::atomic<long long> font_loading_ns{0};

}  // namespace

double fontLoadingMs() {
  return double(font_loading_ns.load()) * 1e-6;
}

const Font& FontSet::face(FontStyle style) const {
  const int i = static_cast<int>(style);
  std::call_once(loaded_[i], [&] {
    const auto t0 = std::chrono::steady_clock::now();
    faces_[i] = std::make_unique<Font>(paths_[i]);
    font_loading_ns +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count();
  });
  return *faces_[i];
}

}  // namespace kinviz::render
