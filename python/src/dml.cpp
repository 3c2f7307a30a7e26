// gnomon.dml: a DAVE-ML model loaded once (const), evaluated from keyword arguments, with its
// check cases and its self-description, as `gnomon dml eval|check|info` give them.
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "models/dml/model.hpp"
#include "python/src/bindings.hpp"

namespace gnomon::python {
namespace {

using dml::Model;

struct PyModel {
  std::shared_ptr<const Model> model;
};

// A variable is named by varID or by its name attribute, as on the command line.
std::optional<std::size_t> find_variable(const Model& m, const std::string& key) {
  if (m.has(key)) return m.index(key);
  for (std::size_t i = 0; i < m.variables().size(); ++i) {
    if (m.variables()[i].name == key) return i;
  }
  return std::nullopt;
}

py::dict variable_dict(const dml::VariableInfo& v) {
  py::dict d;
  d["name"] = v.var_id;
  d["long_name"] = v.name;
  d["units"] = v.units;
  d["description"] = v.description;
  d["initial_value"] = v.initial_value;
  return d;
}

py::list variables(const Model& m, const std::vector<std::size_t>& indices) {
  py::list out;
  for (const std::size_t i : indices) out.append(variable_dict(m.variables()[i]));
  return out;
}

py::dict eval(const PyModel& pm, bool internal, const py::kwargs& inputs) {
  const Model& m = *pm.model;
  std::vector<double> v = m.initial_values<double>();
  for (const auto& [k, value] : inputs) {
    const std::string key = k.cast<std::string>();
    const auto index = find_variable(m, key);
    if (!index) throw py::value_error(m.path() + " has no variable '" + key + "'");
    if (!m.variables()[*index].is_input) {
      throw py::value_error("'" + key + "' is computed by " + m.path() + " and cannot be set");
    }
    if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) ||
        !py::hasattr(value, "__float__")) {
      throw py::type_error("value of '" + key + "' is not a number: " +
                           std::string(py::str(py::type::of(value).attr("__name__"))));
    }
    const double x = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
    if (!std::isfinite(x)) {
      throw py::value_error("value of '" + key +
                            "' is not a finite number: " + std::string(py::repr(value)));
    }
    v[*index] = x;
  }
  {
    py::gil_scoped_release release;
    m.evaluate(v);
  }
  py::dict out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (internal || m.variables()[i].is_output) out[py::str(m.variables()[i].var_id)] = v[i];
  }
  return out;
}

py::dict check(const PyModel& pm) {
  std::vector<dml::CheckShot> shots;
  {
    py::gil_scoped_release release;
    shots = pm.model->run_check_cases();
  }
  py::list list;
  bool passed = true;
  for (const auto& s : shots) {
    py::dict d;
    d["name"] = s.name;
    d["passed"] = s.passed;
    d["worst_var"] = s.worst_var;
    d["worst_ratio"] = s.worst_ratio;
    d["worst_deviation"] = s.worst_deviation;
    d["worst_tol"] = s.worst_tol;
    d["outputs_checked"] = s.outputs_checked;
    d["internal_checked"] = s.internal_checked;
    const auto mismatch = [](bool failed, const dml::CheckMismatch& x) -> py::object {
      if (!failed) return py::none();
      py::dict e;
      e["name"] = x.var_id;
      e["expected"] = x.expected;
      e["found"] = x.found;
      e["tol"] = x.tol;
      return e;
    };
    d["first_bad_internal"] = mismatch(s.internal_failed, s.first_bad_internal);
    d["first_bad_output"] = mismatch(s.output_failed, s.first_bad_output);
    passed = passed && s.passed;
    list.append(d);
  }
  py::dict out;
  out["path"] = pm.model->path();
  out["passed"] = passed;
  out["shots"] = list;
  return out;
}

