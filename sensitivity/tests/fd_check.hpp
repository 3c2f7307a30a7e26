#pragma once
// Sensitivities against central finite differences of whole runs: the test of every column.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "sensitivity/run.hpp"
#include "simulator/run.hpp"

namespace gnomon::sensitivity::testing {

// The sensitivity run of a check integrates at this tolerance, and so do adaptive difference
// runs, so that the finite differences' own error (tolerance / step) stays far below the 1e-6
// they check.
inline simulator::Scenario tight(simulator::Scenario sc, double rtol) {
  sc.solver.rtol = rtol;
  sc.solver.atol = rtol;
  return sc;
}

// The difference runs of a check on a fixed grid: an adaptive integrator's step sequence
// depends on p (on where the events lie, on the kinks it steps over), and that noise divided by
// the difference step can exceed 1e-6 of a column; a fixed step of an 8th-order explicit
// Runge-Kutta method is the same for every p, so the runs' discretisation error is a smooth
// function of p and differences to nothing. Events are still located: time events stop the
// steps, state events are found by root finding, and the grid restarts at each. The steps are
// erk-compensated's, whose compensated sums keep the rounding of y + dy (half an ulp of the
// state per step) from adding up over the run, as it does with ERKStep.
inline constexpr const char* kReferenceTable = "ARKODE_FEHLBERG_13_7_8";
inline simulator::Scenario fixed_step(simulator::Scenario sc, double step_s) {
  sc.solver.method = solvers::Method::erk_compensated;
  sc.solver.fixed_step_s = step_s;
  sc.solver.max_step_s = 0.0;
  sc.solver.arkode.table = kReferenceTable;
  return sc;
}

inline std::vector<std::vector<double>> rows_of(const simulator::Scenario& sc) {
  std::vector<std::vector<double>> rows;
  simulator::run(sc, [&](std::span<const double> r) { rows.emplace_back(r.begin(), r.end()); });
  return rows;
}

struct FdParam {
  std::string name;
  double step;  // of the whole-run differences, in the parameter's unit
  // The central differences' order: 4 (Richardson over h and 2h) or 6 (over h, 2h and 3h).
  int order = 4;
};

struct FdCheck {
  std::string case_id;
  std::vector<FdParam> params;
  std::vector<runner::Override> base;  // applied to the case first
  double rtol = 1e-12;                 // of the sensitivity run (and of adaptive difference runs)
  double tolerance = 1e-6;             // relative, in each column's max norm
  // The first row is the initial condition itself, which no integration touches: its
  // differences may take a smaller step, limited by rounding alone (step x this ratio).
  double first_row_step_ratio = 1.0;
  // > 0: the difference runs integrate with fixed_step at this step; 0: adaptively at rtol.
  double reference_step_s = 0.0;
};

// How the difference runs of a check are integrated.
inline ScenarioFinish reference_finish(double rtol, double reference_step_s) {
  return [=](simulator::Scenario sc) {
    sc = tight(std::move(sc), rtol);
    return reference_step_s > 0.0 ? fixed_step(std::move(sc), reference_step_s) : sc;
  };
}

// Whole runs at p, p +- h, p +- 2h and p +- 3h for one parameter, as the case reader builds
// them, and the first rows alone at p +- r h and p +- 2 r h (r = FdCheck::first_row_step_ratio).
struct FdRuns {
  std::vector<std::vector<double>> nominal, plus, minus, plus2, minus2, plus3, minus3;
  std::vector<double> first_plus, first_minus, first_plus2, first_minus2;
};

// The output row at t = 0: the initial state, no integration.
inline std::vector<double> first_row(const simulator::Scenario& sc) {
  const models::VehicleRunState run =
      sc.vehicle->make_run_state(sc.vehicle_parameters, sc.dml_perturbations);
  std::vector<double> row(simulator::num_output_columns(*sc.vehicle)), ydot;
  simulator::output_row(sc.environment, *sc.vehicle, run, 0.0, simulator::initial_state(sc), row,
                        ydot);
  return row;
}

// The components of one vector (..._X/_Y/_Z, moments _L/_M/_N, _Yaw/_Pitch/_Roll) share a scale:
// the vector's.
inline std::string vector_of(const std::string& column) {
  const auto k = column.find_last_of('_');
  if (k == std::string::npos) return column;
  const std::string suffix = column.substr(k + 1);
  for (const char* c : {"X", "Y", "Z", "L", "M", "N", "Yaw", "Pitch", "Roll"}) {
    if (suffix == c) return column.substr(0, k);
  }
  return column;
}

inline FdRuns fd_runs(const std::string& path, const std::vector<runner::Override>& base,
                      const FdParam& p, const ScenarioFinish& finish, double first_row_step_ratio) {
  const Problem one = make_problem(path, base, {p.name}, finish);
  // The relative steps are of the parameter's scale (a DAVE-ML offset's is the value it
  // offsets).
  const double scale = one.parameters[0].scale;
  const auto at = [&](double step) {
    return make_problem(path, base, {p.name}, finish, step / scale, true);
  };
  const Problem h = at(p.step), h2 = at(2.0 * p.step), h3 = at(3.0 * p.step);
  const double r = first_row_step_ratio;
  FdRuns runs;
  runs.nominal = rows_of(one.nominal);
  runs.plus = rows_of(h.perturbed[0].plus);
  runs.minus = rows_of(h.perturbed[0].minus);
  runs.plus2 = rows_of(h2.perturbed[0].plus);
  runs.minus2 = rows_of(h2.perturbed[0].minus);
  runs.plus3 = rows_of(h3.perturbed[0].plus);
  runs.minus3 = rows_of(h3.perturbed[0].minus);
  if (r == 1.0) {
    runs.first_plus = runs.plus.front();
    runs.first_minus = runs.minus.front();
    runs.first_plus2 = runs.plus2.front();
    runs.first_minus2 = runs.minus2.front();
  } else {
    const Problem f = at(r * p.step), f2 = at(2.0 * r * p.step);
    runs.first_plus = first_row(f.perturbed[0].plus);
    runs.first_minus = first_row(f.perturbed[0].minus);
    runs.first_plus2 = first_row(f2.perturbed[0].plus);
    runs.first_minus2 = first_row(f2.perturbed[0].minus);
  }
  return runs;
}

inline FdRuns fd_runs(const std::string& path, const std::vector<runner::Override>& base,
                      const FdParam& p, double rtol, double first_row_step_ratio) {
  return fd_runs(path, base, p, reference_finish(rtol, 0.0), first_row_step_ratio);
}

// The difference quotients of one parameter's runs at row k and column c, in the parameter's
// unit. The first row (k = 0) takes its own step, r h.
struct Differences {
  const FdRuns& runs;
  double h;
  double first_row_step_ratio;
  int order;

