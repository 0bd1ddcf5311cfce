// A deterministic mutation fuzzer for the three parsers that read untrusted bytes: the scene
// parser with the evaluator behind it, the expression compiler and the PNG decoder.
//
// Seeds: the built-in scenes (assets/scenes/*.yaml), the motion expressions found in them plus
// a few hand-written ones, the golden PNGs (tests/golden/*.png) and a few tiny encoded images.
// Each input is a seed with 1-4 stacked mutations (byte flips, insertions, deletions, splices
// with another corpus entry, and format-aware ones: YAML scalar/key/line edits, expression
// tokens, PNG chunks with their CRC fixed). A mutant whose outcome is new (success, or an error
// message of a shape not seen yet) joins the corpus.
//
// Every input must give success or exactly one error line with a location:
//   scene       SceneError "file:line:col: message" (or a LoopError while evaluating)
//   expression  ExpressionError with a column inside the text (+1 for "at the end")
//   png         PngFormatError "name: message"
// Anything else is a finding: another exception type, a message of several lines or without a
// location, an input slower than --max-ms; a crash or sanitizer report ends the run (the input
// is in --current FILE). Prints inputs/second, the corpus size and the findings; exit status 1
// when there were findings.
//
//   kinviz_fuzz --source DIR [--seed N] [--runs N] [--seconds S] [--max-ms MS]
//               [--findings DIR] [--current FILE] [--target scene|expression|png|generated]
//               [--min-drew N]   (generated: fewer than N inputs that drew a picture fail)
//   kinviz_fuzz --source DIR --write-seeds OUT
//     writes the seeds to OUT/scene, OUT/expression and OUT/png, one file each (the seed corpora
//     of the libFuzzer entry points, libfuzzer_*.cpp), and exits.

#include <sys/resource.h>
#include <unistd.h>

#include <zlib.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/io/png.hpp"
#include "tests/fuzz/fuzz_rng.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

