// The dual stage's reduced model in the 12 plate coordinates p = (p1, p2)
// (docs/model.md section 6), assembled from the generated kernels on the scalar
// type: the maths behind computeCoupledModel / computeDecoupledModel /
// legForces of gsp/dual_stage.h.
//
// Coupled (the physics): Mbar p'' + Cbar_pd + Pbar = [J_d1^T U1 ; J_d2^T U2] + Qbar,
// stage 2's energies with absolute velocities and world gravity.
// Decoupled (the paper's eq. 31): each stage on its own still base, stage 2
// with gravity in its base frame; block-diagonal.
// On the deck (Mounting::deck): stage 2 alone, its base moving with the
// ship; plate 1 is then the ship's frame, its motion prescribed, and only
// stage 2's rows hold equations of motion.
#pragma once

#include "gsp/core/fast_kernels.h"
#include "gsp/core/lu_solve.h"
#include "gsp/core/pose_motion.h"
#include "gsp/core/reflected_inertia.h"
#include "gsp/core/small_cholesky.h"
#include "gsp/core/types.h"

#include <gsp_kernels.h>

#include <Eigen/LU>

#include <cmath>

namespace gsp::core {

namespace layout = gen::layout;

// Where stage 2 stands. lab: on plate 1 of the lower stage (the paper's
// set-up, the E1500 reproducing the ship's motion). deck: on a ship's deck,
// plate 1 being the ship's frame at its motion reference point and the mount
// the lever arm from there to stage 2's base; there is no lower stage.
enum class Mounting { lab, deck };

// The constants of both stages. The parameter arrays (layout in
// gsp_kernels.h) are the caller's and must outlive the view; the upper one
// carries the mount and world gravity.
template <typename real>
struct DualStageParameters {
  const real* lower_param = nullptr;                  // kParam entries
  const real* upper_param = nullptr;                  // kParam entries
  Transform<real> mount;                              // stage 2's base frame in plate 1's, as in upper_param
  Vec3<real> gravity = Vec3<real>::Zero();            // world gravity (m/s^2), as in the param arrays
  real lower_leg_damping = 0, upper_leg_damping = 0;  // N s/m
  Mounting mounting = Mounting::lab;                  // deck: lower_param is not read
  // Each leg's drive reflected as a mass on its length (kg, six per stage;
  // gsp/core/reflected_inertia.h); null: ideal legs, the model unchanged.
  const real* lower_reflected_mass = nullptr;
  const real* upper_reflected_mass = nullptr;
};

template <typename real>
struct CoupledModel {
  RowMat6<real> Jd1 = RowMat6<real>::Zero(), Jd2 = RowMat6<real>::Zero();
  Mat12<real> Mbar = Mat12<real>::Zero();
  Vec12<real> Cbar_pd = Vec12<real>::Zero(), Pbar = Vec12<real>::Zero(), Qbar = Vec12<real>::Zero();
  // Each leg length's acceleration at p'' = 0, d'' - J_d p'' (m/s^2), as the
  // task-space kernels give it: what the drives' reflected inertia needs.
  Vec6<real> leg_bias1 = Vec6<real>::Zero(), leg_bias2 = Vec6<real>::Zero();
};

// The model and what it is built from: stage 2's base motion and its
// parameters with the base gravity updated (the controller's computed-torque
// step reads and writes nothing else). 5.0 kB in double.
template <typename real>
struct ModelData {
  CoupledModel<real> model;
  real upper_param[layout::kParam];  // the upper stage's parameters, base gravity updated
  Vec6<real> twist, twist_bias;      // stage 2's base twist and its bias (base_twist kernel)
  RowMat6<real> A;                   // twist = A p1'
  Vec3<real> gravity_base;           // world gravity in stage 2's base axes
  // Scratch of setUpperStage, here rather than on the stack, which a
  // firmware's control task has little of: the moving task-space kernel's
  // mass matrix over (twist, p2) (lower triangle), its Coriolis and gravity
  // terms, and a 6 x 6 block of the mapping.
  real mq[78];
  Vec12<real> cq, pq;
  Mat6<real> block;
};

// The plant's forward dynamics: the model and the Cholesky factor of Mbar.
// 6.5 kB in double.
template <typename real>
struct DualStageData : ModelData<real> {
  SmallCholesky<12, real> mbar_factor;
};

// The symmetric N x N matrix whose lower triangle (row by row) is `lower`,
// into M.
template <int N, typename real, typename Matrix>
void fillSymmetricFromLower(const real* lower, Matrix& M) {
  for (int r = 0, k = 0; r < N; ++r)
    for (int c = 0; c <= r; ++c, ++k)
      M(r, c) = M(c, r) = lower[k];
}

template <int N, typename real>
Eigen::Matrix<real, N, N> symmetricFromLower(const real* lower) {
  Eigen::Matrix<real, N, N> M;
  fillSymmetricFromLower<N>(lower, M);
  return M;
}

// Generalized leg damping on the plate: J_d^T (-c_d d').
template <typename real>
Vec6<real> legDamping(real c_d, const RowMat6<real>& Jd, const Vec6<real>& pd) {
  return Jd.transpose() * (-c_d * (Jd * pd));
}

template <typename real>
void setBaseGravity(real* param, const Vec3<real>& g_base) {
  for (int k = 0; k < 3; ++k)
    param[layout::param_gravity + k] = g_base[k];
}

// The mount as the kernels hold it (rotation row-major, then translation).
template <typename real>
void setMount(real* param, const Transform<real>& mount) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      param[layout::param_mount_R + 3 * r + c] = mount.R(r, c);
    param[layout::param_mount_t + r] = mount.t[r];
  }
}

