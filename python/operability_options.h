// gsp.operability's options: the sweep's grid, case and limits as
// `gsp operability` takes them (studies::OperabilityOptions), checked with its
// checks and in its words (studies/operability_setup.h), naming its flags.
#pragma once

#include "operability_grid.h"

#include <pybind11/pybind11.h>

namespace gsp::python {

// A number, or (translations, rotations), into o.scale as the CLI's --scale
// takes it. Throws InputError.
void readScale(pybind11::handle scale, studies::OperabilityOptions& o);

}  // namespace gsp::python
