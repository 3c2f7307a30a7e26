// gnomon.Result: a run's rows as NumPy arrays (views into one row-major buffer the Result
// owns), its events, statistics and the CSV the CLI would write.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <string_view>

#include "python/src/bindings.hpp"
#include "simulator/output_file.hpp"

namespace gnomon::python {

std::size_t Result::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw py::key_error("no column '" + name + "' in the result of " + case_id +
                      " (see Result.columns)");
}

std::string column_unit(const std::string& column) {
  if (column == "time") return "s";
  // The units the column names of simulator/output_columns.cpp and the vehicles' extras use,
  // longest first so "ft_s" is not read as "s".
  static constexpr std::array<std::string_view, 26> kUnits = {
      "slug_ft3", "lbf_ft2", "kg_m3", "kg_m2", "ft_min", "deg_s", "rad_s", "nmi_h", "ft_s2",
      "m_s2",     "ftlbf",   "ft_s",  "m_s",   "dgR",    "deg",   "rad",   "lbf",   "pct",
      "Pa",       "Nm",      "kg",    "ft",    "m",      "K",     "N",     "s"};
  std::string_view name = column;
  // A vector component or axis follows the unit (gePosition_ft_X, eulerAngle_deg_Yaw); N is
  // both an axis (aero_bodyMoment_ftlbf_N) and a unit (thrust_N), told apart by what precedes.
  for (std::string_view axis : {"_X", "_Y", "_Z", "_Roll", "_Pitch", "_Yaw", "_L", "_M", "_N"}) {
    if (name.ends_with(axis)) {
      const std::string_view rest = name.substr(0, name.size() - axis.size());
      for (std::string_view u : kUnits) {
        if (rest.ends_with(std::string("_") + std::string(u))) return std::string(u);
      }
    }
  }
  for (std::string_view u : kUnits) {
    if (name.ends_with(std::string("_") + std::string(u))) return std::string(u);
  }
  return "";
}