namespace kinviz::fuzz {

namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Dictionaries

const std::vector<std::string> kYamlValues = {"0",
                                              "-0",
                                              "1",
                                              "-1",
                                              "1e308",
                                              "-1e308",
                                              "1e-320",
                                              "4.9e-324",
                                              "1e400",
                                              "nan",
                                              ".nan",
                                              ".inf",
                                              "-.inf",
                                              "~",
                                              "null",
                                              "[]",
                                              "{}",
                                              "[1, 2]",
                                              "[1, 2, 3, 4]",
                                              "[[1, 2], [3, 4]]",
                                              "{a: 1}",
                                              "\"\"",
                                              "''",
                                              "t",
                                              "1/t",
                                              "1/(t-1)",
                                              "sqrt(-1)",
                                              "log(0)",
                                              "asin(2)",
                                              "t^1e9",
                                              "exp(1000)",
                                              "1e6*t",
                                              "99999999999999999999",
                                              "0x10",
                                              "*a",
                                              "&a x",
                                              "!!binary aGVsbG8=",
                                              "!!str 1",
                                              "|\n  x",
                                              ">-\n  y",
                                              "<<: *a",
                                              "pi",
                                              "deg",
                                              "30 deg",
                                              "30deg",
                                              "-",
                                              "?",
                                              "'",
                                              "\"",
                                              "\"a\\nb\"",
                                              "\"\\0\"",
                                              "I",
                                              "A",
                                              "B",
                                              "F1",
                                              "F2",
                                              "z",
                                              "x",
                                              "[0, 0, 1]",
                                              "[1e308, 1e308, 1e308]",
                                              "[0, 0, 0]",
                                              "revolute",
                                              "prismatic",
                                              "rolling",
                                              "diff_drive",
                                              "bicycle",
                                              "spherical",
                                              "free",
                                              "planar",
                                              "fixed",
                                              "cubic",
                                              "quintic",
                                              "zyx",
                                              "xyz",
                                              "zxz",
                                              "true",
                                              "false",
                                              "yes",
                                              "[t, 1]",
                                              "[[0, 0], [0, 1]]",
                                              "[[0, 0], [1, 1e308]]",
                                              "{solve: 0}",
                                              "{follow: robot.x}",
                                              "{keyframes: [[0, 0], [1, 1]]}",
                                              "sin(t)",
                                              "mod(t, 0)",
                                              "floor(1e308*t)",
                                              "atan2(0, 0)",
                                              "clamp(t, 1, 0)",
                                              "pow(t, 0.5)",
                                              "(t)^0.5",
                                              "-2^0.5",
                                              "abs(t)",
                                              "1e-9*t"};

const std::vector<std::string> kYamlKeys = {"name",
                                            "title",
                                            "description",
                                            "parameters",
                                            "time",
                                            "start",
                                            "end",
                                            "fps",
                                            "figure",
                                            "step",
                                            "frames",
                                            "parent",
                                            "position",
                                            "rotation",
                                            "joint",
                                            "type",
                                            "axis",
                                            "motion",
                                            "coordinate",
                                            "coordinates",
                                            "sequence",
                                            "along",
                                            "radius",
                                            "track",
                                            "left",
                                            "right",
                                            "wheel_radius",
                                            "wheelbase",
                                            "speed",
                                            "steering",
                                            "initial",
                                            "keyframes",
                                            "interpolation",
                                            "follow",
                                            "scale",
                                            "offset",
                                            "solve",
                                            "points",
                                            "frame",
                                            "vectors",
                                            "from",
                                            "to",
                                            "in",
                                            "bodies",
                                            "shape",
                                            "size",
                                            "color",
                                            "width",
                                            "length",
                                            "loops",
                                            "a",
                                            "b",
                                            "components",
                                            "show",
                                            "labels",
                                            "velocity",
                                            "acceleration",
                                            "angular_velocity",
                                            "velocity_sum",
                                            "traces",
                                            "icr",
                                            "centrodes",
                                            "instant_centres",
                                            "screw_axes",
                                            "grid",
                                            "units",
                                            "planar",
                                            "graphical",
                                            "polygons",
                                            "sliding",
                                            "on",
                                            "body",
                                            "camera",
                                            "projection",
                                            "eye",
                                            "target",
                                            "up",
                                            "azimuth",
                                            "elevation",
                                            "margin",
                                            "label",
                                            "euler",
                                            "angles",
                                            "angle"};

const std::vector<std::string> kExpressionTokens = {
    "t",      "pi",       "e",        "a1",      "w",      "(",        ")",      "+",     "-",
    "*",      "/",        "^",        ",",       "0",      "1",        "2",      "0.5",   "1e308",
    "1e-308", "1e400",    ".",        "5.",      "sin(",   "cos(",     "tan(",   "asin(", "acos(",
    "atan(",  "atan2(",   "sinh(",    "cosh(",   "tanh(",  "sqrt(",    "exp(",   "log(",  "abs(",
    "sign(",  "min(",     "max(",     "pow(",    "floor(", "mod(",     "clamp(", "deg",   " ",
    "°",      "\t",       "x",        "tt",      "sinn(",  "1e",       "e5",     "--",    "^-",
    "^^",     "((((((((", "))))))))", "t^t^t^t", "0^0",    "(-1)^0.5", "1/0",    "0/0"};

// ---------------------------------------------------------------------------------------------
// Mutations

std::vector<std::string> splitLines(const Bytes& s) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t end = s.find('\n', pos);
    if (end == std::string::npos) {
      lines.push_back(s.substr(pos));
      break;
    }
    lines.push_back(s.substr(pos, end - pos));
    pos = end + 1;
  }
  return lines;
}

Bytes joinLines(const std::vector<std::string>& lines) {
  Bytes out;
  for (std::size_t i = 0; i < lines.size(); ++i) out += (i ? "\n" : "") + lines[i];
  return out;
}