template <typename real>
Transform<real> mountOf(const real* param) {
  Transform<real> T;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      T.R(r, c) = param[layout::param_mount_R + 3 * r + c];
    T.t[r] = param[layout::param_mount_t + r];
  }
  return T;
}

namespace detail {

// Stage 1 alone on the fixed world base, into the (p1, p1) block.
template <typename real>
void addLowerStage(const DualStageParameters<real>& m, CoupledModel<real>& c, const Vec6<real>& p1,
                   const Vec6<real>& p1d) {
  real mbar[21], cbar[6], pbar[6];
  taskSpace(p1.data(), p1d.data(), m.lower_param, c.Jd1.data(), mbar, cbar, pbar, c.leg_bias1.data());
  c.Mbar.template topLeftCorner<6, 6>() += symmetricFromLower<6>(mbar);
  c.Cbar_pd.template head<6>() += Eigen::Map<const Vec6<real>>(cbar);
  c.Pbar.template head<6>() += Eigen::Map<const Vec6<real>>(pbar);
  c.Qbar.template head<6>() = legDamping(m.lower_leg_damping, c.Jd1, p1d);
}

// Stage 2's base motion and gravity in its base axes, from plate 1's.
template <typename real>
void upperBase(const DualStageParameters<real>& m, ModelData<real>& d, const real* p1, const real* p1d) {
  gen::base_twist(p1, p1d, m.upper_param, d.twist.data(), d.A.data(), d.twist_bias.data(), d.gravity_base.data());
  for (int k = 0; k < layout::kParam; ++k)
    d.upper_param[k] = m.upper_param[k];
  setBaseGravity(d.upper_param, d.gravity_base);
}

// A NaN or Inf anywhere makes its sum NaN or Inf: one pass of additions
// rather than a test per entry (a model whose finite entries summed to
// overflow would be refused too, rightly).
template <typename real>
Status<real> checkModel(const CoupledModel<real>& c) {
  if (!std::isfinite(c.Mbar.sum() + c.Jd1.sum() + c.Jd2.sum() + c.Cbar_pd.sum()))
    return Status<real>::failure(StatusCode::unreachable);
  return Status<real>::success();
}

// The drives' reflected inertia on the stages that have it (stage 1 only
// when `lower` holds equations of motion).
template <typename real>
void addDrives(const DualStageParameters<real>& m, CoupledModel<real>& c, bool lower) {
  if (lower && m.lower_reflected_mass)
    addReflectedInertia(m.lower_reflected_mass, c.Jd1, c.leg_bias1, 0, c.Mbar, c.Cbar_pd);
  if (m.upper_reflected_mass) addReflectedInertia(m.upper_reflected_mass, c.Jd2, c.leg_bias2, 6, c.Mbar, c.Cbar_pd);
}

template <typename real>
bool finite(const Vec12<real>& p, const Vec12<real>& pd) {
  return p.allFinite() && pd.allFinite();
}

}  // namespace detail

