#include "studies/bench_loop.hpp"
#include "simulator/output_columns.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "scenario/validate_case.hpp"
#include "studies/grid.hpp"
#include "validation/compare.hpp"

namespace gnomon::harness {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Combination {
  std::optional<solvers::Method> method;
  std::optional<double> rtol;
};

std::vector<Combination> combinations(const BenchSpec& spec) {
  std::vector<std::optional<solvers::Method>> methods(spec.methods.begin(), spec.methods.end());
  std::vector<std::optional<double>> rtols(spec.rtols.begin(), spec.rtols.end());
  if (methods.empty()) methods.emplace_back();
  if (rtols.empty()) rtols.emplace_back();
  std::vector<Combination> out;
  for (const auto& m : methods) {
    for (const auto& r : rtols) out.push_back({m, r});
  }
  return out;
}

std::string label(const std::string& case_id, const Combination& k) {
  std::string s = case_id + " " + (k.method ? solvers::method_name(*k.method) : "(case defaults)");
  if (k.rtol) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " rtol=%.0e", *k.rtol);
    s += buf;
  }
  return s;
}

simulator::Scenario configured_case(const std::string& id, const BenchSpec& spec,
                                    const Combination& k) {
  simulator::Scenario c = runner::load_case(id);
  if (k.method) c.solver.method = *k.method;
  if (k.rtol) {
    c.solver.rtol = *k.rtol;
    c.solver.atol = *k.rtol;
  }
  if (spec.linear_solver) c.solver.linear_solver = *spec.linear_solver;
  if (spec.jacobian) c.solver.jacobian = *spec.jacobian;
  return c;
}

// The stored rows in NASA's columns and units, as run_to_table makes them; done after the clock
// stops so the timing covers the integration and the output rows only.
validation::Table to_table(const simulator::Scenario& c, const std::vector<double>& flat) {
  validation::Table t;
  t.source = "gnomon " + c.id;
  t.names = runner::column_names(runner::UnitSystem::nasa, c.vehicle->extra_column_names());
  const std::size_t w = t.names.size();
  t.columns.resize(w);
  for (std::size_t i = 0; i < w; ++i) {
    const double f = runner::to_output_units(i, runner::UnitSystem::nasa);
    for (std::size_t r = i; r < flat.size(); r += w) t.columns[i].push_back(flat[r] * f);
  }
  return t;
}

void score(BenchRecord& rec, const simulator::Scenario& c, const std::vector<double>& rows) {
  const validation::Table ours = to_table(c, rows);
  rec.altitude_on_grid_ft = sample(ours, "altitudeMsl_ft", grid_times(end_time(ours)), true);
  try {
    const auto report =
        validation::compare(c.reference_id, ours, runner::participants(c.reference_id));
    rec.max_key_r = report.max_key_r();
    rec.inside = report.inside();
    for (const auto& col : report.columns) {
      if (col.column == "altitudeMsl_ft") rec.max_altitude_error_ft = col.max_error;
    }
  } catch (const std::exception& e) {
    rec.error = std::string("not scored: ") + e.what();
  }
}

void compare_with_tightest(std::vector<BenchRecord>& records, std::size_t first) {
  BenchRecord* tightest = nullptr;
  for (std::size_t i = first; i < records.size(); ++i) {
    if (records[i].ok && (!tightest || records[i].rtol < tightest->rtol)) tightest = &records[i];
  }
  if (!tightest) return;
  char label[64];
  std::snprintf(label, sizeof label, "%s rtol=%.0e", tightest->solver.c_str(), tightest->rtol);
  const auto& ref = tightest->altitude_on_grid_ft;
  for (std::size_t i = first; i < records.size(); ++i) {
    auto& r = records[i];
    if (!r.ok) continue;
    r.tightest_run = label;
    double worst = kNaN;
    for (std::size_t k = 0; k < std::min(ref.size(), r.altitude_on_grid_ft.size()); ++k) {
      const double d = std::abs(r.altitude_on_grid_ft[k] - ref[k]);
      if (!std::isnan(d)) worst = std::isnan(worst) ? d : std::max(worst, d);
    }
    r.max_altitude_diff_tightest_ft = worst;
  }
}

