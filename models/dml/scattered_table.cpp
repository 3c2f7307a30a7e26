// Ungridded (scattered) tables: linear interpolation over the Delaunay simplex holding the
// point, found by a walk through neighbouring simplices. Outside the convex hull the value is
// the one at the nearest point of the hull, interpolated on the hull face it lies on.
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/dml/program.hpp"

namespace gnomon::dml::detail {

namespace {

constexpr std::uint32_t kMaxD = kMaxScatterDims;

// Barycentric coordinates of x in simplex s: lambda[0..dim].
void barycentric(const Program& p, const Scatter& sc, const Simplex& s, const double* x,
                 double* lambda) {
  const std::uint32_t d = sc.dim;
  const double* v0 =
      p.coords.data() + sc.coord_begin + std::size_t{p.simplex_vertices[s.vertex_begin]} * d;
  const double* t = p.transforms.data() + s.transform_begin;
  double rest = 1.0;
  for (std::uint32_t j = 0; j < d; ++j) {
    double l = 0.0;
    for (std::uint32_t k = 0; k < d; ++k) l += t[j * d + k] * (x[k] - v0[k]);
    lambda[j + 1] = l;
    rest -= l;
  }
  lambda[0] = rest;
}

// Smallest barycentric coordinate, and which.
std::uint32_t most_negative(const double* lambda, std::uint32_t count) {
  std::uint32_t worst = 0;
  for (std::uint32_t i = 1; i < count; ++i) {
    if (lambda[i] < lambda[worst]) worst = i;
  }
  return worst;
}

constexpr double kInsideTol = -1e-12;  // rounding at a shared face must not eject a point

double inside_value(const Program& p, const Scatter& sc, const Simplex& s, const double* y,
                    const double* lambda, double* gradient) {
  const std::uint32_t d = sc.dim;
  const std::uint32_t* v = p.simplex_vertices.data() + s.vertex_begin;
  double value = 0.0;
  for (std::uint32_t i = 0; i <= d; ++i) value += lambda[i] * y[v[i]];
  if (gradient) {
    const double* t = p.transforms.data() + s.transform_begin;
    for (std::uint32_t k = 0; k < d; ++k) {
      double g = 0.0;
      for (std::uint32_t j = 0; j < d; ++j) g += (y[v[j + 1]] - y[v[0]]) * t[j * d + k];
      gradient[k] = g;
    }
  }
  return value;
}

// Solves the symmetric positive definite m x m system g z = b in place (Cholesky-free Gauss,
// m <= kMaxD); false when singular.
bool solve(double* g, double* b, std::uint32_t m) {
  for (std::uint32_t c = 0; c < m; ++c) {
    std::uint32_t piv = c;
    for (std::uint32_t r = c + 1; r < m; ++r) {
      if (std::abs(g[r * m + c]) > std::abs(g[piv * m + c])) piv = r;
    }
    if (std::abs(g[piv * m + c]) < 1e-300) return false;
    if (piv != c) {
      for (std::uint32_t k = 0; k < m; ++k) std::swap(g[c * m + k], g[piv * m + k]);
      std::swap(b[c], b[piv]);
    }
    for (std::uint32_t r = c + 1; r < m; ++r) {
      const double f = g[r * m + c] / g[c * m + c];
      for (std::uint32_t k = c; k < m; ++k) g[r * m + k] -= f * g[c * m + k];
      b[r] -= f * b[c];
    }
  }
  for (std::uint32_t c = m; c-- > 0;) {
    for (std::uint32_t k = c + 1; k < m; ++k) b[c] -= g[c * m + k] * b[k];
    b[c] /= g[c * m + c];
  }
  return true;
}

// The nearest point to x on the face spanned by `pts` (m points): its affine coordinates
// beta (all >= 0 when it lies in the face) and the squared distance; false if it falls outside.
bool project(const double* const* pts, std::uint32_t m, std::uint32_t d, const double* x,
             double* beta, double& dist2) {
  double e[kMaxD][kMaxD];  // e[i] = pts[i+1] - pts[0]
  double g[kMaxD * kMaxD], mu[kMaxD];
  const std::uint32_t q = m - 1;
  for (std::uint32_t i = 0; i < q; ++i) {
    for (std::uint32_t k = 0; k < d; ++k) e[i][k] = pts[i + 1][k] - pts[0][k];
  }
  for (std::uint32_t i = 0; i < q; ++i) {
    mu[i] = 0.0;
    for (std::uint32_t k = 0; k < d; ++k) mu[i] += e[i][k] * (x[k] - pts[0][k]);
    for (std::uint32_t j = 0; j < q; ++j) {
      double s = 0.0;
      for (std::uint32_t k = 0; k < d; ++k) s += e[i][k] * e[j][k];
      g[i * q + j] = s;
    }
  }
  if (q > 0 && !solve(g, mu, q)) return false;
  double rest = 1.0;
  for (std::uint32_t i = 0; i < q; ++i) {
    if (mu[i] < kInsideTol) return false;
    beta[i + 1] = mu[i];
    rest -= mu[i];
  }
  if (rest < kInsideTol) return false;
  beta[0] = rest;
  dist2 = 0.0;
  for (std::uint32_t k = 0; k < d; ++k) {
    double c = pts[0][k];
    for (std::uint32_t i = 0; i < q; ++i) c += mu[i] * e[i][k];
    dist2 += (x[k] - c) * (x[k] - c);
  }
  return true;
}

// The nearest point found so far on the hull: the vertices of the face (or sub-face) it lies
// on, its affine coordinates there and its squared distance.
struct NearestPoint {
  double dist2 = std::numeric_limits<double>::infinity();
  std::uint32_t m = 0;
  std::uint32_t vertices[kMaxD];
  double beta[kMaxD];
};

// Tries every sub-face of hull face `face` (each non-empty subset of its vertices).
void nearest_on_face(const double* coords, const std::uint32_t* face, std::uint32_t d,
                     const double* x, NearestPoint& best) {
  for (std::uint32_t mask = 1; mask < (1u << d); ++mask) {
    const double* pts[kMaxD] = {};
    std::uint32_t ids[kMaxD];
    std::uint32_t m = 0;
    for (std::uint32_t i = 0; i < d; ++i) {
      if (mask & (1u << i)) {
        ids[m] = face[i];
        pts[m++] = coords + std::size_t{face[i]} * d;
      }
    }
    double beta[kMaxD], dist2 = 0.0;
    if (!project(pts, m, d, x, beta, dist2) || !(dist2 < best.dist2)) continue;
    best.dist2 = dist2;
    best.m = m;
    std::copy(ids, ids + m, best.vertices);
    std::copy(beta, beta + m, best.beta);
  }
}

// Moving x moves the nearest point along the face only: the face's own linear gradient,
// E (E^T E)^-1 dy, zero at a vertex.
void face_gradient(const double* coords, std::uint32_t d, const double* y, const NearestPoint& best,
                   double* gradient) {
  std::fill(gradient, gradient + d, 0.0);
  const std::uint32_t q = best.m - 1;
  if (q == 0) return;
  double e[kMaxD][kMaxD], g[kMaxD * kMaxD], z[kMaxD];
  const double* p0 = coords + std::size_t{best.vertices[0]} * d;
  for (std::uint32_t i = 0; i < q; ++i) {
    const double* pi = coords + std::size_t{best.vertices[i + 1]} * d;
    for (std::uint32_t k = 0; k < d; ++k) e[i][k] = pi[k] - p0[k];
    z[i] = y[best.vertices[i + 1]] - y[best.vertices[0]];
  }
  for (std::uint32_t i = 0; i < q; ++i) {
    for (std::uint32_t j = 0; j < q; ++j) {
      double s = 0.0;
      for (std::uint32_t k = 0; k < d; ++k) s += e[i][k] * e[j][k];
      g[i * q + j] = s;
    }
  }
  if (!solve(g, z, q)) return;
  for (std::uint32_t k = 0; k < d; ++k) {
    for (std::uint32_t i = 0; i < q; ++i) gradient[k] += e[i][k] * z[i];
  }
}

double outside_value(const Program& p, const Scatter& sc, const double* y, const double* x,
                     double* gradient) {
  const std::uint32_t d = sc.dim;
  const double* coords = p.coords.data() + sc.coord_begin;
  NearestPoint best;
  for (std::uint32_t f = 0; f < sc.face_count; ++f) {
    nearest_on_face(coords, p.hull_faces.data() + sc.face_begin + std::size_t{f} * d, d, x, best);
  }
  double value = 0.0;
  for (std::uint32_t i = 0; i < best.m; ++i) value += best.beta[i] * y[best.vertices[i]];
  if (gradient) face_gradient(coords, d, y, best, gradient);
  return value;
}

}  // namespace

double interpolate_scattered(const Program& p, const Table& table, const double* data,
                             const double* x, double* gradient) {
  const Scatter& sc = p.scatters[table.scatter];
  const double* y = data + table.data_begin;
  const std::uint32_t d = sc.dim;
  double lambda[kMaxD + 1];
  const Simplex* simplices = p.simplices.data() + sc.simplex_begin;
  // Visibility walk: step across the face opposite the most negative coordinate. Crossing a
  // hull face means x is beyond that face's plane, so outside the (convex) hull.
  std::uint32_t cur = sc.start;
  for (std::uint32_t step = 0; step <= sc.simplex_count; ++step) {
    const Simplex& s = simplices[cur];
    barycentric(p, sc, s, x, lambda);
    const std::uint32_t worst = most_negative(lambda, d + 1);
    if (lambda[worst] >= kInsideTol) return inside_value(p, sc, s, y, lambda, gradient);
    const std::uint32_t next = p.simplex_neighbours[s.neighbour_begin + worst];
    if (next == kNone) return outside_value(p, sc, y, x, gradient);
    cur = next;
  }
  // The walk cycled (possible only on a degenerate triangulation): search every simplex.
  for (std::uint32_t i = 0; i < sc.simplex_count; ++i) {
    barycentric(p, sc, simplices[i], x, lambda);
    if (lambda[most_negative(lambda, d + 1)] >= kInsideTol) {
      return inside_value(p, sc, simplices[i], y, lambda, gradient);
    }
  }
  return outside_value(p, sc, y, x, gradient);
}

}  // namespace gnomon::dml::detail
