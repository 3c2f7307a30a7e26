#include "models/dml/scatter_build.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include <Eigen/Dense>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace gnomon::dml::detail {

namespace {

using SimplexList = std::vector<std::vector<std::uint32_t>>;

std::string coords_text(const std::vector<double>& points, std::uint32_t dim, std::size_t i) {
  std::string s = "(";
  for (std::uint32_t k = 0; k < dim; ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.12g", k ? ", " : "", points[i * dim + k]);
    s += buf;
  }
  return s + ")";
}

// Qhull's Delaunay triangulation; an empty list and the first line of Qhull's message on
// failure (for instance every point on one line of a 2-D table).
SimplexList delaunay(std::uint32_t dim, std::size_t count, std::vector<double> points,
                     std::string& error) {
  SimplexList out;
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* err = open_memstream(&buffer, &size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  // Qt: triangulated output; Qbb: scale the lifted coordinate; Qz (low dimensions) or Qx:
  // what Qhull recommends for cospherical input such as a regular grid.
  char flags[64];
  std::snprintf(flags, sizeof flags, "qhull d Qt Qbb Qc %s", dim <= 3 ? "Qz" : "Qx");
  const int code = qh_new_qhull(qh, static_cast<int>(dim), static_cast<int>(count), points.data(),
                                False, flags, nullptr, err);
  if (code == 0) {
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay) continue;
      std::vector<std::uint32_t> ids;
      bool real = true;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        if (id < 0 || static_cast<std::size_t>(id) >= count) real = false;
        ids.push_back(static_cast<std::uint32_t>(id));
      }
      if (real && ids.size() == dim + 1) out.push_back(std::move(ids));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  if (code != 0 || out.empty()) {
    std::string text = buffer ? std::string(buffer, size) : std::string();
    const auto start = text.find_first_not_of(" \n");
    text = start == std::string::npos ? "" : text.substr(start);
    text = text.substr(0, text.find('\n'));
    error = text.empty() ? "no simplex" : text;
    out.clear();
  }
  std::free(buffer);
  return out;
}

SimplexList intervals(std::size_t count, const std::vector<double>& points) {
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return points[a] < points[b]; });
  SimplexList out;
  for (std::size_t i = 0; i + 1 < count; ++i) out.push_back({order[i], order[i + 1]});
  return out;
}

Eigen::Map<const Eigen::VectorXd> point_at(const std::vector<double>& points, std::uint32_t dim,
                                           std::uint32_t i) {
  return Eigen::Map<const Eigen::VectorXd>(points.data() + std::size_t{i} * dim, dim);
}

// The number of points; fails unless there are enough of them in a supported dimension.
std::size_t checked_count(const Reporter& report, int line, const std::string& what,
                          std::uint32_t dim, const std::vector<double>& points) {
  if (dim == 0) report.fail(line, what + " has no independent variable");
  if (dim > kMaxScatterDims) {
    report.fail(line, what + " has " + std::to_string(dim) + " dimensions; at most " +
                          std::to_string(kMaxScatterDims) + " are supported");
  }
  const std::size_t count = points.size() / dim;
  if (count < dim + 1) {
    report.fail(line, what + " has " + std::to_string(count) + " point(s) but a " +
                          std::to_string(dim) + "-dimensional table needs at least " +
                          std::to_string(dim + 1));
  }
  return count;
}

void check_no_duplicates(const Reporter& report, int line, const std::string& what,
                         std::uint32_t dim, std::size_t count, const std::vector<double>& points) {
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  // In size_t: a point index times dim can pass 2^32 in a large table.
  const auto point = [&](std::size_t k) { return &points[k * dim]; };
  const auto less = [&](std::uint32_t a, std::uint32_t b) {
    return std::lexicographical_compare(point(a), point(a) + dim, point(b), point(b) + dim);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 1; i < count; ++i) {
    if (std::equal(point(order[i]), point(order[i]) + dim, point(order[i - 1]))) {
      const auto a = std::min(order[i], order[i - 1]), b = std::max(order[i], order[i - 1]);
      report.fail(line, what + " has duplicate points " + std::to_string(a + 1) + " and " +
                            std::to_string(b + 1) + " at " + coords_text(points, dim, a));
    }
  }
}

