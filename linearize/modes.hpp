#pragma once
// The modes of a linear model: eigenvalues with damping ratio, natural frequency, period and
// time to half or double amplitude; for an aircraft, split into its longitudinal and
// lateral-directional parts when they decouple, and named (docs/linearize.md).
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "linearize/linear_model.hpp"

namespace gnomon::linearize {

struct Mode {
  std::string name;
  std::complex<double> eigenvalue;                 // one per complex pair (the one with Im > 0)
  std::optional<double> damping;                   // -Re / |lambda|; none for lambda = 0
  double frequency_rad_s = 0.0;                    // |lambda|, the natural frequency
  std::optional<double> period_s;                  // 2 pi / Im, oscillatory modes only
  std::optional<double> time_to_half_or_double_s;  // ln 2 / |Re|; none for Re = 0
};

Mode make_mode(std::string name, std::complex<double> eigenvalue);

// The block split: the states of each part, whether the coupling is negligible, and by how much
// the eigenvalues of the two blocks differ from those of the coupled matrix over both.
struct ModeAnalysis {
  bool aircraft_split = false;  // the split was tried (an aircraft with both parts' states)
  bool decoupled = false;
  double coupling_shift = 0.0;  // max |lambda_block - lambda_coupled| / max(|lambda|, floor)
  std::vector<std::string> longitudinal, lateral;
  std::vector<Mode> modes;
};

// Decoupled when every eigenvalue of the two blocks lies within kCouplingTolerance (relative,
// with a floor of kEigenvalueFloor rad/s) of an eigenvalue of the coupled matrix over both.
inline constexpr double kCouplingTolerance = 1e-3;
inline constexpr double kEigenvalueFloor = 1e-3;

ModeAnalysis analyse_modes(const LinearModel& model, bool aircraft);

}  // namespace gnomon::linearize
