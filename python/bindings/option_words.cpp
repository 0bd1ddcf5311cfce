#include "python/bindings/option_words.hpp"

#include <cmath>

#include "app/eval/quantities.hpp"
#include "kinematics/motion/did_you_mean.hpp"

namespace py = pybind11;

namespace kinviz::python {

namespace {

std::string typeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

// One element of an option's value: a str, an int or a float.
std::string scalarWord(const py::handle& value, const std::string& option) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return numberWord(value, option);
}

}  // namespace

std::string numberWord(const py::handle& value, const std::string& option) {
  if (py::isinstance<py::bool_>(value))
    throw py::type_error("option " + option + ": expected a number or a str, got bool");
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (!std::isfinite(v))
      throw py::value_error("option " + option + ": " + py::str(value).cast<std::string>() +
                            " is not a finite number");
    return jsonNumber(v);
  }
  // numpy scalars and other numbers that convert to a float.
  if (py::hasattr(value, "__float__") && !py::isinstance<py::str>(value))
    return numberWord(py::float_(value.attr("__float__")()), option);
  throw py::type_error("option " + option + ": expected a number or a str, got " + typeName(value));
}

std::vector<std::string> optionWords(const Args& spec, const py::dict& options,
                                     const std::set<std::string>& reserved) {
  std::vector<std::string> words;
  std::vector<std::string> known;
  for (const std::string& name : spec.optionNames())
    if (!reserved.count(name)) known.push_back(name);
  for (const auto& [key_handle, value] : options) {
    if (!py::isinstance<py::str>(key_handle)) throw py::type_error("option names are str");
    const std::string key = key_handle.cast<std::string>();
    std::string name = key;
    if (!name.empty() && name.back() == '_') name.pop_back();
    for (char& c : name)
      if (c == '_') c = '-';
    const auto kind = spec.optionKind(name);
    if (!kind || reserved.count(name)) {
      std::string hint = didYouMean(name, known);
      for (char& c : hint)
        if (c == '-') c = '_';
      throw py::value_error("unknown option '" + key + "'" + hint);
    }
    if (value.is_none()) continue;
    const std::string spelled = "'" + key + "'";
    if (!kind->takes_value) {
      if (py::isinstance<py::bool_>(value)) {
        if (value.cast<bool>()) words.push_back("--" + name);
        continue;
      }
      if (!kind->optional_number)
        throw py::type_error("option " + spelled + " is a flag, expected True or False, got " +
                             typeName(value));
      words.push_back("--" + name + "=" + numberWord(value, spelled));
      continue;
    }
    if (py::isinstance<py::bool_>(value))
      throw py::type_error("option " + spelled + " takes a value, expected a str or a number, " +
                           "got bool");
    std::vector<std::string> items;
    if (py::isinstance<py::dict>(value)) {
      for (const auto& [k, v] : value.cast<py::dict>()) {
        if (!py::isinstance<py::str>(k))
          throw py::type_error("option " + spelled + ": the names of a dict are str");
        items.push_back(k.cast<std::string>() + "=" + scalarWord(v, spelled));
      }
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      for (const auto& v : value) items.push_back(scalarWord(v, spelled));
    } else {
      items.push_back(scalarWord(value, spelled));
    }
    if (kind->repeatable) {
      for (const std::string& item : items) words.push_back("--" + name + "=" + item);
    } else {
      std::string joined;
      for (const std::string& item : items) joined += (joined.empty() ? "" : ",") + item;
      words.push_back("--" + name + "=" + joined);
    }
  }
  return words;
}

}  // namespace kinviz::python
