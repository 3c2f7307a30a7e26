#include "adjoint/problem.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "montecarlo/case_batch.hpp"
#include "scenario/case_file.hpp"
#include "scenario/dml_parameters.hpp"
#include "simulator/run.hpp"

namespace gnomon::adjoint {

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& what) {
  throw std::invalid_argument(option + " " + what);
}

// COLUMN@stop: the nominal run must end at a [stop] condition on one of gnomon run's NASA
// columns (its function is differentiated like the objective's column).
void at_stop(const simulator::Scenario& sc, Objective& o) {
  const simulator::RunSummary r = simulator::run(sc, [](std::span<const double>) {});
  if (!r.result.stopped) {
    refuse("--objective", o.text + ": the run of " + sc.id + " does not stop before t = " +
                              std::to_string(sc.end_time_s) + " s (no [stop] condition fires)");
  }
  const auto it = std::find_if(sc.stops.begin(), sc.stops.end(),
                               [&](const auto& s) { return s.reason == r.result.stop_reason; });
  if (it == sc.stops.end() || it->column >= runner::nasa_columns().size()) {
    refuse("--objective", o.text + ": the run stops by " + r.result.stop_reason +
                              ", a condition the adjoint does not differentiate (a [stop] on a "
                              "NASA column or ground_impact)");
  }
  if (!(r.result.t_final > 0.0)) {
    refuse("--objective", o.text + ": the run stops at t = 0 (" + r.result.stop_reason +
                              " holds at the start), where no parameter moves the stop");
  }
  o.at_stop = true;
  o.stop = static_cast<std::size_t>(it - sc.stops.begin());
  o.time_s = r.result.t_final;
}

Objective parse_objective(const std::string& text, const simulator::Scenario& sc,
                          runner::UnitSystem units) {
  const auto at = text.rfind('@');
  if (at == std::string::npos || at == 0 || at + 1 == text.size()) {
    refuse("--objective", text + ": give COLUMN@TIME, a column of gnomon run at a time in s");
  }
  Objective o;
  o.text = text;
  o.column_name = text.substr(0, at);
  const std::string time = text.substr(at + 1);
  if (time == "stop") {
    at_stop(sc, o);
  } else {
    std::size_t used = 0;
    try {
      o.time_s = std::stod(time, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != time.size() || !std::isfinite(o.time_s)) {
      refuse("--objective", text + ": \"" + time + "\" is not a time in s, nor stop");
    }
    if (o.time_s < 0.0 || o.time_s > sc.end_time_s) {
      refuse("--objective", text + ": t = " + time + " s is outside the run (0 to " +
                                std::to_string(sc.end_time_s) + " s)");
    }
  }
  const std::vector<std::string> extras = sc.vehicle->extra_column_names();
  const std::size_t nasa = runner::nasa_columns().size();
  for (const runner::UnitSystem u : {units, runner::UnitSystem::nasa, runner::UnitSystem::si}) {
    const std::vector<std::string> names = runner::column_names(u, extras);
    const auto it = std::find(names.begin(), names.end(), o.column_name);
    if (it == names.end()) continue;
    o.column = static_cast<std::size_t>(it - names.begin());
    if (o.column == 0 && !o.at_stop) {
      refuse("--objective", text + ": the time column has no gradient (but at a stop: time@stop)");
    }
    o.to_output = o.column < nasa ? runner::to_output_units(o.column, u) : 1.0;
    return o;
  }
  refuse("--objective",
         text + ": no column '" + o.column_name + "' in gnomon run's output of " + sc.id);
}

std::string point_name(const std::string& model, const dml::TableInfo& t, std::size_t flat) {
  std::vector<std::size_t> index(t.dims.size());
  for (std::size_t k = t.dims.size(); k-- > 0;) {
    index[k] = flat % t.dims[k];
    flat /= t.dims[k];
  }
  std::string name = model + ":" + t.id + "[";
  for (std::size_t k = 0; k < index.size(); ++k) {
    name += (k ? ";" : "") + std::to_string(index[k]);
  }
  return name + "]";
}

}  // namespace

