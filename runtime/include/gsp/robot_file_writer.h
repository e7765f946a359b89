// A robot as a robot file (the format readRobotFile reads, docs/model.md
// sections 2, 4 and 5): the joints as explicit centres, every body and
// every drive value per leg, numbers in their shortest round-trip form, so
// that reading the text gives the robot back (the joint frames' angles to
// the last bit of their degrees).
#pragma once

#include "gsp/robot_description.h"

#include <string>

namespace gsp {

// `comment` opens the file, each of its lines behind "# ".
std::string robotFileText(const RobotDescription& r, const std::string& comment);

}  // namespace gsp
