// The CLI's warnings ("warning: ..." on stderr) as Python warnings, which a
// caller can filter or turn into errors. Both need the GIL and throw
// py::error_already_set when a filter made one an error.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace gsp::python {

// gsp.RobotWarning (a UserWarning), made once by bindWarnings.
void bindWarnings(pybind11::module_& m);

// A robot's warnings (inertia tensors no real body has; the shipped robots
// have three of the paper's): each text once per process, not at every
// model made from the same robot.
void warnAboutRobot(const std::vector<std::string>& warnings);

// UserWarning for each.
void warnAll(const std::vector<std::string>& warnings);

}  // namespace gsp::python
