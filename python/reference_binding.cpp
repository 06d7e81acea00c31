// The analytic answers the validation runs are held to (engine/reference.h), for a study to plot
// beside its runs: droplab.reference wraps them with their docstrings.
#include <pybind11/stl.h>

#include <complex>
#include <numbers>

#include "app/case/input_error.h"
#include "bindings.h"
#include "engine/drop_mode.h"
#include "engine/reference.h"
#include "engine/sessile_drop.h"

namespace droplab::python {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double Angle(double deg) {
  if (!(deg > 0 && deg < 180)) throw InputError("angle: expected degrees in (0, 180)");
  return deg * kDegToRad;
}

void Positive(double v, const char* what) {
  if (!(v > 0)) throw InputError(std::string(what) + ": expected a positive number");
}

}  // namespace

void BindReference(py::module_& m) {
  m.def(
      "_cap",
      [](double area, double angle_deg) {
        Positive(area, "area");
        const Cap c = CapShape(area, Angle(angle_deg));
        py::dict d;
        d["radius"] = c.radius, d["contact_length"] = c.contact_length, d["height"] = c.height;
        return d;
      },
      py::arg("area"), py::arg("angle"));
  m.def(
      "_meniscus",
      [](double width, double angle_deg) {
        Positive(width, "width");
        const Meniscus s = MeniscusShape(width, Angle(angle_deg));
        py::dict d;
        d["radius"] = s.radius, d["rise"] = s.rise, d["level_centre"] = s.centre;
        return d;
      },
      py::arg("width"), py::arg("angle"));
  m.def(
      "_sessile_drop",
      [](double area, double angle_deg, double b) {
        Positive(area, "area");
        const SessileDrop s = SessileDropShape(area, Angle(angle_deg), b);
        py::dict d;
        d["contact_length"] = s.contact_length, d["height"] = s.height;
        d["apex_curvature"] = s.apex_curvature;
        return d;
      },
      py::arg("area"), py::arg("angle"), py::arg("b"));
  m.def(
      "_drop_mode",
      [](double radius, double rho_in, double mu_in, double rho_out, double mu_out, double sigma,
         int n) {
        Positive(radius, "radius");
        Positive(rho_in, "rho_in");
        Positive(rho_out, "rho_out");
        Positive(sigma, "sigma");
        if (mu_in < 0 || mu_out < 0) throw InputError("viscosity: expected a number >= 0");
        if (n < 2) throw InputError("n: expected a mode of 2 or more");
        const DropFluids f{radius, rho_in, mu_in, rho_out, mu_out, sigma, n};
        const std::complex<double> s = NormalMode(f);
        py::dict d;
        d["period"] = 2 * std::numbers::pi / s.imag();
        d["decay_rate"] = -s.real();
        d["inviscid_period"] = 2 * std::numbers::pi / std::sqrt(InviscidOmega2(f));
        return d;
      },
      py::arg("radius"), py::arg("rho_in"), py::arg("mu_in"), py::arg("rho_out"), py::arg("mu_out"),
      py::arg("sigma"), py::arg("n"));
}

}  // namespace droplab::python
