#include "named_model.h"

#include "gsp/robot_file.h"

namespace gsp::studies {

DualStageModel namedModel(Mounting mounting, const std::string& lower, const std::string& upper,
                          const std::vector<double>& lever_arm, bool strict_inertia,
                          std::vector<std::string>& warnings) {
  const auto stage = [&](const std::string& name) {
    const RobotDescription r = loadRobot(name, {strict_inertia});
    if (namesARobotFile(name)) warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
    return makeStageModel(r);
  };
  if (mounting != Mounting::deck) {
    const StageModel below = stage(lower);  // first: its file is read (and refused) first
    return makeDualStageModel(below, stage(upper));
  }
  Transform lever;
  lever.t << lever_arm[0], lever_arm[1], lever_arm[2];
  return makeDeckModel(stage(upper), lever);
}

}  // namespace gsp::studies
