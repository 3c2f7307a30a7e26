#pragma once
// `gnomon dml eval --sweep`: a grid of input values through a model, to a CSV and a plot.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "models/dml/model.hpp"

namespace gnomon::cli::dml_command {

struct Sweep {
  std::size_t var = 0;
  double from = 0.0, to = 0.0;
  std::size_t count = 0;
  double at(std::size_t i) const {
    return count == 1
               ? from
               : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  }
};

struct EvalOptions {
  bool internal = false;
  std::vector<std::pair<std::size_t, double>> sets;
  std::vector<Sweep> sweeps;
  std::string output, plot;
};

constexpr std::size_t kMaxSweepPoints = 1'000'000;

// Every point of the sweeps' grid (the first swept variable fastest) to opt.output, and with
// opt.plot a plot of each shown variable against the first swept one, one line per value of
// the others. base holds every other input's value. Returns the exit status.
int run_sweep(const dml::Model& m, const EvalOptions& opt, const std::vector<double>& base,
              const std::vector<std::size_t>& shown);

}  // namespace gnomon::cli::dml_command
