// C++ exceptions as Python ones. Bad input keeps the CLI's one-line message (file, line, key)
// and becomes ValueError; a solver failure is gnomon.SolverError, a RuntimeError.
#include <cerrno>
#include <stdexcept>

#include "models/dml/model.hpp"
#include "models/trim/level_flight.hpp"
#include "python/src/bindings.hpp"
#include "scenario/case_file.hpp"
#include "simulator/output_file.hpp"
#include "solvers/integrator.hpp"
#include "validation/table.hpp"

namespace gnomon::python {
namespace {

PyObject* g_solver_error = nullptr;
PyObject* g_trim_error = nullptr;

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("gnomon.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

}  // namespace

[[noreturn]] void raise_solver_error(const std::string& message, py::object partial) {
  py::object error = py::reinterpret_borrow<py::object>(g_solver_error)(message);
  error.attr("partial") = std::move(partial);
  PyErr_SetObject(g_solver_error, error.ptr());
  throw py::error_already_set();
}

void register_errors(py::module_& m) {
  g_solver_error = new_exception(
      m, "SolverError", PyExc_RuntimeError,
      "A run the solver could not finish (step size underflow, too many steps, a model's NaN).\n\n"
      "str(e) is the solver's one-line message (solver, time, cause). e.partial is the Result\n"
      "of the rows computed before the failure (e.partial.complete is False).");
  g_trim_error = new_exception(
      m, "TrimError", PyExc_RuntimeError,
      "The level-flight trim did not converge; str(e) names the case file and the reason.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileMissing& e) {
      py::object error =
          py::reinterpret_borrow<py::object>(PyExc_FileNotFoundError)(ENOENT, e.what(), e.path);
      PyErr_SetObject(PyExc_FileNotFoundError, error.ptr());
    } catch (const runner::CaseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const dml::LoadError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const validation::ValidationError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const trim::TrimError& e) {
      PyErr_SetString(g_trim_error, e.what());
    } catch (const solvers::SolverError& e) {
      // Only where no rows exist (an impossible solver combination found before the run);
      // run_case raises with the partial result itself.
      py::object error = py::reinterpret_borrow<py::object>(g_solver_error)(e.what());
      error.attr("partial") = py::none();
      PyErr_SetObject(g_solver_error, error.ptr());
    } catch (const runner::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::out_of_range& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace gnomon::python
