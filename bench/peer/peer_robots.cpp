#include "peer_robots.h"

#include "balanced_inertia.h"

#include "gsp/robot_file.h"

namespace gsp::peer {
namespace {

PeerRobots build() {
  PeerRobots r;
  const RobotDescription lower = withBalancedInertia(withoutDrives(loadRobot("E1500")), r.balanced);
  const RobotDescription upper = withBalancedInertia(withoutDrives(loadRobot("M600")), r.balanced);
  r.model = makeDualStageModel(makeStageModel(lower), makeStageModel(upper));
  return r;
}

}  // namespace

const PeerRobots& peerRobots() {
  static const PeerRobots r = build();
  return r;
}

}  // namespace gsp::peer
