#include "linearize/linear_output.hpp"

#include <cstdio>

#include "studies/csv_writer.hpp"
#include "studies/format.hpp"
#include "studies/json_writer.hpp"

namespace gnomon::linearize {
namespace {

using harness::JsonWriter;

void quantities(JsonWriter& j, const char* key, const std::vector<NamedQuantity>& list) {
  j.key(key);
  j.begin_array();
  for (const auto& q : list) {
    j.begin_object();
    j.key("name");
    j.value(q.name);
    j.key("unit");
    j.value(q.unit);
    j.end_object();
  }
  j.end_array();
}

void matrix(JsonWriter& j, const char* key, const Eigen::MatrixXd& a) {
  j.key(key);
  j.begin_array();
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    j.begin_array();
    for (Eigen::Index c = 0; c < a.cols(); ++c) j.value(a(r, c));
    j.end_array();
  }
  j.end_array();
}

void vector(JsonWriter& j, const char* key, const Eigen::VectorXd& v) {
  j.key(key);
  j.begin_array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.value(v[i]);
  j.end_array();
}

void optional_value(JsonWriter& j, const char* key, const std::optional<double>& v) {
  j.key(key);
  if (v) {
    j.value(*v);
  } else {
    j.null();
  }
}

void modes(JsonWriter& j, const std::vector<Mode>& list) {
  j.key("modes");
  j.begin_array();
  for (const Mode& m : list) {
    j.begin_object();
    j.key("name");
    j.value(m.name);
    j.key("eigenvalue");
    j.begin_array();
    j.value(m.eigenvalue.real());
    j.value(m.eigenvalue.imag());
    j.end_array();
    optional_value(j, "damping", m.damping);
    j.key("frequency_rad_s");
    j.value(m.frequency_rad_s);
    optional_value(j, "period_s", m.period_s);
    optional_value(j, "time_to_half_or_double_s", m.time_to_half_or_double_s);
    j.end_object();
  }
  j.end_array();
}

void names(JsonWriter& j, const char* key, const std::vector<std::string>& list) {
  j.key(key);
  j.begin_array();
  for (const auto& n : list) j.value(n);
  j.end_array();
}

void csv_matrix(harness::CsvWriter& w, const char* name, const Eigen::MatrixXd& a,
                const std::vector<NamedQuantity>& rows, const std::vector<NamedQuantity>& cols) {
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const auto& rq = rows[static_cast<std::size_t>(r)];
      const auto& cq = cols[static_cast<std::size_t>(c)];
      w.row({name, rq.name, rq.unit, cq.name, cq.unit, harness::exact(a(r, c))});
    }
  }
}

void csv_vector(harness::CsvWriter& w, const char* name, const Eigen::VectorXd& v,
                const std::vector<NamedQuantity>& rows) {
  for (Eigen::Index r = 0; r < v.size(); ++r) {
    const auto& rq = rows[static_cast<std::size_t>(r)];
    w.row({name, rq.name, rq.unit, "", "", harness::exact(v[r])});
  }
}

std::string text_or_empty(const std::optional<double>& v) {
  return v ? harness::exact(*v) : "";
}

std::string text_or_dash(const char* format, const std::optional<double>& v) {
  return v ? harness::fmt(format, *v) : "-";
}

}  // namespace

std::string to_json(const std::string& case_id, const LinearModel& m, const ModeAnalysis& a) {
  JsonWriter j;
  j.begin_object();
  quantities(j, "states", m.states);
  quantities(j, "inputs", m.inputs);
  quantities(j, "outputs", m.outputs);
  matrix(j, "A", m.A);
  matrix(j, "B", m.B);
  matrix(j, "C", m.C);
  matrix(j, "D", m.D);
  modes(j, a.modes);
  j.key("case");
  j.value(case_id);
  j.key("t_s");
  j.value(m.t_s);
  j.key("at_trim");
  j.value(m.at_trim);
  vector(j, "x0", m.x0);
  vector(j, "xdot0", m.xdot0);
  vector(j, "u0", m.u0);
  vector(j, "z0", m.z0);
  j.key("decoupling");
  j.begin_object();
  j.key("tried");
  j.value(a.aircraft_split);
  j.key("decoupled");
  j.value(a.decoupled);
  j.key("eigenvalue_shift");
  j.value(a.coupling_shift);
  j.key("tolerance");
  j.value(kCouplingTolerance);
  names(j, "longitudinal", a.longitudinal);
  names(j, "lateral", a.lateral);
  j.end_object();
  j.end_object();
  return j.str() + "\n";
}

