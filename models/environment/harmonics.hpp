#pragma once
// Gravitation of a spherical-harmonic field with fully normalised (4-pi, geodesy) coefficients
// C̄nm, S̄nm, in the planet-fixed frame:
//
//   V = GM/r sum_n (R/r)^n sum_m P̄nm(sin phi) (C̄nm cos m lambda + S̄nm sin m lambda)
//
// phi the geocentric latitude. The associated Legendre functions come from the modified forward
// column recursion of Holmes & Featherstone (2002, J. Geodesy 76:279-299): P̃nm = P̄nm / cos^m phi,
// sectorial P̃mm by their constant ratio, then down each column
//   P̃nm = a_nm sin(phi) P̃(n-1)m - b_nm P̃(n-2)m,
// which stays stable to high degree (Holmes & Featherstone show it to degree 2700) because the
// cos^m phi factor, which underflows near the poles, is applied per order and not inside the
// recursion. The latitude derivative uses the same column,
//   dP̄nm/dphi = cos^(m-1) phi (f_nm P̃(n-1)m - n sin(phi) P̃nm),
// and for m = 0 the pole-safe form e_n0 cos(phi) P̃n1, so the gradient is finite at the poles.
//
// Everything the recursion needs is computed once when the field is built; evaluation
// allocates nothing and is templated on the scalar (double and gnomon::AD).
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/scalar.hpp"

namespace gnomon::environment {

class SphericalHarmonics {
 public:
  // c and s hold C̄nm and S̄nm at index(n, m) = n (n + 1) / 2 + m for n <= degree; orders above
  // max_order are left out (max_order < 0: all).
  SphericalHarmonics(double gm_m3_s2, double radius_m, int degree, std::vector<double> c,
                     std::vector<double> s, int max_order = -1);

  // The zonal field J2, J3, ... (unnormalised, j[0] = J2) as C̄n0 = -Jn / sqrt(2n + 1).
  static SphericalHarmonics zonal(double gm_m3_s2, double radius_m, const std::vector<double>& j);

  static std::size_t index(int n, int m) {
    return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 +
           static_cast<std::size_t>(m);
  }

  int degree() const { return degree_; }
  int max_order() const { return max_order_; }
  double gm_m3_s2() const { return gm_; }
  double radius_m() const { return radius_; }
  double c(int n, int m) const { return c_[index(n, m)]; }
  double s(int n, int m) const { return s_[index(n, m)]; }

  // Gravitational acceleration at r (planet-fixed axes, m), m/s^2, same axes.
  template <class T>
  Vec3<T> acceleration(const Vec3<T>& r_m) const;

 private:
  // One order m's sums down its column n = m..degree: the potential (lc, ls), radial (rc, rs)
  // and latitude (fc, fs) terms against cos and sin m lambda.
  template <class T>
  struct ColumnSums {
    T lc, ls, rc, rs, fc, fs;
  };
  // The column of order m at t = sin phi, u = cos phi, rho = R / r (rho_m = rho^m). For m = 1
  // it also adds the m = 0 latitude derivative to d_phi; `use` is false for an order the field
  // leaves out, whose column is still walked for that term.
  template <class T>
  ColumnSums<T> column(int m, bool use, const T& t, const T& u, const T& rho, const T& rho_m,
                       const T& zero, T& d_phi) const;

