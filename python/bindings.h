// The parts of the Python module gsp, each binding one area of the runtime
// into the module (module.cpp calls them in this order).
#pragma once

#include <pybind11/pybind11.h>

namespace gsp::python {

namespace py = pybind11;

void bindErrors(py::module_& m);          // gsp.WorkspaceError, the C++ exceptions as Python's
void bindRobots(py::module_& m);          // gsp.Robot, gsp.Body, gsp.robot_names
void bindModels(py::module_& m);          // gsp.Stage, gsp.DualStage
void bindKinematics(py::module_& m);      // inverse and forward kinematics, the workspace check
void bindDynamics(py::module_& m);        // task-space model, forward and inverse dynamics (one stage, dual stage)
void bindRegressor(py::module_& m);       // gsp.regressor, gsp.base_parameters
void bindIdentification(py::module_& m);  // gsp.excite, gsp.identify
void bindShipMotion(py::module_& m);      // gsp.ship_motion
void bindSimulate(py::module_& m);        // gsp.simulate
void bindOperability(py::module_& m);     // gsp.operability
void bindReplay(py::module_& m);          // gsp.replay: a run's replay page
void bindSpeedBaseline(py::module_& m);   // gsp._bench: the C++ loop the Python batch is timed against
void shortenTypeErrors(py::module_& m);   // last: one line for arguments that match no binding

}  // namespace gsp::python
