// The dual stage both engines are compared on: the shipped E1500 carrying the
// M600 on the default mount, with ideal legs (no drives) and the inertia
// tensors balanced so that MuJoCo accepts them (balanced_inertia.h). gsp gets
// this same model, so both engines solve one problem.
#pragma once

#include "gsp/dual_stage.h"

#include <string>
#include <vector>

namespace gsp::peer {

struct PeerRobots {
  DualStageModel model;
  std::vector<std::string> balanced;  // what was changed, one line per body
};

// Built once.
const PeerRobots& peerRobots();

}  // namespace gsp::peer
