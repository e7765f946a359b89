// The evaluations behind gsp dynamics: one stage, or the dual stage in its
// 12 plate coordinates (stage 1 first), at one state.
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/stage_dynamics.h"

#include <Eigen/Core>

#include <stdexcept>
#include <string>

namespace gsp::app {

// A state the dynamics cannot be evaluated at (outside the workspace, a
// numerical failure): the command exits with 3.
class WorkspaceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class DynamicsMode { kForward, kInverse };

// Sizes 6 (one stage) or 12 (dual stage).
struct DynamicsResult {
  Eigen::VectorXd answer;     // p'' (forward) or U (inverse)
  Eigen::VectorXd legs;       // leg lengths, m
  Eigen::VectorXd gravity_U;  // leg forces holding p still (p' = p'' = 0)
  Eigen::MatrixXd Jd;         // dd/dp (block-diagonal for the dual stage)
  Eigen::MatrixXd Mbar;       // task-space mass matrix
};

// `given` is U (forward) or p'' (inverse).
DynamicsResult evaluateStage(const StageModel& m, DynamicsMode mode, const Vector6d& p, const Vector6d& pd,
                             const Vector6d& given);

// `coupled`: docs/model.md section 6's coupled model; otherwise the paper's
// decoupled model (eq. 31).
DynamicsResult evaluateDualStage(const DualStageModel& m, bool coupled, DynamicsMode mode, const Vector12d& p,
                                 const Vector12d& pd, const Vector12d& given);

}  // namespace gsp::app