void byteMutation(Rng& rng, Bytes& s, const Bytes& other) {
  const std::size_t n = s.size();
  switch (rng.below(7)) {
    case 0:  // flip one bit
      if (n) s[rng.below(n)] ^= char(1u << rng.below(8));
      break;
    case 1:  // random byte
      if (n) s[rng.below(n)] = char(rng.below(256));
      break;
    case 2:  // insert bytes
      s.insert(rng.below(n + 1), std::string(1 + rng.below(4), char(rng.below(256))));
      break;
    case 3:  // delete a range
      if (n) {
        const std::size_t at = rng.below(n);
        s.erase(at, 1 + rng.below(std::min<std::size_t>(n - at, 64)));
      }
      break;
    case 4:  // duplicate a range
      if (n) {
        const std::size_t at = rng.below(n);
        const std::size_t len = 1 + rng.below(std::min<std::size_t>(n - at, 64));
        s.insert(rng.below(n + 1), s.substr(at, len));
      }
      break;
    case 5:  // splice: a prefix of this, a suffix of the other
      if (!other.empty()) s = s.substr(0, rng.below(n + 1)) + other.substr(rng.below(other.size()));
      break;
    default:  // insert a piece of the other input
      if (!other.empty()) {
        const std::size_t at = rng.below(other.size());
        s.insert(rng.below(n + 1),
                 other.substr(at, 1 + rng.below(std::min<std::size_t>(other.size() - at, 64))));
      }
      break;
  }
}

// Position of a YAML scalar value on a line: after ": ", "- ", "[" or ", ".
std::optional<std::pair<std::size_t, std::size_t>> scalarSpan(Rng& rng, const std::string& line) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const bool starts = (line[i] == ':' || line[i] == '-' || line[i] == ',') && line[i + 1] == ' ';
    if (!starts && line[i] != '[' && line[i] != '{') continue;
    std::size_t b = i + (starts ? 2 : 1);
    while (b < line.size() && line[b] == ' ') ++b;
    std::size_t e = b;
    while (e < line.size() && line[e] != ',' && line[e] != ']' && line[e] != '}' &&
           line[e] != '#' && !(line[e] == ':' && e + 1 < line.size() && line[e + 1] == ' '))
      ++e;
    if (e > b) spans.emplace_back(b, e - b);
  }
  if (spans.empty()) return std::nullopt;
  return rng.pick(spans);
}

void yamlMutation(Rng& rng, Bytes& s, const Bytes& other) {
  std::vector<std::string> lines = splitLines(s);
  if (lines.empty()) lines.push_back("");
  const std::size_t i = rng.below(lines.size());
  std::string& line = lines[i];
  switch (rng.below(12)) {
    case 9:  // deep nesting around a value
      if (const auto span = scalarSpan(rng, line)) {
        const std::size_t k = std::vector<std::size_t>{2, 10, 70, 3000}[rng.below(4)];
        const bool flow = rng.chance(70);
        line.replace(
            span->first, span->second,
            flow
                ? std::string(k, '[') + line.substr(span->first, span->second) + std::string(k, ']')
                : std::string("\n") + std::string(4, ' ') +
                      [&] {
                        std::string dashes;
                        for (std::size_t d = 0; d < k; ++d) dashes += "- ";
                        return dashes;
                      }() +
                      "x");
      }
      break;
    case 10:  // a long value (names, labels, expressions)
      if (const auto span = scalarSpan(rng, line))
        line.replace(span->first, span->second,
                     std::string(std::vector<std::size_t>{100, 300, 5000, 100000}[rng.below(4)],
                                 "WtW1+("[rng.below(6)]));
      break;
    case 11: {  // a block of lines repeated (many frames, points, keys)
      const std::size_t len = 1 + rng.below(std::min<std::size_t>(lines.size() - i, 6));
      const std::vector<std::string> block(lines.begin() + long(i), lines.begin() + long(i + len));
      const std::size_t times = std::vector<std::size_t>{2, 10, 100}[rng.below(3)];
      for (std::size_t t = 0; t < times; ++t)
        lines.insert(lines.begin() + long(i + len), block.begin(), block.end());
      break;
    }
    case 0:
    case 1:
    case 2:  // replace a scalar value
      if (const auto span = scalarSpan(rng, line))
        line.replace(span->first, span->second, rng.pick(kYamlValues));
      break;
    case 3: {  // replace a key
      const std::size_t colon = line.find(": ");
      std::size_t b = line.find_first_not_of(" -{", 0);
      if (colon != std::string::npos && b != std::string::npos && b < colon)
        line.replace(b, colon - b, rng.pick(kYamlKeys));
      break;
    }
    case 4:  // duplicate a line
      lines.insert(lines.begin() + long(rng.below(lines.size() + 1)), line);
      break;
    case 5:  // delete a line
      lines.erase(lines.begin() + long(i));
      break;
    case 6:  // swap two lines
      std::swap(line, lines[rng.below(lines.size())]);
      break;
    case 7:  // indentation
      if (rng.chance(50))
        line.insert(0, "  ");
      else if (line.rfind("  ", 0) == 0)
        line.erase(0, 2);
      break;
    default: {  // a line of another input
      const std::vector<std::string> theirs = splitLines(other);
      if (!theirs.empty())
        lines.insert(lines.begin() + long(rng.below(lines.size() + 1)), rng.pick(theirs));
      break;
    }
  }
  s = joinLines(lines);
}