std::string to_csv(const LinearModel& m, const ModeAnalysis& a) {
  harness::CsvWriter w({"matrix", "row", "row_unit", "column", "column_unit", "value"});
  csv_matrix(w, "A", m.A, m.states, m.states);
  csv_matrix(w, "B", m.B, m.states, m.inputs);
  csv_matrix(w, "C", m.C, m.outputs, m.states);
  csv_matrix(w, "D", m.D, m.outputs, m.inputs);
  csv_vector(w, "x0", m.x0, m.states);
  csv_vector(w, "xdot0", m.xdot0, m.states);
  csv_vector(w, "u0", m.u0, m.inputs);
  csv_vector(w, "z0", m.z0, m.outputs);
  for (const Mode& mode : a.modes) {
    w.row({"mode", mode.name, "", "eigenvalue_re", "1/s", harness::exact(mode.eigenvalue.real())});
    w.row(
        {"mode", mode.name, "", "eigenvalue_im", "rad/s", harness::exact(mode.eigenvalue.imag())});
    w.row({"mode", mode.name, "", "damping", "1", text_or_empty(mode.damping)});
    w.row(
        {"mode", mode.name, "", "frequency_rad_s", "rad/s", harness::exact(mode.frequency_rad_s)});
    w.row({"mode", mode.name, "", "period_s", "s", text_or_empty(mode.period_s)});
    w.row({"mode", mode.name, "", "time_to_half_or_double_s", "s",
           text_or_empty(mode.time_to_half_or_double_s)});
  }
  return w.text();
}

std::string modes_table(const std::string& case_id, const LinearModel& m, const ModeAnalysis& a) {
  std::string s = case_id + ": linear model at t = " + harness::exact(m.t_s) + " s" +
                  (m.at_trim ? " (the trim)" : "") + ", " + std::to_string(m.states.size()) +
                  " states, " + std::to_string(m.inputs.size()) + " inputs, " +
                  std::to_string(m.outputs.size()) + " outputs\n";
  if (a.aircraft_split && (a.longitudinal.empty() || a.lateral.empty())) {
    s += std::string("  ") + (a.lateral.empty() ? "longitudinal" : "lateral-directional") +
         " states only\n";
  } else if (a.aircraft_split) {
    s += std::string("  longitudinal / lateral-directional: ") +
         (a.decoupled ? "decoupled" : "coupled") + " (eigenvalue shift " +
         harness::fmt("%.2e", a.coupling_shift) + ", tolerance " +
         harness::fmt("%.0e", kCouplingTolerance) + ")\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "  %-22s %14s %14s %9s %12s %10s %12s\n", "mode", "Re [1/s]",
                "Im [rad/s]", "damping", "freq [rad/s]", "period [s]", "t1/2|x2 [s]");
  s += line;
  for (const Mode& mode : a.modes) {
    std::snprintf(line, sizeof line, "  %-22s %14.6g %14.6g %9s %12.6g %10s %12s\n",
                  mode.name.c_str(), mode.eigenvalue.real(), mode.eigenvalue.imag(),
                  text_or_dash("%.4f", mode.damping).c_str(), mode.frequency_rad_s,
                  text_or_dash("%.3f", mode.period_s).c_str(),
                  text_or_dash("%.3f", mode.time_to_half_or_double_s).c_str());
    s += line;
  }
  return s;
}

}  // namespace gnomon::linearize
