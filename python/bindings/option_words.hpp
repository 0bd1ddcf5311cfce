#pragma once
// Python keyword arguments as the words of a kinviz command line: `size="800x500"` is
// `--size=800x500`, `hud=True` is `--hud`, `times=[0, 0.5]` is `--times=0,0.5`,
// `q={"theta1": 0.4}` is `--q=theta1=0.4`. The command's own Args declare which options exist
// and how each is given, so the module takes exactly the options of the command line.

#include <pybind11/pybind11.h>

#include <set>
#include <string>
#include <vector>

#include "app/cli/args.hpp"

namespace kinviz::python {

/// The words of `options` for the command whose options `spec` declares. A trailing underscore
/// of a keyword is dropped (`in_`, `from_`: Python keywords) and underscores read as dashes
/// (`font_size` is --font-size). A value None leaves the option out. Throws
/// pybind11::value_error for an option the command lacks or one in `reserved` (the module gives
/// those itself), pybind11::type_error for a value of the wrong type, both naming the option.
std::vector<std::string> optionWords(const Args& spec, const pybind11::dict& options,
                                     const std::set<std::string>& reserved);

/// A number as the command line reads it: an int in decimal, a float in the shortest text that
/// reads back as the same double. Throws pybind11::value_error naming `option` for a float that
/// is not finite, pybind11::type_error for anything but an int or a float.
std::string numberWord(const pybind11::handle& value, const std::string& option);

}  // namespace kinviz::python