namespace {

py::array_t<double> column_array(const std::shared_ptr<Result>& r, std::size_t i) {
  const auto n = static_cast<py::ssize_t>(r->columns.size());
  py::array_t<double> a({static_cast<py::ssize_t>(r->rows)},
                        {static_cast<py::ssize_t>(sizeof(double)) * n}, r->values.data() + i,
                        py::cast(r));
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::dict stats_dict(const Result& r) {
  const auto& s = r.summary.result.stats;
  py::dict d;
  d["solver"] = r.solver;
  d["rtol"] = r.rtol;
  d["atol"] = r.atol;
  d["steps"] = s.steps;
  d["rhs_evals"] = s.rhs_evals;
  d["jac_evals"] = s.jac_evals;
  d["linear_setups"] = s.linear_setups;
  d["linear_solves"] = s.linear_solves;
  d["newton_iters"] = s.newton_iters;
  d["newton_conv_fails"] = s.newton_conv_fails;
  d["error_test_fails"] = s.error_test_fails;
  d["root_evals"] = s.root_evals;
  d["max_quaternion_norm_error"] = s.max_quaternion_norm_error;
  d["solver_warnings"] = s.solver_warnings;
  d["first_solver_warning"] =
      s.solver_warnings > 0 ? py::object(py::str(s.first_solver_warning)) : py::none();
  d["events"] = r.summary.result.num_events;
  d["rows"] = r.rows;
  d["wall_time_s"] = r.summary.wall_time_s;
  return d;
}

void write_csv(const Result& r, const std::string& path) {
  py::gil_scoped_release release;
  runner::AtomicOutputFile out(path);
  std::string text;
  runner::append_csv_header(text, r.columns);
  const std::size_t n = r.columns.size();
  for (std::size_t k = 0; k < r.rows; ++k) {
    runner::append_csv_row(text, std::span<const double>(r.values.data() + k * n, n));
    if (text.size() > (1 << 16)) {
      out.write(text);
      text.clear();
    }
  }
  out.write(text);
  out.commit();
}

}  // namespace

void register_result(py::module_& m) {
  py::class_<Result, std::shared_ptr<Result>>(
      m, "Result",
      "The rows of one run in NASA's columns and units (the columns `gnomon run --units nasa`\n"
      "writes), with its events and solver statistics. res[\"altitudeMsl_ft\"] and res.time are\n"
      "read-only float64 arrays that share the Result's memory. Made by run().")
      .def_property_readonly(
          "case_id", [](const Result& r) { return r.case_id; }, "The case that was run.")
      .def_property_readonly(
          "columns", [](const Result& r) { return r.columns; },
          "Column names in output order: time, NASA's columns, then the vehicle's extras.")
      .def_property_readonly(
          "units",
          [](const Result& r) {
            py::dict d;
            for (const auto& c : r.columns) d[py::str(c)] = column_unit(c);
            return d;
          },
          "Column -> unit, as the name writes it: \"ft\", \"ft_s\" (ft/s), \"deg_s\", \"nmi_h\"\n"
          "(knots), \"dgR\" (degrees Rankine), \"slug_ft3\", \"\" for a pure number (mach).")
      .def_property_readonly(
          "time", [](const std::shared_ptr<Result>& r) { return column_array(r, 0); },
          "Output times, s (float64 array, one per row).")
      .def(
          "__getitem__",
          [](const std::shared_ptr<Result>& r, const std::string& name) {
            return column_array(r, r->column_index(name));
          },
          py::arg("column"), "res[column] -> float64 array of that column; KeyError if absent.")
      .def(
          "__contains__",
          [](const Result& r, const std::string& name) {
            for (const auto& c : r.columns) {
              if (c == name) return true;
            }
            return false;
          },
          "Whether the result has that column.")
      .def(
          "__len__", [](const Result& r) { return r.rows; }, "The number of rows.")
      .def_property_readonly(
          "data",
          [](const std::shared_ptr<Result>& r) {
            const auto n = static_cast<py::ssize_t>(r->columns.size());
            py::array_t<double> a({static_cast<py::ssize_t>(r->rows), n},
                                  {static_cast<py::ssize_t>(sizeof(double)) * n,
                                   static_cast<py::ssize_t>(sizeof(double))},
                                  r->values.data(), py::cast(r));
            py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
            return a;
          },
          "All rows as a read-only (rows, columns) float64 array, in the order of columns.")
      .def_property_readonly(
          "events",
          [](const Result& r) {
            py::list out;
            for (const auto& e : r.summary.result.log)
              out.append(py::make_tuple(e.t, e.name, e.note));
            return out;
          },
          "The event log as a list of (time_s, name, description), in the order they fired.")
      .def_property_readonly("stats", &stats_dict,
                             "Solver statistics (the fields of `gnomon run --stats`): steps,\n"
                             "rhs_evals, jac_evals, linear_setups, linear_solves, newton_iters,\n"
                             "newton_conv_fails, error_test_fails, root_evals,\n"
                             "max_quaternion_norm_error, solver_warnings, first_solver_warning,\n"
                             "events, rows, wall_time_s, and the solver, rtol and atol.")
      .def_property_readonly(
          "complete", [](const Result& r) { return r.complete; },
          "False for the partial result a SolverError carries.")
      .def_property_readonly(
          "stopped", [](const Result& r) { return r.summary.result.stopped; },
          "Whether a [stop] condition ended the run before its end time.")
      .def_property_readonly(
          "stop_reason", [](const Result& r) { return r.summary.result.stop_reason; },
          "The stop condition that ended the run (\"\" if none).")
      .def_property_readonly(
          "wall_time_s", [](const Result& r) { return r.summary.wall_time_s; },
          "Wall time of the C++ run, s.")
      .def("write_csv", &write_csv, py::arg("path"),
           "write_csv(path)\n\n"
           "Writes the rows as `gnomon run CASE --units nasa -o path` does, with the same writer:\n"
           "the file is byte for byte the CLI's, every number in the shortest form that reads\n"
           "back to the same double. The file appears whole or not at all.")
      .def(
          "to_pandas",
          [](const std::shared_ptr<Result>& r) {
            py::module_ pd;
            try {
              pd = py::module_::import("pandas");
            } catch (py::error_already_set& e) {
              if (!e.matches(PyExc_ImportError)) throw;
              PyErr_SetString(PyExc_ImportError,
                              "Result.to_pandas() needs pandas (Debian: apt install "
                              "python3-pandas); Result.data and Result.columns work without it");
              throw py::error_already_set();
            }
            py::dict cols;
            for (std::size_t i = 0; i < r->columns.size(); ++i) {
              cols[py::str(r->columns[i])] = column_array(r, i).attr("copy")();
            }
            return pd.attr("DataFrame")(cols);
          },
          "A pandas DataFrame with one column per output column (copies). ImportError with\n"
          "what to install when pandas is missing.")
      .def("__repr__", [](const Result& r) {
        return "<gnomon.Result " + r.case_id + ": " + std::to_string(r.rows) + " rows x " +
               std::to_string(r.columns.size()) + " columns, " + r.solver +
               (r.complete ? "" : ", partial") + ">";
      });
}

}  // namespace gnomon::python
