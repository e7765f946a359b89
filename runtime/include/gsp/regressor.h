// The stage's dynamics linear in its standard parameters (docs/model.md
// section 12): the generated regressor, the standard parameters of a robot
// in its column order, and the base parameters, the combinations leg forces
// can identify.
#pragma once

#include "gsp/stage_model.h"
#include "gsp/types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gsp {

// Per leg: its base cross, cylinder and piston (10 inertial parameters
// each, in the kernel layout's order), its reflected mass and viscous
// friction; then the plate with its payload (10).
inline constexpr int kRegressorLegColumns = 32;
inline constexpr int kStandardParameters = 6 * kRegressorLegColumns + 10;  // 202

using RegressorMatrix = Eigen::Matrix<double, 6, kStandardParameters>;
using StandardParameters = Eigen::Matrix<double, kStandardParameters, 1>;

// Y with J_d^T U = Y theta at the plate's pose, rate and acceleration in its
// base frame (a fixed base; task_regressor); J_d too when asked for.
void stageRegressor(const StageModel& m, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd, RegressorMatrix& Y,
                    RowMatrix6d* Jd = nullptr);

// theta of a stage: its parameters as the kernels hold them, its drives'
// reflected mass and viscous friction (zero for ideal legs).
StandardParameters standardParameters(const StageModel& m);
// The same from a param array (layout of generated/gsp_kernels.h) and the drives' terms per leg.
StandardParameters standardParameters(const double* param, const Vector6d& reflected_mass, const Vector6d& viscous);

// What column j of the regressor is: "leg 3 piston I_xy (kg m^2)", "plate m (kg)".
std::string standardParameterName(int j);

// The identifiable combinations: beta = theta_base + K theta_dependent, so
// that Y theta = Y_base beta for every state. Found by a QR factorisation
// with column pivoting of the regressor stacked over `samples` random
// states about the stage's home (seeded: the same basis every time), each
// column scaled to unit norm first; a column whose pivot falls below
// `tolerance` times the first one's depends on the columns before it.
struct BaseParameters {
  std::vector<int> base;       // columns of the independent parameters, ascending
  std::vector<int> dependent;  // the others, ascending
  std::vector<int> no_effect;  // of those, the ones whose column is zero on every sample: not identifiable at all
  Eigen::MatrixXd K;           // base.size() x dependent.size()
  double condition = 0;        // of the scaled base columns over the samples
  Eigen::VectorXd combine(const StandardParameters& theta) const;  // beta
};

BaseParameters baseParameters(const StageModel& m, int samples = 200, std::uint64_t seed = 27, double tolerance = 1e-9);

}  // namespace gsp
