#pragma once
// The frame pipeline: the render thread pushes finished frames and goes on rendering the next
// one while encoder threads compress and write frame_NNNN.png files and an optional consumer
// (e.g. a VideoWriter) receives every frame in push order. The number of frames held at once
// is bounded, so memory does not grow with the length of the run.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/io/png.hpp"
#include "render/draw_list/image.hpp"

namespace kinviz {

class VideoWriter;

/// Returns the file name of frame `number`: "frame_0007.png" (at least four digits).
std::string frameFileName(int number);

/// Pipeline settings.
struct FramePipelineOptions {
  std::filesystem::path outputDir;  ///< folder for frame_NNNN.png; empty: write no PNG files
  int encoderThreads = 0;           ///< PNG encoder threads; 0: hardware_concurrency (>= 1)
  int maxInFlight = 0;              ///< frames held at once; 0: encoderThreads + 2
  PngOptions png = kFramePng;       ///< encoder settings
  /// Called on one thread with every frame, in push order (optional); e.g. forwardTo(video).
  std::function<void(int frameNumber, const render::Image& frame)> consumer;

  /// Sets `consumer` to send frames to `video` (which must outlive the pipeline; the caller
  /// calls video.finish() after the pipeline's finish()).
  void forwardTo(VideoWriter& video);
};

/// Per-stage timings, in milliseconds summed over frames, and the peak number of frames held.
struct FramePipelineStats {
  int frames = 0;           ///< frames pushed
  double encodeMs = 0.0;    ///< PNG compression (all encoder threads together)
  double writeMs = 0.0;     ///< atomic file writes
  double consumerMs = 0.0;  ///< the in-order consumer (video encoding back-pressure)
  double pushWaitMs = 0.0;  ///< time the render thread spent blocked in push()
  int peakInFlight = 0;     ///< most frames held at once

  /// Returns encodeMs / frames (0 without frames).
  double encodeMsPerFrame() const { return frames > 0 ? encodeMs / frames : 0.0; }
};

/// See the file comment. push() and finish() are called from one (the render) thread.
class FramePipeline {
 public:
  /// Starts the encoder (and consumer) threads; throws std::invalid_argument on bad options.
  explicit FramePipeline(FramePipelineOptions options);
  /// Stops and joins the threads; pending frames are dropped if finish() was not called.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  /// Hands frame `frameNumber` (>= 0) over, without copying its pixels; blocks while
  /// maxInFlight frames are held. Rethrows the first error of any stage.
  void push(int frameNumber, render::Image&& frame);
  /// Returns the pixel buffer of a frame the pipeline is done with (an empty image when there
  /// is none yet), so the render thread can draw the next frame into memory it has touched
  /// already instead of a fresh allocation.
  render::Image recycledImage();
  /// Waits until every frame is written and consumed, joins the threads and rethrows the first
  /// error of any stage. Call once.
  void finish();

  /// Returns the timings so far (complete after finish()).
  FramePipelineStats stats() const;

 private:
  struct Slot {
    int number = 0;
    render::Image image;
    bool encoded = false;
    bool consumed = false;
  };

  void encoderLoop();
  void consumerLoop();
  void release(Slot& slot);  // with mutex_ held
  void fail(std::exception_ptr error);
  void stopAndJoin();

  FramePipelineOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable workCv_;   // encoder threads: a frame to encode, or closing
  std::condition_variable orderCv_;  // consumer thread: a frame to consume, or closing
  std::condition_variable spaceCv_;  // push/finish: a frame released, or an error
  std::deque<std::shared_ptr<Slot>> toEncode_;
  std::deque<std::shared_ptr<Slot>> toConsume_;
  std::vector<render::Image> spare_;  // released pixel buffers for recycledImage()
  int inFlight_ = 0;
  bool closing_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  FramePipelineStats stats_;
  std::vector<std::thread> threads_;
};

}  // namespace kinviz
