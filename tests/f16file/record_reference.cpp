// f16_record_reference: writes what the bundled F-16 cases fly to, at full precision (%.17g),
// in the format tests/f16file/f16_file_test.cpp reads (described in the header of
// tests/f16file/data/compiled_f16_reference.txt).
//
// It produced tests/f16file/data/compiled_f16_reference.txt at the last commit where the bundled
// cases flew the compiled F-16 (`type = f16`, models/vehicles/f16.cpp), before that code was
// removed (issue 16). Run now, it records whatever the bundled cases fly, so rerunning it
// against the file F-16 and committing the result would make the test compare the file F-16
// with itself: the reference file is history, not something to regenerate.
//
// usage: f16_record_reference CASE... > FILE    (CASE an id as `gnomon list` prints it, or a path)
#include <cstdio>
#include <exception>
#include <string>

#include <Eigen/Dense>

#include "linearize/flight_model.hpp"
#include "linearize/linear_model.hpp"
#include "scenario/scenario_builder.hpp"
#include "scenario/validate_case.hpp"
#include "validation/compare.hpp"

namespace {

using gnomon::simulator::Scenario;

void print_matrix(const char* name, const Eigen::MatrixXd& m) {
  std::printf("matrix %s %td %td", name, m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %.17g", m(i, j));
  std::printf("\n");
}

void record(const std::string& id) {
  namespace runner = gnomon::runner;
  namespace linearize = gnomon::linearize;
  const Scenario sc = runner::load_case(id);
  std::printf("case %s\n", sc.id.c_str());
  if (sc.trim) {
    std::printf("trim pitch_rad %.17g\n", sc.trim->pitch_rad);
    // The level trim's two controls, the F-16's stick and throttle trims (the compiled F-16
    // had them as fields of their own when the reference was recorded).
    std::printf("trim long_stick %.17g\n", sc.trim->controls.at(0));
    std::printf("trim throttle %.17g\n", sc.trim->controls.at(1));
  }
  const gnomon::validation::Table table = runner::run_to_table(sc);
  for (std::size_t i = 0; i < table.names.size(); ++i)
    std::printf("final %s %.17g\n", table.names[i].c_str(), table.columns[i].back());
  // Only NASA's cases have participants to score against.
  if (sc.reference_id.rfind("atmos_", 0) == 0) {
    const gnomon::validation::Report report =
        gnomon::validation::compare(sc.reference_id, table, runner::participants(sc.reference_id));
    for (const auto& c : report.columns)
      std::printf("r %s %d %.17g %.17g\n", c.column.c_str(), c.key ? 1 : 0, c.r, c.r_w);
  }
  const linearize::OperatingPoint point = linearize::operating_point(sc, 0.0);
  const linearize::FlightModel model(sc.environment, sc.vehicle, point.t_s, point.parameters,
                                     sc.dml_perturbations);
  const linearize::LinearModel lin = linearize::linearize(model, point, {});
  std::printf("inputs");
  for (const auto& u : lin.inputs) std::printf(" %s", u.name.c_str());
  std::printf("\n");
  print_matrix("A", lin.A);
  print_matrix("B", lin.B);
  print_matrix("C", lin.C);
  print_matrix("D", lin.D);
  std::printf("end\n");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    for (int i = 1; i < argc; ++i) record(argv[i]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "f16_record_reference: %s\n", e.what());
    return 2;
  }
  return 0;
}
