#pragma once
// kinviz.Scene: one scene (a built-in example or a scene file, with --set overrides) and what the
// command line does with it, as Python calls. Each call runs the functions the CLI runs: the
// quantities of `eval` (QuantitySet, writeEvalTable), `figure`, `plot` and `render` on the
// words their options make (option_words.hpp). The loaded Scene is immutable, so one object may
// be used from several threads at once; every heavy call releases the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz::python {

class SceneBinding {
 public:
  /// Loads `source` (an example name or a YAML path) with `sets` ({"NAME": VALUE}, as
  /// --set NAME=VALUE). Throws SceneError, UsageError (a malformed override), pybind11 errors.
  SceneBinding(std::string source, const pybind11::dict& sets);

  const std::string& source() const { return source_; }
  const Scene& scene() const { return *scene_; }
  /// The overrides as `--set` words ("NAME=VALUE").
  const std::vector<std::string>& setWords() const { return set_words_; }

  /// Every quantity path (the columns of `eval --csv`), in column order.
  std::vector<std::string> quantities(const pybind11::object& frame) const;
  /// The quantities at `times`: a float gives {path: float}, a sequence or array of times or a
  /// str "A:B:STEP" / "T1,T2,..." gives {path: numpy array}. `frame`: as eval --in.
  pybind11::dict evaluate(const pybind11::object& times, const pybind11::object& frame) const;
  /// The text `eval --csv --times ...` prints (a float: `eval --csv --time T`).
  std::string csv(const pybind11::object& times, const pybind11::object& frame) const;
  /// The text `eval --json --time T` prints.
  std::string json(double time, const pybind11::object& frame) const;
  /// tau, M, h and the energies at the configuration q, qd, qdd (each a dict {name: value} or a
  /// sequence in the order of coordinates(); what is not given keeps the scene's motion) at
  /// `time`, as `eval --json --q ... --qd ... --qdd ...` gives them.
  pybind11::dict dynamics(const pybind11::object& q, const pybind11::object& qd,
                          const pybind11::object& qdd, const pybind11::object& time) const;

  /// The bytes of `kinviz figure` (format png, svg or pdf) with `options` as its options.
  pybind11::bytes figure(const std::string& format, const pybind11::dict& options) const;
  /// The bytes of `kinviz plot`.
  pybind11::bytes plot(const std::string& format, const pybind11::dict& options) const;
  /// The bytes of the video of `kinviz render --video` (format mp4, webm or gif).
  pybind11::bytes animation(const std::string& format, const pybind11::dict& options) const;

 private:
  /// The bytes of a still command (`run`: figureFromArgs, plotFromArgs) written as
  /// STEM.FORMAT in a private folder, with the scene's --set and `options` as its options.
  pybind11::bytes stillBytes(Args args, int (*run)(const Args&, bool), const std::string& stem,
                             const std::string& format, const pybind11::dict& options) const;
  std::string source_;
  std::vector<std::string> set_words_;
  std::vector<Override> overrides_;
  std::shared_ptr<const Scene> scene_;
};

}  // namespace kinviz::python
