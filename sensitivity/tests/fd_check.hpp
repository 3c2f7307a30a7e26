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

// Every run of a check integrates at this tolerance, so that the finite differences' own error
// (tolerance / step) stays far below the 1e-6 they check.
inline simulator::Scenario tight(simulator::Scenario sc, double rtol) {
  sc.solver.rtol = rtol;
  sc.solver.atol = rtol;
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
};

struct FdCheck {
  std::string case_id;
  std::vector<FdParam> params;
  std::vector<runner::Override> base;  // applied to the case first
  double rtol = 1e-12;                 // of every run
  double tolerance = 1e-6;             // relative, in each column's max norm
  // The first row is the initial condition itself, which no integration touches: its
  // differences may take a smaller step, limited by rounding alone (step x this ratio).
  double first_row_step_ratio = 1.0;
};

// Whole runs at p +- h and p +- 2h for one parameter, as the case reader builds them, and the
// first rows alone at p +- r h and p +- 2 r h (r = FdCheck::first_row_step_ratio).
struct FdRuns {
  std::vector<std::vector<double>> plus, minus, plus2, minus2, plus3, minus3;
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
                      const FdParam& p, double rtol, double first_row_step_ratio) {
  const auto finish = [&](simulator::Scenario sc) { return tight(std::move(sc), rtol); };
  const Problem one = make_problem(path, base, {p.name}, finish, 1.0);
  const double scale = std::max(std::abs(one.parameters[0].nominal), 1.0);
  const auto at = [&](double step) {
    return make_problem(path, base, {p.name}, finish, step / scale);
  };
  const Problem h = at(p.step), h2 = at(2.0 * p.step), h3 = at(3.0 * p.step);
  const double r = first_row_step_ratio;
  FdRuns runs;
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

// Central differences of whole runs with Richardson extrapolation over h and 2h,
// (4 D(h) - D(2h)) / 3, whose error is O(h^4): h can be large enough that the runs' own error
// (tolerance x the state's size) divided by h stays far below the check's 1e-6.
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
  const Problem problem = make_problem(path, check.base, names_p, finish);
  const std::vector<std::vector<double>> nominal = rows_of(problem.nominal);
  std::vector<std::vector<double>> rows, d_rows;
  const SensitivitySummary summary =
      run(problem, [&](std::span<const double> r, std::span<const double> d) {
        rows.emplace_back(r.begin(), r.end());
        d_rows.emplace_back(d.begin(), d.end());
      });
  // A row within the shift of an event's time between the runs at p +- 2h has the event in one
  // run and not in the other: no difference quotient exists there.
  const auto near_moving_event = [&](std::size_t j, double t_row) {
    for (const auto& entry : summary.run.result.log) {
      for (const auto& [name, dtau] : summary.event_time_derivatives) {
        if (name != entry.name) continue;
        const double shift = 2.5 * check.params[j].step * std::abs(dtau[j]);
        if (std::abs(t_row - entry.t) <= shift) return true;
      }
    }
    return false;
  };
  const std::size_t columns = rows.front().size();
  const auto names =
      runner::column_names(runner::UnitSystem::si, problem.nominal.vehicle->extra_column_names());
  std::vector<double> scale(columns, 1.0);
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t o = 0; o < columns; ++o) {
      if (vector_of(names[o]) != vector_of(names[c])) continue;
      for (const auto& r : rows) scale[c] = std::max(scale[c], std::abs(r[o]));
    }
  }
  for (std::size_t j = 0; j < check.params.size(); ++j) {
    const FdRuns fd =
        fd_runs(path, check.base, check.params[j], check.rtol, check.first_row_step_ratio);
    for (const auto* r :
         {&fd.plus, &fd.minus, &fd.plus2, &fd.minus2, &fd.plus3, &fd.minus3, &nominal}) {
      ASSERT_EQ(r->size(), rows.size()) << check.params[j].name;
    }
    const double h = check.params[j].step;
    const auto d_fd_at = [&](std::size_t k, std::size_t c) {
      if (k == 0) {
        const double h0 = check.first_row_step_ratio * h;
        const double d1 = (fd.first_plus[c] - fd.first_minus[c]) / (2.0 * h0);
        const double d2 = (fd.first_plus2[c] - fd.first_minus2[c]) / (4.0 * h0);
        return (4.0 * d1 - d2) / 3.0;
      }
      const double d1 = (fd.plus[k][c] - fd.minus[k][c]) / (2.0 * h);
      const double d2 = (fd.plus2[k][c] - fd.minus2[k][c]) / (4.0 * h);
      return (4.0 * d1 - d2) / 3.0;
    };
    // Third order, from p, p + h, p + 2h and p + 3h (or the mirror), for the rows at a kink.
    const auto d_plus3_at = [&](std::size_t k, std::size_t c) {
      return (-11.0 * nominal[k][c] + 18.0 * fd.plus[k][c] - 9.0 * fd.plus2[k][c] +
              2.0 * fd.plus3[k][c]) /
             (6.0 * h);
    };
    const auto d_minus3_at = [&](std::size_t k, std::size_t c) {
      return (11.0 * nominal[k][c] - 18.0 * fd.minus[k][c] + 9.0 * fd.minus2[k][c] -
              2.0 * fd.minus3[k][c]) /
             (6.0 * h);
    };
    // The first row's from its own smaller step.
    const auto d_plus_at = [&](std::size_t k, std::size_t c) {
      if (k == 0) {
        const double h0 = check.first_row_step_ratio * h;
        return (-3.0 * nominal[0][c] + 4.0 * fd.first_plus[c] - fd.first_plus2[c]) / (2.0 * h0);
      }
      return (-3.0 * nominal[k][c] + 4.0 * fd.plus[k][c] - fd.plus2[k][c]) / (2.0 * h);
    };
    const auto d_minus_at = [&](std::size_t k, std::size_t c) {
      if (k == 0) {
        const double h0 = check.first_row_step_ratio * h;
        return (3.0 * nominal[0][c] - 4.0 * fd.first_minus[c] + fd.first_minus2[c]) / (2.0 * h0);
      }
      return (3.0 * nominal[k][c] - 4.0 * fd.minus[k][c] + fd.minus2[k][c]) / (2.0 * h);
    };
    double worst_ratio = 0.0;
    std::size_t worst_column = 0;
    for (std::size_t c = 0; c < columns; ++c) {
      double fd_max = 0.0, err_max = 0.0;
      std::size_t worst = 0;
      for (std::size_t k = 0; k < rows.size(); ++k) {
        if (near_moving_event(j, rows[k][0])) continue;
        const double d_fd = d_fd_at(k, c);
        const double err = std::abs(d_rows[k][j * columns + c] - d_fd);
        fd_max = std::max(fd_max, std::abs(d_fd));
        if (err > err_max) {
          err_max = err;
          worst = k;
        }
      }
      const double allowed = std::max(check.tolerance * fd_max, 1e-9 * scale[c]);
      if (err_max > allowed) {
        // Rows at a kink (see above) are judged by the one-sided differences instead.
        err_max = 0.0;
        for (std::size_t k = 0; k < rows.size(); ++k) {
          if (near_moving_event(j, rows[k][0])) continue;
          const double sens = d_rows[k][j * columns + c];
          double err = std::abs(sens - d_fd_at(k, c));
          if (err > allowed) {
            const double dp = d_plus_at(k, c), dm = d_minus_at(k, c);
            const double dp3 = k == 0 ? dp : d_plus3_at(k, c);
            const double dm3 = k == 0 ? dm : d_minus3_at(k, c);
            const double one_sided = std::min({std::abs(sens - dp3), std::abs(sens - dm3),
                                               std::abs(sens - dp), std::abs(sens - dm)});
            if (std::abs(dp - dm) > allowed && one_sided <= allowed) {
              std::cout << check.case_id << ": d(" << names[c] << ")/d(" << check.params[j].name
                        << ") at t = " << rows[k][0] << ": a kink within 2h; sensitivity " << sens
                        << ", one-sided differences " << dp3 << " and " << dm3 << "\n";
              err = one_sided;
            }
          }
          if (err > err_max) {
            err_max = err;
            worst = k;
          }
        }
      }
      if (err_max / allowed > worst_ratio) {
        worst_ratio = err_max / allowed;
        worst_column = c;
      }
      EXPECT_LE(err_max, allowed) << check.case_id << ": d(" << names[c] << ")/d("
                                  << check.params[j].name << ") at row " << worst
                                  << " (t = " << rows[worst][0] << "): sensitivity "
                                  << d_rows[worst][j * columns + c] << ", finite differences "
                                  << d_fd_at(worst, c) << " (one-sided " << d_plus_at(worst, c)
                                  << " and " << d_minus_at(worst, c) << "), column max " << fd_max;
    }
    // How close the parameter came to failing, for step studies.
    std::cout << check.case_id << ": d(*)/d(" << check.params[j].name << "), step " << h
              << ": the largest error is " << worst_ratio << " of its allowance, in "
              << names[worst_column] << "\n";
  }
}

}  // namespace gnomon::sensitivity::testing
