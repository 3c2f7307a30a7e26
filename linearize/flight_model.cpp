#include "linearize/flight_model.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

#include "simulator/output_columns.hpp"

namespace gnomon::linearize {

const std::vector<NamedQuantity>& rigid_body_flight_states() {
  static const std::vector<NamedQuantity> names = {
      {"latitude", "rad"}, {"longitude", "rad"}, {"altitude", "m"}, {"u", "m/s"},
      {"v", "m/s"},        {"w", "m/s"},         {"phi", "rad"},    {"theta", "rad"},
      {"psi", "rad"},      {"p", "rad/s"},       {"q", "rad/s"},    {"r", "rad/s"}};
  return names;
}

namespace {

// "cross_track_m" -> "m": the vehicles name their states with a unit suffix.
std::string unit_suffix(const std::string& name) {
  const auto k = name.find_last_of('_');
  return k == std::string::npos ? "1" : name.substr(k + 1);
}

eom::Environment mean_wind(eom::Environment env) {
  env.turbulence.model = environment::TurbulenceModel::none;
  return env;
}

}  // namespace

FlightModel::FlightModel(const eom::Environment& env,
                         std::shared_ptr<const models::Vehicle> vehicle, double t_s,
                         std::vector<double> parameters,
                         std::vector<std::shared_ptr<const dml::Perturbation>> perturbations)
    : env_(mean_wind(env)),
      vehicle_(std::move(vehicle)),
      t_s_(t_s),
      run_(vehicle_->make_run_state(std::move(parameters), std::move(perturbations))) {}

std::size_t FlightModel::num_columns() const {
  return runner::nasa_columns().size() + vehicle_->extra_column_names().size();
}

std::vector<NamedQuantity> FlightModel::state_names() const {
  std::vector<NamedQuantity> n = rigid_body_flight_states();
  for (const auto& s : vehicle_->vehicle_state_names()) n.push_back({s, unit_suffix(s)});
  return n;
}

template <class T>
void FlightModel::evaluate_t(std::span<const T> x, std::span<const T> u, std::span<T> xdot,
                             std::span<T> columns) const {
  const std::vector<T> y = from_flight_states<T>(env_, t_s_, x);
  std::vector<T> ydot(y.size());
  eom::Snapshot<T> s;
  // flight_condition fills every other field and leaves this one as set.
  s.condition.input_increments = u;
  eom::derivatives<T>(env_, *vehicle_, run_, t_s_, y, ydot, s);
  const std::vector<T> rates = flight_state_rates<T>(env_, t_s_, y, ydot);
  std::copy(rates.begin(), rates.end(), xdot.begin());
  if (columns.empty()) return;
  const std::size_t nasa = runner::nasa_columns().size();
  runner::fill_nasa_columns(t_s_, s, columns.first(nasa));
  if constexpr (std::is_same_v<T, double>) {
    vehicle_->extra_columns(s.condition, columns.subspan(nasa));
  } else {
    vehicle_->extra_columns_of_pass(s.condition, columns.subspan(nasa));
  }
}

void FlightModel::evaluate(std::span<const double> x, std::span<const double> u,
                           std::span<double> xdot, std::span<double> columns) const {
  evaluate_t(x, u, xdot, columns);
}

void FlightModel::evaluate(std::span<const AD> x, std::span<const AD> u, std::span<AD> xdot,
                           std::span<AD> columns) const {
  evaluate_t(x, u, xdot, columns);
}

Eigen::MatrixXd FlightModel::jacobian(std::span<const double> x, std::span<const double> u) const {
  const auto nx = static_cast<Eigen::Index>(x.size());
  const auto nz = nx + static_cast<Eigen::Index>(u.size());
  const auto nrows = nx + static_cast<Eigen::Index>(num_columns());
  Eigen::MatrixXd jac(nrows, nz);
  std::vector<AD> xa(x.size()), ua(u.size()), xdot(x.size()), cols(num_columns());
  for (Eigen::Index first = 0; first < nz; first += kMaxDerivatives) {
    const Eigen::Index width = std::min<Eigen::Index>(kMaxDerivatives, nz - first);
    const auto seed = [&](Eigen::Index i, double v) {
      return i >= first && i < first + width
                 ? AD(v, static_cast<int>(width), static_cast<int>(i - first))
                 : ad_constant(v, width);
    };
    for (Eigen::Index i = 0; i < nz; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (i < nx) {
        xa[k] = seed(i, x[k]);
      } else {
        ua[k - x.size()] = seed(i, u[k - x.size()]);
      }
    }
    evaluate_t<AD>(xa, ua, xdot, cols);
    for (Eigen::Index r = 0; r < nrows; ++r) {
      const AD& v =
          r < nx ? xdot[static_cast<std::size_t>(r)] : cols[static_cast<std::size_t>(r - nx)];
      if (v.derivatives().size() == 0) {
        jac.block(r, first, 1, width).setZero();
      } else {
        jac.block(r, first, 1, width) = v.derivatives().transpose();
      }
    }
  }
  return jac;
}

}  // namespace gnomon::linearize
