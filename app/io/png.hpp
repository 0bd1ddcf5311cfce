#pragma once
// PNG output and input. Encoding is a small writer on libdeflate (fast zlib levels, one cheap
// filter choice per row); decoding uses libpng and accepts every colour type and bit depth.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/draw_list/image.hpp"

namespace kinviz {

/// Largest image the decoder accepts: width x height pixels (8192 x 8192, the largest image
/// kinviz renders), each side at most kMaxPngSide. Checked from the header, before allocating.
inline constexpr std::uint64_t kMaxPngPixels = 8192ull * 8192ull;
inline constexpr std::uint32_t kMaxPngSide = 65535;
/// Largest PNG file readPng() reads, and largest ancillary chunk the decoder keeps in memory.
inline constexpr std::uint64_t kMaxPngFileBytes = 512ull << 20;
inline constexpr std::uint64_t kMaxPngChunkBytes = 16ull << 20;
/// Most ancillary chunks (text, ICC profile, unknown) a PNG may hold.
inline constexpr std::size_t kMaxPngAncillaryChunks = 1000;

/// A file that is not a valid PNG (or cannot be read); the message starts with the file name.
class PngFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The PNG row filter the encoder applies (PNG spec section 9).
enum class PngFilter {
  None,     ///< raw bytes
  Sub,      ///< difference to the pixel on the left
  Up,       ///< difference to the pixel above
  Paeth,    ///< Paeth predictor
  Adaptive  ///< per row: the one of None/Sub/Up/Paeth with the least sum of |signed bytes|
};

/// Encoder settings; the defaults are the measured best speed/size trade for rendered frames
/// (bench/png_bench.cpp: level 2 + Sub is as small as the adaptive choice and faster).
struct PngOptions {
  int level = 2;                      ///< libdeflate level, 0 (store) .. 12
  PngFilter filter = PngFilter::Sub;  ///< row filter
  bool dropOpaqueAlpha = true;        ///< write RGB when every alpha is 255
  /// Print resolution in pixels per inch, written as the pHYs chunk (pixels per metre, rounded);
  /// 0 writes no pHYs chunk. Must be in (0, 1e6) otherwise (std::invalid_argument).
  double dpi = 0.0;
};

/// A PNG encoder that keeps its working buffers between calls, so encoding a sequence of
/// frames allocates nothing after the first frame (one encoder per thread).
class PngEncoder {
 public:
  /// Returns the PNG file bytes for `image` as encodePng() does; they stay valid until the next
  /// call. Throws std::invalid_argument like encodePng().
  std::span<const std::uint8_t> encode(const render::Image& image, const PngOptions& options = {});

 private:
  std::vector<std::uint8_t> filtered_;              // filter-type byte + filtered row, per row
  std::vector<std::uint8_t> packed_;                // the current and previous row as RGB
  std::vector<std::uint8_t> zeroRow_;               // the row "above" the first one
  std::array<std::vector<std::uint8_t>, 4> trial_;  // adaptive filtering's candidates
  std::vector<std::uint8_t> png_;                   // the file
};

/// Returns the PNG file bytes for `image` (RGBA8, or RGB8 if opaque and allowed); needs
/// width, height >= 1 and rgba.size() == width * height * 4, else throws std::invalid_argument.
std::vector<std::uint8_t> encodePng(const render::Image& image, const PngOptions& options = {});

/// Encodes `image` and writes it to `path` atomically; throws IoError naming the file.
void writePng(const std::filesystem::path& path, const render::Image& image,
              const PngOptions& options = {});

/// Decodes PNG bytes (any colour type, bit depth 1..16, palette, tRNS, interlace) to RGBA8,
/// without gamma conversion; `name` prefixes error messages. Throws PngFormatError.
render::Image decodePng(std::span<const std::uint8_t> bytes, const std::string& name = "<memory>");

/// Reads and decodes the PNG file at `path`; throws PngFormatError ("FILE: not a PNG file",
/// "FILE: cannot read: No such file or directory", ...).
render::Image readPng(const std::filesystem::path& path);

}  // namespace kinviz
