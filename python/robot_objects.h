// gsp.Robot objects where a robot is given: Robot.replace (a checked copy
// with some parameters changed), and the robots of simulate() and
// operability() given as objects rather than names.
#pragma once

#include "named_model.h"

#include "gsp/robot_description.h"

#include <pybind11/pybind11.h>

namespace gsp::python {

namespace py = pybind11;

// `r` with the parameters of `changes` replaced (name, leg_min, leg_max,
// leg_damping, force_limit, gravity, plate, payload; a body as a gsp.Body or
// a dict of mass, com and inertia), checked as a robot file is; a finding
// the original did not have is a gsp.RobotWarning. TypeError for another
// keyword, ValueError (the robot file's message) for a bad value.
RobotDescription replacedRobot(const RobotDescription& r, const py::kwargs& changes);

// The `lower` and `upper` keywords of `kwargs` that are gsp.Robot objects:
// taken out as the robots to build the stages from, each replaced in
// `kwargs` by a name that stands for it in the options ("gsp.Robot(M600)").
studies::GivenRobots takeRobotObjects(py::kwargs& kwargs, const char* lower_key = "lower",
                                      const char* upper_key = "upper");

}  // namespace gsp::python
