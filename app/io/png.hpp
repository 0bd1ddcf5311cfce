#pragma once
// PNG output and input. Encoding is a small writer on libdeflate (fast zlib levels, one cheap
// filter choice per row); decoding uses libpng and accepts every colour type and bit depth.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/io/atomic_file.hpp"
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

/// The deflate implementation behind the IDAT stream.
enum class PngDeflater {
  Libdeflate,  ///< libdeflate, one stream, levels 0..12
  Zlib         ///< zlib, levels 0..9; its stream can be cut into pieces deflated at once
};

/// Encoder settings; the defaults are the measured best speed/size trade for a figure
/// (bench/png_bench.cpp: libdeflate level 2 + Sub is as small as the adaptive choice and
/// faster); the same for frame sequences (kFramePng).
struct PngOptions {
  int level = 2;                      ///< deflate level: libdeflate 0 (store) .. 12, zlib 0 .. 9
  PngFilter filter = PngFilter::Sub;  ///< row filter
  PngDeflater deflater = PngDeflater::Libdeflate;  ///< which deflate
  /// zlib only: the rows in this many pieces (1..64), filtered and deflated on as many threads
  /// at once and joined into one stream as pigz joins them (a byte-aligned flush between
  /// pieces, each primed with the 32 KiB before it). Libdeflate always uses one thread.
  int pieces = 1;
  bool dropOpaqueAlpha = true;  ///< write RGB when every alpha is 255
  /// Print resolution in pixels per inch, written as the pHYs chunk (pixels per metre, rounded);
  /// 0 writes no pHYs chunk. Must be in (0, 1e6) otherwise (std::invalid_argument).
  double dpi = 0.0;
};

/// The settings of the PNG frames of `kinviz render`: libdeflate level 2 + Sub, measured
/// against zlib on a 1920x1080 4x MSAA two-link frame (bench/png_bench.cpp,
/// BM_EncodePngDeflater with KINVIZ_PNG_BENCH_IMAGE): 12.7 ms CPU and 159 KB against zlib
/// level 1's 13.9 ms and 204 KB and libdeflate level 1's 24.5 ms. The encoder threads already
/// encode frames side by side, so a frame is one piece.
inline constexpr PngOptions kFramePng = {
    .level = 2, .filter = PngFilter::Sub, .deflater = PngDeflater::Libdeflate, .pieces = 1};

/// A PNG encoder that keeps its working buffers between calls, so encoding a sequence of
/// frames allocates nothing after the first frame (one encoder per thread).
class PngEncoder {
 public:
  /// Returns the PNG file bytes for `image` as encodePng() does; they stay valid until the next
  /// call. Throws std::invalid_argument like encodePng().
  std::span<const std::uint8_t> encode(const render::Image& image, const PngOptions& options = {});

 private:
  /// Scratch rows of one thread's filtering.
  struct RowScratch {
    std::vector<std::uint8_t> packed;                // the current and previous row as RGB
    std::vector<std::uint8_t> zeroRow;               // the row "above" the first one
    std::array<std::vector<std::uint8_t>, 4> trial;  // adaptive filtering's candidates
  };
  /// A byte buffer that grows without being zero-filled (the encoder writes every byte it
  /// uses): a multi-megabyte zero fill costs a page fault and a pass per page.
  struct Bytes {
    std::unique_ptr<std::uint8_t[]> bytes;
    std::size_t capacity = 0;
    std::uint8_t* reserve(std::size_t n) {
      if (n > capacity) bytes.reset(new std::uint8_t[n]), capacity = n;
      return bytes.get();
    }
  };
  Bytes filtered_;                                   // filter-type byte + filtered row, per row
  std::vector<RowScratch> scratch_;                  // one per piece
  std::vector<std::vector<std::uint8_t>> deflated_;  // zlib: each piece's raw deflate bytes
  Bytes png_;                                        // the file
};

/// Returns the PNG file bytes for `image` (RGBA8, or RGB8 if opaque and allowed); needs
/// width, height >= 1 and rgba.size() == width * height * 4, else throws std::invalid_argument.
std::vector<std::uint8_t> encodePng(const render::Image& image, const PngOptions& options = {});

/// Encodes `image` and writes it to `path` atomically; throws IoError naming the file.
void writePng(const std::filesystem::path& path, const render::Image& image,
              const PngOptions& options = {}, Durability durability = Durability::Flushed);

/// Decodes PNG bytes (any colour type, bit depth 1..16, palette, tRNS, interlace) to RGBA8,
/// without gamma conversion; `name` prefixes error messages. Throws PngFormatError.
render::Image decodePng(std::span<const std::uint8_t> bytes, const std::string& name = "<memory>");

/// Reads and decodes the PNG file at `path`; throws PngFormatError ("FILE: not a PNG file",
/// "FILE: cannot read: No such file or directory", ...).
render::Image readPng(const std::filesystem::path& path);

}  // namespace kinviz