void expressionMutation(Rng& rng, Bytes& s) {
  const std::string& token = rng.pick(kExpressionTokens);
  const std::size_t n = s.size();
  switch (rng.below(3)) {
    case 0:
      s.insert(rng.below(n + 1), token);
      break;
    case 1:
      if (n) {
        const std::size_t at = rng.below(n);
        s.replace(at, 1 + rng.below(std::min<std::size_t>(n - at, 4)), token);
      }
      break;
    default:  // wrap in a function or nest
      s = rng.chance(50) ? token + s + ")" : "(" + s + ")" + token + s;
      break;
  }
  if (s.size() > 4096) s.resize(4096);
}

std::uint32_t readU32(const Bytes& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}
void writeU32(Bytes& s, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s[at + std::size_t(k)] = char(v >> (24 - 8 * k));
}

// A PNG-aware mutation: pick a chunk, change its data or length or header fields, and fix its
// CRC so that libpng looks further than the checksum.
void pngMutation(Rng& rng, Bytes& s) {
  std::vector<std::size_t> chunks;
  for (std::size_t pos = 8; pos + 12 <= s.size();) {
    const std::uint32_t len = readU32(s, pos);
    if (len > s.size() - pos - 12) break;
    chunks.push_back(pos);
    pos += 12 + len;
  }
  if (chunks.empty()) return;
  const std::size_t c = rng.pick(chunks);
  std::uint32_t len = readU32(s, c);
  const bool ihdr = s.compare(c + 4, 4, "IHDR") == 0 && len == 13;
  switch (rng.below(6)) {
    case 0:  // IHDR field: width, height, depth, colour type, interlace
      if (ihdr) {
        const std::uint32_t sizes[] = {0, 1, 2, 7, 8192, 8193, 30000, 65535, 65536, 0x7fffffff};
        const std::size_t field = rng.below(7);
        if (field < 2)
          writeU32(s, c + 8 + 4 * field, sizes[rng.below(std::size(sizes))]);
        else
          s[c + 8 + 8 + field - 2] = char(rng.pick(std::vector<int>{0, 1, 2, 3, 4, 6, 8, 16, 255}));
      }
      break;
    case 1:  // a byte of the data
      if (len) s[c + 8 + rng.below(len)] ^= char(1 + rng.below(255));
      break;
    case 2: {  // a lying length
      const std::uint32_t lies[] = {0, len + 1, len - 1, 0x7fffffff, 0xffffffff, 1u << 24};
      writeU32(s, c, lies[rng.below(std::size(lies))]);
      return;  // no CRC fix: the length is the point
    }
    case 3:  // drop the chunk
      s.erase(c, 12 + len);
      return;
    case 4:  // duplicate the chunk
      s.insert(c, s.substr(c, 12 + len));
      return;
    default: {  // insert an ancillary chunk
      const char* types[] = {"tEXt", "zTXt", "iCCP", "tRNS", "PLTE", "gAMA", "sPLT", "abCD"};
      std::string chunk(8, '\0');
      const std::string data(rng.below(64), char(rng.below(256)));
      writeU32(chunk, 0, std::uint32_t(data.size()));
      chunk.replace(4, 4, types[rng.below(std::size(types))]);
      chunk += data + std::string(4, '\0');
      s.insert(c, chunk);
      len = std::uint32_t(data.size());
      break;
    }
  }
  if (c + 12 + len <= s.size()) {
    const std::uint32_t crc =
        std::uint32_t(::crc32(0, reinterpret_cast<const Bytef*>(s.data() + c + 4), uInt(len + 4)));
    writeU32(s, c + 8 + len, crc);
  }
}

