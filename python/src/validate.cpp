// gnomon.validate(): a run scored against the NESC participants with the library
// `gnomon validate CASE --input FILE` uses (validation/compare.hpp).
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>
#include <sstream>

#include "python/src/bindings.hpp"
#include "scenario/validate_case.hpp"
#include "validation/compare.hpp"
#include "validation/table.hpp"

namespace gnomon::python {
namespace {

const char* verdict_name(validation::Verdict v) {
  switch (v) {
    case validation::Verdict::inside:
      return "inside";
    case validation::Verdict::outside:
      return "outside";
    case validation::Verdict::not_decided:
      return "not_decided";
    case validation::Verdict::incomplete:
      return "incomplete";
  }
  return "outside";
}

validation::Table table_of(const Result& r) {
  validation::Table t;
  t.source = "gnomon " + r.case_id + " (" + r.solver + ")";
  t.names = r.columns;
  const std::size_t n = r.columns.size();
  t.columns.assign(n, std::vector<double>(r.rows));
  for (std::size_t k = 0; k < r.rows; ++k) {
    for (std::size_t i = 0; i < n; ++i) t.columns[i][k] = r.values[k * n + i];
  }
  return t;
}

validation::Report validate(const py::object& ours, const Case& c,
                            const std::optional<std::string>& reference) {
  const std::string ref = reference.value_or(c.scenario->reference_id);
  validation::Table table;
  if (py::isinstance<Result>(ours)) {
    table = table_of(*ours.cast<std::shared_ptr<Result>>());
  } else if (py::isinstance<py::str>(ours) || py::hasattr(ours, "__fspath__")) {
    const std::string path = py::module_::import("os").attr("fspath")(ours).cast<std::string>();
    py::gil_scoped_release release;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw FileMissing(path + ": no such file", path);
    table = validation::read_csv(path);
  } else {
    throw py::type_error("validate(): expected a Result or the path of a CSV, got " +
                         std::string(py::str(py::type::of(ours).attr("__name__"))));
  }
  py::gil_scoped_release release;
  return validation::compare(ref, table, runner::participants(ref));
}

}  // namespace

void register_validate(py::module_& m) {
  py::class_<validation::ColumnResult>(
      m, "ColumnScore",
      "One column of a validation: our trajectory against the participants' envelope.")
      .def_readonly("column", &validation::ColumnResult::column, "NASA column name.")
      .def_readonly("key", &validation::ColumnResult::key, "Whether it decides the verdict.")
      .def_readonly("r", &validation::ColumnResult::r,
                    "max over the grid of |ours - median| / max(running spread, floor).")
      .def_readonly("t_worst_s", &validation::ColumnResult::t_worst, "Where r is reached, s.")
      .def_readonly("r_w", &validation::ColumnResult::r_w,
                    "As r, over the largest spread within t +- 5 s.")
      .def_readonly("t_worst_w_s", &validation::ColumnResult::t_worst_w, "Where r_w is reached.")
      .def_readonly("inside_fraction", &validation::ColumnResult::inside_fraction,
                    "Share of grid points where ours lies within [min, max] of the participants.")
      .def_readonly("max_error", &validation::ColumnResult::max_error,
                    "max |ours - median|, in the column's unit.")
      .def_readonly("max_spread", &validation::ColumnResult::max_spread,
                    "Largest participants' max - min, in the column's unit.")
      .def_readonly("participants", &validation::ColumnResult::participants,
                    "Participant files that have this column.")
      .def("__repr__", [](const validation::ColumnResult& c) {
        return "<gnomon.ColumnScore " + c.column + ": r " + validation::ratio_text(c.r) + ", r_w " +
               validation::ratio_text(c.r_w) + ">";
      });

  py::class_<validation::Report>(
      m, "Validation",
      "A trajectory scored against the participants of a NESC data set, as `gnomon validate`\n"
      "prints it: one ColumnScore per compared column and the verdict. Made by validate().")
      .def_readonly("case_id", &validation::Report::case_id, "The reference data set.")
      .def_readonly("columns", &validation::Report::columns, "ColumnScore per column, key first.")
      .def_property_readonly(
          "table",
          [](const validation::Report& r) {
            py::list out;
            for (const auto& c : r.columns) {
              py::dict d;
              d["column"] = c.column;
              d["key"] = c.key;
              d["judged"] = r.judged(c);
              d["r"] = c.r;
              d["r_w"] = c.r_w;
              d["inside_fraction"] = c.inside_fraction;
              d["participants"] = c.participants;
              out.append(d);
            }
            return out;
          },
          "The per-column table as a list of dicts (column, key, judged, r, r_w,\n"
          "inside_fraction, participants), e.g. for pandas.DataFrame(v.table).")
      .def_property_readonly(
          "verdict", [](const validation::Report& r) { return verdict_name(r.verdict()); },
          "\"inside\", \"outside\", \"not_decided\" (a single participant: case 17) or\n"
          "\"incomplete\" (our run does not cover the compared span).")
      .def_property_readonly(
          "verdict_text", [](const validation::Report& r) { return validation::verdict_text(r); },
          "The verdict line, e.g. \"INSIDE the envelope (max key r = 0.734 on ...)\".")
      .def_property_readonly(
          "inside", [](const validation::Report& r) { return r.inside(); },
          "Complete and r <= 1 on every judged key column.")
      .def_property_readonly(
          "max_key_r", [](const validation::Report& r) { return r.max_key_r(); },
          "Max r over the judged key columns (NaN if none is judged).")
      .def_readonly("complete", &validation::Report::complete,
                    "Our trajectory covers every grid point up to t_end_s.")
      .def_readonly("t_end_s", &validation::Report::t_end, "Last compared time, s.")
      .def_readonly("notes", &validation::Report::notes, "Remarks on the comparison.")
      .def(
          "__str__",
          [](const validation::Report& r) {
            std::ostringstream os;
            validation::print_report(os, r);
            return os.str();
          },
          "The report exactly as `gnomon validate` prints it.")
      .def("__repr__", [](const validation::Report& r) {
        return "<gnomon.Validation " + r.case_id + ": " + validation::verdict_text(r) + ">";
      });

  m.def("validate", &validate, py::arg("result"), py::arg("case"),
        py::arg("reference") = py::none(),
        "validate(result, case, reference=None) -> Validation\n\n"
        "Scores a Result (or the path of a CSV in NASA's columns, as `gnomon validate CASE\n"
        "--input FILE` reads) against the participants of the case's reference data set, or\n"
        "of `reference` (\"atmos_01\"). ValueError with the validation library's message for\n"
        "an unknown data set or a malformed CSV.");
}

}  // namespace gnomon::python
