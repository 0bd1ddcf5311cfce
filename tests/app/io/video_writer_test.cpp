#include "app/io/video_writer.hpp"
#include "tests/temp_dir.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "app/io/atomic_file.hpp"

namespace kinviz {
namespace {

namespace fs = std::filesystem;

using kinviz::test_support::TempDir;

render::Image movingSquare(int w, int h, int k) {
  render::Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const bool in = x >= 2 * k && x < 2 * k + 10 && y >= 10 && y < 20;
      p[0] = in ? 200 : 255;
      p[1] = in ? 30 : 255;
      p[2] = in ? 30 : static_cast<std::uint8_t>(255 - y);
      p[3] = 255;
    }
  }
  return img;
}

// Runs ffprobe on the first video stream and returns its key=value fields.
std::map<std::string, std::string> probe(const fs::path& file) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,pix_fmt "
      "-of default=noprint_wrappers=1 '" +
      file.string() + "'";
  std::map<std::string, std::string> out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char line[256];
  while (std::fgets(line, sizeof(line), p) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const auto eq = s.find('=');
    if (eq != std::string::npos) out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  ::pclose(p);
  return out;
}

struct VideoCase {
  const char* file;
  int w, h;
  const char* codec;
  int probedW, probedH;
  const char* pixFmt;
};

class VideoEncode : public testing::TestWithParam<VideoCase> {};

TEST_P(VideoEncode, TwelveFramesProbeRight) {
  const VideoCase c = GetParam();
  TempDir dir;
  const fs::path out = dir.path() / c.file;
  {
    VideoWriter writer(out, c.w, c.h, VideoOptions{12.0, "ffmpeg"});
    for (int k = 0; k < 12; ++k) writer.write(movingSquare(c.w, c.h, k));
    EXPECT_EQ(writer.framesWritten(), 12);
    EXPECT_FALSE(fs::exists(out));  // only the temporary exists until finish()
    writer.finish();
  }
  ASSERT_TRUE(fs::exists(out));
  EXPECT_EQ(dir.names(), std::vector<std::string>{c.file});  // no temporary left
  const auto info = probe(out);
  EXPECT_EQ(info.count("codec_name") ? info.at("codec_name") : "", c.codec);
  EXPECT_EQ(info.count("width") ? info.at("width") : "", std::to_string(c.probedW));
  EXPECT_EQ(info.count("height") ? info.at("height") : "", std::to_string(c.probedH));
  EXPECT_EQ(info.count("nb_read_frames") ? info.at("nb_read_frames") : "", "12");
  if (c.pixFmt != nullptr) {
    EXPECT_EQ(info.count("pix_fmt") ? info.at("pix_fmt") : "", c.pixFmt);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, VideoEncode,
                         testing::Values(VideoCase{"clip.mp4", 64, 48, "h264", 64, 48, "yuv420p"},
                                         VideoCase{"odd.mp4", 63, 47, "h264", 64, 48, "yuv420p"},
                                         VideoCase{"clip.webm", 64, 48, "vp9", 64, 48, "yuv420p"},
                                         VideoCase{"odd.webm", 33, 21, "vp9", 34, 22, "yuv420p"},
                                         VideoCase{"clip.gif", 63, 47, "gif", 63, 47, nullptr}),
                         [](const testing::TestParamInfo<VideoCase>& info) {
                           std::string name = info.param.file;
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

TEST(VideoWriter, ChoosesFormatByExtension) {
  EXPECT_EQ(videoFormatForPath("a/b.mp4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatForPath("b.WebM"), VideoFormat::WebM);
  EXPECT_EQ(videoFormatForPath("c.gif"), VideoFormat::Gif);
  try {
    videoFormatForPath("movie.avi");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "movie.avi: unsupported video extension '.avi' (supported: .mp4, .webm, .gif)");
  }
  EXPECT_THROW(VideoWriter("x.mkv", 4, 4), std::invalid_argument);
  EXPECT_THROW(VideoWriter("x.mp4", 0, 4), std::invalid_argument);
  EXPECT_THROW(VideoWriter("x.mp4", 4, 4, VideoOptions{0.0, "ffmpeg"}), std::invalid_argument);
}

TEST(VideoWriter, FfmpegMissingFromPathIsAClearError) {
  TempDir dir;
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", dir.path().c_str(), 1);
  std::string message;
  try {
    VideoWriter writer(dir.path() / "a.mp4", 8, 8);
  } catch (const IoError& e) {
    message = e.what();
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(message, "ffmpeg not found on PATH: install the Debian package ffmpeg");
  EXPECT_TRUE(dir.names().empty());
}

TEST(VideoWriter, FindExecutableSearchesPath) {
  EXPECT_EQ(findExecutable("sh", "/nonexistent:/bin:/usr/bin"), fs::path("/bin/sh"));
  EXPECT_TRUE(findExecutable("no-such-program-kinviz", "/bin:/usr/bin").empty());
  EXPECT_EQ(findExecutable("/bin/sh", ""), fs::path("/bin/sh"));
}

TEST(VideoWriter, WrongFrameSizeIsRejected) {
  TempDir dir;
  VideoWriter writer(dir.path() / "a.gif", 16, 16);
  EXPECT_THROW(writer.write(render::Image(16, 15)), std::invalid_argument);
}

TEST(VideoWriter, FfmpegErrorIncludesItsStderrAndLeavesNothing) {
  TempDir dir;
  // The destination folder does not exist: ffmpeg itself fails to open its output.
  const fs::path out = dir.path() / "missing" / "a.mp4";
  VideoWriter writer(out, 16, 16);
  std::string message;
  try {
    for (int k = 0; k < 3; ++k) writer.write(movingSquare(16, 16, 0));
    writer.finish();
  } catch (const IoError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("a.mp4: ffmpeg"), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  EXPECT_TRUE(dir.names().empty());
}

TEST(VideoWriter, FfmpegDyingMidStreamThrowsInsteadOfSigpipe) {
  TempDir dir;
  const fs::path fake = dir.path() / "fake-ffmpeg";
  {
    std::ofstream script(fake);
    script << "#!/bin/sh\necho 'simulated encoder crash' >&2\nexit 3\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  const fs::path out = dir.path() / "a.mp4";
  VideoWriter writer(out, 512, 512, VideoOptions{25.0, fake.string()});
  std::string message;
  try {
    // 1 MiB frames: more than the pipe holds, so writes hit EPIPE once the script has exited.
    for (int k = 0; k < 64; ++k) writer.write(render::Image(512, 512));
    writer.finish();
  } catch (const IoError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("exit status 3"), std::string::npos) << message;
  EXPECT_NE(message.find("simulated encoder crash"), std::string::npos) << message;
  EXPECT_EQ(dir.names(), std::vector<std::string>{"fake-ffmpeg"});
}

TEST(VideoWriter, AbandonedWriterRemovesTemporary) {
  TempDir dir;
  {
    VideoWriter writer(dir.path() / "a.webm", 16, 16);
    writer.write(movingSquare(16, 16, 0));
  }
  EXPECT_TRUE(dir.names().empty());
}

}  // namespace
}  // namespace kinviz
