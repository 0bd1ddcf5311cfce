#include "app/io/png.hpp"

#include <libdeflate.h>
#include <png.h>
#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <thread>

#include "app/cli/short_path.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/input_files.hpp"

namespace kinviz {

namespace {

// ---------------------------------------------------------------------------------------------
// Encoder

// One libdeflate compressor per level and thread, allocated on first use (allocation costs
// more than compressing a small image).
class CompressorCache {
 public:
  ~CompressorCache() {
    for (libdeflate_compressor* c : compressors_) {
      if (c != nullptr) libdeflate_free_compressor(c);
    }
  }
  libdeflate_compressor* get(int level) {
    libdeflate_compressor*& c = compressors_[static_cast<std::size_t>(level)];
    if (c == nullptr) c = libdeflate_alloc_compressor(level);
    if (c == nullptr) throw std::bad_alloc();
    return c;
  }

 private:
  std::array<libdeflate_compressor*, 13> compressors_{};
};

void putU32(std::uint8_t* out, std::uint32_t v) {
  out[0] = static_cast<std::uint8_t>(v >> 24);
  out[1] = static_cast<std::uint8_t>(v >> 16);
  out[2] = static_cast<std::uint8_t>(v >> 8);
  out[3] = static_cast<std::uint8_t>(v);
}

// Completes the chunk at `chunk` whose `size` data bytes are already in place after the 8-byte
// header: writes length and type, and the CRC-32 over type and data. Returns the chunk's end.
std::uint8_t* finishChunk(std::uint8_t* chunk, const char type[4], std::size_t size) {
  putU32(chunk, static_cast<std::uint32_t>(size));
  std::memcpy(chunk + 4, type, 4);
  putU32(chunk + 8 + size, libdeflate_crc32(0, chunk + 4, size + 4));
  return chunk + 12 + size;
}

inline std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a);
  const int pb = std::abs(p - b);
  const int pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  if (pb <= pc) return static_cast<std::uint8_t>(b);
  return static_cast<std::uint8_t>(c);
}

// Filters one row of n bytes with bytes-per-pixel bpp into out (n bytes); prev is the unfiltered
// previous row (all zero for the first row). Returns the sum of |signed byte| of the output.
template <PngFilter F>
unsigned long filterRow(const std::uint8_t* cur, const std::uint8_t* prev, std::uint8_t* out,
                        std::size_t n, std::size_t bpp) {
  unsigned long sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t a = i >= bpp ? cur[i - bpp] : 0;
    const std::uint8_t b = prev[i];
    const std::uint8_t c = i >= bpp ? prev[i - bpp] : 0;
    std::uint8_t v;
    if constexpr (F == PngFilter::None) {
      v = cur[i];
    } else if constexpr (F == PngFilter::Sub) {
      v = static_cast<std::uint8_t>(cur[i] - a);
    } else if constexpr (F == PngFilter::Up) {
      v = static_cast<std::uint8_t>(cur[i] - b);
    } else {
      v = static_cast<std::uint8_t>(cur[i] - paeth(a, b, c));
    }
    out[i] = v;
    sum += static_cast<unsigned long>(std::abs(static_cast<int>(static_cast<std::int8_t>(v))));
  }
  return sum;
}

std::uint8_t filterType(PngFilter f) {
  switch (f) {
    case PngFilter::None:
      return 0;
    case PngFilter::Sub:
      return 1;
    case PngFilter::Up:
      return 2;
    case PngFilter::Paeth:
      return 4;
    case PngFilter::Adaptive:
      break;
  }
  return 0;
}

unsigned long applyFilter(PngFilter f, const std::uint8_t* cur, const std::uint8_t* prev,
                          std::uint8_t* out, std::size_t n, std::size_t bpp) {
  switch (f) {
    case PngFilter::None:
      return filterRow<PngFilter::None>(cur, prev, out, n, bpp);
    case PngFilter::Sub:
      return filterRow<PngFilter::Sub>(cur, prev, out, n, bpp);
    case PngFilter::Up:
      return filterRow<PngFilter::Up>(cur, prev, out, n, bpp);
    case PngFilter::Paeth:
      return filterRow<PngFilter::Paeth>(cur, prev, out, n, bpp);
    case PngFilter::Adaptive:
      break;
  }
  return 0;
}

