#include "montecarlo/dispersion.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "montecarlo/random.hpp"
#include "scenario/case_schema.hpp"
#include "scenario/dml_parameters.hpp"

namespace gnomon::montecarlo {
namespace {

using runner::CaseError;

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream ss{std::string(s)};
  std::string w;
  while (ss >> w) out.push_back(w);
  return out;
}

// "KEY[i]" -> ("KEY", i); "KEY" -> ("KEY", -1); -2 for a malformed index.
int strip_component(std::string& key) {
  const auto open = key.find('[');
  if (open == std::string::npos) return -1;
  const std::string index = key.substr(open + 1, key.size() - open - 2);
  if (key.back() != ']' || index.empty() || index.size() > 3 ||
      index.find_first_not_of("0123456789") != std::string::npos) {
    return -2;
  }
  key = key.substr(0, open);
  return std::stoi(index);
}

// SECTION.KEY or event.NAME.KEY, each with an optional [i] -> (section, name, key); false if
// malformed.
bool split_parameter(const std::string& full, std::string& section, std::string& name,
                     std::string& key) {
  std::string p = full;
  if (strip_component(p) == -2) return false;
  const auto dot = p.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == p.size()) return false;
  section = p.substr(0, dot);
  key = p.substr(dot + 1);
  name.clear();
  if (section == "event") {
    const auto last = key.rfind('.');
    if (last == std::string::npos || last == 0 || last + 1 == key.size()) return false;
    name = key.substr(0, last);
    key = key.substr(last + 1);
  }
  return key.find('.') == std::string::npos;
}

const char* distribution_name(Distribution d) {
  switch (d) {
    case Distribution::normal:
      return "normal";
    case Distribution::uniform:
      return "uniform";
    case Distribution::truncnormal:
      return "truncnormal";
    case Distribution::dml_file:
      return "dml_file";
    case Distribution::per_run_seed:
      return "per_run";
  }
  return "?";
}

// Where a comment starts: '#', or ';' outside a table point's brackets (MODEL:T[1;2]).
std::size_t comment_start(std::string_view line) {
  int depth = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '[') ++depth;
    if (c == ']' && depth > 0) --depth;
    if (c == '#' || (c == ';' && depth == 0)) return i;
  }
  return std::string_view::npos;
}

// MODEL:ID or MODEL:ID[i;j]: checked against the vehicle's models by resolve_dml.
bool valid_dml_name(const std::string& p) {
  const auto colon = p.find(':');
  return colon != 0 && colon + 1 < p.size() && p.find(':', colon + 1) == std::string::npos;
}

// The words of a list "a, b c" (commas or blanks between).
std::vector<std::string> list_words(const std::vector<std::string>& rhs) {
  std::vector<std::string> out;
  for (const auto& w : rhs) {
    std::stringstream ss(w);
    for (std::string part; std::getline(ss, part, ',');) {
      if (!part.empty()) out.push_back(part);
    }
  }
  return out;
}

}  // namespace

std::string exact_text(double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string DispersionSpec::canonical() const {
  std::string out = "[dispersion]\n";
  if (!dml_uncertainty.empty()) {
    out += "dml_uncertainty =";
    for (const auto& w : dml_uncertainty) out += " " + w;
    out += "\n";
  }
  for (const auto& d : parameters) {
    // Sampled as their DAVE-ML files say: dml_uncertainty above stands for them.
    if (d.distribution == Distribution::dml_file) continue;
    out += d.parameter + " = " + distribution_name(d.distribution);
    if (d.distribution == Distribution::per_run_seed) {
      out += "\n";
      continue;
    }
    if (d.distribution != Distribution::uniform) out += " " + exact_text(d.sigma);
    if (d.distribution != Distribution::normal) {
      out += " " + exact_text(d.low) + " " + exact_text(d.high);
    }
    out += "\n";
  }
  std::string corr;
  for (Eigen::Index i = 0; i < correlation.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < correlation.cols(); ++j) {
      if (correlation(i, j) == 0.0) continue;
      if (parameters[static_cast<std::size_t>(i)].distribution == Distribution::dml_file ||
          parameters[static_cast<std::size_t>(j)].distribution == Distribution::dml_file) {
        continue;
      }
      corr += parameters[static_cast<std::size_t>(i)].parameter + " " +
              parameters[static_cast<std::size_t>(j)].parameter + " = " +
              exact_text(correlation(i, j)) + "\n";
    }
  }
  if (!corr.empty()) out += "[correlation]\n" + corr;
  return out;
}

namespace {

struct CorrelationPair {
  std::string a, b;
  double rho;
  int line;
};

// The state of parse_dispersions while it reads lines; fail() names the current line.
struct DispersionParser {
  const std::string& path;
  bool other_sections_allowed;
  DispersionSpec spec;
  std::vector<CorrelationPair> pairs;
  std::string section;
  int line_no = 0;

