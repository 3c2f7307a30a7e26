// `gnomon dml check|eval|info`: the DAVE-ML engine at the command line.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/gnomon/commands.hpp"
#include "models/dml/model.hpp"
#include "studies/csv_writer.hpp"
#include "studies/gnuplot.hpp"

namespace gnomon::cli {

namespace {

constexpr int kOk = 0;
constexpr int kFailed = 1;
constexpr int kBadInput = 2;

const char* const kUsage =
    "usage: gnomon dml check FILE...\n"
    "       gnomon dml eval FILE [--internal] NAME=VALUE...   (--all = --internal)\n"
    "       gnomon dml eval FILE [--internal] [NAME=VALUE...] --sweep VAR=FROM:TO:COUNT\n"
    "                [--sweep VAR2=...] --output sweep.csv [--plot sweep.png]\n"
    "       gnomon dml info FILE\n";

int usage_error(const std::string& problem) {
  std::cerr << "gnomon dml: " << problem << "\n" << kUsage;
  return kBadInput;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string units_of(const dml::VariableInfo& v) {
  return v.units.empty() ? "" : " " + v.units;
}

std::string mismatch_text(const dml::CheckMismatch& m) {
  return "'" + m.var_id + "' expected " + number(m.expected) + ", found " + number(m.found) +
         " (tol " + number(m.tol) + ")";
}

int check(const std::vector<std::string>& files) {
  if (files.empty()) return usage_error("check needs at least one FILE");
  for (const std::string& f : files) {
    if (f.starts_with("--")) return usage_error("unknown option '" + f + "'");
  }
  int status = kOk;
  for (const std::string& file : files) {
    try {
      const dml::Model m = dml::Model::load(file);
      const auto shots = m.run_check_cases();
      std::size_t passed = 0, internal = 0;
      double worst = 0.0;
      std::string worst_var;
      std::cout << file << ": " << shots.size() << " check case(s)\n";
      for (const dml::CheckShot& s : shots) {
        passed += s.passed;
        internal += s.internal_checked;
        if (!s.worst_var.empty() && (worst_var.empty() || s.worst_ratio > worst)) {
          worst = s.worst_ratio;
          worst_var = s.worst_var + " in '" + s.name + "'";
        }
        std::cout << "  " << (s.passed ? "PASS" : "FAIL") << "  " << s.name;
        if (!s.worst_var.empty()) {
          std::cout << "  (worst " << s.worst_var << ": |error| " << number(s.worst_deviation)
                    << " vs tol " << number(s.worst_tol) << ")";
        }
        std::cout << "\n";
        // The earliest computed internal value that disagrees is where to start looking.
        if (s.internal_failed) {
          std::cout << "        first internal value out of tolerance: "
                    << mismatch_text(s.first_bad_internal) << "\n";
        } else if (s.output_failed) {
          std::cout << "        internal values agree; first output out of tolerance: "
                    << mismatch_text(s.first_bad_output) << "\n";
        }
      }
      if (shots.empty()) {
        std::cout << "  no check data: nothing to check, counted as a pass\n";
      } else {
        std::cout << "  " << passed << "/" << shots.size() << " passed, " << internal
                  << " internal value(s) checked, largest |found - expected|/tol " << number(worst)
                  << " (" << worst_var << ")\n";
      }
      if (passed != shots.size() && status == kOk) status = kFailed;
    } catch (const dml::LoadError& e) {
      std::cerr << e.what() << "\n";
      status = kBadInput;
    }
  }
  return status;
}

// A variable may be named by varID or by its name attribute.
std::optional<std::size_t> find_variable(const dml::Model& m, std::string_view key) {
  if (m.has(key)) return m.index(key);
  for (std::size_t i = 0; i < m.variables().size(); ++i) {
    if (m.variables()[i].name == key) return i;
  }
  return std::nullopt;
}

std::optional<double> parse_number(std::string_view text) {
  double value = 0.0;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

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

// The input a NAME names, or a one-line error.
std::optional<std::size_t> settable(const dml::Model& m, const std::string& file,
                                    const std::string& key, const char* what) {
  const auto index = find_variable(m, key);
  if (!index) {
    std::cerr << "gnomon dml eval: " << what << ": " << file << " has no variable '" << key
              << "'\n";
    return std::nullopt;
  }
  if (!m.variables()[*index].is_input) {
    std::cerr << "gnomon dml eval: " << what << ": '" << key << "' is computed by " << file
              << " and cannot be set\n";
    return std::nullopt;
  }
  return index;
}

bool parse_sweep(const dml::Model& m, const std::string& file, const std::string& spec,
                 Sweep& out) {
  const auto fail = [&](const std::string& why) {
    std::cerr << "gnomon dml eval: --sweep '" << spec << "': " << why << "\n";
    return false;
  };
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) return fail("expected VAR=FROM:TO:COUNT");
  const std::string rest = spec.substr(eq + 1);
  const auto c1 = rest.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  if (c2 == std::string::npos) return fail("expected VAR=FROM:TO:COUNT");
  const auto index = settable(m, file, spec.substr(0, eq), "--sweep");
  if (!index) return false;
  const auto from = parse_number(std::string_view(rest).substr(0, c1));
  const auto to = parse_number(std::string_view(rest).substr(c1 + 1, c2 - c1 - 1));
  const auto count = parse_number(std::string_view(rest).substr(c2 + 1));
  if (!from || !to) return fail("FROM and TO must be finite numbers");
  if (!count || *count < 1 || *count != std::floor(*count) || *count > kMaxSweepPoints) {
    return fail("COUNT must be a whole number from 1 to " + std::to_string(kMaxSweepPoints));
  }
  out = {*index, *from, *to, static_cast<std::size_t>(*count)};
  return true;
}

// Every point of the sweeps' grid (the first swept variable fastest) to a CSV, and a plot of
// each printed variable against the first swept one, one line per value of the others.
int run_sweep(const dml::Model& m, const EvalOptions& opt, std::vector<double> base,
              const std::vector<std::size_t>& shown) {
  std::size_t total = 1;
  for (const Sweep& s : opt.sweeps) {
    if (total > kMaxSweepPoints / s.count) {
      std::cerr << "gnomon dml eval: the sweeps have more than " << kMaxSweepPoints << " points\n";
      return kBadInput;
    }
    total *= s.count;
  }
  std::vector<std::string> header;
  for (const Sweep& s : opt.sweeps) header.push_back(m.variables()[s.var].var_id);
  for (const std::size_t i : shown) header.push_back(m.variables()[i].var_id);
  harness::CsvWriter csv(header);
  std::string rows;
  const std::size_t n0 = opt.sweeps.front().count;
  std::vector<double> v = base;
  for (std::size_t k = 0; k < total; ++k) {
    v = base;
    std::size_t rest = k;
    std::vector<std::string> cells;
    for (const Sweep& s : opt.sweeps) {
      v[s.var] = s.at(rest % s.count);
      rest /= s.count;
    }
    m.evaluate(v);
    for (const Sweep& s : opt.sweeps) cells.push_back(number(v[s.var]));
    for (const std::size_t i : shown) cells.push_back(number(v[i]));
    csv.row(cells);
    if (k > 0 && k % n0 == 0) rows += "\n\n";  // a new gnuplot data set per other-sweep value
    for (std::size_t c = 0; c < cells.size(); ++c) rows += (c ? " " : "") + cells[c];
    rows += "\n";
  }
  try {
    csv.write(opt.output);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "wrote " << opt.output << " (" << total << " point(s), " << shown.size()
            << " variable(s))\n";
  if (opt.plot.empty()) return kOk;
  const harness::Gnuplot gnuplot;
  if (!gnuplot.available()) {
    std::cout << harness::kGnuplotMissing << "\n";
    return kOk;
  }
  const std::size_t sets = total / n0;
  const int panels = static_cast<int>(shown.size());
  const int cols = panels > 1 ? 2 : 1;
  const int grid_rows = (panels + cols - 1) / cols;
  harness::PlotScript script;
  script.begin_png(opt.plot, 500 * cols, 40 + 300 * grid_rows);
  script.datablock("sweep", rows);
  const std::string x = m.variables()[opt.sweeps.front().var].var_id;
  script << "set grid\nset key outside right top\nset multiplot layout "
         << std::to_string(grid_rows) << "," << std::to_string(cols) << " title "
         << harness::gp_quote(m.path()) << "\n";
  for (int p = 0; p < panels; ++p) {
    const std::size_t col = opt.sweeps.size() + static_cast<std::size_t>(p) + 1;
    script << "set xlabel " << harness::gp_quote(x) << "\nset ylabel "
           << harness::gp_quote(header[col - 1]) << "\nplot ";
    for (std::size_t set = 0; set < sets; ++set) {
      std::string title;
      std::size_t rest = set;
      for (std::size_t k = 1; k < opt.sweeps.size(); ++k) {
        const Sweep& s = opt.sweeps[k];
        title += (title.empty() ? "" : ", ") + m.variables()[s.var].var_id + "=" +
                 number(s.at(rest % s.count));
        rest /= s.count;
      }
      script << (set ? ", " : "") << "$sweep index " << std::to_string(set)
             << " using 1:" << std::to_string(col) << " "
             << harness::line_style(static_cast<int>(set % 12))
             << (title.empty() ? " notitle" : " title " + harness::gp_quote(title));
    }
    script << "\n";
  }
  script << "unset multiplot\n";
  std::string error;
  if (!gnuplot.render(script, &error)) {
    std::cerr << "gnomon dml eval: --plot " << opt.plot << ": " << error << "\n";
    return kBadInput;
  }
  std::cout << "wrote " << opt.plot << "\n";
  return kOk;
}

int eval(const std::vector<std::string>& args) {
  EvalOptions opt;
  std::vector<std::string> rest, sweep_specs;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    const auto value = [&](const char* name) -> const std::string* {
      if (k + 1 >= args.size()) return nullptr;
      (void)name;
      return &args[++k];
    };
    if (a == "--internal" || a == "--all") {
      opt.internal = true;
    } else if (a == "--sweep" || a == "--output" || a == "--plot") {
      const std::string* v = value(a.c_str());
      if (!v) return usage_error(a + " needs a value");
      if (a == "--sweep") sweep_specs.push_back(*v);
      if (a == "--output") opt.output = *v;
      if (a == "--plot") opt.plot = *v;
    } else if (a.starts_with("--")) {
      return usage_error("unknown option '" + a + "'");
    } else {
      rest.push_back(a);
    }
  }
  if (rest.empty()) return usage_error("eval needs a FILE");
  if (!sweep_specs.empty() && opt.output.empty()) return usage_error("--sweep needs --output");
  if (sweep_specs.empty() && !opt.output.empty()) return usage_error("--output needs --sweep");
  if (!opt.plot.empty() && sweep_specs.empty()) return usage_error("--plot needs --sweep");
  const std::string& file = rest.front();
  try {
    const dml::Model m = dml::Model::load(file);
    std::vector<double> v = m.initial_values<double>();
    std::vector<bool> given(v.size(), false);  // a second NAME=VALUE would silently win
    for (std::size_t k = 1; k < rest.size(); ++k) {
      const std::string& arg = rest[k];
      const auto eq = arg.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::cerr << "gnomon dml eval: expected NAME=VALUE, got '" << arg << "'\n";
        return kBadInput;
      }
      const std::string key = arg.substr(0, eq), text = arg.substr(eq + 1);
      const auto index = settable(m, file, key, "NAME=VALUE");
      if (!index) return kBadInput;
      const auto value = parse_number(text);
      if (!value) {
        std::cerr << "gnomon dml eval: value of '" << key << "' is not a number: '" << text
                  << "'\n";
        return kBadInput;
      }
      if (given[*index]) {
        std::cerr << "gnomon dml eval: '" << key << "' is given twice\n";
        return kBadInput;
      }
      given[*index] = true;
      v[*index] = *value;
    }
    std::vector<std::size_t> shown;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (opt.internal || m.variables()[i].is_output) shown.push_back(i);
    }
    if (!sweep_specs.empty()) {
      for (const std::string& spec : sweep_specs) {
        Sweep s;
        if (!parse_sweep(m, file, spec, s)) return kBadInput;
        for (const Sweep& other : opt.sweeps) {
          if (other.var == s.var) {
            std::cerr << "gnomon dml eval: --sweep '" << spec << "': '"
                      << m.variables()[s.var].var_id << "' is swept twice\n";
            return kBadInput;
          }
        }
        opt.sweeps.push_back(s);
      }
      std::vector<std::size_t> columns;
      for (const std::size_t i : shown) {
        bool swept = false;
        for (const Sweep& s : opt.sweeps) swept = swept || s.var == i;
        if (!swept) columns.push_back(i);
      }
      return run_sweep(m, opt, v, columns);
    }
    m.evaluate(v);
    for (const std::size_t i : shown) {
      const dml::VariableInfo& var = m.variables()[i];
      std::cout << var.var_id << " = " << number(v[i]) << units_of(var) << "\n";
    }
    return kOk;
  } catch (const dml::LoadError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
}

int info(const std::vector<std::string>& args) {
  if (args.size() != 1) return usage_error("info needs exactly one FILE");
  try {
    const dml::Model m = dml::Model::load(args.front());
    const dml::FileHeader& h = m.header();
    std::cout << args.front() << "\n  name: " << h.name << "\n  version: " << h.file_version
              << "\n  created: " << h.creation_date << "\n  variables: " << m.variables().size()
              << ", check cases: " << m.check_case_count() << "\n  inputs:\n";
    for (const std::size_t i : m.declared_inputs()) {
      const dml::VariableInfo& v = m.variables()[i];
      std::cout << "    " << v.var_id << " (" << v.name << ")" << units_of(v) << ", initial "
                << number(v.initial_value) << (v.is_control ? ", control" : "")
                << (v.is_disturbance ? ", disturbance" : "") << "\n";
    }
    std::cout << "  outputs:\n";
    for (const std::size_t i : m.outputs()) {
      const dml::VariableInfo& v = m.variables()[i];
      std::cout << "    " << v.var_id << " (" << v.name << ")" << units_of(v) << "\n";
    }
    // isState/isStateDeriv mark the variables a linear model is built around.
    const auto flagged = [&](const char* title, bool dml::VariableInfo::*flag) {
      std::string list;
      for (const dml::VariableInfo& v : m.variables()) {
        if (v.*flag) list += " " + v.var_id;
      }
      if (!list.empty()) std::cout << "  " << title << ":" << list << "\n";
    };
    flagged("states", &dml::VariableInfo::is_state);
    flagged("state derivatives", &dml::VariableInfo::is_state_deriv);
    flagged("standard AIAA names", &dml::VariableInfo::is_std_aiaa);
    std::cout << "  tables: " << m.tables().size() << "\n";
    for (const dml::TableInfo& t : m.tables()) {
      std::cout << "    " << t.output << " = " << t.id << "(";
      for (std::size_t k = 0; k < t.inputs.size(); ++k) {
        std::cout << (k ? ", " : "") << t.inputs[k];
        if (!t.ungridded) std::cout << "[" << t.dims[k] << "]";
      }
      std::cout << ")"
                << (t.ungridded ? ", ungridded, " + std::to_string(t.dims[0]) + " points" : "")
                << "\n";
    }
    if (!h.description.empty()) std::cout << "  description: " << h.description << "\n";
    for (const std::string& a : h.authors) std::cout << "  author: " << a << "\n";
    for (const dml::Reference& r : h.references) {
      std::cout << "  reference " << r.ref_id << ": " << r.author << ", \"" << r.title << "\", "
                << r.date << (r.accession.empty() ? "" : ", " + r.accession)
                << (r.href.empty() ? "" : ", " + r.href) << "\n";
    }
    for (const dml::ModificationRecord& r : h.modifications) {
      std::cout << "  modification " << r.mod_id
                << (r.ref_id.empty() ? "" : " (ref " + r.ref_id + ")") << ": " << r.author
                << (r.description.empty() ? "" : ": " + r.description) << "\n";
    }
    std::cout << "  provenance: " << m.provenances().size() << "\n";
    for (const dml::Provenance& p : m.provenances()) {
      std::cout << "    " << p.owner << (p.prov_id.empty() ? "" : " [" + p.prov_id + "]") << ": "
                << p.author << (p.creation_date.empty() ? "" : ", " + p.creation_date);
      for (const std::string& d : p.document_refs) std::cout << ", doc " << d;
      for (const std::string& d : p.modification_refs) std::cout << ", mod " << d;
      std::cout << "\n";
    }
    const auto& params = m.uncertain_parameters();
    std::cout << "  uncertain parameters: " << params.size() << "\n";
    for (const dml::UncertainParameter& p : params) {
      using Pdf = dml::UncertainParameter::Pdf;
      using Effect = dml::UncertainParameter::Effect;
      const char* effect = p.effect == Effect::kAdditive         ? "additive"
                           : p.effect == Effect::kMultiplicative ? "multiplicative"
                           : p.effect == Effect::kPercentage     ? "percentage"
                                                                 : "absolute";
      std::cout << "    " << p.name << ": ";
      if (p.pdf == Pdf::kNormal) {
        std::cout << "normal, " << number(p.num_sigmas) << " sigma = -" << number(p.lower) << "/+"
                  << number(p.upper);
      } else {
        std::cout << "uniform [" << number(p.lower) << ", " << number(p.upper) << "]";
      }
      std::cout << ", " << effect << ", nominal " << number(p.nominal) << "\n";
    }
    const dml::Correlation& c = m.correlation();
    for (std::size_t i = 0; i < c.members.size(); ++i) {
      for (std::size_t j = i + 1; j < c.members.size(); ++j) {
        const double r = c.matrix[i * c.members.size() + j];
        if (r != 0.0) {
          std::cout << "    correlation " << c.members[i] << " ~ " << c.members[j] << ": "
                    << number(r) << "\n";
        }
      }
    }
    return kOk;
  } catch (const dml::LoadError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace

int cmd_dml(const std::vector<std::string>& args) {
  if (args.empty()) return usage_error("missing subcommand");
  const std::string& sub = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (sub == "check") return check(rest);
  if (sub == "eval") return eval(rest);
  if (sub == "info") return info(rest);
  if (sub == "--help" || sub == "-h" || sub == "help") {
    std::cout << kUsage;
    return kOk;
  }
  return usage_error("unknown subcommand '" + sub + "'");
}

}  // namespace gnomon::cli
