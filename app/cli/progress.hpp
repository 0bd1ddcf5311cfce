#pragma once
// A one-line progress bar on a terminal: frames done / total, frames per second, time left.
// Redrawn at most ten times a second; silent when the stream is not a terminal.

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace kinviz {

/// Returns the bar text (no line control characters), e.g.
/// "[#########.......]  45/100  12.3 frames/s  0:04 left" for `width` bar cells.
std::string formatProgress(int done, int total, double elapsedSeconds, int width = 30);

/// Progress display for a run of `total` frames. Thread-safe.
class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;

  /// Draws to `out` if `interactive` (by default: when `out` is stderr and stderr is a tty).
  explicit ProgressBar(int total, std::FILE* out = stderr);
  /// As above with interactivity forced on or off.
  ProgressBar(int total, std::FILE* out, bool interactive);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Records `done` frames finished; redraws if 100 ms have passed since the last redraw.
  void update(int done);
  /// As update(done) with an explicit time (for tests).
  void update(int done, Clock::time_point now);
  /// Draws the final state and ends the line (once; also called by the destructor).
  void finish();

  /// Number of redraws so far.
  int redraws() const;

 private:
  void draw(int done, Clock::time_point now);  // with mutex_ held

  mutable std::mutex mutex_;
  std::FILE* out_;
  int total_;
  bool interactive_;
  bool finished_ = false;
  int done_ = 0;
  int redraws_ = 0;
  Clock::time_point start_;
  Clock::time_point lastDraw_;
  bool drawn_ = false;
};

}  // namespace kinviz