namespace detail {

// The first Rows x Cols entries of `out` <- A^T times the block of B at
// (row, col), by plain loops: the mapping's products are 6 x 6 x 6, and
// with Eigen's unrolling off (the firmware) Eigen evaluates them
// coefficient by coefficient through calls, at four times the instructions.
// A column of `out` at a time, its entries side by side (A's rows are
// contiguous, so the compiler's vectors take them), each sum over k in
// order.
template <int Rows, int Cols, typename real, typename MatrixB, typename Out>
void transposeTimes(const RowMat6<real>& A, const MatrixB& B, int row, int col, Out& out) {
  for (int j = 0; j < Cols; ++j) {
    real sum[Rows] = {};
    for (int k = 0; k < 6; ++k) {
      const real b = B(row + k, col + j);
#pragma GCC unroll 6
      for (int i = 0; i < Rows; ++i)
        sum[i] += A(k, i) * b;
    }
    for (int i = 0; i < Rows; ++i)
      out(i, j) = sum[i];
  }
}

// Stage 2 over (its base twist, p2), mapped to (p1, p2) by twist = A p1'
// and twist' = A p1'' + bias: every term of the coupled model but stage 1's
// own.
template <typename real>
void setUpperStage(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                   const Vec12<real>& pd) {
  CoupledModel<real>& c = d.model;
  upperBase(m, d, p.data(), pd.data());
  movingTaskSpace(p.data() + 6, pd.data() + 6, d.twist.data(), d.upper_param, c.Jd2.data(), d.mq, d.cq.data(),
                  d.pq.data(), c.leg_bias2.data());
  // Mbar holds M_q first, then is mapped block by block in place: one 6 x 6
  // temporary, not a copy of M_q.
  fillSymmetricFromLower<12>(d.mq, c.Mbar);
  d.cq.noalias() += c.Mbar.template leftCols<6>() * d.twist_bias;
  Mat6<real>& t = d.block;
  transposeTimes<6, 6>(d.A, c.Mbar, 0, 0, t);
  for (int col = 0; col < 6; ++col) {  // top-left <- t A, a column at a time as transposeTimes
    real sum[6] = {};
    for (int k = 0; k < 6; ++k) {
      const real a = d.A(k, col);
#pragma GCC unroll 6
      for (int r = 0; r < 6; ++r)
        sum[r] += t(r, k) * a;
    }
    for (int r = 0; r < 6; ++r)
      c.Mbar(r, col) = sum[r];
  }
  transposeTimes<6, 6>(d.A, c.Mbar, 0, 6, t);
  c.Mbar.template topRightCorner<6, 6>() = t;
  c.Mbar.template bottomLeftCorner<6, 6>() = t.transpose();
  transposeTimes<6, 1>(d.A, d.cq, 0, 0, c.Cbar_pd);
  c.Cbar_pd.template tail<6>() = d.cq.template tail<6>();
  transposeTimes<6, 1>(d.A, d.pq, 0, 0, c.Pbar);
  c.Pbar.template tail<6>() = d.pq.template tail<6>();
  c.Qbar.template tail<6>() = legDamping(m.upper_leg_damping, c.Jd2, Vec6<real>(pd.template tail<6>()));
}

}  // namespace detail

// Status: not_finite for NaN or Inf in p or p' (d left as it was),
// unreachable when a leg cannot take the pose.
template <typename real>
Status<real> computeCoupledModel(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                 const Vec12<real>& pd) {
  if (!detail::finite(p, pd)) return Status<real>::failure(StatusCode::not_finite);
  detail::setUpperStage(m, d, p, pd);
  detail::addLowerStage(m, d.model, Vec6<real>(p.template head<6>()), Vec6<real>(pd.template head<6>()));
  detail::addDrives(m, d.model, true);
  return detail::checkModel(d.model);
}

// Stage 2 on a base moving with plate 1 (the deck): the coupled model
// without stage 1. Its rows 6..11 are stage 2's equations of motion,
//   Mbar_21 p1'' + Mbar_22 p2'' + Cbar_pd_2 + Pbar_2 = J_d2^T U2 + Qbar_2,
// with plate 1's motion given; rows 0..5 hold only stage 2's load on its
// base (Jd1 stays zero). Status as computeCoupledModel's.
template <typename real>
Status<real> computeMountedModel(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                 const Vec12<real>& pd) {
  if (!detail::finite(p, pd)) return Status<real>::failure(StatusCode::not_finite);
  detail::setUpperStage(m, d, p, pd);
  d.model.Jd1.setZero();
  d.model.Qbar.template head<6>().setZero();
  d.model.leg_bias1.setZero();
  detail::addDrives(m, d.model, false);
  return detail::checkModel(d.model);
}

