// gnomon.linearize(): the linear model `gnomon linearize` writes, as a dict of NumPy arrays with
// the same keys as its JSON (docs/linearize.md).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "linearize/linear_model.hpp"
#include "linearize/modes.hpp"
#include "python/src/bindings.hpp"

namespace gnomon::python {
namespace {

py::list quantities(const std::vector<linearize::NamedQuantity>& list) {
  py::list out;
  for (const auto& q : list) {
    py::dict d;
    d["name"] = q.name;
    d["unit"] = q.unit;
    out.append(d);
  }
  return out;
}

py::object optional(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}

py::list modes(const std::vector<linearize::Mode>& list) {
  py::list out;
  for (const auto& m : list) {
    py::dict d;
    d["name"] = m.name;
    d["eigenvalue"] = py::make_tuple(m.eigenvalue.real(), m.eigenvalue.imag());
    d["damping"] = optional(m.damping);
    d["frequency_rad_s"] = m.frequency_rad_s;
    d["period_s"] = optional(m.period_s);
    d["time_to_half_or_double_s"] = optional(m.time_to_half_or_double_s);
    out.append(d);
  }
  return out;
}

}  // namespace

void register_linearize(py::module_& m) {
  m.def(
      "linearize",
      [](const Case& c, double at, std::vector<std::string> states, std::vector<std::string> inputs,
         std::vector<std::string> outputs) {
        const simulator::Scenario& s = *c.scenario;
        linearize::Selection sel{std::move(states), std::move(inputs), std::move(outputs)};
        linearize::LinearModel lm;
        linearize::ModeAnalysis a;
        {
          py::gil_scoped_release release;
          const linearize::OperatingPoint point = linearize::operating_point(s, at);
          const linearize::FlightModel model(s.environment, s.vehicle, point.t_s, point.parameters,
                                             s.dml_perturbations);
          lm = linearize::linearize(model, point, sel);
          a = linearize::analyse_modes(lm, !s.vehicle->linear_inputs().empty());
        }
        py::dict d;
        d["states"] = quantities(lm.states);
        d["inputs"] = quantities(lm.inputs);
        d["outputs"] = quantities(lm.outputs);
        d["A"] = lm.A;
        d["B"] = lm.B;
        d["C"] = lm.C;
        d["D"] = lm.D;
        d["modes"] = modes(a.modes);
        d["case"] = s.id;
        d["t_s"] = lm.t_s;
        d["at_trim"] = lm.at_trim;
        d["x0"] = lm.x0;
        d["xdot0"] = lm.xdot0;
        d["u0"] = lm.u0;
        d["z0"] = lm.z0;
        d["decoupled"] = a.decoupled;
        return d;
      },
      py::arg("case"), py::arg("at") = 0.0, py::arg("states") = std::vector<std::string>{},
      py::arg("inputs") = std::vector<std::string>{},
      py::arg("outputs") = std::vector<std::string>{},
      "linearize(case, at=0.0, states=[], inputs=[], outputs=[]) -> dict\n\n"
      "A, B, C, D (NumPy arrays) about the trim, or the state at time `at` on the run, with the\n"
      "keys of `gnomon linearize --format json` (docs/linearize.md). Bad names or times raise\n"
      "ValueError with the CLI's message.");
}

}  // namespace gnomon::python
