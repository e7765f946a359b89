#include "errors.h"

#include "bindings.h"

#include "scenario_file.h"
#include "simulate_study.h"

#include "gsp/tolerances.h"
#include "gsp/motion_csv.h"
#include "gsp/robot_file.h"
#include "gsp/scatter_diagram.h"
#include "gsp/vessel_rao.h"

#include "operability_grid.h"

namespace gsp::python {

std::string rowPrefix(long row) { return row >= 0 ? "row " + std::to_string(row) + ": " : ""; }

void fail(const Status& s, const std::string& what, long row, int stage) {
  throw WorkspaceFailure(rowPrefix(row) + what + ": " + describe(s), s.stage == 0 && stage ? s.atStage(stage) : s, row);
}

void throwNotFinite(const char* result, const char* given, long row) {
  throw WorkspaceFailure(rowPrefix(row) + "the result " + result + " is not finite (NaN or Inf) for this \"p\", " +
                             "\"pd\" and \"" + given + "\": the robot's numbers or the inputs are too large for double",
                         Status::failure(StatusCode::not_finite), row);
}

namespace {

// The Python object or None.
py::object optionalInt(bool present, long value) { return present ? py::object(py::int_(value)) : py::none(); }

}  // namespace

void bindErrors(py::module_& m) {
  // Lives as long as the interpreter (pybind11's own exceptions do the same).
  static py::exception<WorkspaceFailure> workspace_error(m, "WorkspaceError", PyExc_ValueError);
  workspace_error.doc() =
      "A state outside the workspace (a leg beyond its stroke, cond(J_d) over the stage's max_condition, a "
      "pose no leg configuration reaches), or a computation that failed there; a ValueError. The message is the "
      "CLI's (exit 3) and names the stage and the leg. Attributes: code (str: 'leg_too_short', 'leg_too_long', "
      "'near_singularity', 'unreachable', 'not_finite', 'no_convergence', 'singular_matrix', ...), stage (1, 2 or "
      "None), leg (1-based, or None), value and limit (the offending number and its bound, m or the condition "
      "number), row (the batch row, or None for one state).";
  static const auto raise_workspace_error = [](const char* message, const Status& s, long row) {
    py::object error = py::handle(workspace_error.ptr())(message);  // an instance, to carry the attributes
    error.attr("code") = toString(s.code);
    error.attr("stage") = optionalInt(s.stage > 0, s.stage);
    error.attr("leg") = optionalInt(s.leg >= 0, s.leg + 1);
    error.attr("value") = s.value;
    error.attr("limit") = s.limit;
    error.attr("row") = optionalInt(row >= 0, row);
    PyErr_SetObject(workspace_error.ptr(), error.ptr());
  };
  // By value: pybind11's translator type takes it so.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const WorkspaceFailure& e) {
      raise_workspace_error(e.what(), e.status(), e.row());
    } catch (const studies::WorkspaceError& e) {
      raise_workspace_error(e.what(), e.status(), -1);
    } catch (const RobotFileError& e) {
      // The files and options a caller gives: bad input, as the CLI's exit 2.
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const MotionFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ToleranceFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ScatterFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const VesselFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const studies::ScenarioFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const studies::GridFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const studies::RunInputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace gsp::python
