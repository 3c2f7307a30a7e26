#include "linearize/linear_model.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "simulator/output_columns.hpp"
#include "simulator/run.hpp"

namespace gnomon::linearize {
namespace {

std::optional<std::size_t> find_name(const std::vector<NamedQuantity>& list,
                                     const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].name == name) return i;
  }
  return std::nullopt;
}

std::string names_of(const std::vector<NamedQuantity>& list) {
  std::string s;
  for (const auto& q : list) s += (s.empty() ? "" : ",") + q.name;
  return s;
}

// Indices of `wanted` in `all` (all of them when `wanted` is empty).
std::vector<std::size_t> pick(const std::vector<NamedQuantity>& all,
                              const std::vector<std::string>& wanted, const char* option,
                              const char* what) {
  std::vector<std::size_t> idx;
  if (wanted.empty()) {
    for (std::size_t i = 0; i < all.size(); ++i) idx.push_back(i);
    return idx;
  }
  for (const auto& w : wanted) {
    const auto k = find_name(all, w);
    if (!k) {
      throw std::invalid_argument(std::string(option) + ": unknown " + what + " \"" + w +
                                  "\" (known: " + (all.empty() ? "none" : names_of(all)) + ")");
    }
    idx.push_back(*k);
  }
  return idx;
}

// One output: a row of [A B] (a state) or of the column Jacobian, times a unit factor.
struct OutputRow {
  NamedQuantity quantity;
  Eigen::Index jacobian_row = 0;
  double factor = 1.0;  // output units per SI unit
};

std::string column_unit(const std::string& name) {
  // Units are the name's own suffix: altitudeMsl_ft -> ft, bodyAngularRateWrtEi_deg_s_Roll ->
  // deg_s.
  const auto first = name.find('_');
  if (first == std::string::npos) return "1";
  std::string rest = name.substr(first + 1);
  for (const char* axis : {"_X", "_Y", "_Z", "_Roll", "_Pitch", "_Yaw", "_L", "_M", "_N"}) {
    const std::string a(axis);
    if (rest.size() > a.size() && rest.compare(rest.size() - a.size(), a.size(), a) == 0) {
      rest.resize(rest.size() - a.size());
      break;
    }
  }
  return rest;
}

// A NASA column (either unit system) or one of the vehicle's own, in the unit its name carries.
std::optional<OutputRow> column_output(const std::string& name, Eigen::Index nx,
                                       const std::vector<std::string>& extras) {
  const auto& cols = runner::nasa_columns();
  for (std::size_t i = 1; i < cols.size(); ++i) {  // not "time"
    const bool nasa = cols[i].nasa_name == name;
    if (nasa || cols[i].si_name == name) {
      return OutputRow{{name, column_unit(name)},
                       nx + static_cast<Eigen::Index>(i),
                       nasa ? 1.0 / cols[i].si_per_nasa : 1.0};
    }
  }
  for (std::size_t i = 0; i < extras.size(); ++i) {
    if (extras[i] == name) {
      return OutputRow{{name, column_unit(name)}, nx + static_cast<Eigen::Index>(cols.size() + i)};
    }
  }
  return std::nullopt;
}

std::vector<OutputRow> pick_outputs(const std::vector<NamedQuantity>& states,
                                    const std::vector<std::size_t>& kept_states,
                                    const std::vector<std::string>& wanted,
                                    const std::vector<std::string>& extras) {
  std::vector<OutputRow> rows;
  const auto nx = static_cast<Eigen::Index>(states.size());
  if (wanted.empty()) {
    for (std::size_t k : kept_states) rows.push_back({states[k], static_cast<Eigen::Index>(k)});
    return rows;
  }
  for (const auto& w : wanted) {
    if (const auto k = find_name(states, w)) {
      rows.push_back({states[*k], static_cast<Eigen::Index>(*k)});
    } else if (const auto c = column_output(w, nx, extras)) {
      rows.push_back(*c);
    } else {
      throw std::invalid_argument("--outputs: unknown output \"" + w +
                                  "\" (a state name or an output column of gnomon run, "
                                  "e.g. altitudeMsl_ft)");
    }
  }
  return rows;
}

}  // namespace