Bytes mutate(Rng& rng, Target target, const Bytes& seed, const Bytes& other) {
  Bytes s = seed;
  const int rounds = 1 + int(rng.below(rng.chance(70) ? 2 : 4));
  for (int r = 0; r < rounds; ++r) {
    const bool aware = rng.chance(80);
    if (!aware) {
      byteMutation(rng, s, other);
    } else if (target == Target::Scene) {
      yamlMutation(rng, s, other);
    } else if (target == Target::Expression) {
      expressionMutation(rng, s);
    } else if (target == Target::Generated) {
      byteMutation(rng, s, other);  // any bytes seed another scene and command line
    } else {
      pngMutation(rng, s);
    }
  }
  const std::size_t cap = target == Target::Png ? std::size_t(4) << 20 : std::size_t(1) << 18;
  if (s.size() > cap) s.resize(cap);
  return s;
}

// ---------------------------------------------------------------------------------------------
// The run

struct Options {
  fs::path source = KINVIZ_SOURCE_DIR;
  std::uint64_t seed = 1;
  long runs = -1;
  double seconds = 10;
  double max_ms = 2000;
  std::optional<fs::path> findings;
  std::optional<fs::path> current;
  std::optional<Target> only;
  std::optional<fs::path> write_seeds;
  long min_drew = 0;  ///< generated: fewer inputs that drew a picture is a failure
};

int writeSeeds(const Options& opt) {
  for (const Target t : {Target::Scene, Target::Expression, Target::Png, Target::Generated}) {
    const fs::path dir = *opt.write_seeds / targetName(t);
    fs::create_directories(dir);
    const std::vector<Bytes> seeds = seedInputs(t, opt.source);
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "seed-%04zu", i);
      std::ofstream(dir / name, std::ios::binary) << seeds[i];
    }
    std::printf("kinviz_fuzz: %zu %s seeds in %s\n", seeds.size(), targetName(t), dir.c_str());
  }
  return 0;
}

struct Corpus {
  std::vector<Bytes> inputs;
  std::vector<std::size_t> accepted;  ///< indices of inputs that parse (seeds included)
  std::set<std::string> signatures;
  /// Mostly an accepted input, so that mutations reach past the first error into the evaluator.
  const Bytes& pick(Rng& rng) const {
    if (!accepted.empty() && rng.chance(80)) return inputs[accepted[rng.below(accepted.size())]];
    return inputs[rng.below(inputs.size())];
  }
};

// Watchdog: an input running longer than 10x --max-ms (at least 10 s) is a hang; the process
// says so and ends, since the input cannot be interrupted.
std::atomic<long> g_inputStartMs{-1};
std::atomic<bool> g_done{false};

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

long nowMs() {
  return long(std::chrono::duration_cast<std::chrono::milliseconds>(
                  std::chrono::steady_clock::now().time_since_epoch())
                  .count());
}

