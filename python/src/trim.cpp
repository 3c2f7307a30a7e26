// gnomon.trim(): the F-16 level-flight trim at the case's initial point, as `gnomon trim`
// computes it (from pitch 0 and the control file's own trims).
#include <pybind11/stl.h>

#include "core/units.hpp"
#include "models/trim/level_flight.hpp"
#include "python/src/bindings.hpp"

namespace gnomon::python {
namespace {

struct Trim {
  std::string case_id;
  trim::LevelFlightTrim t;
};

}  // namespace

void register_trim(py::module_& m) {
  py::class_<Trim>(m, "TrimResult",
                   "A level-flight trim: the unknowns found, the controls and air data they\n"
                   "mean at the trim point, and the residual accelerations left. Made by trim().")
      .def_property_readonly(
          "unknowns",
          [](const Trim& r) {
            py::dict d;
            d["pitch_deg"] = r.t.pitch_rad / units::deg;
            for (std::size_t i = 0; i < r.t.control_names.size(); ++i) {
              d[py::str(r.t.control_names[i])] = r.t.controls[i];
            }
            return d;
          },
          "pitch_deg and the level trim's two controls by parameter name, SI (the F-16's\n"
          "long_stick_trim and throttle_trim, fractions).")
      .def_property_readonly(
          "controls",
          [](const Trim& r) {
            py::dict d;
            d["thrust_lbf"] = r.t.thrust_N / units::lbf;
            return d;
          },
          "thrust_lbf at the trim (the vehicle's [columns] give its control deflections).")
      .def_property_readonly(
          "air_data",
          [](const Trim& r) {
            py::dict d;
            d["alpha_deg"] = r.t.alpha_rad / units::deg;
            d["true_airspeed_kt"] = r.t.true_airspeed_m_s / units::knot;
            d["equivalent_airspeed_kt"] = r.t.equivalent_airspeed_m_s / units::knot;
            d["mach"] = r.t.mach;
            return d;
          },
          "alpha_deg, true_airspeed_kt, equivalent_airspeed_kt and mach at the trim point.")
      .def_property_readonly(
          "residuals",
          [](const Trim& r) {
            py::dict d;
            d["u_dot_m_s2"] = r.t.residual[0];
            d["w_dot_m_s2"] = r.t.residual[1];
            d["q_dot_rad_s2"] = r.t.residual[2];
            return d;
          },
          "The body accelerations left at the trim: u_dot_m_s2, w_dot_m_s2, q_dot_rad_s2.")
      .def_property_readonly(
          "iterations", [](const Trim& r) { return r.t.iterations; }, "Newton iterations taken.")
      .def("__repr__", [](const Trim& r) {
        return "<gnomon.TrimResult " + r.case_id + ": pitch " +
               std::to_string(r.t.pitch_rad / units::deg) + " deg, " + r.t.control_names.back() +
               " " + std::to_string(r.t.controls.back()) + ">";
      });

  m.def(
      "trim",
      [](const Case& c) {
        const simulator::Scenario& s = *c.scenario;
        if (!s.vehicle->trim_declaration().level) {
          throw py::value_error(s.path + ": vehicle " + s.vehicle->name() +
                                " has no trim (trim() is the level-flight trim of a vehicle file "
                                "with [trim] equations = level)");
        }
        Trim r{s.id, {}};
        py::gil_scoped_release release;
        eom::InitialCondition ic = s.initial;
        ic.euler_rad[1] = 0.0;
        try {
          r.t = trim::trim_level_flight(s.environment, *s.vehicle, s.vehicle->initial_parameters(),
                                        ic);
        } catch (const trim::TrimError& e) {
          throw trim::TrimError(s.path + ": " + e.what());
        }
        return r;
      },
      py::arg("case"),
      "trim(case) -> TrimResult\n\n"
      "Straight, wings-level trim of the F-16 at the case's initial point (position, velocity,\n"
      "heading), from pitch 0 and the control file's own trims, as `gnomon trim CASE` does.\n"
      "ValueError for a vehicle without a trim; gnomon.TrimError when it does not converge.");
}

}  // namespace gnomon::python