OperatingPoint operating_point(const simulator::Scenario& sc, double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0 || t_s > sc.end_time_s) {
    throw std::invalid_argument("--at: " + std::to_string(t_s) + " s is outside the run [0, " +
                                std::to_string(sc.end_time_s) + "] s of " + sc.path);
  }
  simulator::StateAt at;
  try {
    at = simulator::state_at(sc, t_s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--at: ") + e.what());
  }
  OperatingPoint p;
  p.t_s = t_s;
  p.at_trim = t_s == 0.0 && sc.trim.has_value();
  p.y.assign(at.y.begin(),
             at.y.begin() + static_cast<std::ptrdiff_t>(eom::kRigidBodyStates +
                                                        sc.vehicle->num_vehicle_states()));
  p.parameters = at.parameters;
  return p;
}

std::vector<double> flight_states_at(const FlightModel& model, const OperatingPoint& point) {
  return to_flight_states<double>(model.environment(), model.t_s(), point.y);
}

LinearModel linearize(const FlightModel& model, const OperatingPoint& point, const Selection& sel) {
  const std::vector<NamedQuantity> states = model.state_names();
  std::vector<NamedQuantity> inputs;
  for (const auto& in : model.vehicle().linear_inputs()) inputs.push_back({in.name, in.unit});
  const std::vector<std::size_t> xs = pick(states, sel.states, "--states", "state");
  const std::vector<std::size_t> us = pick(inputs, sel.inputs, "--inputs", "input");
  const std::vector<OutputRow> zs =
      pick_outputs(states, xs, sel.outputs, model.vehicle().extra_column_names());

  const std::vector<double> x0 = flight_states_at(model, point);
  const std::vector<double> u0(inputs.size(), 0.0);
  const Eigen::MatrixXd jac = model.jacobian(x0, u0);
  std::vector<double> xdot(x0.size()), cols(model.num_columns());
  model.evaluate(x0, u0, xdot, cols);

  const auto nx = static_cast<Eigen::Index>(states.size());
  const auto m = static_cast<Eigen::Index>(xs.size());
  const auto p = static_cast<Eigen::Index>(us.size());
  const auto q = static_cast<Eigen::Index>(zs.size());
  LinearModel lm;
  lm.t_s = point.t_s;
  lm.at_trim = point.at_trim;
  lm.A.resize(m, m);
  lm.B.resize(m, p);
  lm.C.resize(q, m);
  lm.D.resize(q, p);
  lm.x0.resize(m);
  lm.xdot0.resize(m);
  lm.u0 = Eigen::VectorXd::Zero(p);
  lm.z0.resize(q);
  const auto col_of_state = [&](Eigen::Index j) { return static_cast<Eigen::Index>(xs[j]); };
  const auto col_of_input = [&](Eigen::Index j) { return nx + static_cast<Eigen::Index>(us[j]); };
  for (Eigen::Index i = 0; i < m; ++i) {
    lm.states.push_back(states[xs[i]]);
    lm.x0[i] = x0[xs[i]];
    lm.xdot0[i] = xdot[xs[i]];
    for (Eigen::Index j = 0; j < m; ++j) lm.A(i, j) = jac(col_of_state(i), col_of_state(j));
    for (Eigen::Index j = 0; j < p; ++j) lm.B(i, j) = jac(col_of_state(i), col_of_input(j));
  }
  for (Eigen::Index j = 0; j < p; ++j) lm.inputs.push_back(inputs[us[j]]);
  for (Eigen::Index i = 0; i < q; ++i) {
    const OutputRow& z = zs[i];
    lm.outputs.push_back(z.quantity);
    const bool is_state = z.jacobian_row < nx;
    for (Eigen::Index j = 0; j < m; ++j) lm.C(i, j) = z.factor * jac(z.jacobian_row, xs[j]);
    for (Eigen::Index j = 0; j < p; ++j)
      lm.D(i, j) = z.factor * jac(z.jacobian_row, col_of_input(j));
    if (is_state) {
      // A state output is the state itself: C is a row of the identity, D zero.
      lm.C.row(i).setZero();
      lm.D.row(i).setZero();
      for (Eigen::Index j = 0; j < m; ++j) {
        if (static_cast<Eigen::Index>(xs[j]) == z.jacobian_row) lm.C(i, j) = 1.0;
      }
      lm.z0[i] = x0[static_cast<std::size_t>(z.jacobian_row)];
    } else {
      lm.z0[i] = z.factor * cols[static_cast<std::size_t>(z.jacobian_row - nx)];
    }
  }
  return lm;
}

}  // namespace gnomon::linearize