template <typename real>
Status<real> computeDecoupledModel(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                   const Vec12<real>& pd) {
  if (!detail::finite(p, pd)) return Status<real>::failure(StatusCode::not_finite);
  CoupledModel<real>& c = d.model;
  const Vec6<real> p1 = p.template head<6>(), p1d = pd.template head<6>(), p2 = p.template tail<6>(),
                   p2d = pd.template tail<6>();
  detail::upperBase(m, d, p1.data(), p1d.data());
  real mbar[21], cbar[6], pbar[6];
  taskSpace(p2.data(), p2d.data(), d.upper_param, c.Jd2.data(), mbar, cbar, pbar, c.leg_bias2.data());
  c.Mbar.setZero();
  c.Mbar.template bottomRightCorner<6, 6>() = symmetricFromLower<6>(mbar);
  c.Cbar_pd << Vec6<real>::Zero(), Eigen::Map<const Vec6<real>>(cbar);
  c.Pbar << Vec6<real>::Zero(), Eigen::Map<const Vec6<real>>(pbar);
  c.Qbar.template tail<6>() = legDamping(m.upper_leg_damping, c.Jd2, p2d);
  detail::addLowerStage(m, c, p1, p1d);
  detail::addDrives(m, c, true);
  return detail::checkModel(c);
}

// tau -> U = (J_d1^-T tau1, J_d2^-T tau2); U is left as it was when either is singular.
template <typename real>
Status<real> legForces(const RowMat6<real>& Jd1, const RowMat6<real>& Jd2, const Vec12<real>& tau, Vec12<real>& U) {
  const Eigen::PartialPivLU<Mat6<real>> lu1(Jd1.transpose()), lu2(Jd2.transpose());
  if (!(std::abs(lu1.determinant()) > 0)) return Status<real>::failure(StatusCode::singular_matrix).atStage(1);
  if (!(std::abs(lu2.determinant()) > 0)) return Status<real>::failure(StatusCode::singular_matrix).atStage(2);
  U.template head<6>() = luSolve<real>(lu1, tau.template head<6>());
  U.template tail<6>() = luSolve<real>(lu2, tau.template tail<6>());
  return Status<real>::success();
}

// U = J_d^-T (Mbar p'' + Cbar p' + Pbar - Qbar) with a computed model.
template <typename real>
Status<real> inverseDynamics(const CoupledModel<real>& c, const Vec12<real>& pdd, Vec12<real>& U) {
  if (!pdd.allFinite()) return Status<real>::failure(StatusCode::not_finite);
  Vec12<real> tau = c.Cbar_pd + c.Pbar - c.Qbar;
  tau.noalias() += c.Mbar.lazyProduct(pdd);  // as computed torque's (control_laws.h)
  return legForces(c.Jd1, c.Jd2, tau, U);
}

// p'' with a computed model: Mbar p'' = [J_d1^T U1; J_d2^T U2] + Qbar - Cbar_pd - Pbar.
template <typename real>
Status<real> solveAccelerations(DualStageData<real>& d, const Vec12<real>& U, Vec12<real>& pdd) {
  if (!U.allFinite()) return Status<real>::failure(StatusCode::not_finite);
  const CoupledModel<real>& c = d.model;
  if (!d.mbar_factor.compute(c.Mbar)) return Status<real>::failure(StatusCode::singular_matrix);
  pdd.template head<6>().noalias() = c.Jd1.transpose() * U.template head<6>();
  pdd.template tail<6>().noalias() = c.Jd2.transpose() * U.template tail<6>();
  pdd += c.Qbar - c.Cbar_pd - c.Pbar;
  d.mbar_factor.solveInPlace(pdd);
  return Status<real>::success();
}

// The plant: p'' from the leg forces on the coupled (or the decoupled) model.
template <typename real>
Status<real> coupledForwardDynamics(const DualStageParameters<real>& m, DualStageData<real>& d, const Vec12<real>& p,
                                    const Vec12<real>& pd, const Vec12<real>& U, Vec12<real>& pdd) {
  if (Status<real> s = computeCoupledModel(m, d, p, pd); !s.ok()) return s;
  return solveAccelerations(d, U, pdd);
}