std::vector<std::string> expand_names(const models::Vehicle& vehicle,
                                      const std::vector<std::string>& params) {
  std::vector<std::string> out;
  for (const std::string& name : params) {
    if (name.size() < 2 || name.compare(name.size() - 2, 2, ":*") != 0) {
      out.push_back(name);
      continue;
    }
    const std::string model = name.substr(0, name.size() - 2);
    const dml::Model* found = nullptr;
    for (const auto& ref : vehicle.dml_models()) {
      if (ref.model->model_name() == model) found = ref.model;
    }
    if (!found) {
      refuse("--params",
             name + ": vehicle " + vehicle.name() + " has no DAVE-ML model '" + model + "'");
    }
    for (const dml::TableInfo& t : found->tables()) {
      if (t.ungridded) continue;
      std::size_t points = 1;
      for (const std::size_t d : t.dims) points *= d;
      for (std::size_t k = 0; k < points; ++k) out.push_back(point_name(model, t, k));
    }
  }
  return out;
}

models::Perturbations offset_perturbations(const simulator::Scenario& sc, const DmlParameter& d,
                                           double offset) {
  runner::DmlTarget t;
  t.slot = d.slot;
  t.kind = d.table_point ? runner::DmlTarget::Kind::table_point : runner::DmlTarget::Kind::variable;
  t.index = d.index;
  t.flat = d.flat;
  return runner::with_offset(*sc.vehicle, sc.dml_perturbations, t, offset);
}

GradientProblem make_problem(const std::string& case_path,
                             const std::vector<runner::Override>& overrides,
                             const std::string& objective, const std::vector<std::string>& params,
                             runner::UnitSystem units, bool hold_trim,
                             const sensitivity::ScenarioFinish& finish) {
  GradientProblem p;
  p.nominal = montecarlo::case_scenario_factory(case_path, overrides, finish)({});
  p.units = units;
  p.objective = parse_objective(objective, p.nominal, units);
  if (params.empty()) throw std::invalid_argument("--params: give at least one parameter");
  p.names = expand_names(*p.nominal.vehicle, params);
  std::vector<std::string> sorted = p.names;
  std::sort(sorted.begin(), sorted.end());
  if (const auto d = std::adjacent_find(sorted.begin(), sorted.end()); d != sorted.end()) {
    refuse("--params", *d + ": given twice");
  }
  const bool trims = runner::CaseFile::load(case_path).has_section("trim");
  const auto refs = p.nominal.vehicle->dml_models();
  std::vector<std::string> case_names;
  for (const std::string& name : p.names) {
    if (!runner::is_dml_parameter(name)) {
      p.is_dml.push_back(false);
      p.where.push_back(case_names.size());
      case_names.push_back(name);
      continue;
    }
    runner::DmlTarget t;
    try {
      t = runner::find_dml_parameter(*p.nominal.vehicle, name);
    } catch (const std::invalid_argument& e) {
      refuse("--params", e.what());
    }
    if (t.kind == runner::DmlTarget::Kind::uncertain) {
      refuse("--params", name + ": an uncertain parameter, whose value is a sample; give its " +
                             "variable or table");
    }
    if (t.kind == runner::DmlTarget::Kind::table_point &&
        refs[t.slot].model->tables()[t.index].ungridded) {
      refuse("--params", name + ": a point of an ungridded table; the adjoint takes gridded " +
                             "tables' points");
    }
    if (trims && !hold_trim && !p.nominal.trim && !p.nominal.steady_trim) {
      refuse("--params", name + ": " + p.nominal.id +
                             " has a [trim] the adjoint does not differentiate; --hold-trim "
                             "differentiates the run from its trimmed start instead "
                             "(docs/adjoint.md)");
    }
    p.retrim = trims && !hold_trim;
    DmlParameter d;
    d.slot = t.slot;
    d.table_point = t.kind == runner::DmlTarget::Kind::table_point;
    d.index = t.index;
    d.flat = t.flat;
    d.step = sensitivity::difference_step(runner::offset_base_value(*p.nominal.vehicle, t));
    p.is_dml.push_back(true);
    p.where.push_back(p.dml.size());
    p.dml.push_back(d);
  }
  if (!case_names.empty()) {
    try {
      p.case_params = sensitivity::make_problem(case_path, overrides, case_names, finish);
    } catch (const std::invalid_argument& e) {
      std::string what = e.what();
      if (what.rfind("--param ", 0) == 0) what = what.substr(8);
      refuse("--params", what);
    }
  }
  return p;
}

}  // namespace gnomon::adjoint
