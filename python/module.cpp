// The compiled part of the Python module: droplab/__init__.py imports it as droplab._droplab.
#include "bindings.h"

PYBIND11_MODULE(_droplab, m) {
  m.doc() = "DropLab's engine and case reader (the package droplab is its Python face)";
  droplab::python::BindCase(m);
  droplab::python::BindSimulation(m);
  droplab::python::BindReference(m);
  droplab::python::BindPng(m);
}
