// The robots a command names, as the runtime's model: the lab's dual stage
// (`lower` carrying `upper`) or, on the deck, `upper` alone at the lever
// arm (m, ship frame). gsp simulate, gsp operability and the Python module
// build their models with it.
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/robot_description.h"

#include <memory>
#include <string>
#include <vector>

namespace gsp::studies {

// The legs' drives a study simulates: none (ideal force sources, the
// paper's legs: every robot's [actuator] table dropped) or each robot's own
// (its reflected inertia in the model, its friction, force loop and
// torque-speed curve in the plant; gsp/leg_drives.h).
enum class Actuators { none, robot };

// Names are shipped robots or robot files. A robot file's warnings are
// appended to `warnings`; the shipped robots' known findings are not (they
// are stated once, in docs/model.md and by `gsp robot check`). With
// `strict_inertia` an inertia tensor that breaks the triangle inequality,
// in a file or a shipped robot, is an error. A bad file throws
// RobotFileError.
DualStageModel namedModel(Mounting mounting, const std::string& lower, const std::string& upper,
                          const std::vector<double>& lever_arm, bool strict_inertia, std::vector<std::string>& warnings,
                          Actuators actuators = Actuators::none);

// Robots given as descriptions rather than names (gsp.Robot objects): a
// stage whose description is set is built from it (checked again under
// `strict_inertia`, its warnings already said where it was made); the
// other is loaded by its name.
struct GivenRobots {
  std::shared_ptr<const RobotDescription> lower, upper;
};
DualStageModel namedModel(Mounting mounting, const std::string& lower, const std::string& upper,
                          const std::vector<double>& lever_arm, bool strict_inertia, const GivenRobots& given,
                          std::vector<std::string>& warnings, Actuators actuators = Actuators::none);

// A robot by name or file, its file's warnings appended to `warnings`
// (the shipped robots' known findings are not).
RobotDescription loadNamedRobot(const std::string& name, bool strict_inertia, std::vector<std::string>& warnings);

}  // namespace gsp::studies
