#pragma once
// Video output by piping raw RGBA frames into the ffmpeg command-line tool: MP4 (H.264,
// yuv420p), WebM (VP9, yuv420p) or GIF (palette generated from the whole clip).

#include <filesystem>
#include <string>
#include <vector>

#include "render/draw_list/image.hpp"

namespace kinviz {

/// A video container/codec pair, chosen by file extension.
enum class VideoFormat {
  Mp4,   ///< .mp4: H.264 (libx264), yuv420p, odd sizes padded to even
  WebM,  ///< .webm: VP9 (libvpx-vp9), yuv420p, odd sizes padded to even
  Gif    ///< .gif: palettegen + paletteuse in one filter graph
};

/// Returns the format for the extension of `path` (.mp4, .webm, .gif, any case); throws
/// std::invalid_argument naming the path and the supported extensions otherwise.
VideoFormat videoFormatForPath(const std::filesystem::path& path);

/// Encoder settings.
struct VideoOptions {
  double fps = 30.0;              ///< frames per second, > 0
  std::string ffmpeg = "ffmpeg";  ///< program name looked up on PATH, or a path containing '/'
};

/// Returns the full path of `program` found on the ':'-separated `searchPath` (or `program`
/// itself if it contains '/' and is executable); empty if not found.
std::filesystem::path findExecutable(const std::string& program, const std::string& searchPath);

/// Returns ffmpeg's argument list (without the program name) to encode width x height RGBA
/// frames from stdin at `fps` into `output` in `format`.
std::vector<std::string> ffmpegArguments(VideoFormat format, int width, int height, double fps,
                                         const std::filesystem::path& output);

/// One video being written: frames go through a pipe into an ffmpeg child process that writes
/// a temporary file next to the destination; finish() renames it into place once ffmpeg exits
/// with status 0. Errors are IoError carrying ffmpeg's last stderr lines. A writer destroyed
/// without finish() stops ffmpeg and removes the temporary. Not thread-safe.
class VideoWriter {
 public:
  /// Starts ffmpeg for `path`; throws std::invalid_argument (extension, size, fps) or IoError
  /// ("ffmpeg not found on PATH: install the Debian package ffmpeg", spawn failure).
  VideoWriter(std::filesystem::path path, int width, int height, VideoOptions options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame (must be width x height); throws std::invalid_argument on a wrong size,
  /// IoError if ffmpeg has died (the process is not killed by SIGPIPE).
  void write(const render::Image& frame);
  /// Closes the stream, waits for ffmpeg and renames the video into place; throws IoError.
  void finish();

  /// The destination path.
  const std::filesystem::path& path() const { return path_; }
  /// Number of frames sent so far.
  int framesWritten() const { return frames_; }

 private:
  [[noreturn]] void failWithFfmpegOutput(const std::string& what);
  int waitChild();
  std::string stderrTail() const;
  void abort() noexcept;

  std::filesystem::path path_;
  std::filesystem::path tempPath_;
  int width_;
  int height_;
  int frames_ = 0;
  int pipeFd_ = -1;
  int stderrFd_ = -1;
  int pid_ = -1;
  int cleanupSlot_ = -1;  // app/io/temp_cleanup.hpp
  bool done_ = false;
};

}  // namespace kinviz
