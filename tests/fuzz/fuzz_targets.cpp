#include "tests/fuzz/fuzz_targets.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include "app/io/png.hpp"
#include "kinematics/motion/expression.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz::fuzz {

namespace fs = std::filesystem;

const char* targetName(Target t) {
  switch (t) {
    case Target::Scene:
      return "scene";
    case Target::Expression:
      return "expression";
    case Target::Png:
      return "png";
    case Target::Generated:
      return "generated";
  }
  return "?";
}

std::string shapeOf(const std::string& message) {
  std::string out;
  bool quoted = false;
  for (std::size_t i = 0; i < message.size() && out.size() < 120; ++i) {
    const char c = message[i];
    if (c == '\'') {
      quoted = !quoted;
      out += c;
    } else if (quoted) {
      continue;
    } else if ((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+') {
      if (out.empty() || out.back() != '#') out += '#';
    } else {
      out += c;
    }
  }
  return out;
}

static bool oneLine(const std::string& s) {
  return !s.empty() && s.find('\n') == std::string::npos && s.find('\r') == std::string::npos &&
         s.find('\0') == std::string::npos;
}

// "file:LINE:COL: message" with LINE, COL >= 1 and LINE within the input. (Parsed by hand:
// std::regex recurses per character and overflows the stack on long messages.)
static bool hasLocation(const std::string& what, const std::string& file, const Bytes& input) {
  if (what.rfind(file + ":", 0) != 0) return false;
  std::size_t i = file.size() + 1;
  long numbers[2] = {0, 0};
  for (long& n : numbers) {
    const std::size_t start = i;
    while (i < what.size() && what[i] >= '0' && what[i] <= '9' && i - start < 9)
      n = n * 10 + (what[i++] - '0');
    if (i == start || i >= what.size() || what[i] != ':') return false;
    ++i;
  }
  if (what.compare(i, 1, " ") != 0 || i + 1 >= what.size()) return false;
  const long lines = 1 + std::count(input.begin(), input.end(), '\n');
  return numbers[0] >= 1 && numbers[1] >= 1 && numbers[0] <= std::max(1L, lines);
}

Outcome runScene(const Bytes& input) {
  Outcome o;
  const std::string file = "fuzz.yaml";
  try {
    const Scene scene = parseScene(input, file);
    const Model& m = scene.model;
    Data data(m);
    // The evaluator as check and figure use it: the start, the end and points in between, and
    // far outside the span (a state at any time must cost bounded work or be a clear error).
    const double span = m.end_time - m.start_time;
    std::string loop_error;
    for (int k = 0; k <= 10; ++k) {
      try {
        const double t = k <= 8 ? m.start_time + span * k / 8 : k == 9 ? 1e300 : -1e300;
        evaluate(m, data, t);
        for (std::size_t f = 0; f < m.frames.size(); ++f) frameState(m, data, int(f));
        for (std::size_t p = 0; p < m.points.size(); ++p) pointState(m, data, int(p));
      } catch (const LoopError& e) {
        loop_error = e.what();
        if (!oneLine(loop_error)) {
          o.ok = false;
          o.problem = "LoopError message is not one line: " + loop_error;
        }
        break;
      }
    }
    // Accepted scenes are told apart by their structure, so that varied mechanisms stay.
    o.signature = "ok " + std::to_string(m.frames.size()) + " frames " +
                  std::to_string(m.coordinates.size()) + " coordinates " +
                  std::to_string(m.loops.size()) + " loops " + std::to_string(m.bases.size()) +
                  " bases " + std::to_string(m.points.size()) + " points " +
                  (loop_error.empty() ? "" : "loop error: " + shapeOf(loop_error));
  } catch (const SceneError& e) {
    const std::string what = e.what();
    o.signature = shapeOf(e.message());
    if (!oneLine(what) || !hasLocation(what, file, input)) {
      o.ok = false;
      o.problem = "SceneError without one line file:line:col: " + what;
    }
  } catch (const std::exception& e) {
    o.ok = false;
    o.problem = std::string("uncaught exception: ") + e.what();
  }
  return o;
}

Outcome runExpression(const Bytes& input) {
  Outcome o;
  const ParameterMap params = {{"a1", 1.0}, {"w", 2.0}, {"deg", 3.14159265358979323846 / 180}};
  try {
    const Expression e =
        Expression::parseWith(input,
                              [&params](std::string_view name) -> std::optional<double> {
                                const auto it = params.find(name);
                                if (it == params.end()) return std::nullopt;
                                return it->second;
                              },
                              {"a1", "w", "deg"});
    for (double t : {0.0, 1.0, -1.0, 0.5, 1e308, -1e308, 1e-300}) {
      (void)e.evaluate(t);
      try {
        (void)e.evaluateChecked(t);
      } catch (const ExpressionError& err) {
        // what() quotes the text as given (newlines too); the detail must be one line.
        if (!oneLine(err.detail()) || err.column() < 1 || err.column() > int(input.size()) + 1) {
          o.ok = false;
          o.problem =
              "evaluateChecked error without a column inside the text: " + std::string(err.what());
          return o;
        }
      }
    }
    o.signature = e.dependsOnTime() ? "ok t" : "ok const";
  } catch (const ExpressionError& err) {
    o.signature = shapeOf(err.detail());
    // what() quotes the text as given (newlines too); the detail must be one line.
    if (!oneLine(err.detail()) || err.column() < 1 || err.column() > int(input.size()) + 1) {
      o.ok = false;
      o.problem = "ExpressionError without one line and a column inside the text (column " +
                  std::to_string(err.column()) + "): " + err.what();
    }
  } catch (const std::exception& e) {
    o.ok = false;
    o.problem = std::string("uncaught exception: ") + e.what();
  }
  return o;
}

Outcome runPng(const Bytes& input) {
  Outcome o;
  try {
    const render::Image image =
        decodePng(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(input.data()),
                                                input.size()),
                  "fuzz.png");
    if (image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4) {
      o.ok = false;
      o.problem = "decoded image has a pixel buffer of the wrong size";
    }
    o.signature = "ok";
  } catch (const PngFormatError& e) {
    const std::string what = e.what();
    o.signature = shapeOf(what);
    if (!oneLine(what) || what.rfind("fuzz.png: ", 0) != 0) {
      o.ok = false;
      o.problem = "PngFormatError without one line 'name: message': " + what;
    }
  } catch (const std::exception& e) {
    o.ok = false;
    o.problem = std::string("uncaught exception: ") + e.what();
  }
  return o;
}

