// Builds every kernel the project emits for one stage, in a fixed order.
#pragma once

#include "kernel.h"
#include "lagrangian.h"
#include "stage_model.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gsp::derive {

// The derivation shared by the kernels: symbols, the stage models and the
// dynamics of every body group.
struct StageDerivation {
  StageSymbols s;
  StageModel fixed, moving, twist;  // base fixed, posed by coordinates, moving with a twist
  std::array<GroupDynamics, layout::kLegs> leg, moving_leg;
  GroupDynamics plate, moving_plate;
  GroupDynamics twist_leg, twist_plate;  // leg 1 and the plate over (twist, own coordinates)
  GroupDynamics joint_twist_leg;         // leg 1 over (its joint frame's twist, d, theta, psi)
};

std::unique_ptr<StageDerivation> derive_stage();

struct KernelRecipe {
  std::string name;
  std::function<Kernel(const StageDerivation&)> build;
};

// Every kernel, in emission order.
const std::vector<KernelRecipe>& kernel_recipes();

}  // namespace gsp::derive
