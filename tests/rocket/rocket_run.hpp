#pragma once
// Runs a case-17 case through the runner (the same path as `gnomon run`) and keeps its rows,
// event log and the NESC sim_06 rows keyed by the 0.1 s output index.
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"
#include "validation/reference.hpp"
#include "validation/table.hpp"

namespace gnomon::rocket_test {

inline std::size_t column(const std::string& nasa_name) {
  const auto& cols = runner::nasa_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (cols[i].nasa_name == nasa_name) return i;
  }
  throw std::out_of_range("no NASA column " + nasa_name);
}

struct CaseRun {
  std::map<long, std::vector<double>> rows;  // SI rows by round(t / 0.1 s)
  std::vector<events::EventLogEntry> log;
  double wall_time_s = 0.0;

  // SI values, looked up by the NASA column name.
  double at(long k, const std::string& nasa_name) const { return rows.at(k)[column(nasa_name)]; }
  double final(const std::string& nasa_name) const {
    return rows.rbegin()->second[column(nasa_name)];
  }
};

inline CaseRun run(const std::string& case_id, std::optional<solvers::Method> method = {},
                   std::optional<double> rtol = {}) {
  simulator::Scenario c = runner::load_case(case_id);
  if (method) c.solver.method = *method;
  if (rtol) c.solver.rtol = *rtol;
  CaseRun r;
  const auto summary = simulator::run(c, [&](std::span<const double> row) {
    r.rows[std::lround(row[0] / 0.1)] = std::vector<double>(row.begin(), row.end());
  });
  r.log = summary.result.log;
  r.wall_time_s = summary.wall_time_s;
  return r;
}

// sim_06 in NASA units, by round(t / 0.1 s); its times carry float noise.
struct Reference {
  validation::Table table;
  std::map<long, std::size_t> row_of;

  Reference() {
    const auto files = validation::participant_files("atmos_17");
    if (files.size() != 1) throw std::runtime_error("expected sim_06 alone for atmos_17");
    table = validation::read_csv(files.front());
    const auto& t = *table.find("time");
    for (std::size_t i = 0; i < t.size(); ++i) row_of[std::lround(t[i] / 0.1)] = i;
  }
  double at(long k, const std::string& name) const { return (*table.find(name))[row_of.at(k)]; }
};

}  // namespace gnomon::rocket_test
