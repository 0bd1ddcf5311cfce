#include "app/commands/frame_pipeline.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "app/io/atomic_file.hpp"
#include "app/io/png.hpp"
#include "app/io/video_writer.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

using kinviz::test_support::TempDir;

// A frame whose first pixel encodes its number, with some structure to compress.
render::Image numberedFrame(int number, int w = 96, int h = 64) {
  render::Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(number);
      p[1] = static_cast<std::uint8_t>(x + number);
      p[2] = static_cast<std::uint8_t>(y * 3);
      p[3] = 255;
    }
  }
  return img;
}

TEST(FramePipeline, FrameFileNames) {
  EXPECT_EQ(frameFileName(7), "frame_0007.png");
  EXPECT_EQ(frameFileName(12345), "frame_12345.png");
}

TEST(FramePipeline, WritesFramesWithCallerNumbersAndForwardsInOrder) {
  TempDir dir;
  std::vector<int> order;
  FramePipelineOptions opt;
  opt.outputDir = dir.path();
  opt.encoderThreads = 3;
  opt.consumer = [&](int number, const render::Image& frame) {
    EXPECT_EQ(frame.pixel(0, 0)[0], number);
    order.push_back(number);
  };
  FramePipeline pipeline(opt);
  for (int n = 40; n < 60; ++n) {
    render::Image frame = numberedFrame(n);
    pipeline.push(n, std::move(frame));
    EXPECT_TRUE(frame.rgba.empty());  // moved, not copied
  }
  pipeline.finish();
  std::vector<int> expectedOrder;
  std::vector<std::string> expectedNames;
  for (int n = 40; n < 60; ++n) {
    expectedOrder.push_back(n);
    expectedNames.push_back(frameFileName(n));
  }
  EXPECT_EQ(order, expectedOrder);
  EXPECT_EQ(dir.names(), expectedNames);  // nothing else, no temporaries
  for (int n = 40; n < 60; ++n) {
    EXPECT_EQ(readPng(dir.path() / frameFileName(n)).rgba, numberedFrame(n).rgba);
  }
  const FramePipelineStats s = pipeline.stats();
  EXPECT_EQ(s.frames, 20);
  EXPECT_GT(s.encodeMs, 0.0);
  EXPECT_GT(s.encodeMsPerFrame(), 0.0);
}

TEST(FramePipeline, PeakFramesHeldIsBounded) {
  TempDir dir;
  std::atomic<int> consumed{0};
  FramePipelineOptions opt;
  opt.outputDir = dir.path();
  opt.encoderThreads = 2;
  opt.maxInFlight = 3;
  // A slow consumer (like a video encoder) makes the render thread wait.
  opt.consumer = [&](int, const render::Image&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    ++consumed;
  };
  FramePipeline pipeline(opt);
  for (int n = 0; n < 30; ++n) pipeline.push(n, numberedFrame(n));
  pipeline.finish();
  EXPECT_EQ(consumed.load(), 30);
  EXPECT_EQ(pipeline.stats().peakInFlight, 3);
  EXPECT_GT(pipeline.stats().pushWaitMs, 0.0);
  EXPECT_EQ(dir.names().size(), 30u);
}

// The render thread draws into pixel buffers the pipeline is done with, so a long run does
// not allocate (and page in) a fresh frame each time; at most maxInFlight buffers are kept.
TEST(FramePipeline, RecyclesPixelBuffersOfWrittenFrames) {
  TempDir dir;
  FramePipelineOptions opt;
  opt.outputDir = dir.path();
  opt.encoderThreads = 2;
  opt.maxInFlight = 3;
  FramePipeline pipeline(opt);
  EXPECT_TRUE(pipeline.recycledImage().rgba.empty());  // nothing released yet
  std::vector<const std::uint8_t*> pushed;
  int recycled = 0;
  for (int n = 0; n < 40; ++n) {
    render::Image frame = pipeline.recycledImage();
    if (!frame.rgba.empty()) {
      ++recycled;
      EXPECT_NE(std::find(pushed.begin(), pushed.end(), frame.rgba.data()), pushed.end());
    }
    const render::Image content = numberedFrame(n);
    frame.width = content.width;
    frame.height = content.height;
    frame.rgba.assign(content.rgba.begin(), content.rgba.end());  // keeps the capacity
    pushed.push_back(frame.rgba.data());
    pipeline.push(n, std::move(frame));
  }
  pipeline.finish();
  EXPECT_GT(recycled, 20);
  int kept = 0;
  while (!pipeline.recycledImage().rgba.empty()) ++kept;
  EXPECT_GE(kept, 1);
  EXPECT_LE(kept, opt.maxInFlight);
  for (int n = 0; n < 40; ++n) {
    EXPECT_EQ(readPng(dir.path() / frameFileName(n)).rgba, numberedFrame(n).rgba) << n;
  }
}

