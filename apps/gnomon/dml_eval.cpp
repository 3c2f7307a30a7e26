// `gnomon dml eval FILE [NAME=VALUE...] [--sweep ...]`: a model's outputs at given inputs.
#include <charconv>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "apps/gnomon/dml_command.hpp"
#include "apps/gnomon/dml_sweep.hpp"

namespace gnomon::cli::dml_command {

namespace {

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

// The command line split into options, the FILE and its NAME=VALUE arguments, and the
// --sweep specs (parsed once the model is loaded).
struct EvalCommand {
  EvalOptions opt;
  std::vector<std::string> rest, sweep_specs;
};

// The usage error's status when the options do not go together, else nothing.
std::optional<int> check_eval_command(const EvalCommand& cmd) {
  const bool sweeping = !cmd.sweep_specs.empty();
  if (cmd.rest.empty()) return usage_error("eval needs a FILE");
  if (sweeping && cmd.opt.output.empty()) return usage_error("--sweep needs --output");
  if (!sweeping && !cmd.opt.output.empty()) return usage_error("--output needs --sweep");
  if (!cmd.opt.plot.empty() && !sweeping) return usage_error("--plot needs --sweep");
  return std::nullopt;
}

// The parsed command line, or the exit status of a usage error.
std::variant<EvalCommand, int> parse_eval_args(const std::vector<std::string>& args) {
  EvalCommand cmd;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--internal" || a == "--all") {
      cmd.opt.internal = true;
    } else if (a == "--sweep" || a == "--output" || a == "--plot") {
      if (k + 1 >= args.size()) return usage_error(a + " needs a value");
      const std::string& v = args[++k];
      if (a == "--sweep") cmd.sweep_specs.push_back(v);
      if (a == "--output") cmd.opt.output = v;
      if (a == "--plot") cmd.opt.plot = v;
    } else if (a.starts_with("--")) {
      return usage_error("unknown option '" + a + "'");
    } else {
      cmd.rest.push_back(a);
    }
  }
  if (const auto status = check_eval_command(cmd)) return *status;
  return cmd;
}

// The NAME=VALUE arguments (rest[1...]) into v; false after a one-line error.
bool apply_settings(const dml::Model& m, const std::vector<std::string>& rest,
                    std::vector<double>& v) {
  const std::string& file = rest.front();
  std::vector<bool> given(v.size(), false);  // a second NAME=VALUE would silently win
  for (std::size_t k = 1; k < rest.size(); ++k) {
    const std::string& arg = rest[k];
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "gnomon dml eval: expected NAME=VALUE, got '" << arg << "'\n";
      return false;
    }
    const std::string key = arg.substr(0, eq), text = arg.substr(eq + 1);
    const auto index = settable(m, file, key, "NAME=VALUE");
    if (!index) return false;
    const auto value = parse_number(text);
    if (!value) {
      std::cerr << "gnomon dml eval: value of '" << key << "' is not a number: '" << text << "'\n";
      return false;
    }
    if (given[*index]) {
      std::cerr << "gnomon dml eval: '" << key << "' is given twice\n";
      return false;
    }
    given[*index] = true;
    v[*index] = *value;
  }
  return true;
}

// The --sweep specs into opt.sweeps; false after a one-line error.
bool parse_sweeps(const dml::Model& m, const std::string& file,
                  const std::vector<std::string>& specs, EvalOptions& opt) {
  for (const std::string& spec : specs) {
    Sweep s;
    if (!parse_sweep(m, file, spec, s)) return false;
    for (const Sweep& other : opt.sweeps) {
      if (other.var == s.var) {
        std::cerr << "gnomon dml eval: --sweep '" << spec << "': '" << m.variables()[s.var].var_id
                  << "' is swept twice\n";
        return false;
      }
    }
    opt.sweeps.push_back(s);
  }
  return true;
}

// The shown variables that are not swept: the swept ones lead each CSV row already.
std::vector<std::size_t> unswept(const std::vector<std::size_t>& shown,
                                 const std::vector<Sweep>& sweeps) {
  std::vector<std::size_t> columns;
  for (const std::size_t i : shown) {
    bool swept = false;
    for (const Sweep& s : sweeps) swept = swept || s.var == i;
    if (!swept) columns.push_back(i);
  }
  return columns;
}

int eval_model(EvalCommand& cmd) {
  const std::string& file = cmd.rest.front();
  const dml::Model m = dml::Model::load(file);
  std::vector<double> v = m.initial_values<double>();
  if (!apply_settings(m, cmd.rest, v)) return kBadInput;
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (cmd.opt.internal || m.variables()[i].is_output) shown.push_back(i);
  }
  if (!cmd.sweep_specs.empty()) {
    if (!parse_sweeps(m, file, cmd.sweep_specs, cmd.opt)) return kBadInput;
    return run_sweep(m, cmd.opt, v, unswept(shown, cmd.opt.sweeps));
  }
  m.evaluate(v);
  for (const std::size_t i : shown) {
    const dml::VariableInfo& var = m.variables()[i];
    std::cout << var.var_id << " = " << number(v[i]) << units_of(var) << "\n";
  }
  return kOk;
}

}  // namespace

int eval(const std::vector<std::string>& args) {
  auto parsed = parse_eval_args(args);
  if (const int* status = std::get_if<int>(&parsed)) return *status;
  try {
    return eval_model(std::get<EvalCommand>(parsed));
  } catch (const dml::LoadError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
}

}  // namespace gnomon::cli::dml_command
