#include "gsp/kinematics.h"

#include "gsp/core/control_laws.h"
#include "gsp/core/fast_kernels.h"
#include "gsp/core/forward_kinematics.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace gsp {

Status inverseKinematics(const StageModel& m, const Vector6d& p, const Vector6d& pd, StageKinematics& k) {
  if (!p.allFinite() || !pd.allFinite()) return Status::failure(StatusCode::not_finite);
  double trig[24];
  core::taskKinematics(p.data(), pd.data(), m.param.data(), k.lengths.data(), trig, k.qd.data(), k.H.data(),
                       k.s.data());
  for (int i = 0; i < kLegs; ++i) {
    const double* t = trig + 4 * i;  // sin theta, cos theta, sin psi, cos psi
    if (!(k.lengths[i] > 0) || !(t[3] > 0) || !std::isfinite(t[0] + t[1] + t[2]))
      return Status::failure(StatusCode::unreachable, i);
    k.q[i] = k.lengths[i];
    k.q[6 + i] = std::atan2(t[0], t[1]);
    k.q[12 + i] = std::atan2(t[2], t[3]);
  }
  k.Jd = k.H.topRows<6>();
  return Status::success();
}

void jointAccelerations(const StageKinematics& k, const Vector6d& pdd, Vector18d& qdd) {
  qdd.noalias() = k.H * pdd;
  qdd += k.s;
}

void fullCoordinates(const StageKinematics& k, const Vector6d& p, const Vector6d& pd, Vector24d& X, Vector24d& Xd) {
  X << k.q, p;
  Xd << k.qd, pd;
}

Status checkLegStrokes(const StageModel& m, const Vector6d& lengths) {
  return core::checkLegLengths(lengths.data(), core::StageLimits<double>{m.leg_min, m.leg_max}, 0);
}

double conditionNumber(const RowMatrix6d& Jd) {
  const Eigen::JacobiSVD<Matrix6d> svd(Jd);
  const Vector6d& sv = svd.singularValues();
  if (!(sv[5] > 0)) return std::numeric_limits<double>::infinity();
  return sv[0] / sv[5];
}

Status checkSingularity(const StageModel& m, const RowMatrix6d& Jd) {
  // cond_2 <= ||J_d||_F ||J_d^-1||_F: the LU's bound decides a pose well
  // inside the limit (the plan's poses nearly all) without the SVD.
  const Eigen::PartialPivLU<Matrix6d> lu(Jd.transpose());
  if (Jd.norm() * core::detail::inverseFrobenius<double>(lu) <= m.max_condition) return Status::success();
  const double c = conditionNumber(Jd);
  if (!(c <= m.max_condition)) return Status::failure(StatusCode::near_singularity, -1, c, m.max_condition);
  return Status::success();
}

namespace {

Status lengths_and_jacobian(const StageModel& m, const Vector6d& p, Vector6d& lengths, RowMatrix6d& Jd) {
  core::taskJacobian(p.data(), m.param.data(), lengths.data(), Jd.data());
  if (!lengths.allFinite() || !Jd.allFinite()) return Status::failure(StatusCode::unreachable);
  return Status::success();
}

}  // namespace

Status checkWorkspace(const StageModel& m, const Vector6d& p) {
  if (!p.allFinite()) return Status::failure(StatusCode::not_finite);
  Vector6d lengths;
  RowMatrix6d Jd;
  if (Status s = lengths_and_jacobian(m, p, lengths, Jd); !s.ok()) return s;
  if (Status s = checkLegStrokes(m, lengths); !s.ok()) return s;
  return checkSingularity(m, Jd);
}

Status forwardKinematics(const StageModel& m, const Vector6d& lengths, const Vector6d& seed,
                         ForwardKinematicsResult& result, const ForwardKinematicsOptions& options) {
  if (!seed.allFinite()) return Status::failure(StatusCode::not_finite);
  if (Status s = checkLegStrokes(m, lengths); !s.ok()) return s;
  result.p = seed;
  core::KinematicsResult<double> r;
  const Status s =
      core::forwardKinematics(m.param.data(), lengths, options.max_iterations, options.tolerance, result.p, r);
  result.iterations = r.iterations;
  result.residual = r.residual;
  return s;
}

}  // namespace gsp