  double step(std::size_t k) const { return k == 0 ? first_row_step_ratio * h : h; }
  double plus(std::size_t k, std::size_t c) const {
    return k == 0 ? runs.first_plus[c] : runs.plus[k][c];
  }
  double minus(std::size_t k, std::size_t c) const {
    return k == 0 ? runs.first_minus[c] : runs.minus[k][c];
  }
  double plus2(std::size_t k, std::size_t c) const {
    return k == 0 ? runs.first_plus2[c] : runs.plus2[k][c];
  }
  double minus2(std::size_t k, std::size_t c) const {
    return k == 0 ? runs.first_minus2[c] : runs.minus2[k][c];
  }
  // Central, Richardson-extrapolated over h and 2h, O(h^4), or over h, 2h and 3h, O(h^6) (the
  // first row, which has no runs at +-3h, over h and 2h of its smaller step).
  double central(std::size_t k, std::size_t c) const {
    const double d1 = (plus(k, c) - minus(k, c)) / (2.0 * step(k));
    const double d2 = (plus2(k, c) - minus2(k, c)) / (4.0 * step(k));
    if (order == 4 || k == 0) return (4.0 * d1 - d2) / 3.0;
    const double d3 = (runs.plus3[k][c] - runs.minus3[k][c]) / (6.0 * h);
    return 1.5 * d1 - 0.6 * d2 + 0.1 * d3;
  }
  // The widest run of the central stencil, in steps: an event between p - this h and p + this h
  // moves across the rows near it.
  double reach() const { return order == 4 ? 2.0 : 3.0; }
  // One-sided, second order, from p, p + h and p + 2h (or the mirror).
  double forward(std::size_t k, std::size_t c) const {
    return (-3.0 * runs.nominal[k][c] + 4.0 * plus(k, c) - plus2(k, c)) / (2.0 * step(k));
  }
  double backward(std::size_t k, std::size_t c) const {
    return (3.0 * runs.nominal[k][c] - 4.0 * minus(k, c) + minus2(k, c)) / (2.0 * step(k));
  }
  // One-sided, third order, from p ... p + 3h (or the mirror); the first row has no such runs
  // and falls back on the second-order ones.
  double forward3(std::size_t k, std::size_t c) const {
    if (k == 0) return forward(k, c);
    return (-11.0 * runs.nominal[k][c] + 18.0 * runs.plus[k][c] - 9.0 * runs.plus2[k][c] +
            2.0 * runs.plus3[k][c]) /
           (6.0 * h);
  }
  double backward3(std::size_t k, std::size_t c) const {
    if (k == 0) return backward(k, c);
    return (11.0 * runs.nominal[k][c] - 18.0 * runs.minus[k][c] + 9.0 * runs.minus2[k][c] -
            2.0 * runs.minus3[k][c]) /
           (6.0 * h);
  }
};

// The run with sensitivities, and each column's name and scale.
struct SensitivityRuns {
  std::vector<std::vector<double>> rows, d_rows;
  SensitivitySummary summary;
  std::vector<std::string> names;
  std::vector<double> scale;  // max_rows |value| over the column's vector, at least 1 SI unit

