// Loads the shipped E1500, computes the static leg forces at home and checks
// them against docs/model.md's 727.438 N / 938.102 N.
#include <gsp/robot_file.h>
#include <gsp/stage_dynamics.h>

#include <cmath>
#include <cstdio>
#include <memory>

int main() {
  const gsp::StageModel m = gsp::makeStageModel(gsp::loadRobot("E1500"));
  auto data = std::make_unique<gsp::StageData>();
  gsp::Vector6d U;
  const gsp::Status s = gsp::inverseDynamics(m, *data, m.home, gsp::Vector6d::Zero(), gsp::Vector6d::Zero(), U);
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", gsp::describe(s).c_str());
    return 1;
  }
  std::printf("static leg forces: %.3f %.3f N\n", U[0], U[1]);
  return std::abs(U[0] - 727.438) < 1e-3 && std::abs(U[1] - 938.102) < 1e-3 ? 0 : 1;
}
