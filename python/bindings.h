#pragma once
// The parts of the Python module `droplab._droplab`, each adding its names to the module
// (python/README.md); droplab/__init__.py builds the package's Python face on them.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "app/case/parameter_table.h"

namespace droplab::python {

namespace py = pybind11;

// A case as load_case gives it: what LoadCase read, and the --set list it was read with, so that
// droplab.run can hand the command line's RunCase the same case.
struct LoadedCase {
  Case c;
  std::vector<std::string> overrides;
};

// A key's value as Python sees it: float, int, bool or str.
py::object ToPython(const KeyValue& v);

void BindCase(py::module_& m);        // CaseError, Case, load_case, keys, run_case
void BindSimulation(py::module_& m);  // Simulation, SimulationError
void BindReference(py::module_& m);   // the analytic answers
void BindPng(py::module_& m);         // PNG bytes of a frame

}  // namespace droplab::python