  std::size_t columns() const { return names.size(); }
  double d(std::size_t k, std::size_t j, std::size_t c) const {
    return d_rows[k][j * columns() + c];
  }
};

inline std::vector<double> column_scales(const std::vector<std::vector<double>>& rows,
                                         const std::vector<std::string>& names) {
  std::vector<double> scale(names.size(), 1.0);
  for (std::size_t c = 0; c < names.size(); ++c) {
    for (std::size_t o = 0; o < names.size(); ++o) {
      if (vector_of(names[o]) != vector_of(names[c])) continue;
      for (const auto& r : rows) scale[c] = std::max(scale[c], std::abs(r[o]));
    }
  }
  return scale;
}

inline SensitivityRuns sensitivity_runs(const Problem& problem) {
  SensitivityRuns s;
  s.summary = run(problem, [&](std::span<const double> r, std::span<const double> d) {
    s.rows.emplace_back(r.begin(), r.end());
    s.d_rows.emplace_back(d.begin(), d.end());
  });
  s.names =
      runner::column_names(runner::UnitSystem::si, problem.nominal.vehicle->extra_column_names());
  s.scale = column_scales(s.rows, s.names);
  return s;
}

// A row within the shift of an event's time between the runs at p +- 2h (or +- 3h, the
// stencil's reach) has the event in one run and not in the other: no difference quotient exists
// there. Half a step's shift more is left as a margin.
inline bool near_moving_event(const SensitivityRuns& s, std::size_t j, double shift_per_dtau,
                              double t_row) {
  for (const auto& entry : s.summary.run.result.log) {
    for (const auto& [name, dtau] : s.summary.event_time_derivatives) {
      if (name == entry.name && std::abs(t_row - entry.t) <= shift_per_dtau * std::abs(dtau[j])) {
        return true;
      }
    }
  }
  return false;
}

// The kink rule (see expect_matches_finite_differences): the error of the sensitivity at a row
// whose central difference misses by more than `allowed`, judged by the one-sided differences
// if they show a kink within 2h, else the central difference's.
inline double kink_judged_error(const Differences& fd, double sens, std::size_t k, std::size_t c,
                                double allowed) {
  const double central = std::abs(sens - fd.central(k, c));
  if (central <= allowed) return central;
  const double dp = fd.forward(k, c), dm = fd.backward(k, c);
  const double one_sided =
      std::min({std::abs(sens - fd.forward3(k, c)), std::abs(sens - fd.backward3(k, c)),
                std::abs(sens - dp), std::abs(sens - dm)});
  if (std::abs(dp - dm) > allowed && one_sided <= allowed) return one_sided;
  return central;
}

struct ColumnError {
  double err = 0.0;                // max_rows |sensitivity - reference|
  double fd_max = 0.0;             // max_rows |central difference|
  double allowed = 0.0;            // tolerance x fd_max, at least 1e-9 x the column's scale
  std::size_t row = 0;             // where err is
  std::vector<std::size_t> kinks;  // rows judged by the one-sided differences
};

// One column of parameter j against the differences: the central ones on every row first; if
// they fail, the kink rule on each row.
inline ColumnError column_error(const SensitivityRuns& s, const Differences& fd, std::size_t j,
                                std::size_t c, double tolerance) {
  ColumnError e;
  std::vector<std::size_t> rows;
  const double shift = (fd.reach() + 0.5) * fd.h;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    if (!near_moving_event(s, j, shift, s.rows[k][0])) rows.push_back(k);
  }
  for (std::size_t k : rows) e.fd_max = std::max(e.fd_max, std::abs(fd.central(k, c)));
  e.allowed = std::max(tolerance * e.fd_max, 1e-9 * s.scale[c]);
  const auto judge = [&](bool kinks) {
    e.err = 0.0;
    for (std::size_t k : rows) {
      const double sens = s.d(k, j, c);
      const double central = std::abs(sens - fd.central(k, c));
      const double err = kinks ? kink_judged_error(fd, sens, k, c, e.allowed) : central;
      if (kinks && err < central) e.kinks.push_back(k);
      if (err > e.err) {
        e.err = err;
        e.row = k;
      }
    }
  };
  judge(false);
  if (e.err > e.allowed) judge(true);
  return e;
}