bool isOpaque(const render::Image& image) {
  const std::uint8_t* p = image.rgba.data();
  const std::size_t n = image.rgba.size();
  std::uint8_t all = 255;
  for (std::size_t i = 3; i < n; i += 4) all &= p[i];
  return all == 255;
}

// ---------------------------------------------------------------------------------------------
// Decoder

struct MemoryReader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos;
};

struct ErrorSink {
  char message[256];
};

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (length > reader->size - reader->pos) png_error(png, "file is truncated");
  std::memcpy(out, reader->data + reader->pos, length);
  reader->pos += length;
}

void onPngError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof(sink->message), "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// Decodes into `image` (already default-constructed by the caller) and returns nullptr, or
// returns the libpng error text. Only trivially destructible objects live in this frame
// between setjmp and a possible longjmp.
const char* decodeInto(const std::uint8_t* data, std::size_t size, render::Image& image,
                       std::vector<png_bytep>& rows, ErrorSink& sink) {
  MemoryReader reader{data, size, 0};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, onPngError, onPngWarning);
  if (png == nullptr) return "cannot create libpng reader";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "cannot create libpng info";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return sink.message;
  }
  png_set_read_fn(png, &reader, readFromMemory);
  // Every allocation libpng makes is bounded: the image size (checked below, before the pixel
  // buffer exists), ancillary chunks (text, ICC profiles, unknown chunks) and their number.
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);
  png_set_chunk_malloc_max(png, kMaxPngChunkBytes);
  png_set_chunk_cache_max(png, kMaxPngAncillaryChunks);
  png_read_info(png, info);

  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (std::uint64_t(width) * height > kMaxPngPixels) {
    std::snprintf(sink.message, sizeof(sink.message),
                  "the image is %ux%u pixels, more than the limit of %llu pixels (8192x8192)",
                  unsigned(width), unsigned(height),
                  static_cast<unsigned long long>(kMaxPngPixels));
    png_destroy_read_struct(&png, &info, nullptr);
    return sink.message;
  }
  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);

  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (bitDepth == 16) png_set_scale_16(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_gray_to_rgb(png);
  }
  if (!(colorType & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(width) * 4) {
    png_error(png, "unexpected row layout after conversion to RGBA8");
  }

  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) {
    rows[y] = image.rgba.data() + static_cast<std::size_t>(y) * width * 4;
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return nullptr;
}

std::uint32_t readU32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

