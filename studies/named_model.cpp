#include "named_model.h"

#include "gsp/robot_file.h"

namespace gsp::studies {

RobotDescription loadNamedRobot(const std::string& name, bool strict_inertia, std::vector<std::string>& warnings) {
  RobotDescription r = loadRobot(name, {strict_inertia});
  if (namesARobotFile(name)) warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  return r;
}

DualStageModel namedModel(Mounting mounting, const std::string& lower, const std::string& upper,
                          const std::vector<double>& lever_arm, bool strict_inertia, std::vector<std::string>& warnings,
                          Actuators actuators) {
  return namedModel(mounting, lower, upper, lever_arm, strict_inertia, {}, warnings, actuators);
}

DualStageModel namedModel(Mounting mounting, const std::string& lower, const std::string& upper,
                          const std::vector<double>& lever_arm, bool strict_inertia, const GivenRobots& given,
                          std::vector<std::string>& warnings, Actuators actuators) {
  const auto stage = [&](const std::string& name, const std::shared_ptr<const RobotDescription>& object) {
    RobotDescription r = object ? (strict_inertia ? checkedRobot(*object, {true}) : *object)
                                : loadNamedRobot(name, strict_inertia, warnings);
    return makeStageModel(actuators == Actuators::none ? withoutDrives(std::move(r)) : std::move(r));
  };
  if (mounting != Mounting::deck) {
    const StageModel below = stage(lower, given.lower);  // first: its file is read (and refused) first
    return makeDualStageModel(below, stage(upper, given.upper));
  }
  Transform lever;
  lever.t << lever_arm[0], lever_arm[1], lever_arm[2];
  return makeDeckModel(stage(upper, given.upper), lever);
}

}  // namespace gsp::studies
