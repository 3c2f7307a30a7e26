// A Monte Carlo dispersion through Gnomon::montecarlo's installed headers and library: the
// spec is parsed, run 1 is sampled inside its bounds, and the normal quantile matches a table.
#include <cmath>
#include <cstdio>

#include "montecarlo/dispersion.hpp"
#include "montecarlo/random.hpp"

int main() {
  namespace mc = gnomon::montecarlo;
  mc::DispersionSpec spec = mc::parse_dispersions(
      "[dispersion]\ninitial.altitude_ft = uniform 900 1100\n", "consumer.dispersions", false);
  spec.parameters.at(0).nominal = 1000.0;
  const double altitude_ft = mc::sample(spec, mc::run_seed(1, 1), 1).at(0);
  // The 97.5 % point of the standard normal distribution, 1.959963984540054 to 16 digits.
  const double z975 = mc::normal_quantile(0.975);
  std::printf("run 1 altitude %.3f ft, z(0.975) = %.15f\n", altitude_ft, z975);
  const bool ok = spec.parameters.size() == 1 && altitude_ft > 900.0 && altitude_ft < 1100.0 &&
                  altitude_ft != 1000.0 && std::abs(z975 - 1.959963984540054) < 1e-12;
  return ok ? 0 : 1;
}