// The reference of the work-precision diagrams: 100 times tighter than the tightest tolerance
// asked for, but not below 1e-13. There round-off in the ECEF position (6.4e6 m) sets the
// floor: on case 13.1 every pair of runs at 1e-12..1e-14 with any method agrees to 1e-7..3e-7
// ft, except cvode-bdf at 1e-14, which is 6e-7 ft from all of them.
constexpr double kReferenceTighterBy = 1e-2;
constexpr double kReferenceFloorRtol = 1e-13;

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = kNaN;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const double d = std::abs(a[k] - b[k]);
    if (!std::isnan(d)) worst = std::isnan(worst) ? d : std::max(worst, d);
  }
  return worst;
}

void compare_with_reference(const std::string& id, const BenchSpec& spec,
                            std::vector<BenchRecord>& records, std::size_t first) {
  if (spec.rtols.empty()) return;
  const double rtol =
      std::max(*std::min_element(spec.rtols.begin(), spec.rtols.end()) * kReferenceTighterBy,
               kReferenceFloorRtol);
  char label[64];
  std::snprintf(label, sizeof label, "cvode-bdf rtol=%.0e", rtol);
  std::vector<double> ref;
  try {
    simulator::Scenario c = runner::load_case(id);
    c.solver.method = solvers::Method::cvode_bdf;
    c.solver.rtol = rtol;
    c.solver.atol = rtol;
    std::vector<double> rows;
    simulator::run(c, [&rows](std::span<const double> row) {
      rows.insert(rows.end(), row.begin(), row.end());
    });
    const validation::Table t = to_table(c, rows);
    ref = sample(t, "altitudeMsl_ft", grid_times(end_time(t)), true);
  } catch (const std::exception&) {
    return;  // no reference: the diagrams fall back to the tightest run
  }
  for (std::size_t i = first; i < records.size(); ++i) {
    if (!records[i].ok) continue;
    records[i].reference_run = label;
    records[i].max_altitude_error_reference_ft =
        max_abs_difference(records[i].altitude_on_grid_ft, ref);
  }
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::size_t bench_size(const BenchSpec& spec) {
  return spec.cases.size() * combinations(spec).size();
}

namespace {

// One combination of one case, spec.repeat times: the fastest and median wall times, the last
// run's statistics and score. A failure is recorded in the result, never thrown.
BenchRecord bench_one(const std::string& id, const BenchSpec& spec, const Combination& k) {
  BenchRecord rec;
  rec.case_id = id;
  rec.solver = k.method ? solvers::method_name(*k.method) : "";
  std::vector<double> rows;
  try {
    for (int rep = 0; rep < std::max(spec.repeat, 1); ++rep) {
      simulator::Scenario c = configured_case(id, spec, k);
      rec.solver = solvers::method_name(c.solver.method);
      rec.rtol = c.solver.rtol;
      rec.atol = c.solver.atol;
      rec.linear_solver = c.solver.linear_solver == solvers::LinearSolver::klu ? "klu" : "dense";
      rec.jacobian = c.solver.jacobian == solvers::JacobianKind::fd ? "fd" : "ad";
      rows.clear();
      rows.reserve(static_cast<std::size_t>(c.end_time_s / c.output_interval_s + 2) *
                   simulator::num_output_columns(*c.vehicle));
      const auto start = std::chrono::steady_clock::now();
      const simulator::RunSummary s = simulator::run(c, [&rows](std::span<const double> row) {
        rows.insert(rows.end(), row.begin(), row.end());
      });
      rec.wall_times_s.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      rec.stats = s.result.stats;
      rec.rows = s.rows;
      if (rep + 1 == std::max(spec.repeat, 1)) {
        rec.ok = true;
        score(rec, c, rows);
      }
    }
  } catch (const std::exception& e) {
    // A case file that does not load and a solver failure alike are results, not aborts.
    rec.ok = false;
    rec.error = e.what();
  }
  if (!rec.wall_times_s.empty()) {
    rec.wall_min_s = *std::min_element(rec.wall_times_s.begin(), rec.wall_times_s.end());
    rec.wall_median_s = median(rec.wall_times_s);
  }
  return rec;
}

}  // namespace

std::vector<BenchRecord> run_bench(const BenchSpec& spec, const BenchProgress& progress) {
  const auto combos = combinations(spec);
  const std::size_t total = bench_size(spec);
  std::vector<BenchRecord> records;
  std::size_t index = 0;
  for (const auto& id : spec.cases) {
    const std::size_t first = records.size();
    for (const auto& k : combos) {
      if (progress) progress(index, total, label(id, k));
      ++index;
      records.push_back(bench_one(id, spec, k));
    }
    compare_with_tightest(records, first);
    compare_with_reference(id, spec, records, first);
  }
  return records;
}

}  // namespace gnomon::harness
