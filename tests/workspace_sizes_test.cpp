// The hot paths' workspaces hold what their step reads and writes, nothing
// else: a few kB each (README, "Architecture"). The check paths' workspaces
// (gsp/kkt_check.h) are the large ones. Bounds allow for AVX-512 alignment
// (64-byte Eigen members); the figures are printed for the README.
#include "gsp/controller.h"
#include "gsp/kkt_check.h"
#include "gsp/stage_dynamics.h"

#include <gtest/gtest.h>

#include <iostream>

namespace gsp::test {
namespace {

TEST(WorkspaceSizes, HotPathDataIsAFewKilobytes) {
  std::cout << "[ info ] bytes: StageData " << sizeof(StageData) << ", core::ModelData<double> "
            << sizeof(core::ModelData<double>) << ", DualStageData " << sizeof(DualStageData) << ", ControllerData "
            << sizeof(ControllerData) << ", core::ControllerData<float> " << sizeof(core::ControllerData<float>)
            << "; check paths: StageKktData " << sizeof(StageKktData) << ", DualStageKktData "
            << sizeof(DualStageKktData) << "\n";
  EXPECT_LE(sizeof(StageData), 1536u);
  // The model's and the controller's hold the scratch a firmware's small
  // stack cannot (the mapping's products, the plates' frames).
  EXPECT_LE(sizeof(core::ModelData<double>), 5696u);
  EXPECT_LE(sizeof(DualStageData), 6976u);
  // 64 more for stage 2's relative goal (one cache line of padding), 64 for the
  // legs' length bias beside J_d
  EXPECT_LE(sizeof(ControllerData), 6784u);
  EXPECT_LE(sizeof(core::ControllerData<float>), 3456u);
  // The controller's data is the model's and its own state, not a plant's workspace.
  EXPECT_LT(sizeof(ControllerData), sizeof(DualStageData));
}

}  // namespace
}  // namespace gsp::test