// Every column of parameter j; prints the rows judged as kinks and how close the parameter came
// to failing (for step studies).
inline void expect_parameter_matches(const FdCheck& check, const SensitivityRuns& s,
                                     const FdRuns& runs, std::size_t j) {
  const FdParam& p = check.params[j];
  for (const auto* r : {&runs.nominal, &runs.plus, &runs.minus, &runs.plus2, &runs.minus2,
                        &runs.plus3, &runs.minus3}) {
    ASSERT_EQ(r->size(), s.rows.size()) << p.name;
  }
  const Differences fd{runs, p.step, check.first_row_step_ratio, p.order};
  double worst_ratio = 0.0;
  std::size_t worst_column = 0;
  for (std::size_t c = 0; c < s.columns(); ++c) {
    const ColumnError e = column_error(s, fd, j, c, check.tolerance);
    for (std::size_t k : e.kinks) {
      std::cout << check.case_id << ": d(" << s.names[c] << ")/d(" << p.name
                << ") at t = " << s.rows[k][0] << ": a kink within 2h; sensitivity " << s.d(k, j, c)
                << ", one-sided differences " << fd.forward3(k, c) << " and " << fd.backward3(k, c)
                << "\n";
    }
    if (e.err / e.allowed > worst_ratio) {
      worst_ratio = e.err / e.allowed;
      worst_column = c;
    }
    const std::size_t k = e.row;
    EXPECT_LE(e.err, e.allowed) << check.case_id << ": d(" << s.names[c] << ")/d(" << p.name
                                << ") at row " << k << " (t = " << s.rows[k][0] << "): sensitivity "
                                << s.d(k, j, c) << ", finite differences " << fd.central(k, c)
                                << " (one-sided " << fd.forward(k, c) << " and "
                                << fd.backward(k, c) << "), column max " << e.fd_max;
  }
  std::cout << check.case_id << ": d(*)/d(" << p.name << "), step " << p.step
            << ": the largest error is " << worst_ratio << " of its allowance, in "
            << s.names[worst_column] << "\n";
}

// Central differences of whole runs with Richardson extrapolation over h and 2h,
// (4 D(h) - D(2h)) / 3, whose error is O(h^4): h can be large enough that the runs' own error
// divided by h stays far below the check's 1e-6.
// For each parameter j and output column c: max_rows |sens - fd| <= tolerance * max_rows |fd|,
// with a floor of 1e-9 x the column's scale (max_rows |value| over the column and the other
// components of its vector, at least 1 SI unit), which decides for the columns that are zero.
//
// A kink: where a column has no derivative (a layer boundary of the atmosphere, a breakpoint of
// a linearly interpolated table, a limiter) and the kink lies between the runs at p - 2h and
// p + 2h, the central difference straddles it and is no reference. The second-order one-sided
// differences from the nominal run,
//   D+ = (-3 x(p) + 4 x(p + h) - x(p + 2h)) / 2h,   D- = (3 x(p) - 4 x(p - h) + x(p - 2h)) / 2h,
// then differ by far more than their error (both have the same leading error, -h^2 x'''/3, so
// on a smooth row they agree to O(h^3)): one of them straddles the kink, the other does not and
// is the derivative at p (the nominal run lies on one side of the kink). A row whose central
// difference fails is accepted if and only if |D+ - D-| exceeds the allowed error (so a kink
// lies within 2h) and the sensitivity agrees, to the same allowed error, with one of the
// one-sided differences: D+, D-, or the third-order (-11 x(p) + 18 x(p + h) - 9 x(p + 2h) +
// 2 x(p + 3h)) / 6h or its mirror, whose stencil may reach a second kink the shorter one does
// not (the first row: the second-order ones of its small step). Such rows are printed.
inline void expect_matches_finite_differences(const FdCheck& check) {
  const std::string path = runner::resolve_case_path(check.case_id);
  const auto finish = [&](simulator::Scenario sc) { return tight(std::move(sc), check.rtol); };
  std::vector<std::string> names_p;
  for (const auto& p : check.params) names_p.push_back(p.name);
  const SensitivityRuns s = sensitivity_runs(make_problem(path, check.base, names_p, finish));
  const ScenarioFinish reference = reference_finish(check.rtol, check.reference_step_s);
  for (std::size_t j = 0; j < check.params.size(); ++j) {
    expect_parameter_matches(
        check, s, fd_runs(path, check.base, check.params[j], reference, check.first_row_step_ratio),
        j);
  }
}

}  // namespace gnomon::sensitivity::testing