// Appends to `p` every simplex of `raw` that is not flat, with its barycentric transform;
// returns those kept.
SimplexList keep_solid(Program& p, std::uint32_t dim, const std::vector<double>& points,
                       const SimplexList& raw) {
  // Bounding-box scale, to tell a flat simplex (Qt may leave some) from a small one.
  double scale = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) scale = std::max(scale, std::abs(points[i]));
  scale = std::max(scale, 1e-300);
  SimplexList kept;
  for (const auto& s : raw) {
    Eigen::MatrixXd a(dim, dim);
    for (std::uint32_t j = 0; j < dim; ++j) {
      a.col(j) = point_at(points, dim, s[j + 1]) - point_at(points, dim, s[0]);
    }
    if (std::abs(a.determinant()) <= 1e-12 * std::pow(scale, dim)) continue;
    const Eigen::MatrixXd t = a.inverse();
    Simplex out;
    out.vertex_begin = static_cast<std::uint32_t>(p.simplex_vertices.size());
    out.transform_begin = static_cast<std::uint32_t>(p.transforms.size());
    p.simplex_vertices.insert(p.simplex_vertices.end(), s.begin(), s.end());
    for (std::uint32_t r = 0; r < dim; ++r) {
      for (std::uint32_t c = 0; c < dim; ++c) p.transforms.push_back(t(r, c));
    }
    p.simplices.push_back(out);
    kept.push_back(s);
  }
  return kept;
}

// Neighbours across each face (the face opposite vertex k), and the hull's faces.
void link_faces(Program& p, Scatter& sc, std::uint32_t dim, const SimplexList& kept) {
  std::map<std::vector<std::uint32_t>, std::vector<std::pair<std::uint32_t, std::uint32_t>>> faces;
  for (std::uint32_t i = 0; i < kept.size(); ++i) {
    for (std::uint32_t k = 0; k <= dim; ++k) {
      std::vector<std::uint32_t> f;
      for (std::uint32_t j = 0; j <= dim; ++j) {
        if (j != k) f.push_back(kept[i][j]);
      }
      std::sort(f.begin(), f.end());
      faces[f].push_back({i, k});
    }
  }
  std::vector<std::uint32_t> neighbours(kept.size() * (dim + 1), kNone);
  sc.face_begin = static_cast<std::uint32_t>(p.hull_faces.size());
  for (const auto& [f, users] : faces) {
    if (users.size() == 2) {
      neighbours[users[0].first * (dim + 1) + users[0].second] = users[1].first;
      neighbours[users[1].first * (dim + 1) + users[1].second] = users[0].first;
    } else if (users.size() == 1) {
      p.hull_faces.insert(p.hull_faces.end(), f.begin(), f.end());
      ++sc.face_count;
    }
  }
  for (std::uint32_t i = 0; i < kept.size(); ++i) {
    p.simplices[sc.simplex_begin + i].neighbour_begin =
        static_cast<std::uint32_t>(p.simplex_neighbours.size());
    const auto first = static_cast<std::ptrdiff_t>(i) * (dim + 1);
    p.simplex_neighbours.insert(p.simplex_neighbours.end(), neighbours.begin() + first,
                                neighbours.begin() + first + dim + 1);
  }
}

// The walk starts from the simplex nearest the centroid, so a typical walk is short.
std::uint32_t central_simplex(std::uint32_t dim, std::size_t count,
                              const std::vector<double>& points, const SimplexList& kept) {
  std::uint32_t start = 0;
  Eigen::VectorXd centroid = Eigen::VectorXd::Zero(dim);
  for (std::uint32_t i = 0; i < count; ++i) centroid += point_at(points, dim, i);
  centroid /= static_cast<double>(count);
  double best = INFINITY;
  for (std::uint32_t i = 0; i < kept.size(); ++i) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(dim);
    for (const std::uint32_t v : kept[i]) c += point_at(points, dim, v);
    const double d2 = (c / static_cast<double>(dim + 1) - centroid).squaredNorm();
    if (d2 < best) {
      best = d2;
      start = i;
    }
  }
  return start;
}

}  // namespace

std::uint32_t build_scatter(Program& p, const Reporter& report, int line, const std::string& id,
                            std::uint32_t dim, const std::vector<double>& points) {
  const std::string what = "ungridded table '" + id + "'";
  const std::size_t count = checked_count(report, line, what, dim, points);
  check_no_duplicates(report, line, what, dim, count, points);
  std::string error;
  const SimplexList raw = dim == 1 ? intervals(count, points) : delaunay(dim, count, points, error);
  if (raw.empty()) {
    report.fail(line, what + ": the points do not span " + std::to_string(dim) +
                          " dimensions (Qhull: " + error + ")");
  }

  Scatter sc;
  sc.dim = dim;
  sc.point_count = static_cast<std::uint32_t>(count);
  sc.coord_begin = static_cast<std::uint32_t>(p.coords.size());
  p.coords.insert(p.coords.end(), points.begin(), points.end());
  sc.simplex_begin = static_cast<std::uint32_t>(p.simplices.size());
  const SimplexList kept = keep_solid(p, dim, points, raw);
  if (kept.empty()) report.fail(line, what + ": every simplex is flat");
  sc.simplex_count = static_cast<std::uint32_t>(kept.size());
  link_faces(p, sc, dim, kept);
  sc.start = central_simplex(dim, count, points, kept);
  p.scatters.push_back(sc);
  return static_cast<std::uint32_t>(p.scatters.size() - 1);
}

}  // namespace gnomon::dml::detail
