// The robots a command names, as the runtime's model: the lab's dual stage
// (`lower` carrying `upper`) or, on the deck, `upper` alone at the lever
// arm (m, ship frame). gsp simulate, gsp operability and the Python module
// build their models with it.
#pragma once

#include "gsp/dual_stage.h"

#include <string>
#include <vector>

namespace gsp::studies {

// Names are shipped robots or robot files.
// The robot files' warnings are appended to `warnings`; a bad file throws
// RobotFileError.
DualStageModel namedModel(Mounting mounting, const std::string& lower, const std::string& upper,
                          const std::vector<double>& lever_arm, std::vector<std::string>& warnings);

}  // namespace gsp::studies