py::list uncertain(const Model& m) {
  using Pdf = dml::UncertainParameter::Pdf;
  using Effect = dml::UncertainParameter::Effect;
  py::list out;
  for (const auto& p : m.uncertain_parameters()) {
    // A table point is described by the variable the table feeds.
    std::string var = p.target;
    if (!p.point.empty()) {
      for (const auto& t : m.tables()) {
        if (t.id == p.target) var = t.output;
      }
    }
    py::dict d;
    d["name"] = p.name;
    d["target"] = p.target;
    d["point"] = p.point;
    d["units"] = "";
    d["description"] = "";
    if (const auto i = find_variable(m, var)) {
      d["units"] = m.variables()[*i].units;
      d["description"] = m.variables()[*i].description;
    }
    d["pdf"] = p.pdf == Pdf::kNormal ? "normal" : "uniform";
    d["effect"] = p.effect == Effect::kAdditive         ? "additive"
                  : p.effect == Effect::kMultiplicative ? "multiplicative"
                  : p.effect == Effect::kPercentage     ? "percentage"
                                                        : "absolute";
    d["nominal"] = p.nominal;
    d["num_sigmas"] = p.num_sigmas;
    d["lower"] = p.lower;
    d["upper"] = p.upper;
    d["symmetric"] = p.symmetric;
    out.append(d);
  }
  return out;
}

}  // namespace

void register_dml(py::module_& parent) {
  py::module_ m = parent.def_submodule(
      "dml", "DAVE-ML (AIAA S-119) models: load(path) -> Model, evaluated without any XML.");
  py::class_<PyModel>(m, "Model",
                      "A DAVE-ML model parsed once into its compiled form; const, so it may be\n"
                      "evaluated from several threads. Made by gnomon.dml.load().")
      .def_property_readonly(
          "path", [](const PyModel& p) { return p.model->path(); }, "The file loaded.")
      .def_property_readonly(
          "name", [](const PyModel& p) { return p.model->header().name; }, "fileHeader name.")
      .def_property_readonly(
          "inputs",
          [](const PyModel& p) { return variables(*p.model, p.model->declared_inputs()); },
          "The variables flagged <isInput/>, in file order, each a dict: name (varID),\n"
          "long_name (the name attribute), units, description, initial_value.")
      .def_property_readonly(
          "outputs", [](const PyModel& p) { return variables(*p.model, p.model->outputs()); },
          "The variables flagged <isOutput/>, described as inputs are.")
      .def_property_readonly(
          "uncertain_parameters", [](const PyModel& p) { return uncertain(*p.model); },
          "The quantities a Monte Carlo study may perturb, each a dict: name\n"
          "(\"MODEL:varID\" or \"MODEL:tableID[i;j]\"), target, point, units and description\n"
          "(of the variable, or of the variable the table feeds), pdf, effect, nominal,\n"
          "num_sigmas, lower, upper, symmetric.")
      .def(
          "eval", [](const PyModel& p, const py::kwargs& inputs) { return eval(p, false, inputs); },
          "eval(**inputs) -> dict\n\n"
          "Evaluates the model with the given inputs (by varID or name; the others at their\n"
          "initialValue) and returns every <isOutput/> variable: varID -> value, in the file's\n"
          "units. ValueError for an unknown or computed variable or a non-finite value.")
      .def(
          "eval_all",
          [](const PyModel& p, const py::kwargs& inputs) { return eval(p, true, inputs); },
          "eval_all(**inputs) -> dict\n\n"
          "As eval(), returning every variable (inputs and internal values too), as\n"
          "`gnomon dml eval --internal` prints them.")
      .def("check", &check,
           "check() -> dict\n\n"
           "Runs the file's checkData static shots, as `gnomon dml check` does: {path, passed,\n"
           "shots: [{name, passed, worst_var, worst_ratio, worst_deviation, worst_tol,\n"
           "outputs_checked, internal_checked, first_bad_internal, first_bad_output}]}.\n"
           "A file without check data passes with no shots.")
      .def("__repr__",
           [](const PyModel& p) { return "<gnomon.dml.Model " + p.model->path() + ">"; });

  m.def(
      "load",
      [](const py::object& path_like) {
        const std::string path =
            py::module_::import("os").attr("fspath")(path_like).cast<std::string>();
        py::gil_scoped_release release;
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) throw FileMissing(path + ": no such file", path);
        return PyModel{std::make_shared<const Model>(Model::load(path))};
      },
      py::arg("path"),
      "load(path) -> Model\n\n"
      "Parses and compiles a DAVE-ML file. FileNotFoundError when it does not exist;\n"
      "ValueError with the loader's \"FILE:LINE: problem\" for a malformed or invalid file.");
}

}  // namespace gnomon::python
