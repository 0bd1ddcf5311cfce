#include "python/bindings/scene_binding.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "app/cli/args.hpp"
#include "app/cli/configuration_options.hpp"
#include "app/cli/time_list.hpp"
#include "app/commands/plot_command.hpp"
#include "app/commands/render_commands.hpp"
#include "app/eval/eval_dynamics.hpp"
#include "app/eval/eval_table.hpp"
#include "app/eval/quantities.hpp"
#include "app/eval/quantity_table.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/scene_source.hpp"
#include "python/bindings/option_words.hpp"
#include "python/bindings/temporary_folder.hpp"

namespace py = pybind11;

namespace kinviz::python {

namespace {

std::optional<std::string> frameName(const py::object& frame) {
  if (frame.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(frame))
    throw py::type_error("option 'frame': expected a frame's name (str)");
  return frame.cast<std::string>();
}

// The instants of `times`: nullopt for one number, else the list (a str as --times reads it).
std::optional<std::vector<double>> timeList(const py::object& times) {
  if (py::isinstance<py::bool_>(times))
    throw py::type_error("option 'times': expected a number, a sequence of numbers or a str");
  if (py::isinstance<py::float_>(times) || py::isinstance<py::int_>(times)) return std::nullopt;
  if (py::isinstance<py::str>(times)) return parseTimeList(times.cast<std::string>(), "times");
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times);
  } catch (const py::error_already_set&) {
  }
  if (a && a.ndim() == 0) return std::nullopt;  // a numpy scalar
  if (!a || a.ndim() > 1)
    throw py::type_error(
        "option 'times': expected a number, a one-dimensional sequence of numbers or a str");
  if (a.size() > kMaxInstants)
    throw py::value_error("option 'times': " + std::to_string(a.size()) +
                          " instants, expected at most " + std::to_string(kMaxInstants));
  std::vector<double> out(a.data(), a.data() + a.size());
  for (double t : out)
    if (!std::isfinite(t)) throw py::value_error("option 'times': a time is not finite");
  return out;
}

double timeValue(const py::object& time, const std::string& option) {
  if (py::isinstance<py::bool_>(time) || py::isinstance<py::str>(time) ||
      !py::hasattr(time, "__float__"))
    throw py::type_error("option '" + option + "': expected a number");
  const double t = py::float_(time.attr("__float__")()).cast<double>();
  if (!std::isfinite(t)) throw py::value_error("option '" + option + "': not a finite number");
  return t;
}

// The `--q`-style text of one of q, qd, qdd: "NAME=VALUE,..." from a dict, or from a sequence
// in the order of `names`.
std::string configurationText(const py::object& given, const std::vector<std::string>& names,
                              const std::string& option) {
  std::string text;
  const auto add = [&](const std::string& name, const py::handle& v) {
    text += (text.empty() ? "" : ",") + name + "=" + numberWord(v, "'" + option + "'");
  };
  if (py::isinstance<py::dict>(given)) {
    for (const auto& [k, v] : given.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error("option '" + option + "': the names of a dict are str");
      add(k.cast<std::string>(), v);
    }
    return text;
  }
  if (py::isinstance<py::str>(given) || !py::isinstance<py::sequence>(given)) {
    py::array_t<double, py::array::forcecast> a;
    try {
      a = py::array_t<double, py::array::forcecast>::ensure(given);
    } catch (const py::error_already_set&) {
    }
    if (!a || py::isinstance<py::str>(given))
      throw py::type_error("option '" + option +
                           "': expected a dict {name: value} or a sequence of numbers");
    return configurationText(py::list(a.attr("tolist")()), names, option);
  }
  const py::sequence seq = given.cast<py::sequence>();
  if (seq.size() != names.size())
    throw py::value_error("option '" + option + "': " + std::to_string(seq.size()) +
                          " values, expected " + std::to_string(names.size()) + " (" +
                          [&] {
                            std::string all;
                            for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
                            return all;
                          }() +
                          ")");
  for (std::size_t i = 0; i < names.size(); ++i) add(names[i], seq[i]);
  return text;
}

// The most values one table of evaluate() or csv() holds (docs/limits.md).
constexpr double kMaxTableValues = 50'000'000;

void checkTableSize(std::size_t instants, std::size_t quantities) {
  if (double(instants) * double(quantities) > kMaxTableValues)
    throw py::value_error("option 'times': " + std::to_string(instants) + " instants of " +
                          std::to_string(quantities) +
                          " quantities are more than 50,000,000 values, expected fewer instants " +
                          "(docs/limits.md)");
}

