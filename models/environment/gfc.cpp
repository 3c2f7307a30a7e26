#include "models/environment/gfc.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

namespace gnomon::environment {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Fortran-style exponents (1.0D-06) occur in older files.
bool to_double(std::string s, double& x) {
  for (char& ch : s) {
    if (ch == 'D' || ch == 'd') ch = 'e';
  }
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, x);
  return ec == std::errc() && ptr == end && std::isfinite(x);
}

bool to_int(const std::string& s, int& n) {
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, n);
  return ec == std::errc() && ptr == end;
}

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw GfcError(path + ": cannot open the gravity-field file");
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw GfcError(path_ + ":" + std::to_string(line_no_) + ": " + message);
  }
  bool next(std::vector<std::string>& words) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      words = split(line);
      if (!words.empty()) return true;
    }
    return false;
  }
  int line() const { return line_no_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
};

struct HeaderSeen {
  bool gm = false, radius = false, degree = false;
};

// Returns false on end_of_head.
bool parse_header_line(Reader& rd, const std::vector<std::string>& w, GfcField& h,
                       HeaderSeen& seen) {
  const std::string& key = w[0];
  if (key == "end_of_head") return false;
  if (key == "earth_gravity_constant" || key == "radius") {
    double x = 0.0;
    if (w.size() < 2 || !to_double(w[1], x) || !(x > 0.0)) {
      rd.fail(key + ": expected a positive number");
    }
    (key == "radius" ? h.radius_m : h.gm_m3_s2) = x;
    (key == "radius" ? seen.radius : seen.gm) = true;
  } else if (key == "max_degree") {
    if (w.size() < 2 || !to_int(w[1], h.max_degree) || h.max_degree < 0) {
      rd.fail("max_degree: expected a non-negative integer");
    }
    seen.degree = true;
  } else if (key == "norm") {
    if (w.size() < 2 || w[1] != "fully_normalized") {
      rd.fail("norm: only fully_normalized coefficients are supported");
    }
  } else if (key == "modelname" && w.size() >= 2) {
    h.model_name = w[1];
  } else if (key == "gfc") {
    rd.fail("coefficient before end_of_head");
  }
  // Other header lines (product_type, errors, tide_system, free text) carry nothing used.
  return true;
}

GfcField parse_header(Reader& rd) {
  GfcField h;
  h.path = rd.path();
  HeaderSeen seen;
  bool closed = false;
  std::vector<std::string> w;
  while (rd.next(w)) {
    if (!parse_header_line(rd, w, h, seen)) {
      closed = true;
      break;
    }
  }
  if (!closed) rd.fail("no end_of_head line: not an ICGEM .gfc file, or truncated in its header");
  if (!seen.gm) throw GfcError(rd.path() + ": header has no earth_gravity_constant");
  if (!seen.radius) throw GfcError(rd.path() + ": header has no radius");
  if (!seen.degree) throw GfcError(rd.path() + ": header has no max_degree");
  return h;
}

struct Coefficients {
  std::vector<double> c, s;
  std::vector<char> seen;
};

void read_gfc_line(Reader& rd, const std::vector<std::string>& w, const GfcField& h, int degree,
                   Coefficients& co) {
  const std::string& key = w[0];
  if (key == "gfct" || key == "trnd" || key == "acos" || key == "asin" || key == "dot") {
    rd.fail(key + ": time-variable fields are not supported");
  }
  if (key != "gfc") rd.fail("expected a gfc line, found \"" + key + "\"");
  int n = 0, m = 0;
  double cnm = 0.0, snm = 0.0;
  if (w.size() < 5) rd.fail("gfc line needs n, m, C and S");
  if (!to_int(w[1], n) || !to_int(w[2], m) || n < 0 || m < 0 || m > n) {
    rd.fail("bad degree/order \"" + w[1] + " " + w[2] + "\"");
  }
  if (n > h.max_degree) rd.fail("degree " + w[1] + " above the header's max_degree");
  if (!to_double(w[3], cnm) || !to_double(w[4], snm)) rd.fail("C or S is not a finite number");
  for (std::size_t i = 5; i < w.size(); ++i) {
    double sigma = 0.0;
    if (!to_double(w[i], sigma)) rd.fail("sigma is not a finite number");
  }
  if (n > degree) return;
  const std::size_t k = SphericalHarmonics::index(n, m);
  if (co.seen[k]) rd.fail("coefficient " + w[1] + " " + w[2] + " given twice");
  co.seen[k] = 1;
  co.c[k] = cnm;
  co.s[k] = snm;
}

void check_complete(const std::string& path, const Reader& rd, int degree,
                    const std::vector<char>& seen) {
  for (int n = 0; n <= degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (!seen[SphericalHarmonics::index(n, m)]) {
        throw GfcError(path + ":" + std::to_string(rd.line()) + ": truncated: no coefficient " +
                       std::to_string(n) + " " + std::to_string(m) + " (needed up to degree " +
                       std::to_string(degree) + ")");
      }
    }
  }
}

}  // namespace

GfcField read_gfc_header(const std::string& path) {
  Reader rd(path);
  return parse_header(rd);
}

SphericalHarmonics read_gfc(const std::string& path, int degree, GfcField* header) {
  Reader rd(path);
  const GfcField h = parse_header(rd);
  if (header) *header = h;
  if (degree < 0 || degree > h.max_degree) {
    throw GfcError(path + ": degree " + std::to_string(degree) + " requested, the file has " +
                   std::to_string(h.max_degree));
  }
  const std::size_t count = SphericalHarmonics::index(degree + 1, 0);
  Coefficients co{std::vector<double>(count, 0.0), std::vector<double>(count, 0.0),
                  std::vector<char>(count, 0)};
  std::vector<std::string> w;
  while (rd.next(w)) read_gfc_line(rd, w, h, degree, co);
  check_complete(path, rd, degree, co.seen);
  return SphericalHarmonics(h.gm_m3_s2, h.radius_m, degree, std::move(co.c), std::move(co.s));
}

}  // namespace gnomon::environment
