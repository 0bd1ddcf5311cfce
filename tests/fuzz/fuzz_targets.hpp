#pragma once
// The fuzz targets shared by the deterministic mutation driver (fuzz_driver.cpp) and the
// libFuzzer entry points (libfuzzer_*.cpp): each runs one input through one parser and judges
// the outcome, and the seed inputs come from the examples.
//
// Every input must give success or exactly one error line with a location:
//   scene       SceneError "file:line:col: message" (or a LoopError while evaluating)
//   expression  ExpressionError with a column inside the text (+1 for "at the end")
//   png         PngFormatError "name: message"
//   generated   a generated scene and command line, run as `kinviz` runs it
//               (generated_target.cpp): exit 0 with its output, or 2 with one located line
// Anything else is a finding (Outcome::ok false, with the problem).

#include <filesystem>
#include <string>
#include <vector>

namespace kinviz::fuzz {

using Bytes = std::string;  // any bytes, also NUL

enum class Target { Scene, Expression, Png, Generated };
const char* targetName(Target t);

struct Outcome {
  bool ok = true;          // success or an accepted error
  std::string signature;   // the shape of the result (decides corpus membership)
  std::string problem;     // for a finding: what is wrong
  bool drew = false;       // generated: the command drew its picture (figure, render, plot)
  std::string reproducer;  // generated: the scene, its first line the command line
};

/// The shape of a message: quoted text, numbers and the file name removed, so that only new
/// kinds of messages (not new values) count as new outcomes.
std::string shapeOf(const std::string& message);

/// The scene parser and the evaluator at the start, end, in between and at +-1e300.
Outcome runScene(const Bytes& input);
/// The expression compiler with the parameters a1, w, deg, evaluated at a few times.
Outcome runExpression(const Bytes& input);
/// The PNG decoder.
Outcome runPng(const Bytes& input);
/// A scene and a command line generated from the input's bytes (any bytes: they seed the
/// generators), run in this process as `kinviz` runs it.
Outcome runGenerated(const Bytes& input);
/// The descriptor of the console's standard error while a generated command's is captured.
int consoleStderr();
/// The target's run.
Outcome runTarget(Target target, const Bytes& input);

/// The seeds of a target from the source tree: the built-in scenes and the findings
/// (tests/bad_inputs, tests/fuzz/corpus); the motion expressions in the built-in scenes plus a
/// few hand-written ones; tiny encoded images and the golden PNGs.
std::vector<Bytes> seedInputs(Target target, const std::filesystem::path& source);

Bytes readFile(const std::filesystem::path& p);

}  // namespace kinviz::fuzz