const std::string kDynamicsTau = "dynamics.tau.";
const std::string kDynamicsBias = "dynamics.bias.";
const std::string kMassMatrix = "dynamics.mass_matrix.";

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The coordinates tau is indexed by: the names of the dynamics.tau columns.
std::vector<std::string> dynamicsCoordinates(const QuantitySet& quantities) {
  std::vector<std::string> names;
  for (const QuantityColumn& c : quantities.columns())
    if (startsWith(c.path, kDynamicsTau)) names.push_back(c.path.substr(kDynamicsTau.size()));
  return names;
}

void checkFormat(const std::string& format, std::initializer_list<const char*> formats,
                 const std::string& what) {
  std::string expected;
  for (const char* f : formats) {
    if (format == f) return;
    expected += std::string(expected.empty() ? "" : ", ") + f;
  }
  throw py::value_error("format: '" + format + "' is not a " + what + " format, expected one of " +
                        expected);
}

}  // namespace

SceneBinding::SceneBinding(std::string source, const py::dict& sets) : source_(std::move(source)) {
  for (const auto& [k, v] : sets) {
    if (!py::isinstance<py::str>(k)) throw py::type_error("option 'set': the names are str");
    const std::string name = k.cast<std::string>();
    set_words_.push_back(
        name + "=" +
        (py::isinstance<py::str>(v) ? v.cast<std::string>() : numberWord(v, "'set' " + name)));
  }
  overrides_ = parseOverrides(set_words_);
  py::gil_scoped_release release;
  scene_ = std::make_shared<const Scene>(loadScene(source_, overrides_));
}

std::vector<std::string> SceneBinding::quantities(const py::object& frame) const {
  const int in = expressedInFrame(scene_->model, frameName(frame));
  QuantitySet set(*scene_, in, !frame.is_none());
  std::vector<std::string> out;
  for (const QuantityColumn& c : set.columns()) out.push_back(c.path);
  return out;
}

py::dict SceneBinding::evaluate(const py::object& times, const py::object& frame) const {
  const int in = expressedInFrame(scene_->model, frameName(frame));
  const std::optional<std::vector<double>> list = timeList(times);
  py::dict out;
  if (!list) {
    const double t = timeValue(times, "times");
    std::optional<QuantitySet> set;
    std::vector<double> values;
    {
      py::gil_scoped_release release;
      set.emplace(*scene_, in, !frame.is_none());
      set->evaluate(t, values);
    }
    for (const QuantityColumn& c : set->columns())
      out[py::str(c.path)] = py::float_(values[std::size_t(c.slot)]);
    return out;
  }
  std::optional<QuantitySet> set;
  {
    py::gil_scoped_release release;
    set.emplace(*scene_, in, !frame.is_none());
  }
  const std::vector<QuantityColumn>& columns = set->columns();
  checkTableSize(list->size(), columns.size());
  const auto n = py::ssize_t(list->size());
  const auto width = py::ssize_t(columns.size());
  // One table, instant by instant in rows; each quantity a column view of it.
  py::array_t<double> table({n, width});
  double* cells = table.mutable_data();
  {
    py::gil_scoped_release release;
    evaluateTable(*scene_, in, !frame.is_none(), *list, cells);
  }
  for (py::ssize_t c = 0; c < width; ++c) {
    py::array_t<double> column({n}, {py::ssize_t(sizeof(double)) * width}, cells + c, table);
    column.attr("flags").attr("writeable") = false;
    out[py::str(columns[std::size_t(c)].path)] = column;
  }
  return out;
}

