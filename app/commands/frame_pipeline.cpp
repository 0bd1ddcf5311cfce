#include "app/commands/frame_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "app/io/atomic_file.hpp"
#include "app/io/video_writer.hpp"

namespace kinviz {

namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

std::string frameFileName(int number) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "frame_%04d.png", number);
  return buf;
}

void FramePipelineOptions::forwardTo(VideoWriter& video) {
  consumer = [&video](int, const render::Image& frame) { video.write(frame); };
}

FramePipeline::FramePipeline(FramePipelineOptions options) : options_(std::move(options)) {
  if (options_.encoderThreads < 0) {
    throw std::invalid_argument("frame pipeline: encoder threads " +
                                std::to_string(options_.encoderThreads) + " must be >= 0");
  }
  if (options_.maxInFlight < 0) {
    throw std::invalid_argument("frame pipeline: frames in flight " +
                                std::to_string(options_.maxInFlight) + " must be >= 0");
  }
  if (options_.encoderThreads == 0) {
    options_.encoderThreads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  }
  if (options_.maxInFlight == 0) options_.maxInFlight = options_.encoderThreads + 2;
  const int encoders = options_.outputDir.empty() ? 0 : options_.encoderThreads;
  try {
    for (int i = 0; i < encoders; ++i) threads_.emplace_back([this] { encoderLoop(); });
    if (options_.consumer) threads_.emplace_back([this] { consumerLoop(); });
  } catch (...) {
    stopAndJoin();
    throw;
  }
}

FramePipeline::~FramePipeline() {
  stopAndJoin();
}

void FramePipeline::stopAndJoin() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    if (!finished_ && !error_) {
      // Abandoned without finish(): drop what has not started.
      toEncode_.clear();
      toConsume_.clear();
    }
  }
  workCv_.notify_all();
  orderCv_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

void FramePipeline::fail(std::exception_ptr error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = error;
  }
  workCv_.notify_all();
  orderCv_.notify_all();
  spaceCv_.notify_all();
}

void FramePipeline::release(Slot& slot) {
  // Both stages are done with the pixels; keep the buffer for a later frame (at most
  // maxInFlight of them, so the memory stays bounded).
  if (static_cast<int>(spare_.size()) < options_.maxInFlight) {
    spare_.push_back(std::move(slot.image));
  }
  slot.image = render::Image();
  --inFlight_;
  spaceCv_.notify_all();
}

void FramePipeline::push(int frameNumber, render::Image&& frame) {
  if (frameNumber < 0) {
    throw std::invalid_argument("frame pipeline: frame number " + std::to_string(frameNumber) +
                                " must be >= 0");
  }
  const auto start = std::chrono::steady_clock::now();
  auto slot = std::make_shared<Slot>();
  slot->number = frameNumber;
  slot->image = std::move(frame);
  const bool encode = !options_.outputDir.empty();
  const bool consume = static_cast<bool>(options_.consumer);
  slot->encoded = !encode;
  slot->consumed = !consume;
  std::unique_lock<std::mutex> lock(mutex_);
  if (finished_) throw std::logic_error("frame pipeline: push() after finish()");
  spaceCv_.wait(lock, [&] { return error_ || inFlight_ < options_.maxInFlight; });
  stats_.pushWaitMs += msSince(start);
  if (error_) std::rethrow_exception(error_);
  ++stats_.frames;
  if (!encode && !consume) return;  // nothing to do with it
  ++inFlight_;
  stats_.peakInFlight = std::max(stats_.peakInFlight, inFlight_);
  if (encode) toEncode_.push_back(slot);
  if (consume) toConsume_.push_back(slot);
  lock.unlock();
  if (encode) workCv_.notify_one();
  if (consume) orderCv_.notify_one();
}

render::Image FramePipeline::recycledImage() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spare_.empty()) return {};
  render::Image image = std::move(spare_.back());
  spare_.pop_back();
  return image;
}

void FramePipeline::encoderLoop() {
  PngEncoder encoder;
  for (;;) {
    std::shared_ptr<Slot> slot;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      workCv_.wait(lock, [&] { return error_ || closing_ || !toEncode_.empty(); });
      if (error_ || toEncode_.empty()) return;
      slot = std::move(toEncode_.front());
      toEncode_.pop_front();
    }
    try {
      const auto t0 = std::chrono::steady_clock::now();
      const std::span<const std::uint8_t> bytes = encoder.encode(slot->image, options_.png);
      const double encodeMs = msSince(t0);
      const auto t1 = std::chrono::steady_clock::now();
      writeFileAtomic(options_.outputDir / frameFileName(slot->number), bytes,
                      Durability::Replaced);
      const double writeMs = msSince(t1);
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.encodeMs += encodeMs;
      stats_.writeMs += writeMs;
      slot->encoded = true;
      if (slot->consumed) release(*slot);
    } catch (...) {
      fail(std::current_exception());
      return;
    }
  }
}

void FramePipeline::consumerLoop() {
  for (;;) {
    std::shared_ptr<Slot> slot;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      orderCv_.wait(lock, [&] { return error_ || closing_ || !toConsume_.empty(); });
      if (error_ || toConsume_.empty()) return;
      slot = std::move(toConsume_.front());
      toConsume_.pop_front();
    }
    try {
      const auto t0 = std::chrono::steady_clock::now();
      options_.consumer(slot->number, slot->image);
      const double ms = msSince(t0);
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.consumerMs += ms;
      slot->consumed = true;
      if (slot->encoded) release(*slot);
    } catch (...) {
      fail(std::current_exception());
      return;
    }
  }
}

void FramePipeline::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (finished_) throw std::logic_error("frame pipeline: finish() called twice");
    finished_ = true;
    closing_ = true;
  }
  workCv_.notify_all();
  orderCv_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

FramePipelineStats FramePipeline::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace kinviz