// Walks the chunk list and returns an error text when a chunk claims more bytes than the file
// holds (libpng would allocate the claimed size first, up to 2 GB), or when the image data
// cannot hold the image the header declares: deflate expands at most 1032 times, so a 100-byte
// file cannot be a valid 8192x8192 image, and its pixels need not be allocated to find out.
const char* checkChunkLengths(std::span<const std::uint8_t> bytes, char* message,
                              std::size_t size) {
  std::size_t pos = 8;
  std::uint64_t idat = 0;
  std::uint64_t needed = 0;  // uncompressed image data the header asks for (0: unknown)
  std::size_t ancillary = 0;
  while (bytes.size() - pos >= 8) {
    const std::uint8_t* c = bytes.data() + pos;
    const std::uint32_t length = readU32(c);
    const std::size_t left = bytes.size() - pos - 8;
    if (length > left) {
      char type[5] = {};
      for (int i = 0; i < 4; ++i) {
        const char ch = static_cast<char>(c[4 + i]);
        type[i] = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ? ch : '?';
      }
      std::snprintf(message, size,
                    "chunk '%s' at byte %zu claims %u bytes but only %zu follow (truncated or "
                    "corrupt file)",
                    type, pos, unsigned(length), left);
      return message;
    }
    if (pos == 8 && length == 13 && std::memcmp(c + 4, "IHDR", 4) == 0) {
      const std::uint64_t w = readU32(c + 8), h = readU32(c + 12);
      const unsigned depth = c[16], colour = c[17], interlace = c[20];
      const unsigned channels = colour == 0 || colour == 3 ? 1
                                : colour == 2              ? 3
                                : colour == 4              ? 2
                                : colour == 6              ? 4
                                                           : 0;
      // Adam7 splits the rows into 7 passes; halving keeps the bound below every layout.
      // (An image over the pixel limit is left to that clearer message.)
      if (channels != 0 && depth >= 1 && depth <= 16 && w * h <= kMaxPngPixels)
        needed = h * ((w * channels * depth + 7) / 8 + 1) / (interlace ? 2 : 1);
    }
    // Ancillary chunks (a lower-case first letter: tEXt, iCCP, unknown ones) within the limits
    // of docs/limits.md; libpng would skip those past its own limits with a warning only.
    if ((c[4] & 0x20) != 0) {
      char type[5] = {};
      for (int i = 0; i < 4; ++i) {
        const char ch = static_cast<char>(c[4 + i]);
        type[i] = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') ? ch : '?';
      }
      if (length > kMaxPngChunkBytes) {
        std::snprintf(message, size,
                      "ancillary chunk '%s' at byte %zu has %u bytes, more than the limit of "
                      "%llu bytes (16 MiB)",
                      type, pos, unsigned(length),
                      static_cast<unsigned long long>(kMaxPngChunkBytes));
        return message;
      }
      if (++ancillary > kMaxPngAncillaryChunks) {
        std::snprintf(message, size,
                      "ancillary chunk '%s' at byte %zu is one more than the limit of %zu "
                      "ancillary chunks",
                      type, pos, kMaxPngAncillaryChunks);
        return message;
      }
    }
    if (std::memcmp(c + 4, "IDAT", 4) == 0) idat += length;
    if (std::memcmp(c + 4, "IEND", 4) == 0) break;
    pos += 8 + std::size_t(length) + std::min<std::size_t>(4, left - length);
  }
  if (idat > 0 && idat * 1032 + 64 < needed) {
    std::snprintf(message, size,
                  "%llu bytes of image data cannot hold the %llu bytes the header asks for "
                  "(truncated or corrupt file)",
                  static_cast<unsigned long long>(idat), static_cast<unsigned long long>(needed));
    return message;
  }
  return nullptr;
}

}  // namespace

