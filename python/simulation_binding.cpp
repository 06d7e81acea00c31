// Simulation as the module shows it (droplab/__init__.py wraps it with its docstrings).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "simulation.h"

namespace droplab::python {
namespace {

Look LookOf(const std::string& mode, const std::string& style, const std::string& overlays,
            int width, int height) {
  return Look{mode, style, overlays, width, height};
}

std::optional<WorldRect> ZoomOf(const std::optional<std::array<double, 4>>& z) {
  if (!z) return std::nullopt;
  return WorldRect{(*z)[0], (*z)[1], (*z)[2], (*z)[3]};
}

}  // namespace

void BindSimulation(py::module_& m) {
  py::register_exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  py::class_<Simulation>(m, "_Simulation")
      .def(py::init<const LoadedCase&, int, const std::string&>(), py::arg("case"),
           py::arg("threads"), py::arg("restart"))
      .def("step", &Simulation::Step)
      .def("run", &Simulation::Run, py::arg("until") = py::none())
      .def("set", &Simulation::Set, py::arg("key"), py::arg("value"))
      .def("get", &Simulation::Get, py::arg("key"))
      .def("particles", &Simulation::Particles)
      .def("measure", &Simulation::Measure)
      .def("reference", &Simulation::Reference)
      .def("save_state", &Simulation::SaveState, py::arg("path"))
      .def(
          "frame",
          [](Simulation& s, const std::string& mode, const std::string& style,
             const std::string& overlays, int width, int height,
             const std::optional<std::array<double, 4>>& zoom) {
            return s.Frame(LookOf(mode, style, overlays, width, height), ZoomOf(zoom));
          },
          py::arg("mode"), py::arg("style"), py::arg("overlays"), py::arg("width"),
          py::arg("height"), py::arg("zoom"))
      .def(
          "record",
          [](Simulation& s, const std::string& path, std::optional<double> until,
             std::optional<double> frame_dt, const std::string& mode, const std::string& style,
             const std::string& overlays, int width, int height,
             const std::optional<std::array<double, 4>>& zoom, int fps) {
            return s.Record(Film{path, until, frame_dt,
                                 LookOf(mode, style, overlays, width, height), ZoomOf(zoom), fps});
          },
          py::arg("path"), py::arg("until"), py::arg("frame_dt"), py::arg("mode"), py::arg("style"),
          py::arg("overlays"), py::arg("width"), py::arg("height"), py::arg("zoom"), py::arg("fps"))
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("steps", &Simulation::steps)
      .def_property_readonly("last_dt", &Simulation::last_dt)
      .def_property_readonly("size", &Simulation::size)
      .def_property_readonly("end_time", [](const Simulation& s) { return s.loaded().run.t_end; })
      .def_property_readonly("name", [](const Simulation& s) { return s.loaded().name; });
}

}  // namespace droplab::python
