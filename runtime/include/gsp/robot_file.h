// Reading robot files (TOML). Errors name the file, the key and the problem.
#pragma once

#include "gsp/robot_description.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gsp {

class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RobotFileOptions {
  // Inertia tensors that break the triangle inequality are an error instead of a warning.
  bool strict_inertia = false;
};

// Reads a robot file; throws RobotFileError.
RobotDescription readRobotFile(const std::string& path, const RobotFileOptions& options = {});
// Parses robot-file text; `source_name` is used in messages.
RobotDescription parseRobotText(std::string_view text, const std::string& source_name,
                                const RobotFileOptions& options = {});

// The robot with ideal legs: its [actuator] table dropped (the paper's legs,
// today's results bit for bit).
RobotDescription withoutDrives(RobotDescription r);

// `r` checked as a robot file's description is (after a change in code,
// gsp.Robot.replace): the same errors (RobotFileError naming r.source) and
// its warnings found anew.
RobotDescription checkedRobot(RobotDescription r, const RobotFileOptions& options = {});

// Whether a robot given as `name_or_path` is a robot file (it holds a '/'
// or ends in ".toml"), not a shipped robot's name ("E1500").
bool namesARobotFile(const std::string& name_or_path);

// The names of the robots shipped with gsp ("E1500", "M600").
std::vector<std::string> shippedRobotNames();

// The robots shipped with gsp ("E1500", "M600"), or a path to a robot file.
// A name that is neither (not namesARobotFile, no such file) is refused with
// the shipped names and the closest of them.
RobotDescription loadRobot(const std::string& name_or_path, const RobotFileOptions& options = {});

}  // namespace gsp
