// gnomon.gradient(): `gnomon gradient` as a NumPy array (docs/adjoint.md).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>

#include "adjoint/gradient.hpp"
#include "python/src/bindings.hpp"

namespace gnomon::python {
namespace {

py::dict gradient_of(const Case& c, const std::string& objective,
                     const std::vector<std::string>& params, bool hold_trim,
                     const std::string& units) {
  if (units != "nasa" && units != "si")
    throw std::invalid_argument("units: \"" + units + "\" is not nasa or si");
  const runner::UnitSystem u = units == "si" ? runner::UnitSystem::si : runner::UnitSystem::nasa;
  const std::string path = runner::resolve_case_path(c.source);
  const adjoint::GradientProblem problem =
      adjoint::make_problem(path, c.overrides, objective, params, u, hold_trim);
  adjoint::GradientResult g;
  {
    py::gil_scoped_release release;
    g = adjoint::gradient(problem);
  }
  py::array_t<double> grad(static_cast<py::ssize_t>(g.gradient.size()));
  std::copy(g.gradient.begin(), g.gradient.end(), grad.mutable_data());
  py::dict out;
  out["case"] = problem.nominal.id;
  out["objective"] = problem.objective.text;
  out["value"] = g.value;
  out["params"] = problem.names;
  out["gradient"] = grad;
  return out;
}

}  // namespace

void register_gradient(py::module_& m) {
  m.def("gradient", &gradient_of, py::arg("case"), py::arg("objective"), py::arg("params"),
        py::arg("hold_trim") = false, py::arg("units") = "nasa",
        "gradient(case, objective, params, hold_trim=False, units='nasa') -> dict\n\n"
        "The gradient of one output column at one time ('altitudeMsl_ft@20') by every parameter\n"
        "('F16_aero:*' for every table point), by the CVODES adjoint, as `gnomon gradient`\n"
        "computes it: 'value' (the objective), 'params' (MODEL:* expanded) and 'gradient' (one\n"
        "derivative per param, the column's unit per the parameter's). A trimmed case re-trims\n"
        "by DAVE-ML parameters unless hold_trim=True (the trimmed state and controls held).\n"
        "Bad input raises ValueError with the CLI's message.");
}

}  // namespace gnomon::python