TEST(FramePipeline, WorkerErrorPropagatesToCaller) {
  TempDir dir;
  const fs::path notADir = dir.path() / "file";
  std::ofstream(notADir) << "x";
  FramePipelineOptions opt;
  opt.outputDir = notADir;
  opt.encoderThreads = 2;
  FramePipeline pipeline(opt);
  std::string message;
  int pushed = 0;
  try {
    for (int n = 0; n < 1000; ++n) {
      pipeline.push(n, numberedFrame(n));
      ++pushed;
    }
    pipeline.finish();
  } catch (const IoError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
  EXPECT_LT(pushed, 1000);  // the pipeline stopped early
  EXPECT_EQ(dir.names(), std::vector<std::string>{"file"});
}

TEST(FramePipeline, ConsumerErrorPropagatesFirstErrorWins) {
  FramePipelineOptions opt;  // no PNG files, consumer only
  opt.consumer = [](int number, const render::Image&) {
    if (number == 3) throw std::runtime_error("consumer failed at 3");
    if (number > 3) throw std::runtime_error("later error");
  };
  FramePipeline pipeline(opt);
  std::string message;
  try {
    for (int n = 0; n < 100; ++n) pipeline.push(n, numberedFrame(n, 8, 8));
    pipeline.finish();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "consumer failed at 3");
}

TEST(FramePipeline, FinishRethrowsAfterLastPush) {
  TempDir dir;
  FramePipelineOptions opt;
  opt.outputDir = dir.path() / "missing";
  opt.encoderThreads = 1;
  FramePipeline pipeline(opt);
  pipeline.push(0, numberedFrame(0));
  EXPECT_THROW(pipeline.finish(), IoError);
}

TEST(FramePipeline, ForwardsToVideoWriter) {
  TempDir dir;
  VideoWriter video(dir.path() / "clip.mp4", 96, 64, VideoOptions{24.0, "ffmpeg"});
  FramePipelineOptions opt;
  opt.outputDir = dir.path();
  opt.forwardTo(video);
  FramePipeline pipeline(opt);
  for (int n = 0; n < 12; ++n) pipeline.push(n, numberedFrame(n));
  pipeline.finish();
  video.finish();
  EXPECT_EQ(video.framesWritten(), 12);
  EXPECT_EQ(dir.names().size(), 13u);
  EXPECT_TRUE(fs::exists(dir.path() / "clip.mp4"));
}

TEST(FramePipeline, BadOptionsAndMisuse) {
  FramePipelineOptions bad;
  bad.encoderThreads = -1;
  EXPECT_THROW(FramePipeline{bad}, std::invalid_argument);
  FramePipeline pipeline(FramePipelineOptions{});
  EXPECT_THROW(pipeline.push(-1, numberedFrame(0)), std::invalid_argument);
  pipeline.finish();
  EXPECT_THROW(pipeline.push(0, numberedFrame(0)), std::logic_error);
}

TEST(FramePipeline, AbandonedPipelineJoinsCleanly) {
  TempDir dir;
  {
    FramePipelineOptions opt;
    opt.outputDir = dir.path();
    opt.encoderThreads = 1;
    FramePipeline pipeline(opt);
    for (int n = 0; n < 3; ++n) pipeline.push(n, numberedFrame(n));
  }
  for (const std::string& name : dir.names()) EXPECT_EQ(name.front(), 'f') << name;
}

}  // namespace
}  // namespace kinviz