  [[noreturn]] void fail(const std::string& m) const {
    throw CaseError(path + ":" + std::to_string(line_no) + ": " + m);
  }

  void section_header(std::string_view line) {
    if (line.back() != ']') fail("section header without a closing ']'");
    section = std::string(trim(line.substr(1, line.size() - 2)));
    if (!other_sections_allowed && section != "dispersion" && section != "correlation") {
      fail("[" + section + "]: a dispersion file has only [dispersion] and [correlation]");
    }
  }

  void correlation_entry(const std::vector<std::string>& lhs, const std::vector<std::string>& rhs) {
    if (lhs.size() != 2 || rhs.size() != 1) {
      fail("expected 'PARAMETER_A PARAMETER_B = RHO'");
    }
    const auto rho = runner::parse_number(rhs[0]);
    if (!rho || std::abs(*rho) > 1.0) {
      fail(lhs[0] + " " + lhs[1] + ": \"" + rhs[0] + "\" is not a correlation in [-1, 1]");
    }
    if (lhs[0] == lhs[1]) fail(lhs[0] + ": a parameter's correlation with itself is 1");
    pairs.push_back(CorrelationPair{lhs[0], lhs[1], *rho, line_no});
  }

  void check_parameter_name(Dispersion& d) const {
    std::string s, n, k;
    if (runner::is_dml_parameter(d.parameter)) {
      if (!valid_dml_name(d.parameter)) {
        fail(d.parameter + ": not a DAVE-ML parameter name MODEL:ID or MODEL:TABLE[i;j]");
      }
    } else if (!split_parameter(d.parameter, s, n, k)) {
      fail(d.parameter +
           ": not a parameter name SECTION.KEY or SECTION.KEY[i] (for example "
           "initial.altitude_ft, initial.velocity_ned_ft_s[0])");
    } else {
      std::string bare = d.parameter;
      d.component = strip_component(bare);
    }
    for (const auto& other : spec.parameters) {
      if (other.parameter == d.parameter) {
        fail(d.parameter + ": given twice (first on line " + std::to_string(other.line) + ")");
      }
    }
  }

  std::vector<double> numbers(const Dispersion& d, const std::vector<std::string>& rhs) const {
    std::vector<double> x;
    for (std::size_t i = 1; i < rhs.size(); ++i) {
      const auto v = runner::parse_number(rhs[i]);
      if (!v) fail(d.parameter + ": \"" + rhs[i] + "\" is not a finite number");
      x.push_back(*v);
    }
    return x;
  }

  // Fills d's distribution from "NAME NUMBERS..."; false for per_run (no bounds to check).
  bool set_distribution(Dispersion& d, const std::vector<std::string>& rhs) const {
    const std::vector<double> x = numbers(d, rhs);
    const auto need = [&](std::size_t count, const char* usage) {
      if (x.size() != count) fail(d.parameter + ": expected '" + usage + "'");
    };
    if (rhs[0] == "normal") {
      need(1, "normal SIGMA");
      d.distribution = Distribution::normal;
      d.sigma = x[0];
    } else if (rhs[0] == "uniform") {
      need(2, "uniform LOW HIGH");
      d.distribution = Distribution::uniform;
      d.low = x[0];
      d.high = x[1];
    } else if (rhs[0] == "truncnormal") {
      need(3, "truncnormal SIGMA LOW HIGH");
      d.distribution = Distribution::truncnormal;
      d.sigma = x[0];
      d.low = x[1];
      d.high = x[2];
    } else if (rhs[0] == "per_run") {
      need(0, "per_run");
      if (d.parameter != "turbulence.seed") {
        fail(d.parameter + ": per_run applies to the integer seed turbulence.seed only");
      }
      d.distribution = Distribution::per_run_seed;
      return false;
    } else {
      fail(d.parameter + ": \"" + rhs[0] + "\" is not normal, uniform, truncnormal or per_run");
    }
    return true;
  }

  void check_bounds(const Dispersion& d) const {
    if (d.distribution != Distribution::uniform && !(d.sigma > 0.0)) {
      fail(d.parameter + ": SIGMA must be positive");
    }
    if (d.distribution != Distribution::normal && !(d.low < d.high)) {
      fail(d.parameter + ": LOW must be below HIGH");
    }
  }