  double gm_;
  double radius_;
  int degree_;
  int max_order_;
  std::vector<double> c_, s_;
  std::vector<double> a_, b_, f_;  // column recursion and derivative factors, index(n, m)
  std::vector<double> sectorial_;  // P̃mm
  std::vector<double> e0_;         // e_n0 = sqrt(n (n + 1) / 2)
};

template <class T>
SphericalHarmonics::ColumnSums<T> SphericalHarmonics::column(int m, bool use, const T& t,
                                                             const T& u, const T& rho,
                                                             const T& rho_m, const T& zero,
                                                             T& d_phi) const {
  ColumnSums<T> c{zero, zero, zero, zero, zero, zero};
  T prev = zero;  // P̃(n-1)m
  T cur = zero + sectorial_[static_cast<std::size_t>(m)];
  T rho_n = rho_m;
  for (int n = m; n <= degree_; ++n) {
    if (n > m) {
      const std::size_t k = index(n, m);
      const T next = a_[k] * t * cur - b_[k] * prev;
      prev = cur;
      cur = next;
      rho_n = rho_n * rho;
    }
    const std::size_t k = index(n, m);
    const T w = rho_n * cur;
    if (m == 1) {
      // The m = 0 latitude derivative, e_n0 cos(phi) P̃n1, with C̄n0.
      d_phi = d_phi + (e0_[static_cast<std::size_t>(n)] * c_[index(n, 0)]) * u * w;
    }
    if (!use) continue;
    const double cnm = c_[k];
    const double snm = s_[k];
    if (cnm == 0.0 && snm == 0.0) continue;
    const double n1 = n + 1.0;
    c.lc = c.lc + cnm * w;
    c.ls = c.ls + snm * w;
    c.rc = c.rc + (n1 * cnm) * w;
    c.rs = c.rs + (n1 * snm) * w;
    if (m > 0) {
      const T dw = f_[k] * rho_n * prev - static_cast<double>(n) * t * w;
      c.fc = c.fc + cnm * dw;
      c.fs = c.fs + snm * dw;
    }
  }
  return c;
}

template <class T>
Vec3<T> SphericalHarmonics::acceleration(const Vec3<T>& r_m) const {
  using std::sqrt;
  const T x = r_m(0);
  const T y = r_m(1);
  const T z = r_m(2);
  const T p2 = x * x + y * y;
  const T r2 = p2 + z * z;
  const T r = sqrt(r2);
  const T zero = T(0.0) * r;
  const T t = z / r;  // sin phi
  // On the axis the longitude is undefined; lambda = 0 there gives the right (finite) limit.
  const bool on_axis = value_of(p2) <= 0.0;
  const T p = on_axis ? zero : T(sqrt(p2));
  const T u = p / r;  // cos phi
  const T cos_l = on_axis ? T(zero + 1.0) : T(x / p);
  const T sin_l = on_axis ? zero : T(y / p);
  const T rho = radius_ / r;

  T d_r = zero;                        // sum of u^m (R_C cos + R_S sin), radial
  T d_phi = zero;                      // latitude
  T d_lam = zero;                      // longitude, already divided by cos phi
  T cos_m = zero + 1.0, sin_m = zero;  // cos m lambda, sin m lambda
  T u_m = zero + 1.0;                  // u^m
  T u_m1 = zero + 1.0;                 // u^(m-1) for m >= 1
  T rho_m = zero + 1.0;                // rho^m
  // Column 1 is needed for the m = 0 latitude derivative even when the field is zonal.
  const int last_order = max_order_ < 1 ? (degree_ >= 1 ? 1 : 0) : max_order_;
  for (int m = 0; m <= last_order; ++m) {
    if (m > 0) {
      const T c_next = cos_m * cos_l - sin_m * sin_l;
      sin_m = sin_m * cos_l + cos_m * sin_l;
      cos_m = c_next;
      u_m1 = u_m;
      u_m = u_m * u;
      rho_m = rho_m * rho;
    }
    if (m > degree_) break;
    const bool use = m <= max_order_;
    const ColumnSums<T> c = column(m, use, t, u, rho, rho_m, zero, d_phi);
    if (!use) continue;
    d_r = d_r + u_m * (c.rc * cos_m + c.rs * sin_m);
    if (m > 0) {
      d_phi = d_phi + u_m1 * (c.fc * cos_m + c.fs * sin_m);
      d_lam = d_lam + static_cast<double>(m) * u_m1 * (c.ls * cos_m - c.lc * sin_m);
    }
  }
  const T k = gm_ / r2;
  // e_r = (u cos l, u sin l, t), e_phi = (-t cos l, -t sin l, u), e_lambda = (-sin l, cos l, 0).
  const T a_r = -k * d_r;
  const T a_phi = k * d_phi;
  const T a_lam = k * d_lam;
  Vec3<T> a;
  a << a_r * u * cos_l - a_phi * t * cos_l - a_lam * sin_l,
      a_r * u * sin_l - a_phi * t * sin_l + a_lam * cos_l, a_r * t + a_phi * u;
  return a;
}

extern template Vec3<double> SphericalHarmonics::acceleration(const Vec3<double>&) const;
extern template Vec3<AD> SphericalHarmonics::acceleration(const Vec3<AD>&) const;

}  // namespace gnomon::environment
