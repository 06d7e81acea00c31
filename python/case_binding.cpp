// Cases: reading them (load_case), their keys, and a whole run as `droplab run` makes it.
#include <pybind11/stl.h>

#include "app/case/case_file.h"
#include "app/case/input_error.h"
#include "app/case/run_case.h"
#include "bindings.h"

namespace droplab::python {

py::object ToPython(const KeyValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

namespace {

py::dict KeyInfo(const Key& k) {
  py::dict d;
  d["path"] = k.path;
  d["type"] = KeyTypeName(k.type);
  d["unit"] = k.unit;
  d["default"] = k.DefaultText();
  d["meaning"] = k.meaning;
  d["choices"] = k.choices;
  d["accepts"] = k.AcceptsText();
  d["live"] = static_cast<bool>(k.live);
  return d;
}

py::tuple RunCaseReleased(const std::string& path, const std::vector<std::string>& overrides,
                          const std::string& out, int threads, const std::string& restart,
                          bool progress, bool vtk) {
  RunOptions o;
  o.case_path = path;
  o.overrides = overrides;
  o.out_dir = out;
  o.threads = threads;
  o.restart = restart;
  o.progress = progress;
  o.vtk = vtk;
  std::string error;
  int code;
  {
    py::gil_scoped_release free;
    code = RunCase(o, nullptr, nullptr, &error);
  }
  return py::make_tuple(code, error);
}

}  // namespace

void BindCase(py::module_& m) {
  py::register_exception<InputError>(m, "CaseError", PyExc_ValueError);

  py::class_<LoadedCase>(m, "Case",
                         R"(A case file as read, with the --set overrides it was read with.

Made by droplab.load_case; every check of the command line has passed. Hand it to
droplab.Simulation or droplab.run.)")
      .def_property_readonly(
          "name", [](const LoadedCase& c) { return c.c.name; },
          "The case's name: its file name without folder and extension.")
      .def_property_readonly(
          "path", [](const LoadedCase& c) { return c.c.path; }, "The case file's path.")
      .def_property_readonly(
          "overrides", [](const LoadedCase& c) { return c.overrides; },
          "The --set list it was read with, as the command line writes it (KEY=VALUE).")
      .def_property_readonly(
          "end_time", [](const LoadedCase& c) { return c.c.run.t_end; },
          "time.end, s: where droplab.run and Simulation.run stop unless told otherwise.")
      .def(
          "get",
          [](const LoadedCase& c, const std::string& key) {
            const std::optional<KeyValue> v = ValueAt(c.c, key);
            if (!v)
              throw InputError(key +
                               ": no such key in this case (droplab.keys() lists them; an "
                               "element of an array of tables by its index, fill.1.radius)");
            return ToPython(*v);
          },
          py::arg("key"),
          R"(The value of a key (a dotted path of droplab.keys(), e.g. "surface.sigma" or
"fill.1.radius"), in its unit; raises CaseError for a key the case does not have.)");

  m.def(
      "_load_case",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return LoadedCase{LoadCase(path, overrides), overrides};
      },
      py::arg("path"), py::arg("overrides"), "LoadCase with --set strings (load_case wraps it).");

  m.def(
      "_keys",
      [] {
        py::list keys;
        for (const Key& k : CaseKeys()) keys.append(KeyInfo(k));
        return keys;
      },
      "The keys of droplab keys, as dicts (keys() wraps it).");

  m.def("_run_case", &RunCaseReleased, py::arg("path"), py::arg("overrides"), py::arg("out"),
        py::arg("threads"), py::arg("restart"), py::arg("progress"), py::arg("vtk"),
        "droplab run with these options, the GIL released: (exit code, message) (run wraps it).");
}

}  // namespace droplab::python