namespace {

// Filters rows [y0, y1) of `image` into `filtered` (each row: its filter-type byte, then the
// filtered bytes), with bpp bytes per pixel (3: the alpha dropped). Needs the row above y0 as it
// is, so pieces of an image filter independently.
void filterRows(const render::Image& image, std::size_t y0, std::size_t y1, bool rgb,
                PngFilter filter, std::uint8_t* filtered, std::vector<std::uint8_t>& packed,
                std::vector<std::uint8_t>& zeroRow,
                std::array<std::vector<std::uint8_t>, 4>& trial) {
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::size_t bpp = rgb ? 3 : 4;
  const std::size_t rowBytes = w * bpp;
  packed.resize(rgb ? 2 * rowBytes : 0);
  zeroRow.assign(rowBytes, 0);
  if (filter == PngFilter::Adaptive) {
    for (auto& t : trial) t.resize(rowBytes);
  }
  // Row y as the encoder sees it (RGB rows packed into slot y % 2).
  const auto rowOf = [&](std::size_t y) -> const std::uint8_t* {
    const std::uint8_t* src = image.rgba.data() + y * w * 4;
    if (!rgb) return src;
    std::uint8_t* dst = packed.data() + (y % 2) * rowBytes;
    for (std::size_t x = 0; x < w; ++x) {
      dst[3 * x + 0] = src[4 * x + 0];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
    return dst;
  };
  const std::uint8_t* prev = y0 == 0 ? zeroRow.data() : rowOf(y0 - 1);
  for (std::size_t y = y0; y < y1; ++y) {
    const std::uint8_t* cur = rowOf(y);
    std::uint8_t* out = filtered + (y - y0) * (rowBytes + 1);
    if (filter == PngFilter::Adaptive) {
      constexpr std::array<PngFilter, 4> kCandidates = {PngFilter::None, PngFilter::Sub,
                                                        PngFilter::Up, PngFilter::Paeth};
      std::size_t best = 0;
      unsigned long bestSum = ~0ul;
      for (std::size_t k = 0; k < kCandidates.size(); ++k) {
        const unsigned long s =
            applyFilter(kCandidates[k], cur, prev, trial[k].data(), rowBytes, bpp);
        if (s < bestSum) {
          bestSum = s;
          best = k;
        }
        if (s == 0) break;
      }
      out[0] = filterType(kCandidates[best]);
      std::memcpy(out + 1, trial[best].data(), rowBytes);
    } else {
      out[0] = filterType(filter);
      applyFilter(filter, cur, prev, out + 1, rowBytes, bpp);
    }
    prev = cur;
  }
}

// Raw deflate of `n` bytes at `data` into `out` with zlib at `level`, primed with the `primed`
// bytes before data (the window of the piece before). A piece that is not the last ends with a
// sync flush: byte-aligned, no final block, so the pieces concatenate into one stream.
void deflatePiece(const std::uint8_t* data, std::size_t n, std::size_t primed, int level, bool last,
                  std::vector<std::uint8_t>& out) {
  z_stream zs{};
  if (deflateInit2(&zs, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::bad_alloc();
  if (primed > 0 && deflateSetDictionary(&zs, data - primed, static_cast<uInt>(primed)) != Z_OK) {
    deflateEnd(&zs);
    throw std::runtime_error("encodePng: zlib refused the piece's dictionary");
  }
  out.resize(deflateBound(&zs, static_cast<uLong>(n)) + 64);
  zs.next_in = const_cast<Bytef*>(data);
  zs.avail_in = static_cast<uInt>(n);
  zs.next_out = out.data();
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&zs, last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool done = last ? rc == Z_STREAM_END : rc == Z_OK && zs.avail_in == 0 && zs.avail_out > 0;
  out.resize(out.size() - zs.avail_out);
  deflateEnd(&zs);
  if (!done) throw std::runtime_error("encodePng: zlib output exceeded its bound");
}

// Calls work(k) for k = 0 .. n - 1, each on its own thread (0 on this one), and rethrows the
// first exception once all are done.
template <class Work>
void forEachPiece(std::size_t n, const Work& work) {
  if (n == 1) {
    work(0);
    return;
  }
  std::vector<std::exception_ptr> errors(n);
  const auto guarded = [&](std::size_t k) {
    try {
      work(k);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(n - 1);
  for (std::size_t k = 1; k < n; ++k) {
    try {
      threads.emplace_back(guarded, k);
    } catch (const std::system_error&) {
      guarded(k);  // no thread to spare: this piece here
    }
  }
  guarded(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

std::span<const std::uint8_t> PngEncoder::encode(const render::Image& image,
                                                 const PngOptions& options) {
  if (image.width < 1 || image.height < 1) {
    throw std::invalid_argument("encodePng: image size " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " must be at least 1x1");
  }
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::size_t h = static_cast<std::size_t>(image.height);
  if (image.rgba.size() != w * h * 4) {
    throw std::invalid_argument("encodePng: pixel buffer holds " +
                                std::to_string(image.rgba.size()) + " bytes, expected " +
                                std::to_string(w * h * 4) + " for " + std::to_string(w) + "x" +
                                std::to_string(h) + " RGBA8");
  }
  const bool zlib = options.deflater == PngDeflater::Zlib;
  const int maxLevel = zlib ? 9 : 12;
  if (options.level < 0 || options.level > maxLevel) {
    throw std::invalid_argument("encodePng: level " + std::to_string(options.level) +
                                " outside 0.." + std::to_string(maxLevel));
  }
  if (options.pieces < 1 || options.pieces > 64) {
    throw std::invalid_argument("encodePng: pieces " + std::to_string(options.pieces) +
                                " outside 1..64");
  }
  if (options.dpi != 0.0 && !(options.dpi > 0.0 && options.dpi < 1e6)) {
    throw std::invalid_argument("encodePng: dpi must be in (0, 1e6), got " +
                                std::to_string(options.dpi));
  }
  const bool rgb = options.dropOpaqueAlpha && isOpaque(image);
  const std::size_t bpp = rgb ? 3 : 4;
  const std::size_t rowBytes = w * bpp;
  const std::size_t line = rowBytes + 1;

  // Filtered scanlines: one filter-type byte, then the row.
  // The buffers keep their capacity between calls: fresh multi-megabyte allocations would be
  // zero-filled page by page by the kernel, which costs more than the filtering.
  std::uint8_t* const filtered = filtered_.reserve(h * line);
  const std::size_t filteredSize = h * line;
  const std::size_t pieces = zlib ? std::min<std::size_t>(std::size_t(options.pieces), h) : 1;
  scratch_.resize(std::max<std::size_t>(scratch_.size(), pieces));
  deflated_.resize(std::max<std::size_t>(deflated_.size(), pieces));
  std::vector<uLong> adler(pieces, 1);
  const auto rowsOf = [&](std::size_t k) {
    return std::pair{h * k / pieces, h * (k + 1) / pieces};
  };
  // Pieces filter their rows at once, then deflate them at once (each piece is primed with the
  // filtered bytes before it, so every piece's filtering is done first).
  const auto filterPiece = [&](std::size_t k) {
    const auto [y0, y1] = rowsOf(k);
    RowScratch& s = scratch_[k];
    filterRows(image, y0, y1, rgb, options.filter, filtered + y0 * line, s.packed, s.zeroRow,
               s.trial);
  };
  const auto deflate = [&](std::size_t k) {
    const auto [y0, y1] = rowsOf(k);
    const std::uint8_t* data = filtered + y0 * line;
    const std::size_t n = (y1 - y0) * line;
    adler[k] = adler32(1, data, static_cast<uInt>(n));
    deflatePiece(data, n, std::min<std::size_t>(y0 * line, 32768), options.level, k + 1 == pieces,
                 deflated_[k]);
  };
  forEachPiece(pieces, filterPiece);
  if (zlib) forEachPiece(pieces, deflate);

  // Layout: signature (8), IHDR (12 + 13), pHYs (12 + 9) when a resolution is given, IDAT
  // (12 + zlib stream), IEND (12). The zlib stream is compressed straight into place.
  const std::size_t phys = options.dpi > 0.0 ? 12 + 9 : 0;
  const std::size_t kIdatData = 8 + 25 + phys + 8;
  std::size_t zsize = 0;
  std::uint8_t* png = nullptr;
  if (zlib) {
    std::size_t total = 2 + 4;
    for (std::size_t k = 0; k < pieces; ++k) total += deflated_[k].size();
    png = png_.reserve(kIdatData + total + 4 + 12);
    std::uint8_t* z = png + kIdatData;
    // zlib header: deflate with a 32 KiB window, the level's FLEVEL, no dictionary.
    z[0] = 0x78;
    z[1] = options.level < 2 ? 0x01 : options.level < 6 ? 0x5E : options.level == 6 ? 0x9C : 0xDA;
    std::size_t at = 2;
    uLong sum = 1;
    for (std::size_t k = 0; k < pieces; ++k) {
      std::memcpy(z + at, deflated_[k].data(), deflated_[k].size());
      at += deflated_[k].size();
      const auto [y0, y1] = rowsOf(k);
      sum = k == 0 ? adler[0]
                   : adler32_combine(sum, adler[k], static_cast<z_off_t>((y1 - y0) * line));
    }
    putU32(z + at, static_cast<std::uint32_t>(sum));
    zsize = at + 4;
  } else {
    thread_local CompressorCache cache;
    libdeflate_compressor* compressor = cache.get(options.level);
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor, filteredSize);
    png = png_.reserve(kIdatData + bound + 4 + 12);
    zsize = libdeflate_zlib_compress(compressor, filtered, filteredSize, png + kIdatData, bound);
    if (zsize == 0) throw std::runtime_error("encodePng: libdeflate output exceeded its bound");
  }

  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::memcpy(png, kSignature, 8);
  std::uint8_t* ihdr = png + 8;
  putU32(ihdr + 8, static_cast<std::uint32_t>(w));
  putU32(ihdr + 12, static_cast<std::uint32_t>(h));
  ihdr[16] = 8;            // bit depth
  ihdr[17] = rgb ? 2 : 6;  // colour type: truecolour, or truecolour with alpha
  ihdr[18] = 0;            // deflate
  ihdr[19] = 0;            // adaptive filtering
  ihdr[20] = 0;            // no interlace
  std::uint8_t* idat = finishChunk(ihdr, "IHDR", 13);
  if (phys > 0) {
    // Pixels per metre in x and y, unit 1 (metre).
    const auto per_metre = static_cast<std::uint32_t>(std::lround(options.dpi / 0.0254));
    putU32(idat + 8, per_metre);
    putU32(idat + 12, per_metre);
    idat[16] = 1;
    idat = finishChunk(idat, "pHYs", 9);
  }
  std::uint8_t* iend = finishChunk(idat, "IDAT", zsize);
  std::uint8_t* end = finishChunk(iend, "IEND", 0);
  return {png, static_cast<std::size_t>(end - png)};
}

std::vector<std::uint8_t> encodePng(const render::Image& image, const PngOptions& options) {
  PngEncoder encoder;
  const std::span<const std::uint8_t> bytes = encoder.encode(image, options);
  return {bytes.begin(), bytes.end()};
}

void writePng(const std::filesystem::path& path, const render::Image& image,
              const PngOptions& options, Durability durability) {
  PngEncoder encoder;
  writeFileAtomic(path, encoder.encode(image, options), durability);
}

render::Image decodePng(std::span<const std::uint8_t> bytes, const std::string& name) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) {
    throw PngFormatError(name + ": not a PNG file");
  }
  render::Image image;
  std::vector<png_bytep> rows;
  ErrorSink sink{};
  if (const char* e = checkChunkLengths(bytes, sink.message, sizeof(sink.message)))
    throw PngFormatError(name + ": invalid PNG: " + e);
  const char* error = decodeInto(bytes.data(), bytes.size(), image, rows, sink);
  if (error != nullptr) throw PngFormatError(name + ": invalid PNG: " + error);
  return image;
}

render::Image readPng(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw PngFormatError(ioErrorMessage(path, "cannot read", errno));
  struct stat st {};
  if (::fstat(::fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
    std::fclose(f);
    throw PngFormatError(shortPath(path.string()) + ": not a regular file, expected a PNG file");
  }
  if (std::uint64_t(st.st_size) > kMaxPngFileBytes) {
    std::fclose(f);
    throw PngFormatError(shortPath(path.string()) + ": " + std::to_string(st.st_size) +
                         " bytes, more than the limit of " + std::to_string(kMaxPngFileBytes) +
                         " bytes for a PNG file");
  }
  noteInputFile(path);
  std::vector<std::uint8_t> bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  std::uint8_t buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0 && bytes.size() <= kMaxPngFileBytes) {
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw PngFormatError(ioErrorMessage(path, "cannot read", err));
  return decodePng(bytes, shortPath(path.string()));
}

}  // namespace kinviz