Outcome runTarget(Target target, const Bytes& input) {
  switch (target) {
    case Target::Scene:
      return runScene(input);
    case Target::Expression:
      return runExpression(input);
    case Target::Png:
      return runPng(input);
    case Target::Generated:
      return runGenerated(input);
  }
  return runPng(input);
}

Bytes readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

static std::vector<fs::path> sortedFiles(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The motion expressions of the scenes: the values of "motion:" keys and quoted scalars that
// mention t.
static std::vector<Bytes> expressionsIn(const std::vector<Bytes>& scenes) {
  std::set<Bytes> found = {
      "pi/4 + 0.5*sin(2*t)", "a1 * cos(w*t)^2", "30 deg",    "-2^2",      "atan2(sin(t), cos(t))",
      "clamp(t, 0, 1)",      "mod(t, 2) - 1",   "sqrt(t^2)", "(t^2)^1.5", "max(t, 1 - t)",
      "sign(t - 0.5)*t"};
  static const std::regex quoted("\"([^\"\\n]*)\"");
  static const std::regex motion("motion: ([^{\\[\\n#][^\\n#]*)");
  for (const Bytes& s : scenes) {
    for (const std::regex* re : {&quoted, &motion}) {
      for (auto it = std::sregex_iterator(s.begin(), s.end(), *re); it != std::sregex_iterator();
           ++it) {
        const std::string e = (*it)[1];
        if (e.find('t') != std::string::npos && e.size() < 200) found.insert(e);
      }
    }
  }
  return {found.begin(), found.end()};
}

static std::vector<Bytes> tinyPngs() {
  std::vector<Bytes> out;
  for (const auto& [w, h, alpha] : {std::tuple{1, 1, false}, std::tuple{3, 2, true},
                                    std::tuple{16, 9, false}, std::tuple{5, 5, true}}) {
    render::Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(std::size_t(w * h * 4));
    for (std::size_t i = 0; i < img.rgba.size(); ++i)
      img.rgba[i] = std::uint8_t(i % 4 == 3 ? (alpha ? i * 37 : 255) : i * 11);
    const std::vector<std::uint8_t> png = encodePng(img);
    out.emplace_back(png.begin(), png.end());
  }
  return out;
}

std::vector<Bytes> seedInputs(Target target, const fs::path& source) {
  if (target == Target::Generated) {
    // Generator seeds: eight bytes each; every mutation of them is another scene and command.
    std::vector<Bytes> seeds;
    for (int i = 0; i < 16; ++i) seeds.push_back("seed-" + std::to_string(100 + i));
    return seeds;
  }
  std::vector<Bytes> scenes;
  for (const fs::path& p : sortedFiles(source / "assets" / "scenes", ".yaml"))
    scenes.push_back(readFile(p));
  if (target == Target::Scene) {
    // The findings: their reproducers, rejected (tests/bad_inputs) or valid now
    // (tests/fuzz/corpus).
    for (const char* folder : {"tests/bad_inputs", "tests/fuzz/corpus"})
      for (const fs::path& p : sortedFiles(source / folder, ".yaml")) scenes.push_back(readFile(p));
    return scenes;
  }
  if (target == Target::Expression) return expressionsIn(scenes);
  std::vector<Bytes> pngs = tinyPngs();
  for (const fs::path& p : sortedFiles(source / "tests" / "golden", ".png"))
    pngs.push_back(readFile(p));
  return pngs;
}

}  // namespace kinviz::fuzz
