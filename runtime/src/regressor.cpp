#include "gsp/regressor.h"

#include <gsp_kernels.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <random>

namespace gsp {

namespace L = gen::layout;

void stageRegressor(const StageModel& m, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd, RegressorMatrix& Y,
                    RowMatrix6d* Jd) {
  RowMatrix6d J;
  gen::task_regressor(p.data(), pd.data(), pdd.data(), m.param.data(), J.data(), Y.data());
  if (Jd) *Jd = J;
}

StandardParameters standardParameters(const double* param, const Vector6d& reflected_mass, const Vector6d& viscous) {
  StandardParameters theta;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 30; ++j)
      theta[kRegressorLegColumns * i + j] = param[L::param_leg + i * L::kLegStride + L::leg_cross + j];
    theta[kRegressorLegColumns * i + 30] = reflected_mass[i];
    theta[kRegressorLegColumns * i + 31] = viscous[i];
  }
  for (int j = 0; j < 10; ++j)
    theta[6 * kRegressorLegColumns + j] = param[L::param_plate + j];
  return theta;
}

StandardParameters standardParameters(const StageModel& m) {
  Vector6d viscous = Vector6d::Zero();
  if (m.robot.has_actuators)
    for (int i = 0; i < 6; ++i)
      viscous[i] = m.robot.actuators[i].viscous;
  return standardParameters(m.param.data(), Eigen::Map<const Vector6d>(m.reflected_mass.data()), viscous);
}

std::string standardParameterName(int j) {
  static const std::array<const char*, 10> inertial = {
      "m (kg)",        "h_x (kg m)",    "h_y (kg m)",    "h_z (kg m)",    "I_xx (kg m^2)",
      "I_yy (kg m^2)", "I_zz (kg m^2)", "I_xy (kg m^2)", "I_xz (kg m^2)", "I_yz (kg m^2)"};
  static const std::array<const char*, 3> bodies = {"cross", "cylinder", "piston"};
  if (j >= 6 * kRegressorLegColumns) return std::string("plate ") + inertial[j - 6 * kRegressorLegColumns];
  const int leg = j / kRegressorLegColumns, k = j % kRegressorLegColumns;
  const std::string prefix = "leg " + std::to_string(leg + 1) + " ";
  if (k == 30) return prefix + "reflected mass (kg)";
  if (k == 31) return prefix + "viscous friction (N s/m)";
  return prefix + bodies[k / 10] + " " + inertial[k % 10];
}

Eigen::VectorXd BaseParameters::combine(const StandardParameters& theta) const {
  Eigen::VectorXd beta(base.size());
  for (size_t b = 0; b < base.size(); ++b) {
    beta[b] = theta[base[b]];
    for (size_t d = 0; d < dependent.size(); ++d)
      beta[b] += K(b, d) * theta[dependent[d]];
  }
  return beta;
}

BaseParameters baseParameters(const StageModel& m, int samples, std::uint64_t seed, double tolerance) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::MatrixXd W(6 * samples, kStandardParameters);
  RegressorMatrix Y;
  for (int n = 0; n < samples; ++n) {
    Vector6d p, pd, pdd;
    for (int k = 0; k < 6; ++k) {
      // About the home: +-5 cm and +-0.1 rad, rates and accelerations of a
      // machine's order, all axes excited.
      p[k] = m.home[k] + (k < 3 ? 0.05 : 0.1) * unit(rng);
      pd[k] = 0.3 * unit(rng);
      pdd[k] = 3.0 * unit(rng);
    }
    stageRegressor(m, p, pd, pdd, Y);
    W.middleRows<6>(6 * n) = Y;
  }
  const Eigen::VectorXd norms = W.colwise().norm().transpose();
  const double largest = norms.maxCoeff();
  Eigen::VectorXd scale(kStandardParameters);
  BaseParameters b;
  for (int j = 0; j < kStandardParameters; ++j) {
    const bool none = !(norms[j] > 1e-12 * largest);
    scale[j] = none ? 1 : 1 / norms[j];
    if (none) b.no_effect.push_back(j);
  }
  const Eigen::MatrixXd Ws = W * scale.asDiagonal();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ws);
  const Eigen::MatrixXd R = qr.matrixR().topRows(kStandardParameters).triangularView<Eigen::Upper>();
  const double first = std::abs(R(0, 0));
  int rank = 0;
  while (rank < kStandardParameters && std::abs(R(rank, rank)) > tolerance * first)
    ++rank;
  // Pivoted order: the first `rank` columns are independent; the rest are
  // R11^-1 R12 of them, in scaled units.
  std::vector<int> order(kStandardParameters);
  for (int j = 0; j < kStandardParameters; ++j)
    order[j] = qr.colsPermutation().indices()[j];
  const Eigen::MatrixXd K_scaled = R.topLeftCorner(rank, rank)
                                       .triangularView<Eigen::Upper>()
                                       .solve(R.topRightCorner(rank, kStandardParameters - rank));
  // Ascending column order for a readable basis.
  std::vector<int> base_pos(order.begin(), order.begin() + rank), dep_pos(order.begin() + rank, order.end());
  std::vector<int> base_sorted(rank), dep_sorted(kStandardParameters - rank);
  std::vector<int> base_idx(rank), dep_idx(kStandardParameters - rank);
  for (int k = 0; k < rank; ++k)
    base_idx[k] = k;
  for (int k = 0; k < kStandardParameters - rank; ++k)
    dep_idx[k] = k;
  std::sort(base_idx.begin(), base_idx.end(), [&](int a, int c) { return base_pos[a] < base_pos[c]; });
  std::sort(dep_idx.begin(), dep_idx.end(), [&](int a, int c) { return dep_pos[a] < dep_pos[c]; });
  b.K.resize(rank, kStandardParameters - rank);
  for (int r = 0; r < rank; ++r) {
    b.base.push_back(base_pos[base_idx[r]]);
    for (int c = 0; c < kStandardParameters - rank; ++c) {
      // beta_b = theta_b + sum K theta_d in physical units: theta_scaled = theta / scale.
      const int bj = base_pos[base_idx[r]], dj = dep_pos[dep_idx[c]];
      b.K(r, c) = K_scaled(base_idx[r], dep_idx[c]) * scale[bj] / scale[dj];
    }
  }
  for (int c = 0; c < kStandardParameters - rank; ++c)
    b.dependent.push_back(dep_pos[dep_idx[c]]);
  Eigen::MatrixXd Wb(W.rows(), rank);
  for (int r = 0; r < rank; ++r)
    Wb.col(r) = Ws.col(b.base[r]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Wb);
  b.condition = svd.singularValues()(0) / svd.singularValues()(rank - 1);
  return b;
}

}  // namespace gsp