  void dispersion_entry(const std::vector<std::string>& lhs, const std::vector<std::string>& rhs) {
    if (lhs.size() != 1 || rhs.empty()) fail("expected 'PARAMETER = DISTRIBUTION ...'");
    if (lhs[0] == "dml_uncertainty") {
      if (spec.dml_uncertainty_line) fail("dml_uncertainty given twice");
      spec.dml_uncertainty = list_words(rhs);
      spec.dml_uncertainty_line = line_no;
      return;
    }
    Dispersion d;
    d.parameter = lhs[0];
    d.line = line_no;
    check_parameter_name(d);
    if (set_distribution(d, rhs)) check_bounds(d);
    spec.parameters.push_back(d);
  }

  void read_line(std::string_view line) {
    const auto hash = comment_start(line);
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) return;
    if (line.front() == '[') {
      section_header(line);
      return;
    }
    if (section != "dispersion" && section != "correlation") {
      if (!other_sections_allowed) fail("entry outside [dispersion] or [correlation]");
      return;
    }
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) fail("expected 'PARAMETER = DISTRIBUTION ...'");
    const auto lhs = words(line.substr(0, eq));
    const auto rhs = words(line.substr(eq + 1));
    if (section == "correlation") {
      correlation_entry(lhs, rhs);
    } else {
      dispersion_entry(lhs, rhs);
    }
  }

  Eigen::Index index_of(const CorrelationPair& p, const std::string& name) const {
    const auto n = static_cast<Eigen::Index>(spec.parameters.size());
    for (Eigen::Index i = 0; i < n; ++i) {
      if (spec.parameters[static_cast<std::size_t>(i)].parameter == name) return i;
    }
    throw CaseError(path + ":" + std::to_string(p.line) + ": " + name +
                    ": not a parameter of [dispersion]");
  }

  void check_not_seed(const CorrelationPair& p, Eigen::Index i, Eigen::Index j) const {
    for (const Eigen::Index k : {i, j}) {
      if (spec.parameters[static_cast<std::size_t>(k)].distribution == Distribution::per_run_seed) {
        throw CaseError(path + ":" + std::to_string(p.line) + ": " +
                        spec.parameters[static_cast<std::size_t>(k)].parameter +
                        ": a per_run seed has no correlation");
      }
    }
  }

  void build_correlation() {
    const auto n = static_cast<Eigen::Index>(spec.parameters.size());
    spec.correlation = Eigen::MatrixXd::Identity(n, n);
    std::vector<std::pair<Eigen::Index, Eigen::Index>> seen;
    for (const CorrelationPair& p : pairs) {
      Eigen::Index i = index_of(p, p.a), j = index_of(p, p.b);
      if (i > j) std::swap(i, j);
      if (std::find(seen.begin(), seen.end(), std::make_pair(i, j)) != seen.end()) {
        throw CaseError(path + ":" + std::to_string(p.line) + ": " + p.a + " " + p.b +
                        ": correlation given twice");
      }
      seen.emplace_back(i, j);
      check_not_seed(p, i, j);
      spec.correlation(i, j) = spec.correlation(j, i) = p.rho;
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(spec.correlation);
    if (llt.info() != Eigen::Success) {
      throw CaseError(path + ": [correlation]: the correlation matrix is not positive definite");
    }
    spec.cholesky = llt.matrixL();
  }
};

}  // namespace

DispersionSpec parse_dispersions(const std::string& text, const std::string& path,
                                 bool other_sections_allowed) {
  DispersionParser parser{path, other_sections_allowed, {}, {}, {}, 0};
  parser.spec.source = path;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++parser.line_no;
    parser.read_line(line);
  }
  parser.build_correlation();
  return std::move(parser.spec);
}

DispersionSpec load_dispersions(const std::string& path, bool other_sections_allowed) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path + ": cannot open the dispersion file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (ss.str().size() > (1u << 20)) throw CaseError(path + ": too large for a dispersion file");
  return parse_dispersions(ss.str(), path, other_sections_allowed);
}

namespace {

void resolve_nominal(Dispersion& d, const std::string& source, const std::string& case_path,
                     const runner::CaseFile& cf) {
  const auto fail = [&](const std::string& m) {
    throw CaseError(source + ":" + std::to_string(d.line) + ": " + d.parameter + ": " + m);
  };
  std::string section, name, key;
  split_parameter(d.parameter, section, name, key);
  const auto value = cf.text(section, key, name);
  if (!value) {
    fail("the case " + case_path +
         " does not give this key, so it has no nominal value (give it in the case or with "
         "--set, in this unit)");
  }
  const runner::KeySchema* schema = runner::find_key(section, key);
  if (schema && schema->kind == runner::ValueKind::integer &&
      d.distribution != Distribution::per_run_seed) {
    fail("an integer key, and a sample is a real number" +
         std::string(d.parameter == "turbulence.seed"
                         ? " (turbulence.seed = per_run gives each run its own seed)"
                         : ""));
  }
  std::string text = *value;
  if (d.component >= 0) {
    d.list_words = words(text);
    if (static_cast<std::size_t>(d.component) >= d.list_words.size()) {
      fail("the case's list \"" + text + "\" has " + std::to_string(d.list_words.size()) +
           " component(s), numbered from 0");
    }
    text = d.list_words[static_cast<std::size_t>(d.component)];
  }
  const auto x = runner::parse_number(text);
  if (!x) {
    fail("the case's value \"" + text + "\" is not one number" +
         (d.component < 0 && words(text).size() > 1
              ? std::string(" (a list: disperse one component, ") + d.parameter + "[0])"
              : std::string(" (keys that are words or integers cannot be dispersed)")));
  }
  d.nominal = *x;
  if (d.distribution == Distribution::truncnormal && !(d.low <= d.nominal && d.nominal <= d.high)) {
    fail("the nominal value " + exact_text(d.nominal) + " is outside [LOW, HIGH]");
  }
}

}  // namespace

