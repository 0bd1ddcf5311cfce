// The kinviz Python module's compiled part, kinviz._kinviz: the Scene binding, the built-in
// examples and the errors. python/kinviz/__init__.py wraps it (figures and animations as objects
// a notebook shows inline).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "app/cli/args.hpp"
#include "app/cli/time_list.hpp"
#include "app/cli/version.hpp"
#include "app/eval/quantities.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/embedded_scenes.hpp"
#include "kinematics/multibody/scene_error.hpp"
#include "python/bindings/scene_binding.hpp"

namespace py = pybind11;
using kinviz::python::SceneBinding;

PYBIND11_MODULE(_kinviz, m) {
  m.doc() = "kinviz: rigid-body kinematics made visible (the compiled part of the module)";
  // A scene error keeps its "file:line:col: message"; it is a ValueError, as bad input is.
  static py::exception<kinviz::SceneError> scene_error(m, "SceneError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const kinviz::SceneError& e) {
      py::object error = py::reinterpret_borrow<py::object>(scene_error.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      PyErr_SetObject(scene_error.ptr(), error.ptr());
    } catch (const kinviz::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const kinviz::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  m.def(
      "version", [] { return std::string(kinviz::version()); }, "kinviz's version");
  m.def(
      "examples",
      [] {
        std::vector<std::string> names;
        for (const kinviz::EmbeddedScene& s : kinviz::embeddedScenes()) names.emplace_back(s.name);
        return names;
      },
      "The names of the built-in example scenes (as `kinviz examples` lists them).");
  m.def(
      "number_text", [](double v) { return kinviz::jsonNumber(v); }, py::arg("value"),
      "A number as every kinviz table prints it: the shortest text that reads back as the same "
      "double.");

  m.def(
      "time_list",
      [](const std::string& text) {
        const std::vector<double> times = kinviz::parseTimeList(text, "times");
        py::array_t<double> out(py::ssize_t(times.size()));
        std::copy(times.begin(), times.end(), out.mutable_data());
        return out;
      },
      py::arg("text"), "The instants of `--times TEXT` (A:B:STEP or T1,T2,...) as a numpy array.");

  py::class_<SceneBinding>(m, "SceneBinding")
      .def(py::init<std::string, py::dict>(), py::arg("source"), py::arg("set") = py::dict())
      .def_property_readonly("source", &SceneBinding::source)
      .def_property_readonly("name", [](const SceneBinding& s) { return s.scene().name; })
      .def_property_readonly("title", [](const SceneBinding& s) { return s.scene().title; })
      .def_property_readonly("start_time",
                             [](const SceneBinding& s) { return s.scene().model.start_time; })
      .def_property_readonly("end_time",
                             [](const SceneBinding& s) { return s.scene().model.end_time; })
      .def_property_readonly("fps", [](const SceneBinding& s) { return s.scene().fps; })
      .def_property_readonly("coordinates",
                             [](const SceneBinding& s) {
                               std::vector<std::string> names;
                               for (const auto& c : s.scene().model.coordinates)
                                 names.push_back(c.name);
                               return names;
                             })
      .def_property_readonly("frames",
                             [](const SceneBinding& s) {
                               std::vector<std::string> names;
                               for (const auto& f : s.scene().model.frames) names.push_back(f.name);
                               return names;
                             })
      .def("quantities", &SceneBinding::quantities, py::arg("frame") = py::none())
      .def("evaluate", &SceneBinding::evaluate, py::arg("times"), py::arg("frame") = py::none())
      .def("csv", &SceneBinding::csv, py::arg("times"), py::arg("frame") = py::none())
      .def("json", &SceneBinding::json, py::arg("time"), py::arg("frame") = py::none())
      .def("dynamics", &SceneBinding::dynamics, py::arg("q") = py::none(),
           py::arg("qd") = py::none(), py::arg("qdd") = py::none(), py::arg("time") = py::none())
      .def("_figure", &SceneBinding::figure)
      .def("_plot", &SceneBinding::plot)
      .def("_animation", &SceneBinding::animation);
}
