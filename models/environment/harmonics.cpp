#include "models/environment/harmonics.hpp"

#include <stdexcept>
#include <utility>

namespace gnomon::environment {

SphericalHarmonics::SphericalHarmonics(double gm_m3_s2, double radius_m, int degree,
                                       std::vector<double> c, std::vector<double> s, int max_order)
    : gm_(gm_m3_s2),
      radius_(radius_m),
      degree_(degree),
      max_order_(max_order < 0 || max_order > degree ? degree : max_order),
      c_(std::move(c)),
      s_(std::move(s)) {
  if (degree < 0) throw std::invalid_argument("spherical harmonics: negative degree");
  const std::size_t count = index(degree + 1, 0);
  if (c_.size() != count || s_.size() != count) {
    throw std::invalid_argument("spherical harmonics: coefficient count does not match degree");
  }
  a_.assign(count, 0.0);
  b_.assign(count, 0.0);
  f_.assign(count, 0.0);
  for (int n = 1; n <= degree; ++n) {
    const double dn = n;
    for (int m = 0; m < n; ++m) {
      const double dm = m;
      const std::size_t k = index(n, m);
      a_[k] = std::sqrt((2 * dn - 1) * (2 * dn + 1) / ((dn - dm) * (dn + dm)));
      if (n - m >= 2) {
        b_[k] = std::sqrt((2 * dn + 1) * (dn + dm - 1) * (dn - dm - 1) /
                          ((dn - dm) * (dn + dm) * (2 * dn - 3)));
      }
      f_[k] = std::sqrt((dn * dn - dm * dm) * (2 * dn + 1) / (2 * dn - 1));
    }
  }
  // Sectorial ratios P̃mm = P̄mm / cos^m; one more than the degree for the m = 1 column a zonal
  // field of degree 0 never reads.
  sectorial_.assign(static_cast<std::size_t>(degree) + 2, 0.0);
  sectorial_[0] = 1.0;
  if (degree + 1 >= 1) sectorial_[1] = std::sqrt(3.0);
  for (int m = 2; m <= degree + 1; ++m) {
    const double dm = m;
    sectorial_[static_cast<std::size_t>(m)] =
        std::sqrt((2 * dm + 1) / (2 * dm)) * sectorial_[static_cast<std::size_t>(m - 1)];
  }
  e0_.assign(static_cast<std::size_t>(degree) + 1, 0.0);
  for (int n = 0; n <= degree; ++n) {
    e0_[static_cast<std::size_t>(n)] = std::sqrt(n * (n + 1.0) / 2.0);
  }
}

SphericalHarmonics SphericalHarmonics::zonal(double gm_m3_s2, double radius_m,
                                             const std::vector<double>& j) {
  const int degree = static_cast<int>(j.size()) + 1;
  std::vector<double> c(index(degree + 1, 0), 0.0), s(c.size(), 0.0);
  c[index(0, 0)] = 1.0;
  for (int n = 2; n <= degree; ++n) {
    c[index(n, 0)] = -j[static_cast<std::size_t>(n - 2)] / std::sqrt(2.0 * n + 1.0);
  }
  return SphericalHarmonics(gm_m3_s2, radius_m, degree, std::move(c), std::move(s), 0);
}

template Vec3<double> SphericalHarmonics::acceleration(const Vec3<double>&) const;
template Vec3<AD> SphericalHarmonics::acceleration(const Vec3<AD>&) const;

}  // namespace gnomon::environment