void resolve_nominals(DispersionSpec& spec, const std::string& case_path,
                      const std::vector<runner::Override>& overrides) {
  runner::CaseFile cf = runner::CaseFile::load(case_path);
  for (const auto& o : overrides) {
    if (!runner::is_dml_parameter(o.parameter)) {
      cf.set(o.parameter, o.value, o.parameter + " = " + o.value);
    }
  }
  for (Dispersion& d : spec.parameters) {
    if (runner::is_dml_parameter(d.parameter)) continue;  // resolve_dml
    resolve_nominal(d, spec.source, case_path, cf);
  }
}

std::vector<double> sample(const DispersionSpec& spec, std::uint64_t seed, std::uint64_t run) {
  const std::size_t n = spec.parameters.size();
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = spec.parameters[i].nominal;
  if (run == 0) return out;
  Eigen::VectorXd e(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) e[static_cast<Eigen::Index>(i)] = standard_normal(seed, i);
  const Eigen::VectorXd z = spec.cholesky * e;
  for (std::size_t i = 0; i < n; ++i) {
    const Dispersion& d = spec.parameters[i];
    const double zi = z[static_cast<Eigen::Index>(i)];
    switch (d.distribution) {
      case Distribution::normal:
        out[i] = d.nominal + d.sigma * zi;
        break;
      case Distribution::uniform:
        out[i] = d.low + (d.high - d.low) * normal_cdf(zi);
        break;
      case Distribution::truncnormal: {
        // Inverse transform on the truncated CDF, so a correlated draw keeps its rank.
        const double a = normal_cdf((d.low - d.nominal) / d.sigma);
        const double b = normal_cdf((d.high - d.nominal) / d.sigma);
        const double p = std::clamp(a + (b - a) * normal_cdf(zi), 1e-300, 1.0 - 1e-16);
        out[i] = std::clamp(d.nominal + d.sigma * normal_quantile(p), d.low, d.high);
        break;
      }
      case Distribution::per_run_seed:
        out[i] = static_cast<double>(seed >> 11);
        break;
      case Distribution::dml_file:
        // DAVE-ML's normal bounds are spreads below and above the neutral sample (equal when
        // symmetric); a uniform PDF's are the lowest and highest sample.
        out[i] = d.file_uniform ? d.low + (d.high - d.low) * normal_cdf(zi)
                                : d.nominal + zi * (zi < 0.0 ? d.sigma_below : d.sigma_above);
        break;
    }
  }
  return out;
}

std::vector<runner::Override> as_overrides(const DispersionSpec& spec,
                                           const std::vector<double>& values) {
  std::vector<runner::Override> out;
  // Components of one list key become one override of the whole list.
  std::vector<std::pair<std::string, std::vector<std::string>>> lists;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const Dispersion& d = spec.parameters[i];
    if (d.distribution == Distribution::per_run_seed) {
      out.push_back(
          runner::Override{d.parameter, std::to_string(static_cast<std::uint64_t>(values[i]))});
      continue;
    }
    if (d.component < 0) {
      out.push_back(runner::Override{d.parameter, exact_text(values[i])});
      continue;
    }
    const std::string key = d.parameter.substr(0, d.parameter.rfind('['));
    auto it = std::find_if(lists.begin(), lists.end(),
                           [&](const auto& entry) { return entry.first == key; });
    if (it == lists.end()) it = lists.insert(lists.end(), {key, d.list_words});
    it->second[static_cast<std::size_t>(d.component)] = exact_text(values[i]);
  }
  for (const auto& [key, list] : lists) {
    std::string text;
    for (const auto& w : list) text += (text.empty() ? "" : " ") + w;
    out.push_back(runner::Override{key, text});
  }
  return out;
}

}  // namespace gnomon::montecarlo
