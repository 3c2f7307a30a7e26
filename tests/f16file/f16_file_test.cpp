// The F-16 defined by vehicles/f16.vehicle (and its f16_gnc and f16_cross_track variants) is
// the compiled F-16 it replaced (models/vehicles/f16.cpp, removed in issue 16) in every F-16
// case: the same trim and the same linearisation at the trim (A, B, C, D), to 1e-9 relative.
//
// The compiled F-16 is gone, so what it flew to is a regression reference recorded from it
// before the removal: data/compiled_f16_reference.txt (its header names the tool and the
// commit). The bundled cases fly the vehicle files; this test loads them as bundled.
//
// The record also holds every final value and every r and r_w, which the file F-16 met to
// 1e-9 until the equations of motion began to measure the position from the initial point
// (models/eom/rigid_body.hpp). That changed every run's rounding, and an adaptive run carries
// a change of rounding into its step sequence: the final values moved by up to 1e-5 of
// themselves, and more in columns that are zero but for noise (the lateral moments of level
// flight), which no tolerance separates from a difference in the vehicle. The trim and the
// linear model involve no integration and stay bit-for-bit comparable; the trajectories are
// guarded from that change on by tests/baseline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "linearize/flight_model.hpp"
#include "linearize/linear_model.hpp"
#include "scenario/scenario_builder.hpp"
#include "scenario/validate_case.hpp"
#include "validation/compare.hpp"

namespace gnomon::runner {
namespace {

constexpr double kRelative = 1e-9;

struct RecordedR {
  bool key = false;
  double r = 0.0, r_w = 0.0;
};

// One case as the compiled F-16 flew it.
struct Recorded {
  std::map<std::string, double> trim;  // pitch_rad, long_stick, throttle
  std::vector<std::pair<std::string, double>> final_values;
  std::vector<std::pair<std::string, RecordedR>> r;
  std::vector<std::string> inputs;
  std::map<std::string, Eigen::MatrixXd> matrices;  // A, B, C, D
};

// "ROWS COLS" and the entries row by row.
Eigen::MatrixXd read_matrix(std::istringstream& ss) {
  Eigen::Index rows = 0, cols = 0;
  ss >> rows >> cols;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) ss >> m(i, j);
  return m;
}

std::map<std::string, Recorded> read_reference() {
  const std::string path = std::string(GNOMON_F16FILE_DATA_DIR) + "/compiled_f16_reference.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::map<std::string, Recorded> out;
  Recorded* c = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string kind, name;
    ss >> kind;
    if (kind == "case") {
      ss >> name;
      c = &out[name];
    } else if (kind == "end") {
      c = nullptr;
    } else if (!c) {
      throw std::runtime_error(path + ": " + kind + " outside a case");
    } else if (kind == "trim") {
      ss >> name >> c->trim[name];
    } else if (kind == "final") {
      double v = 0.0;
      ss >> name >> v;
      c->final_values.emplace_back(name, v);
    } else if (kind == "r") {
      RecordedR r;
      int key = 0;
      ss >> name >> key >> r.r >> r.r_w;
      r.key = key != 0;
      c->r.emplace_back(name, r);
    } else if (kind == "inputs") {
      while (ss >> name) c->inputs.push_back(name);
      ss.clear();  // the loop ends on the end of the line
    } else if (kind == "matrix") {
      ss >> name;
      c->matrices[name] = read_matrix(ss);
    }
    if (ss.fail()) throw std::runtime_error(path + ": bad line: " + line);
  }
  return out;
}

const Recorded& recorded(const std::string& id) {
  static const std::map<std::string, Recorded> all = read_reference();
  const auto it = all.find(id);
  if (it == all.end()) throw std::runtime_error(id + ": not in the recorded reference");
  return it->second;
}

std::string case_path(const std::string& id) {
  const std::string dir = GNOMON_CASES_DIR;
  return id == "f16_turbulence" ? dir + "/examples/f16_turbulence.case" : dir + "/" + id + ".case";
}

bool close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::abs(a - b) <= kRelative * std::max(std::abs(a), std::abs(b));
}

class F16File : public ::testing::TestWithParam<std::string> {};

TEST_P(F16File, TrimsAsTheCompiledF16Did) {
  const std::string& id = GetParam();
  const Recorded& want = recorded(id);
  const simulator::Scenario sc = load_case(case_path(id));
  ASSERT_EQ(sc.vehicle->name().rfind("f16", 0), 0u) << "not the file F-16";
  ASSERT_TRUE(sc.trim);
  ASSERT_EQ(sc.trim->control_names.size(), 2u);
  EXPECT_EQ(sc.trim->control_names[0], "long_stick_trim");
  EXPECT_EQ(sc.trim->control_names[1], "throttle_trim");
  EXPECT_TRUE(close(want.trim.at("pitch_rad"), sc.trim->pitch_rad))
      << want.trim.at("pitch_rad") << " against " << sc.trim->pitch_rad;
  EXPECT_TRUE(close(want.trim.at("long_stick"), sc.trim->controls[0]));
  EXPECT_TRUE(close(want.trim.at("throttle"), sc.trim->controls[1]));
}

// `gnomon linearize` sees the same F-16 through the file's [linear_input] sections: the same
// inputs, and A, B, C, D at the trim to 1e-9 of each matrix's largest entry.
TEST_P(F16File, LinearisesAsTheCompiledF16Did) {
  const std::string& id = GetParam();
  const Recorded& want = recorded(id);
  const simulator::Scenario sc = load_case(case_path(id));
  const linearize::OperatingPoint point = linearize::operating_point(sc, 0.0);
  const linearize::FlightModel model(sc.environment, sc.vehicle, point.t_s, point.parameters,
                                     sc.dml_perturbations);
  const linearize::LinearModel b = linearize::linearize(model, point, {});
  ASSERT_EQ(want.inputs.size(), 4u);
  ASSERT_EQ(b.inputs.size(), want.inputs.size());
  for (std::size_t i = 0; i < b.inputs.size(); ++i) EXPECT_EQ(b.inputs[i].name, want.inputs[i]);
  const std::pair<const char*, const Eigen::MatrixXd*> pairs[] = {
      {"A", &b.A}, {"B", &b.B}, {"C", &b.C}, {"D", &b.D}};
  for (const auto& [name, y] : pairs) {
    const Eigen::MatrixXd& x = want.matrices.at(name);
    ASSERT_EQ(x.rows(), y->rows()) << name;
    ASSERT_EQ(x.cols(), y->cols()) << name;
    const double scale = x.cwiseAbs().maxCoeff();
    EXPECT_LE((x - *y).cwiseAbs().maxCoeff(), kRelative * scale) << name;
  }
  EXPECT_GT(want.matrices.at("B").cwiseAbs().maxCoeff(), 0.0);  // the inputs move the airframe
}

INSTANTIATE_TEST_SUITE_P(Cases, F16File,
                         ::testing::Values("atmos_11", "atmos_12", "atmos_13p1", "atmos_13p2",
                                           "atmos_13p3", "atmos_13p4", "atmos_15", "atmos_16",
                                           "f16_turbulence"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace gnomon::runner
