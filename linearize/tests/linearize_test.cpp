// The F-16 of case 11 linearised about its trim: A, B (and C, D for output columns) against
// central finite differences of the nonlinear model, the kinematic entries against their closed
// forms, a perturbation flown nonlinearly against the linear model (second order), bad names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/wgs84.hpp"
#include "linearize/linear_model.hpp"
#include "linearize/response.hpp"
#include "scenario/scenario_builder.hpp"
#include "simulator/output_columns.hpp"

namespace gnomon::linearize {
namespace {

struct Case11 {
  simulator::Scenario scenario = runner::load_case("atmos_11");
  OperatingPoint point = operating_point(scenario, 0.0);
  FlightModel model{scenario.environment, scenario.vehicle, point.t_s, point.parameters,
                    scenario.dml_perturbations};
};

const Case11& case11() {
  static const Case11 c;
  return c;
}

// Central-difference steps, one per state and input. Truncation is h^2 f''' / (6 f') relative
// and rounding about eps |f| / h. Latitude and longitude: 5e-4 rad (3 km): the loads vary with
// them on the scale of the Earth's radius (truncation ~1e-7), while the position, some 6e6 m,
// rounds to 1e-9 m in every evaluation, which a smaller step would divide by less. Attitude
// 1e-5 rad, altitude 0.03 m, velocity 2e-3 m/s of 170 m/s, rates 1e-7 rad/s, surfaces 1e-5 deg,
// throttle 1e-6.
std::vector<double> fd_steps(const std::vector<double>& x, std::size_t inputs) {
  std::vector<double> h = {5e-4, 5e-4, 0.03, 2e-3, 2e-3, 2e-3, 1e-5, 1e-5, 1e-5, 1e-7, 1e-7, 1e-7};
  for (std::size_t i = h.size(); i < x.size(); ++i) h.push_back(1e-3);
  for (std::size_t i = 0; i < inputs; ++i) h.push_back(i == 3 ? 1e-6 : 1e-5);
  return h;
}

Eigen::MatrixXd finite_differences(const FlightModel& m, const std::vector<double>& x0,
                                   const std::vector<double>& u0) {
  const std::size_t nx = x0.size(), nu = u0.size(), nc = m.num_columns();
  const std::vector<double> h = fd_steps(x0, nu);
  Eigen::MatrixXd fd(static_cast<Eigen::Index>(nx + nc), static_cast<Eigen::Index>(nx + nu));
  for (std::size_t j = 0; j < nx + nu; ++j) {
    std::vector<double> rows[2];
    for (int side = 0; side < 2; ++side) {
      std::vector<double> x = x0, u = u0;
      const double step = side == 0 ? h[j] : -h[j];
      (j < nx ? x[j] : u[j - nx]) += step;
      std::vector<double> xdot(nx), cols(nc);
      m.evaluate(x, u, xdot, cols);
      rows[side] = xdot;
      rows[side].insert(rows[side].end(), cols.begin(), cols.end());
    }
    for (std::size_t i = 0; i < nx + nc; ++i) {
      fd(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          (rows[0][i] - rows[1][i]) / (2.0 * h[j]);
    }
  }
  return fd;
}

// |exact - fd| <= 1e-6 |exact| + 1e-9 * (the row's largest |entry|), entry by entry.
void expect_agree(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& fd, Eigen::Index first_row,
                  Eigen::Index rows, const Eigen::VectorXd& extra_floor = {}) {
  for (Eigen::Index i = first_row; i < first_row + rows; ++i) {
    const double scale = exact.row(i).cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < exact.cols(); ++j) {
      const double floor = 1e-9 * scale + (extra_floor.size() ? extra_floor[j] : 0.0);
      EXPECT_LE(std::abs(exact(i, j) - fd(i, j)), 1e-6 * std::abs(exact(i, j)) + floor)
          << "row " << i << " column " << j << ": exact " << exact(i, j) << " fd " << fd(i, j);
    }
  }
}

// The output columns include rows whose derivatives by the position and the attitude cancel to
// zero (the air data by the attitude, the altitude by the latitude), and there both sides keep
// the rounding of the Earth-centred frame the state is integrated in, per column j of row i:
// - AD: d(position)/d(latitude or longitude) is some R = 6.4e6 m/rad in Earth-centred axes, held
//   in doubles to eps R, so 4 eps R |d row / d altitude| remains;
// - the differences: the body velocity passes through ECI axes, where the Earth's rotation adds
//   omega R (465 m/s), so every evaluation rounds it by about eps (|v| + omega R), which the
//   central difference divides by 2 h_j, times the row's derivative by the body velocity.
Eigen::VectorXd earth_frame_rounding(const Eigen::MatrixXd& exact, Eigen::Index i,
                                     const std::vector<double>& x0,
                                     const std::vector<double>& steps) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double speed = std::hypot(x0[kU], x0[kV], x0[kW]);
  const double v_rounding = 4.0 * kEps * (speed + wgs84::omega_earth * wgs84::a);
  const double by_velocity =
      std::max({std::abs(exact(i, kU)), std::abs(exact(i, kV)), std::abs(exact(i, kW))});
  Eigen::VectorXd floor(exact.cols());
  for (Eigen::Index j = 0; j < exact.cols(); ++j) {
    floor[j] = v_rounding * by_velocity / (2.0 * steps[static_cast<std::size_t>(j)]);
    if (j == kLatitude || j == kLongitude) {
      floor[j] += 4.0 * kEps * wgs84::a * std::abs(exact(i, kAltitude));
    }
  }
  return floor;
}

TEST(Linearize, StateAndInputJacobianMatchesCentralDifferences) {
  const Case11& c = case11();
  const std::vector<double> x0 = flight_states_at(c.model, c.point);
  const std::vector<double> u0(c.model.num_inputs(), 0.0);
  const Eigen::MatrixXd exact = c.model.jacobian(x0, u0);
  const Eigen::MatrixXd fd = finite_differences(c.model, x0, u0);
  expect_agree(exact, fd, 0, static_cast<Eigen::Index>(x0.size()));
}

TEST(Linearize, OutputColumnJacobianMatchesCentralDifferences) {
  const Case11& c = case11();
  const std::vector<double> x0 = flight_states_at(c.model, c.point);
  const std::vector<double> u0(c.model.num_inputs(), 0.0);
  const Eigen::MatrixXd exact = c.model.jacobian(x0, u0);
  const Eigen::MatrixXd fd = finite_differences(c.model, x0, u0);
  const auto nx = static_cast<Eigen::Index>(x0.size());
  const std::vector<double> steps = fd_steps(x0, u0.size());
  // Every column but time (row nx), whose derivative is zero by construction.
  for (Eigen::Index i = nx + 1; i < nx + static_cast<Eigen::Index>(c.model.num_columns()); ++i) {
    expect_agree(exact, fd, i, 1, earth_frame_rounding(exact, i, x0, steps));
  }
}

// The vehicle's own columns (surface deflections, throttle) are outputs too. In case 11 the
// laws are off and they are constants; in case 13.1 at its trim the SAS and autopilot move them
// with the state, and their rows are checked against central differences as NASA's.
TEST(Linearize, TheVehicleColumnsJacobianMatchesCentralDifferences) {
  const simulator::Scenario sc = runner::load_case("atmos_13p1");
  const OperatingPoint point = operating_point(sc, 0.0);
  const FlightModel model{sc.environment, sc.vehicle, point.t_s, point.parameters,
                          sc.dml_perturbations};
  const std::vector<double> x0 = flight_states_at(model, point);
  const std::vector<double> u0(model.num_inputs(), 0.0);
  const Eigen::MatrixXd exact = model.jacobian(x0, u0);
  const Eigen::MatrixXd fd = finite_differences(model, x0, u0);
  const auto nasa = static_cast<Eigen::Index>(runner::nasa_columns().size());
  const auto extras = static_cast<Eigen::Index>(model.num_columns()) - nasa;
  ASSERT_EQ(extras, 4);
  const Eigen::Index first = static_cast<Eigen::Index>(x0.size()) + nasa;
  // The elevator follows the altitude (the autopilot's error) and the pitch rate (the SAS).
  EXPECT_GT(std::abs(exact(first, kAltitude)), 1.0);
  EXPECT_GT(std::abs(exact(first, kQ)), 1.0);
  expect_agree(exact, fd, first, extras);

  Selection sel;
  sel.outputs = {"elevatorDeflection_deg", "throttle_pct"};
  const LinearModel lm = linearize(model, point, sel);
  ASSERT_EQ(lm.C.rows(), 2);
  EXPECT_EQ(lm.outputs[0].unit, "deg");
  EXPECT_EQ(lm.C(0, kQ), exact(first, kQ));
  std::vector<double> xdot(x0.size()), cols(model.num_columns());
  model.evaluate(x0, u0, xdot, cols);
  EXPECT_EQ(lm.z0[1], cols[static_cast<std::size_t>(nasa + 3)]);
}

// h' = -v_D = u sin(theta) - v sin(phi) cos(theta) - w cos(phi) cos(theta); theta' = q cos(phi)
// - r sin(phi) + (NED's rate); phi' = p + ...: closed forms of the kinematic rows at the trim.
TEST(Linearize, KinematicRowsHaveTheirClosedForms) {
  const Case11& c = case11();
  const LinearModel lm = linearize(c.model, c.point, {});
  const double th = lm.x0[kTheta], ph = lm.x0[kPhi];
  EXPECT_NEAR(lm.A(kAltitude, kU), std::sin(th), 1e-14);
  EXPECT_NEAR(lm.A(kAltitude, kW), -std::cos(ph) * std::cos(th), 1e-14);
  EXPECT_NEAR(lm.A(kTheta, kQ), std::cos(ph), 1e-14);
  EXPECT_NEAR(lm.A(kPhi, kP), 1.0, 1e-14);
  EXPECT_NEAR(lm.A(kPsi, kR), std::cos(ph) / std::cos(th), 1e-14);
  // Surfaces do not move the position or the attitude directly.
  EXPECT_EQ(lm.B.topRows(3).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(lm.B.middleRows(kPhi, 3).cwiseAbs().maxCoeff(), 0.0);
  ASSERT_EQ(lm.inputs.size(), 4u);
  EXPECT_EQ(lm.inputs[0].name, "elevator");
  // Nose-down pitching moment from trailing edge down elevator, more thrust speeds up.
  EXPECT_LT(lm.B(kQ, 0), 0.0);
  EXPECT_GT(lm.B(kU, 3), 0.0);
}

TEST(Linearize, SelectionKeepsRowsAndColumnsInOrder) {
  const Case11& c = case11();
  const LinearModel all = linearize(c.model, c.point, {});
  Selection sel;
  sel.states = {"theta", "q", "u", "w"};
  sel.inputs = {"elevator"};
  sel.outputs = {"altitudeRateWrtMsl_ft_min", "q"};
  const LinearModel lm = linearize(c.model, c.point, sel);
  ASSERT_EQ(lm.A.rows(), 4);
  EXPECT_EQ(lm.A(0, 1), all.A(kTheta, kQ));
  EXPECT_EQ(lm.B(1, 0), all.B(kQ, 0));
  // The climb-rate column is -v_D, so its row is the altitude row of A in ft/min, reached
  // through the output columns rather than the flight-state rates.
  const double ft_min = 0.3048 / 60.0;
  for (int j = 0; j < 4; ++j) {
    const std::size_t k[] = {kTheta, kQ, kU, kW};
    EXPECT_NEAR(lm.C(0, j), all.A(kAltitude, static_cast<Eigen::Index>(k[j])) / ft_min,
                1e-12 * std::abs(lm.C(0, j)) + 1e-12);
  }
  EXPECT_EQ(lm.outputs[0].unit, "ft_min");
  EXPECT_EQ(lm.z0[1], all.x0[kQ]);
  EXPECT_EQ(lm.C(1, 1), 1.0);
  EXPECT_EQ(lm.D(1, 0), 0.0);
}

TEST(Linearize, UnknownNamesAreErrorsNamingTheOption) {
  const Case11& c = case11();
  for (const char* option : {"--states", "--inputs", "--outputs"}) {
    Selection sel;
    (option[2] == 's' ? sel.states : option[2] == 'i' ? sel.inputs : sel.outputs) = {"nope"};
    try {
      linearize(c.model, c.point, sel);
      ADD_FAILURE() << option << " nope was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string(option) + ": unknown", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(operating_point(c.scenario, 181.0), std::invalid_argument);
  EXPECT_THROW(operating_point(c.scenario, std::nan("")), std::invalid_argument);
  EXPECT_THROW(operating_point(c.scenario, -1.0), std::invalid_argument);
}

// The nonlinear response minus the linear one is second order in the perturbation: halving the
// perturbation divides the largest error (over 4 s, over u, w, q, theta and altitude, each scaled
// by its largest linear deviation at the full size) by 4. The perturbation is longitudinal: case
// 11's trim fixes u', w' and q' only, and over the rotating Earth its side velocity grows at v' =
// 0.0148 m/s^2, so the reference drifts laterally and a lateral perturbation meets A along that
// drift, an error of order (perturbation) x (drift) that does not halve twice as fast
// (docs/linearize.md).
TEST(Linearize, PerturbationAgreesToSecondOrder) {
  const Case11& c = case11();
  const LinearModel lm = linearize(c.model, c.point, {});
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(lm.x0.size());
  dx[kU] = 0.5;    // m/s
  dx[kW] = 0.25;   // m/s
  dx[kQ] = 0.005;  // rad/s
  // Each state's error over its largest linear deviation at the full size, so the sizes do not
  // change with the perturbation and the ratio shows the order.
  const Response full = response(c.scenario, c.point, lm, dx, 4.0);
  const Eigen::VectorXd size = full.linear.cwiseAbs().colwise().maxCoeff().transpose();
  const auto error = [&](double scale) {
    const Response r = scale == 1.0 ? full : response(c.scenario, c.point, lm, scale * dx, 4.0);
    double worst = 0.0;
    for (const std::size_t k : {kU, kW, kQ, kTheta, kAltitude}) {
      const auto i = static_cast<Eigen::Index>(k);
      const double e = (r.nonlinear.col(i) - r.linear.col(i)).cwiseAbs().maxCoeff() / size[i];
      worst = std::max(worst, e);
    }
    return worst;
  };
  const double e1 = error(1.0), e2 = error(0.5), e3 = error(0.25);
  EXPECT_LT(e1, 0.05);  // and small: the linear model follows the nonlinear one
  EXPECT_NEAR(e1 / e2, 4.0, 0.2) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 4.0, 0.2) << e2 << " " << e3;
}

// F itself is the flight-state form of the simulator's dynamics: integrated by classical RK4
// (h = 0.005 s) in flight states, a side-velocity perturbation of the trim gives, after 4 s, the
// deviation the simulator gives in its own state (both differences of two runs).
TEST(Linearize, FlightModelIntegratedIsTheSimulation) {
  const Case11& c = case11();
  const LinearModel lm = linearize(c.model, c.point, {});
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(lm.x0.size());
  dx[kV] = 0.25;
  // The case's atol = 1e-10 bounds the quaternion's error per step; tighter here, so the
  // simulator's deviation is good to more digits than compared.
  simulator::Scenario tight = c.scenario;
  tight.solver.rtol = 1e-13;
  tight.solver.atol = 1e-14;
  const Response sim = response(tight, c.point, lm, dx, 4.0);
  const std::vector<double> u(c.model.num_inputs(), 0.0);
  const auto rk4 = [&](std::vector<double> x) {
    const double h = 0.005;
    const std::size_t n = x.size();
    const auto f = [&](const std::vector<double>& xx) {
      std::vector<double> d(n);
      c.model.evaluate(xx, u, d, {});
      return d;
    };
    const auto along = [&](const std::vector<double>& k, double a) {
      std::vector<double> xx(n);
      for (std::size_t i = 0; i < n; ++i) xx[i] = x[i] + a * k[i];
      return xx;
    };
    for (int step = 0; step < 800; ++step) {
      const auto k1 = f(x), k2 = f(along(k1, h / 2)), k3 = f(along(k2, h / 2)),
                 k4 = f(along(k3, h));
      for (std::size_t i = 0; i < n; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    return x;
  };
  std::vector<double> x0(lm.x0.data(), lm.x0.data() + lm.x0.size()), x1 = x0;
  x1[kV] += 0.25;
  const std::vector<double> a = rk4(x1), b = rk4(x0);
  const Eigen::Index last = sim.nonlinear.rows() - 1;
  ASSERT_EQ(sim.times_s.back(), 4.0);
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const double d_sim = sim.nonlinear(last, static_cast<Eigen::Index>(i));
    EXPECT_NEAR(a[i] - b[i], d_sim, 1e-4 * std::abs(d_sim) + 1e-12) << "state " << i;
  }
  // The trim fixes u', w', q' only: over the rotating Earth the side velocity is not steady.
  EXPECT_NEAR(lm.xdot0[kU], 0.0, 1e-9);
  EXPECT_GT(std::abs(lm.xdot0[kV]), 1e-3);
}

}  // namespace
}  // namespace gnomon::linearize