std::string SceneBinding::csv(const py::object& times, const py::object& frame) const {
  const int in = expressedInFrame(scene_->model, frameName(frame));
  std::vector<double> list;
  if (const auto l = timeList(times)) {
    list = *l;
  } else {
    list = {timeValue(times, "times")};
  }
  checkTableSize(list.size(), QuantitySet(*scene_, in, !frame.is_none()).columns().size());
  py::gil_scoped_release release;
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* f = ::open_memstream(&buffer, &size);
  if (!f) throw std::bad_alloc();
  try {
    writeEvalTable(*scene_, in, !frame.is_none(), list, TableFormat::Csv, f);
  } catch (...) {
    std::fclose(f);
    std::free(buffer);
    throw;
  }
  std::fclose(f);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

std::string SceneBinding::json(double time, const py::object& frame) const {
  const int in = expressedInFrame(scene_->model, frameName(frame));
  if (!std::isfinite(time)) throw py::value_error("option 'time': not a finite number");
  py::gil_scoped_release release;
  QuantitySet set(*scene_, in, !frame.is_none());
  std::vector<double> values;
  set.evaluate(time, values);
  std::string out;
  set.appendJson(out, values, true);
  return out;
}

py::dict SceneBinding::dynamics(const py::object& q, const py::object& qd, const py::object& qdd,
                                const py::object& time) const {
  if (!hasEvalDynamics(scene_->model))
    throw py::value_error("scene '" + scene_->name +
                          "' has no inertia, expected a scene with masses (docs/dynamics.md)");
  const double T = time.is_none() ? scene_->model.start_time : timeValue(time, "time");
  std::vector<std::string> names;
  {
    const QuantitySet plain(*scene_);
    names = dynamicsCoordinates(plain);
  }
  const auto text = [&](const py::object& given, const char* option) {
    return given.is_none() ? std::vector<std::string>{}
                           : std::vector<std::string>{configurationText(given, names, option)};
  };
  const std::vector<CoordinateSetting> settings =
      parseConfiguration(text(q, "q"), text(qd, "qd"), text(qdd, "qdd"));
  std::vector<double> values;
  std::vector<QuantityColumn> columns;
  {
    py::gil_scoped_release release;
    const Scene configured = loadConfiguredScene(source_, overrides_, settings, T);
    QuantitySet set(configured);
    set.evaluate(T, values);
    columns = set.columns();
  }
  const auto n = py::ssize_t(names.size());
  py::array_t<double> tau(n), bias(n), M({n, n});
  py::dict energy;
  for (const QuantityColumn& c : columns) {
    const double v = values[std::size_t(c.slot)];
    const auto index = [&](const std::string& name) {
      for (py::ssize_t i = 0; i < n; ++i)
        if (names[std::size_t(i)] == name) return i;
      return py::ssize_t(-1);
    };
    if (startsWith(c.path, kDynamicsTau)) {
      tau.mutable_at(index(c.path.substr(kDynamicsTau.size()))) = v;
    } else if (startsWith(c.path, kDynamicsBias)) {
      bias.mutable_at(index(c.path.substr(kDynamicsBias.size()))) = v;
    } else if (startsWith(c.path, kMassMatrix)) {
      const std::string ij = c.path.substr(kMassMatrix.size());
      const auto dot = ij.find('.');
      M.mutable_at(std::stol(ij.substr(0, dot)), std::stol(ij.substr(dot + 1))) = v;
    } else if (startsWith(c.path, "dynamics.energy.")) {
      energy[py::str(c.path.substr(16))] = v;
    }
  }
  py::dict out;
  out["coordinates"] = names;
  out["time"] = T;
  out["tau"] = tau;
  out["M"] = M;
  out["h"] = bias;
  out["energy"] = energy;
  return out;
}

py::bytes SceneBinding::stillBytes(Args args, int (*run)(const Args&, bool),
                                   const std::string& stem, const std::string& format,
                                   const py::dict& options) const {
  TemporaryFolder folder;
  const std::string file = (folder.path() / (stem + "." + format)).string();
  std::vector<std::string> words = {source_, "-o", file};
  for (const std::string& s : set_words_) words.push_back("--set=" + s);
  for (std::string& w : optionWords(args, options, {"o", "set"})) words.push_back(std::move(w));
  args.parse(words);
  usePackagePaths(args);
  std::string bytes;
  {
    py::gil_scoped_release release;
    run(args, false);
    bytes = readBytes(file);
  }
  return py::bytes(bytes);
}

py::bytes SceneBinding::figure(const std::string& format, const py::dict& options) const {
  checkFormat(format, {"png", "svg", "pdf"}, "figure");
  return stillBytes(figureArgs(), figureFromArgs, "figure", format, options);
}

py::bytes SceneBinding::plot(const std::string& format, const py::dict& options) const {
  checkFormat(format, {"png", "svg", "pdf"}, "plot");
  return stillBytes(plotArgs(), plotFromArgs, "plot", format, options);
}

py::bytes SceneBinding::animation(const std::string& format, const py::dict& options) const {
  checkFormat(format, {"mp4", "webm", "gif"}, "video");
  TemporaryFolder folder;
  const std::string video = (folder.path() / ("animation." + format)).string();
  Args args = renderArgs();
  std::vector<std::string> words = {source_,   "-o",  (folder.path() / "frames").string(),
                                    "--video", video, "--quiet"};
  for (const std::string& s : set_words_) words.push_back("--set=" + s);
  for (std::string& w : optionWords(args, options, {"o", "set", "video", "quiet"}))
    words.push_back(std::move(w));
  args.parse(words);
  std::string bytes;
  {
    py::gil_scoped_release release;
    renderFromArgs(args);
    bytes = readBytes(video);
  }
  return py::bytes(bytes);
}

}  // namespace kinviz::python
