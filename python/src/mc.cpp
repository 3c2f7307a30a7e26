// gnomon.mc(): a Monte Carlo batch from Python, the same runs as `gnomon mc` (montecarlo/):
// run k sampled from (seed, k), built through the case reader's override path with the case's
// own values from replace(), run on T threads with the GIL released. The summary comes back
// as columns, which the Python side turns into a NumPy structured array.
#include <pybind11/stl.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

#include "montecarlo/batch.hpp"
#include "montecarlo/dispersion.hpp"
#include "montecarlo/summary_files.hpp"
#include "python/src/bindings.hpp"
#include "scenario/scenario_builder.hpp"
#include "scenario/vehicle_cache.hpp"
#include "solvers/registry.hpp"

namespace gnomon::python {
namespace {

montecarlo::DispersionSpec batch_dispersions(const std::string& case_path,
                                             const std::vector<runner::Override>& overrides,
                                             const std::optional<std::string>& file) {
  montecarlo::DispersionSpec spec;
  if (file) {
    spec = montecarlo::load_dispersions(*file, false);
  } else {
    std::ifstream in(case_path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    spec = montecarlo::parse_dispersions(text.str(), case_path, true);
  }
  montecarlo::resolve_nominals(spec, case_path, overrides);
  if (montecarlo::has_dml(spec)) {
    const simulator::Scenario nominal =
        runner::build_scenario(runner::parse_case(case_path, overrides));
    montecarlo::resolve_dml(spec, *nominal.vehicle);
  }
  if (spec.parameters.empty()) {
    throw runner::CaseError(case_path +
                            ": nothing to disperse: the case has no [dispersion] and no "
                            "dispersions file was given");
  }
  return spec;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The files `gnomon mc --out` writes (HDF5 and the CSV beside it), with the attributes that
// record how the batch was made.
void write_files(const std::string& out, const Case& c, const std::string& case_path,
                 const montecarlo::DispersionSpec& spec, const montecarlo::BatchLayout& layout,
                 const simulator::Scenario& nominal, std::uint64_t seed,
                 const std::vector<montecarlo::RunRecord>& records) {
  std::string set_text;
  for (const auto& o : c.overrides) set_text += o.parameter + "=" + o.value + " ";
  const auto& o = nominal.solver;
  const std::string solver = solvers::method_name(o.method) +
                             " rtol=" + montecarlo::exact_text(o.rtol) +
                             " atol=" + montecarlo::exact_text(o.atol);
  montecarlo::write_hdf5(out, layout, records,
                         {{"case_id", nominal.id},
                          {"case_path", case_path},
                          {"case_text", read_text(case_path)},
                          {"set", set_text},
                          {"dispersion_spec", spec.canonical()},
                          {"dispersion_source", spec.source},
                          {"gnomon_version", GNOMON_VERSION},
                          {"solver_settings", solver},
                          {"seed", std::to_string(seed)},
                          {"trajectories", "none"}},
                         false);
  const std::string stem = out.ends_with(".h5") ? out.substr(0, out.size() - 3) : out;
  montecarlo::write_summary_csv(stem + ".csv", layout, records);
}

py::tuple mc(const Case& c, std::uint64_t runs, std::uint64_t seed, unsigned threads,
             const std::optional<std::string>& dispersions, const std::optional<std::string>& out) {
  if (runs < 1) throw std::invalid_argument("runs must be at least 1");
  if (threads < 1 || threads > 1024) throw std::invalid_argument("threads must be 1 to 1024");
  const std::string case_path = runner::resolve_case_path(c.source);
  const montecarlo::DispersionSpec spec = batch_dispersions(case_path, c.overrides, dispersions);
  auto cache = std::make_shared<runner::VehicleCache>();
  const std::vector<runner::Override> base = c.overrides;
  const montecarlo::ScenarioFactory factory =
      [case_path, base, cache](const std::vector<runner::Override>& dispersed) {
        std::vector<runner::Override> all = base;
        all.insert(all.end(), dispersed.begin(), dispersed.end());
        return runner::build_scenario(runner::parse_case(case_path, all), cache.get());
      };
  const simulator::Scenario nominal = factory({});
  // Every dispersed key must be one the case reader knows: read it once at its nominal value.
  factory(montecarlo::as_overrides(spec, montecarlo::sample(spec, 0, 0)));
  const montecarlo::BatchLayout layout = montecarlo::make_layout(nominal, spec);
  montecarlo::BatchSettings settings;
  settings.seed = seed;
  std::vector<std::uint64_t> todo(runs);
  for (std::uint64_t k = 0; k < runs; ++k) todo[k] = k;
  std::vector<montecarlo::RunRecord> records;
  records.reserve(runs);
  {
    py::gil_scoped_release release;
    montecarlo::run_batch(spec, layout, factory, settings, todo, threads,
                          [&](std::vector<montecarlo::RunRecord>&& done) {
                            for (auto& r : done) records.push_back(std::move(r));
                          });
  }
  std::sort(records.begin(), records.end(),
            [](const auto& a, const auto& b) { return a.run < b.run; });
  if (out) {
    py::gil_scoped_release release;
    write_files(*out, c, case_path, spec, layout, nominal, seed, records);
  }
  // Columns in the summary's field order (docs/montecarlo.md).
  py::list names, columns;
  const auto add = [&](const std::string& name, auto get) {
    py::list values;
    for (const auto& r : records) values.append(get(r));
    names.append(name);
    columns.append(values);
  };
  add("run", [](const auto& r) { return r.run; });
  add("seed", [](const auto& r) { return r.seed; });
  add("status", [](const auto& r) { return r.status; });
  add("message", [](const auto& r) { return r.message; });
  for (std::size_t i = 0; i < layout.input_names.size(); ++i) {
    add(layout.input_names[i], [i](const auto& r) { return r.inputs[i]; });
  }
  for (std::size_t i = 0; i < layout.output_names.size(); ++i) {
    add(layout.output_names[i], [i](const auto& r) { return r.outputs[i]; });
  }
  for (std::size_t i = 0; i < layout.event_names.size(); ++i) {
    add(layout.event_names[i], [i](const auto& r) { return r.event_times[i]; });
  }
  add("steps", [](const auto& r) { return r.steps; });
  add("rhs_evals", [](const auto& r) { return r.rhs_evals; });
  add("wall_time_s", [](const auto& r) { return r.wall_time_s; });
  return py::make_tuple(names, columns);
}

}  // namespace

void register_mc(py::module_& m) {
  m.def("_mc", &mc, py::arg("case"), py::arg("runs"), py::arg("seed"), py::arg("threads"),
        py::arg("dispersions") = std::nullopt, py::arg("out") = std::nullopt,
        "_mc(case, runs, seed, threads, dispersions=None, out=None) -> (names, columns)\n\n"
        "The batch behind gnomon.mc: the summary as parallel lists, in the field order of\n"
        "`gnomon mc`'s /summary table; with out, also the HDF5 file and the CSV beside it.");
}

}  // namespace gnomon::python
