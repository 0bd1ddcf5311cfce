#include "app/io/video_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "app/io/atomic_file.hpp"
#include "app/io/temp_cleanup.hpp"

extern char** environ;

namespace kinviz {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isExecutableFile(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

std::string formatFps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", fps);
  return buf;
}

// Blocks SIGPIPE in the calling thread for its lifetime, so that writing to a pipe whose reader
// has died fails with EPIPE instead of killing the process; a SIGPIPE raised meanwhile is
// consumed before the old mask is restored.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipeSet_);
    sigaddset(&pipeSet_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipeSet_, &oldMask_);
  }
  ~SigpipeGuard() {
    if (!wasPending_) {
      sigset_t pending;
      sigpending(&pending);
      if (sigismember(&pending, SIGPIPE) == 1) {
        const struct timespec zero {};
        while (sigtimedwait(&pipeSet_, nullptr, &zero) == -1 && errno == EINTR) {
        }
      }
    }
    pthread_sigmask(SIG_SETMASK, &oldMask_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t pipeSet_;
  sigset_t oldMask_;
  bool wasPending_ = false;
};

}  // namespace

VideoFormat videoFormatForPath(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".webm") return VideoFormat::WebM;
  if (ext == ".gif") return VideoFormat::Gif;
  throw std::invalid_argument(path.string() + ": unsupported video extension '" +
                              path.extension().string() + "' (supported: .mp4, .webm, .gif)");
}

