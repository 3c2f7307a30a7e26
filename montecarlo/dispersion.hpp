#pragma once
// Dispersions of a Monte Carlo batch: which case-file parameters vary, how, and how they are
// correlated. Read from a case file's [dispersion] and [correlation] sections or from a file of
// its own in the same syntax (docs/montecarlo.md):
//
//   [dispersion]
//   initial.altitude_ft = normal 100              # SIGMA, about the case's own value
//   event.altitude_step.time_s = uniform 4 6      # LOW HIGH, absolute values
//   F16_inertia:vrsPositionOfCM = truncnormal 1 -2 2  # SIGMA LOW HIGH (an offset, % MAC)
//   [correlation]
//   initial.altitude_ft F16_inertia:vrsPositionOfCM = 0.3
//
// Values are in the unit of the parameter's name. Only scalar keys can vary.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "models/vehicles/vehicle.hpp"
#include "scenario/case_file.hpp"
#include "scenario/case_spec.hpp"

namespace gnomon::montecarlo {

// dml_file: a DAVE-ML <uncertainty> element, sampled as its file defines it (its PDF, bounds
// and correlations); the value is the sample, which the model applies as its effect says.
// per_run_seed: an integer seed key (turbulence.seed) that takes each run's own seed (its top
// 53 bits, so the float64 summary field holds it exactly); run 0 keeps the case's.
enum class Distribution { normal, uniform, truncnormal, dml_file, per_run_seed };

struct Dispersion {
  std::string parameter;  // SECTION.KEY or event.NAME.KEY, as in docs/architecture.md
  Distribution distribution = Distribution::normal;
  double sigma = 0.0;  // normal, truncnormal
  double low = 0.0;    // uniform, truncnormal
  double high = 0.0;
  double nominal = 0.0;  // the case's value (after any --set); a DAVE-ML parameter's neutral
  int line = 0;
  // SECTION.KEY[i]: component i of a list key (initial.velocity_ned_ft_s[0]); -1 for a scalar.
  // list_words: the case's list, whose other components a run keeps.
  int component = -1;
  std::vector<std::string> list_words;
  // dml_file: normal (split at the nominal: sigma below and above) or uniform on [low, high].
  bool file_uniform = false;
  double sigma_below = 0.0, sigma_above = 0.0;
  // dml_file: where its correlation comes from (Vehicle::dml_models() slot, correlation group
  // of dml::Model::correlation(), the table point or empty for a variable).
  std::size_t dml_slot = 0, dml_group = 0;
  std::vector<std::size_t> dml_point;
};

struct DispersionSpec {
  std::string source;  // the file the spec was read from
  std::vector<Dispersion> parameters;
  // dml_uncertainty = all | NAME ...: the DAVE-ML <uncertainty> elements to sample (a model
  // MODEL, an uncertain variable or table MODEL:ID, or all); expanded by resolve_dml.
  std::vector<std::string> dml_uncertainty;
  int dml_uncertainty_line = 0;
  // Correlation of the underlying standard normals (a Gaussian copula), and its Cholesky factor.
  Eigen::MatrixXd correlation;
  Eigen::MatrixXd cholesky;
  // The spec in canonical form (one line per entry, exact_text numbers): recorded in the output and
  // compared on --resume.
  std::string canonical() const;
};

// Reads the [dispersion] and [correlation] sections of `text`. With `other_sections_allowed`
// (a case file) other sections are left alone; otherwise (a --dispersions file) they are
// errors. Throws runner::CaseError naming the file and line.
DispersionSpec parse_dispersions(const std::string& text, const std::string& path,
                                 bool other_sections_allowed);
// The same for a file on disk.
DispersionSpec load_dispersions(const std::string& path, bool other_sections_allowed);

// Sets every parameter's nominal value from the case (with the --set overrides applied) and
// checks it against its distribution. Throws runner::CaseError.
void resolve_nominals(DispersionSpec& spec, const std::string& case_path,
                      const std::vector<runner::Override>& overrides);

// Checks the DAVE-ML parameters (MODEL:ID) against the vehicle's models, sets their nominal
// (neutral) values, and appends one dml_file parameter per <uncertainty> that dml_uncertainty
// selects, with the files' correlations. Throws runner::CaseError naming the file and line.
void resolve_dml(DispersionSpec& spec, const models::Vehicle& vehicle);

// True when the spec has DAVE-ML parameters or dml_uncertainty (resolve_dml is needed).
bool has_dml(const DispersionSpec& spec);

// The sampled values of run k (run 0: the nominal values).
std::vector<double> sample(const DispersionSpec& spec, std::uint64_t run_seed, std::uint64_t run);

// The values as case-file overrides, in the shortest form that reads back to the same double.
std::vector<runner::Override> as_overrides(const DispersionSpec& spec,
                                           const std::vector<double>& values);

// The shortest text that reads back to the same double (std::to_chars).
std::string exact_text(double x);

}  // namespace gnomon::montecarlo
