// The dynamics calls behind gsp.task_space_model, gsp.forward_dynamics and
// gsp.inverse_dynamics (dynamics.cpp): one stage on a fixed base
// (docs/model.md section 5) and the dual stage, coupled (section 6) or
// decoupled (the paper's eq. 31). Each takes one state or a batch, checks
// it as `gsp dynamics` does (the workspace first, unless told not to), and
// computes without the GIL.
#pragma once

#include "gsp/dual_stage.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace gsp::python {

namespace py = pybind11;

enum class Direction { forward, inverse };  // U -> p'', or p'' -> U

// Jd, Mbar, Cbar_pd, Pbar, Qbar.
py::dict stageTaskSpaceModel(const StageModel& m, py::handle p, py::handle pd, py::handle Q_plate,
                             bool check_workspace);
// `given` is U (forward) or p'' (inverse).
py::array_t<double> stageDynamics(const StageModel& m, Direction direction, py::handle p, py::handle pd,
                                  py::handle given, py::handle Q_plate, bool check_workspace);

py::dict dualTaskSpaceModel(const DualStageModel& m, bool coupled, py::handle p, py::handle pd, bool check_workspace);
py::array_t<double> dualDynamics(const DualStageModel& m, bool coupled, Direction direction, py::handle p,
                                 py::handle pd, py::handle given, bool check_workspace);

}  // namespace gsp::python