int run(const Options& opt) {
  std::map<Target, Corpus> corpus;
  for (const Target t : {Target::Scene, Target::Expression, Target::Png, Target::Generated})
    corpus[t].inputs = seedInputs(t, opt.source);
  const std::vector<Bytes>& scenes = corpus[Target::Scene].inputs;
  if (scenes.empty()) {
    std::fprintf(stderr, "kinviz_fuzz: no scenes under %s/assets/scenes\n", opt.source.c_str());
    return 2;
  }
  std::map<Target, std::size_t> seeds;
  for (auto& [t, c] : corpus) {
    seeds[t] = c.inputs.size();
    for (std::size_t i = 0; i < c.inputs.size(); ++i) c.accepted.push_back(i);
  }
  if (opt.findings) fs::create_directories(*opt.findings);

  const long hang_ms = std::max(10000L, long(10 * opt.max_ms));
  std::thread watchdog([&] {
    while (!g_done.load()) {
      const long start = g_inputStartMs.load();
      if (start >= 0 && nowMs() - start > hang_ms) {
        // The console's standard error: a generated command's own is captured to a file.
        ::dprintf(consoleStderr(),
                  "kinviz_fuzz: FINDING: an input has run for more than %ld ms%s%s\n", hang_ms,
                  opt.current ? "; it is in " : "", opt.current ? opt.current->c_str() : "");
        ::_exit(1);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });

  Rng rng(opt.seed);
  const std::vector<Target> targets = {Target::Scene, Target::Expression, Target::Png};
  std::map<Target, long> executed, accepted, drew;
  std::map<Target, double> slowest;
  long findings = 0;
  double slowest_ms = 0;
  const auto t0 = std::chrono::steady_clock::now();
  long n = 0;
  for (;; ++n) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (opt.runs >= 0 ? n >= opt.runs : elapsed >= opt.seconds) break;
    const Target target = opt.only ? *opt.only : targets[std::size_t(n % 3)];
    Corpus& c = corpus[target];
    const Bytes& first = c.pick(rng);
    const Bytes input = mutate(rng, target, first, c.inputs[rng.below(c.inputs.size())]);
    if (opt.current) {
      std::ofstream(*opt.current, std::ios::binary | std::ios::trunc) << input;
    }
    const long start = nowMs();
    g_inputStartMs.store(start);
    const double cpu_start = threadCpuMs();
    Outcome o = runTarget(target, input);
    // The slowness judged is the CPU time this thread spent on the input (user and system), so a
    // machine busy with other work does not turn a fast input into a finding; a hang is still
    // caught by the watchdog on the wall clock.
    const double ms = threadCpuMs() - cpu_start;
    g_inputStartMs.store(-1);
    ++executed[target];
    if (o.signature.rfind("ok", 0) == 0) ++accepted[target];
    if (o.drew) ++drew[target];
    slowest_ms = std::max(slowest_ms, ms);
    slowest[target] = std::max(slowest[target], ms);
    if (o.ok && ms > opt.max_ms) {
      o.ok = false;
      o.problem = "took " + std::to_string(long(ms)) + " ms, more than " +
                  std::to_string(long(opt.max_ms)) + " ms";
    }
    if (!o.ok) {
      ++findings;
      std::string shown = input.substr(0, 200);
      for (char& ch : shown)
        if (ch == '\n')
          ch = '|';
        else if (std::uint8_t(ch) < 0x20 || std::uint8_t(ch) >= 0x7f)
          ch = '?';
      std::printf("FINDING %ld (%s, input %ld): %s\n  input: %s%s\n", findings, targetName(target),
                  n, o.problem.c_str(), shown.c_str(), input.size() > 200 ? "..." : "");
      if (opt.findings) {
        const char* ext = target == Target::Png                                    ? ".png"
                          : target == Target::Scene || target == Target::Generated ? ".yaml"
                                                                                   : ".txt";
        const fs::path f = *opt.findings / ("finding-" + std::to_string(findings) + ext);
        std::ofstream(f, std::ios::binary) << (o.reproducer.empty() ? input : o.reproducer);
        std::ofstream(fs::path(f).replace_extension(".why")) << o.problem << "\n";
      }
    } else if (c.signatures.insert(o.signature).second && c.inputs.size() < 4000) {
      if (o.signature.rfind("ok", 0) == 0) c.accepted.push_back(c.inputs.size());
      c.inputs.push_back(input);
    }
  }
  g_done.store(true);
  watchdog.join();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "kinviz_fuzz: seed %llu: %ld inputs in %.1f s (%.0f inputs/s); slowest input %.0f ms\n",
      static_cast<unsigned long long>(opt.seed), n, secs, n / std::max(secs, 1e-9), slowest_ms);
  for (Target t : {Target::Scene, Target::Expression, Target::Png, Target::Generated}) {
    if (executed[t] == 0) continue;
    std::printf(
        "  %-10s %7ld inputs (%ld accepted), corpus %zu (%zu seeds + %zu kept), %zu outcome "
        "shapes, slowest %.0f ms\n",
        targetName(t), executed[t], accepted[t], corpus[t].inputs.size(), seeds[t],
        corpus[t].inputs.size() - seeds[t], corpus[t].signatures.size(), slowest[t]);
    if (t == Target::Generated)
      std::printf("  %-10s %7ld of them drew a picture (figure, render or plot written)\n", "",
                  drew[t]);
  }
  std::printf("kinviz_fuzz: %ld finding(s)\n", findings);
  const long drawn = drew[Target::Generated];
  if (drawn < opt.min_drew) {
    std::printf("kinviz_fuzz: only %ld generated inputs drew a picture, expected at least %ld\n",
                drawn, opt.min_drew);
    return 1;
  }
  return findings == 0 ? 0 : 1;
}

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "kinviz_fuzz: %s\nusage: kinviz_fuzz [--source DIR] [--seed N] [--runs N] "
               "[--seconds S] [--max-ms MS] [--findings DIR] [--current FILE] "
               "[--target scene|expression|png|generated] [--min-drew N] [--write-seeds DIR]\n",
               why.c_str());
  std::exit(2);
}

}  // namespace

