// The `generated` fuzz target: the input's bytes seed a generator of a scene and a command line
// (scene_generator.cpp, option_generator.cpp), and the command runs in this process exactly as
// `kinviz WORDS` does (runCli), its standard output and error captured. The outcome is judged as
// the command line promises (docs/limits.md):
//   exit 0   the output exists and is what its name says (PNG, SVG, PDF, frame PNGs); eval's
//            output is valid UTF-8 and --json has no bare nan or inf
//   exit 2   one line `file:line:col: message`, or `kinviz: message` with the usage line; no
//            output was written
//   always   the scene file is unchanged and no temporary is left next to an output
// Anything else is a finding, reported with the scene and the command line to reproduce it.

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/io/input_files.hpp"
#include "kinematics/multibody/utf8_text.hpp"
#include "tests/fuzz/fuzz_rng.hpp"
#include "tests/fuzz/fuzz_targets.hpp"
#include "tests/fuzz/option_generator.hpp"
#include "tests/fuzz/scene_generator.hpp"

namespace kinviz::fuzz {

namespace fs = std::filesystem;

namespace {

int g_console_stderr = -1;

// The folder this process runs its generated commands in (one per process, removed at exit).
struct WorkFolder {
  fs::path path;
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& workFolder() {
  static const WorkFolder dir{[] {
    // In memory where the system has it: the figures' files (renamed into place without an
    // fsync) then never wait on a loaded disk.
    std::error_code ec;
    const fs::path base =
        fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    const fs::path d = base / ("kinviz-fuzz-generated-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }()};
  return dir.path;
}

// Standard output and error of this process sent to two files while a command runs.
class Capture {
 public:
  Capture(const fs::path& out, const fs::path& err) {
    std::fflush(nullptr);
    std::cout.flush();
    saved_out_ = ::dup(1);
    saved_err_ = ::dup(2);
    if (g_console_stderr < 0) g_console_stderr = saved_err_;
    redirect(out, 1);
    redirect(err, 2);
  }
  ~Capture() {
    std::fflush(nullptr);
    std::cout.flush();
    std::cerr.flush();
    ::dup2(saved_out_, 1);
    ::dup2(saved_err_, 2);
    ::close(saved_out_);
    if (g_console_stderr != saved_err_) ::close(saved_err_);
  }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;

 private:
  static void redirect(const fs::path& p, int fd) {
    const int f = ::open(p.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
    ::dup2(f, fd);
    ::close(f);
  }
  int saved_out_ = -1, saved_err_ = -1;
};

std::uint64_t seedOf(const Bytes& input) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (const char c : input) h = (h ^ std::uint8_t(c)) * 1099511628211ull;
  return h;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool located(const std::string& line, const std::string& file) {
  if (line.rfind(file + ":", 0) != 0) return false;
  std::size_t i = file.size() + 1;
  for (int k = 0; k < 2; ++k) {
    const std::size_t start = i;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
    if (i == start || i >= line.size() || line[i] != ':' || line.compare(start, 1, "0") == 0)
      return false;
    ++i;
  }
  return line.compare(i, 1, " ") == 0;
}

bool startsWith(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// A bare nan or inf where a JSON value goes (after ':', ',' or '[').
bool bareNonFinite(const std::string& json) {
  bool quoted = false;
  char last = 0;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '"' && (i == 0 || json[i - 1] != '\\')) quoted = !quoted;
    if (quoted) continue;
    if ((last == ':' || last == ',' || last == '[') &&
        (json.compare(i, 3, "nan") == 0 || json.compare(i, 4, "-nan") == 0 ||
         json.compare(i, 3, "inf") == 0 || json.compare(i, 4, "-inf") == 0))
      return true;
    if (c != ' ') last = c;
  }
  return false;
}

std::string commandLine(const std::vector<std::string>& words) {
  std::string s = "kinviz";
  for (const std::string& w : words) s += " " + w;
  return s;
}

}  // namespace

int consoleStderr() {
  return g_console_stderr >= 0 ? g_console_stderr : 2;
}

Outcome runGenerated(const Bytes& input) {
  Outcome o;
  Rng rng(seedOf(input));
  const GeneratedScene scene = generateScene(rng);
  const fs::path dir = workFolder();
  for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
  const fs::path scene_path = dir / "scene.yaml";
  const fs::path out_dir = dir / "out";
  fs::create_directories(out_dir);
  std::ofstream(scene_path, std::ios::binary) << scene.yaml;
  const std::vector<std::string> words = generateOptions(rng, scene, scene_path, out_dir);
  const std::string command = words.front();
  o.reproducer = "# " + commandLine(words) + "\n" + scene.yaml;

  std::vector<std::string> argv_words = {"kinviz"};
  argv_words.insert(argv_words.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& w : argv_words) argv.push_back(w.data());
  argv.push_back(nullptr);
  forgetInputFiles();
  int status = 0;
  {
    const Capture capture(dir / "stdout", dir / "stderr");
    status = runCli(int(argv_words.size()), argv.data());
  }
  const std::string out = readFile(dir / "stdout");
  const std::string err = readFile(dir / "stderr");
  const std::vector<std::string> err_lines = lines(err);
  const auto finding = [&](const std::string& what) {
    o.ok = false;
    o.problem = commandLine(words) + ": " + what + "; stderr: " + err.substr(0, 300);
  };

  std::vector<fs::path> outputs;
  for (const auto& e : fs::recursive_directory_iterator(out_dir)) outputs.push_back(e.path());
  for (const fs::path& p : outputs)
    if (p.filename().string().find(".tmp") != std::string::npos)
      return finding("a temporary was left behind: " + p.filename().string()), o;
  if (readFile(scene_path) != scene.yaml) return finding("the scene file was changed"), o;
  if (firstInvalidUtf8(out) != out.size() || firstInvalidUtf8(err) != err.size())
    return finding("output is not valid UTF-8"), o;

  if (status == 2) {
    o.signature = command + " error " + (err_lines.empty() ? "" : shapeOf(err_lines[0]));
    if (err_lines.empty()) return finding("exit status 2 without a message"), o;
    const bool scene_error = err_lines.size() == 1 && located(err_lines[0], scene_path.string());
    const bool set_error = err_lines.size() == 1 && startsWith(err_lines[0], "--set:");
    const bool usage = err_lines.size() == 2 && startsWith(err_lines[0], "kinviz: ") &&
                       startsWith(err_lines[1], "usage: ");
    const bool png = err_lines.size() == 1 && startsWith(err_lines[0], "kinviz: ");
    if (!scene_error && !set_error && !usage && !png)
      return finding("exit status 2 without one located line or a usage error"), o;
    if (!outputs.empty())
      return finding("exit status 2 but an output was written: " + outputs.front().string()), o;
    return o;
  }
  // Known and open (issue 26): a loop that closes at the start but not later in the motion is
  // found by figure, render, eval and plot while they sample the motion; it is a LoopError, which
  // those commands report as "kinviz: loop 'L' at t = ...: cannot close" with exit status 1,
  // without a place in the file. Counted apart (its own outcome shape), not yet a finding.
  if (status == 1 && err_lines.size() == 1 && startsWith(err_lines[0], "kinviz: loop '") &&
      err_lines[0].find("cannot close") != std::string::npos) {
    o.signature = command + " loop cannot close (exit 1, not located)";
    return o;
  }
  if (status != 0) return finding("exit status " + std::to_string(status)), o;

  o.signature = "ok " + command;
  if (command == "eval" && bareNonFinite(out))
    return finding("eval printed nan or inf where JSON needs a number or null"), o;
  if (command == "figure" || command == "plot") {
    const fs::path file = words[3];
    const std::string bytes = readFile(file);
    const std::string ext = file.extension().string();
    const bool right = ext == ".png"   ? startsWith(bytes, "\x89PNG\r\n\x1a\n")
                       : ext == ".svg" ? bytes.find("<svg") != std::string::npos
                                       : startsWith(bytes, "%PDF-");
    if (!right) return finding("the output is not a " + ext + " file"), o;
    o.drew = true;
  } else if (command == "render") {
    if (!fs::exists(out_dir / "frames" / "frame_0000.png"))
      return finding("render wrote no frame_0000.png"), o;
    o.drew = true;
  }
  return o;
}

}  // namespace kinviz::fuzz