template <typename real>
Status<real> decoupledForwardDynamics(const DualStageParameters<real>& m, DualStageData<real>& d, const Vec12<real>& p,
                                      const Vec12<real>& pd, const Vec12<real>& U, Vec12<real>& pdd) {
  if (Status<real> s = computeDecoupledModel(m, d, p, pd); !s.ok()) return s;
  return solveAccelerations(d, U, pdd);
}

// U from p'' on the coupled (or the decoupled) model.
template <typename real>
Status<real> coupledInverseDynamics(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                    const Vec12<real>& pd, const Vec12<real>& pdd, Vec12<real>& U) {
  if (Status<real> s = computeCoupledModel(m, d, p, pd); !s.ok()) return s;
  return inverseDynamics(d.model, pdd, U);
}

template <typename real>
Status<real> decoupledInverseDynamics(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                      const Vec12<real>& pd, const Vec12<real>& pdd, Vec12<real>& U) {
  if (Status<real> s = computeDecoupledModel(m, d, p, pd); !s.ok()) return s;
  return inverseDynamics(d.model, pdd, U);
}

template <typename real>
Status<real> solveDeckAccelerations(const ModelData<real>& d, const Vec6<real>& p1dd, const Vec12<real>& U,
                                    Vec12<real>& pdd);

// The deck's plant: p2'' from the leg forces U2 (U's tail) with plate 1's
// motion prescribed (p1, p1' in p and pd, its acceleration p1dd):
//   Mbar_22 p2'' = J_d2^T U2 + Qbar_2 - Cbar_pd_2 - Pbar_2 - Mbar_21 p1''.
// pdd is (p1dd, p2''). A 6 x 6 Cholesky factor on the stack.
template <typename real>
Status<real> deckForwardDynamics(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                 const Vec12<real>& pd, const Vec6<real>& p1dd, const Vec12<real>& U,
                                 Vec12<real>& pdd) {
  if (!U.allFinite() || !p1dd.allFinite()) return Status<real>::failure(StatusCode::not_finite);
  if (Status<real> s = computeMountedModel(m, d, p, pd); !s.ok()) return s;
  return solveDeckAccelerations(d, p1dd, U, pdd);
}

// p'' = (p1dd, p2'') on the deck with a computed mounted model.
template <typename real>
Status<real> solveDeckAccelerations(const ModelData<real>& d, const Vec6<real>& p1dd, const Vec12<real>& U,
                                    Vec12<real>& pdd) {
  if (!U.allFinite()) return Status<real>::failure(StatusCode::not_finite);
  const CoupledModel<real>& c = d.model;
  SmallCholesky<6, real> factor;
  if (!factor.compute(Mat6<real>(c.Mbar.template bottomRightCorner<6, 6>())))
    return Status<real>::failure(StatusCode::singular_matrix).atStage(2);
  Vec6<real> a2 = c.Qbar.template tail<6>() - c.Cbar_pd.template tail<6>() - c.Pbar.template tail<6>();
  a2.noalias() += c.Jd2.transpose() * U.template tail<6>();
  a2.noalias() -= c.Mbar.template bottomLeftCorner<6, 6>() * p1dd;
  factor.solveInPlace(a2);
  pdd << p1dd, a2;
  return Status<real>::success();
}

// U2 = J_d2^-T (Mbar_21 p1'' + Mbar_22 p2'' + Cbar_pd_2 + Pbar_2 - Qbar_2) on
// the deck (U1 = 0: there is no lower stage).
template <typename real>
Status<real> deckInverseDynamics(const DualStageParameters<real>& m, ModelData<real>& d, const Vec12<real>& p,
                                 const Vec12<real>& pd, const Vec12<real>& pdd, Vec12<real>& U) {
  if (!pdd.allFinite()) return Status<real>::failure(StatusCode::not_finite);
  if (Status<real> s = computeMountedModel(m, d, p, pd); !s.ok()) return s;
  const CoupledModel<real>& c = d.model;
  Vec6<real> tau = c.Cbar_pd.template tail<6>() + c.Pbar.template tail<6>() - c.Qbar.template tail<6>();
  tau.noalias() += c.Mbar.template bottomRows<6>() * pdd;
  const Eigen::PartialPivLU<Mat6<real>> lu(c.Jd2.transpose());
  if (!(std::abs(lu.determinant()) > 0)) return Status<real>::failure(StatusCode::singular_matrix).atStage(2);
  U << Vec6<real>::Zero(), luSolve(lu, tau);
  return Status<real>::success();
}

}  // namespace gsp::core