int fuzzMain(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage("option " + a + " needs a value");
    const std::string v = argv[++i];
    try {
      if (a == "--source") {
        opt.source = v;
      } else if (a == "--seed") {
        opt.seed = std::stoull(v);
      } else if (a == "--runs") {
        opt.runs = std::stol(v);
      } else if (a == "--seconds") {
        opt.seconds = std::stod(v);
      } else if (a == "--max-ms") {
        opt.max_ms = std::stod(v);
      } else if (a == "--min-drew") {
        opt.min_drew = std::stol(v);
      } else if (a == "--findings") {
        opt.findings = v;
      } else if (a == "--write-seeds") {
        opt.write_seeds = v;
      } else if (a == "--current") {
        opt.current = v;
      } else if (a == "--target") {
        if (v == "scene")
          opt.only = Target::Scene;
        else if (v == "expression")
          opt.only = Target::Expression;
        else if (v == "png")
          opt.only = Target::Png;
        else if (v == "generated")
          opt.only = Target::Generated;
        else
          usage("unknown target '" + v + "'");
      } else {
        usage("unknown option '" + a + "'");
      }
    } catch (const std::logic_error&) {
      usage("option " + a + ": bad value '" + v + "'");
    }
  }
#if !defined(__SANITIZE_ADDRESS__)
  // Memory per input is bounded too: without AddressSanitizer (which reserves terabytes of
  // address space), an allocation past 4 GiB fails as std::bad_alloc and is a finding.
  struct rlimit limit {
    rlim_t(4) << 30, rlim_t(4) << 30
  };
  ::setrlimit(RLIMIT_AS, &limit);
#endif
  if (opt.write_seeds) return writeSeeds(opt);
  return run(opt);
}

}  // namespace kinviz::fuzz

int main(int argc, char** argv) {
  return kinviz::fuzz::fuzzMain(argc, argv);
}
