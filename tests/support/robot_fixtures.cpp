#include "robot_fixtures.h"

#include "gsp/robot_file.h"

namespace gsp::fixtures {

const StageModel& e1500() {
  static const StageModel m = makeStageModel(withoutDrives(loadRobot("E1500")));
  return m;
}

const StageModel& m600() {
  static const StageModel m = makeStageModel(withoutDrives(loadRobot("M600")));
  return m;
}

const DualStageModel& dual() {
  static const DualStageModel m = makeDualStageModel(e1500(), m600());
  return m;
}

const DualStageModel& drivenDual() {
  static const DualStageModel m =
      makeDualStageModel(makeStageModel(loadRobot("E1500")), makeStageModel(loadRobot("M600")));
  return m;
}

}  // namespace gsp::fixtures
