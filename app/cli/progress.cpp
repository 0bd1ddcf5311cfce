#include "app/cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace kinviz {

namespace {

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

}  // namespace

std::string formatProgress(int done, int total, double elapsedSeconds, int width) {
  const int clampedDone = std::clamp(done, 0, std::max(total, 0));
  const double fraction = total > 0 ? static_cast<double>(clampedDone) / total : 1.0;
  const int filled = static_cast<int>(std::floor(fraction * width));
  std::string bar = "[";
  bar.append(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '.');
  bar += ']';
  const int digits = static_cast<int>(std::to_string(std::max(total, 0)).size());
  char counts[64];
  std::snprintf(counts, sizeof(counts), " %*d/%d", digits, clampedDone, total);
  std::string s = bar + counts;
  if (elapsedSeconds > 0.0 && clampedDone > 0) {
    const double rate = clampedDone / elapsedSeconds;
    char r[64];
    std::snprintf(r, sizeof(r), "  %.1f frames/s", rate);
    s += r;
    if (clampedDone < total) {
      s += "  " + formatDuration((total - clampedDone) / rate) + " left";
    } else {
      s += "  " + formatDuration(elapsedSeconds) + " total";
    }
  }
  return s;
}

ProgressBar::ProgressBar(int total, std::FILE* out)
    : ProgressBar(total, out, out == stderr && ::isatty(STDERR_FILENO) == 1) {}

ProgressBar::ProgressBar(int total, std::FILE* out, bool interactive)
    : out_(out), total_(total), interactive_(interactive), start_(Clock::now()) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(int done) {
  update(done, Clock::now());
}

void ProgressBar::update(int done, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = std::max(done_, done);
  if (!interactive_ || finished_) return;
  if (drawn_ && now - lastDraw_ < kRedrawInterval) return;
  draw(done_, now);
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!interactive_) return;
  draw(done_, Clock::now());
  std::fputc('\n', out_);
  std::fflush(out_);
}

int ProgressBar::redraws() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return redraws_;
}

void ProgressBar::draw(int done, Clock::time_point now) {
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // Carriage return, the bar, then clear to the end of the line.
  std::fprintf(out_, "\r%s\x1b[K", formatProgress(done, total_, elapsed).c_str());
  std::fflush(out_);
  lastDraw_ = now;
  drawn_ = true;
  ++redraws_;
}

}  // namespace kinviz