std::filesystem::path findExecutable(const std::string& program, const std::string& searchPath) {
  if (program.find('/') != std::string::npos) {
    return isExecutableFile(program) ? std::filesystem::path(program) : std::filesystem::path();
  }
  std::size_t start = 0;
  while (start <= searchPath.size()) {
    std::size_t end = searchPath.find(':', start);
    if (end == std::string::npos) end = searchPath.size();
    const std::string dir = searchPath.substr(start, end - start);
    const std::filesystem::path candidate =
        std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (isExecutableFile(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

std::vector<std::string> ffmpegArguments(VideoFormat format, int width, int height, double fps,
                                         const std::filesystem::path& output) {
  std::vector<std::string> args = {
      "-hide_banner", "-loglevel",
      "error",        "-y",
      "-f",           "rawvideo",
      "-pix_fmt",     "rgba",
      "-s",           std::to_string(width) + "x" + std::to_string(height),
      "-r",           formatFps(fps),
      "-i",           "-",
      "-an"};
  // yuv420p subsamples chroma 2x2, so odd sizes are padded with white to even ones.
  const std::string padEven = "pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:white";
  switch (format) {
    case VideoFormat::Mp4:
      args.insert(args.end(),
                  {"-vf", padEven, "-c:v", "libx264", "-preset", "veryfast", "-crf", "18",
                   "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"});
      break;
    case VideoFormat::WebM:
      args.insert(args.end(),
                  {"-vf", padEven, "-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-deadline",
                   "good", "-cpu-used", "5", "-row-mt", "1", "-pix_fmt", "yuv420p", "-f", "webm"});
      break;
    case VideoFormat::Gif:
      args.insert(args.end(), {"-filter_complex",
                               "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse",
                               "-loop", "0", "-f", "gif"});
      break;
  }
  args.push_back(output.string());
  return args;
}

VideoWriter::VideoWriter(std::filesystem::path path, int width, int height, VideoOptions options)
    : path_(std::move(path)), width_(width), height_(height) {
  const VideoFormat format = videoFormatForPath(path_);
  if (width < 1 || height < 1) {
    throw std::invalid_argument(path_.string() + ": video frame size " + std::to_string(width) +
                                "x" + std::to_string(height) + " must be at least 1x1");
  }
  if (!(options.fps > 0.0) || options.fps > 1000.0) {
    throw std::invalid_argument(path_.string() + ": frame rate " + formatFps(options.fps) +
                                " outside (0, 1000]");
  }
  const char* pathEnv = std::getenv("PATH");
  const std::filesystem::path exe = findExecutable(options.ffmpeg, pathEnv ? pathEnv : "");
  if (exe.empty()) {
    if (options.ffmpeg.find('/') != std::string::npos) {
      throw IoError(options.ffmpeg + ": ffmpeg not found or not executable");
    }
    throw IoError(options.ffmpeg + " not found on PATH: install the Debian package ffmpeg");
  }
  checkReplaceable(path_);
  tempPath_ = temporaryPathFor(path_);
  cleanupSlot_ = registerTemporaryFile(tempPath_.c_str());

  // ffmpeg's stderr goes to an anonymous temporary file, read back on failure.
  std::string errTemplate =
      (std::filesystem::temp_directory_path() / "kinviz-ffmpeg-XXXXXX").string();
  stderrFd_ = ::mkostemp(errTemplate.data(), O_CLOEXEC);
  if (stderrFd_ < 0) throw IoError(ioErrorMessage(errTemplate, "cannot create log file", errno));
  ::unlink(errTemplate.c_str());

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    const int err = errno;
    ::close(stderrFd_);
    throw IoError(ioErrorMessage(path_, "cannot create pipe to ffmpeg", err));
  }
  ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups per frame; failure is harmless

  std::vector<std::string> args = ffmpegArguments(format, width, height, options.fps, tempPath_);
  args.insert(args.begin(), exe.string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, stderrFd_, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, pipeOnly;
  sigemptyset(&none);
  sigemptyset(&pipeOnly);
  sigaddset(&pipeOnly, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &pipeOnly);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, exe.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    ::close(stderrFd_);
    throw IoError(ioErrorMessage(exe, "cannot start ffmpeg", rc));
  }
  pid_ = pid;
  pipeFd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  if (!done_) abort();
  if (stderrFd_ >= 0) ::close(stderrFd_);
  unregisterTemporaryFile(cleanupSlot_);
}

void VideoWriter::abort() noexcept {
  if (pipeFd_ >= 0) {
    ::close(pipeFd_);
    pipeFd_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  ::unlink(tempPath_.c_str());
  done_ = true;
}

void VideoWriter::write(const render::Image& frame) {
  if (done_) throw IoError(path_.string() + ": video already finished or failed");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgba.size() != static_cast<std::size_t>(width_) * height_ * 4) {
    throw std::invalid_argument(path_.string() + ": frame " + std::to_string(frames_) + " is " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", expected " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  }
  SigpipeGuard guard;
  const std::uint8_t* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(pipeFd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      if (err == EPIPE) failWithFfmpegOutput("ffmpeg stopped reading frames");
      failWithFfmpegOutput(std::string("cannot send frame to ffmpeg: ") + std::strerror(err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

int VideoWriter::waitChild() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      status = -1;
      break;
    }
  }
  pid_ = -1;
  return status;
}

void VideoWriter::finish() {
  if (done_) throw IoError(path_.string() + ": video already finished or failed");
  ::close(pipeFd_);
  pipeFd_ = -1;
  const int status = waitChild();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string what;
    if (status != -1 && WIFEXITED(status)) {
      what = "ffmpeg failed with exit status " + std::to_string(WEXITSTATUS(status));
    } else if (status != -1 && WIFSIGNALED(status)) {
      what = std::string("ffmpeg was killed by signal ") + ::strsignal(WTERMSIG(status));
    } else {
      what = "ffmpeg could not be waited for";
    }
    failWithFfmpegOutput(what);
  }
  try {
    renameAtomic(tempPath_, path_);
  } catch (...) {
    ::unlink(tempPath_.c_str());
    done_ = true;
    throw;
  }
  done_ = true;
}

std::string VideoWriter::stderrTail() const {
  std::string text;
  if (stderrFd_ < 0) return text;
  const off_t size = ::lseek(stderrFd_, 0, SEEK_END);
  if (size <= 0) return text;
  const off_t from = std::max<off_t>(0, size - 4096);
  text.resize(static_cast<std::size_t>(size - from));
  const ssize_t n = ::pread(stderrFd_, text.data(), text.size(), from);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  // Keep the last five non-empty lines.
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::size_t cut = text.size();
  for (int lines = 0; lines < 5 && cut != std::string::npos && cut > 0; ++lines) {
    cut = text.rfind('\n', cut - 1);
  }
  if (cut != std::string::npos && cut < text.size()) text = text.substr(cut + 1);
  return text;
}

void VideoWriter::failWithFfmpegOutput(const std::string& what) {
  if (pipeFd_ >= 0) {
    ::close(pipeFd_);
    pipeFd_ = -1;
  }
  std::string status;
  if (pid_ > 0) {
    const int st = waitChild();
    if (st != -1 && WIFEXITED(st))
      status = " (exit status " + std::to_string(WEXITSTATUS(st)) + ")";
  }
  ::unlink(tempPath_.c_str());
  done_ = true;
  std::string message = path_.string() + ": " + what + status;
  const std::string tail = stderrTail();
  message += tail.empty() ? std::string("; ffmpeg printed nothing") : ":\n" + tail;
  throw IoError(message);
}

}  // namespace kinviz
