#include "gsp/kkt_check.h"

#include <cmath>

namespace gsp {

namespace {

// Generalized forces in X: leg damping on the d rows, Q_plate on the p rows.
void full_coordinate_forces(const StageModel& m, const StageKktData& d, const Vector6d& Q_plate, Vector24d& Q) {
  Q.setZero();
  Q.head<6>() = -m.leg_damping * d.Xd.head<6>();
  Q.tail<6>() = Q_plate;
}

Status full_coordinates_at(const StageModel& m, StageKktData& d, const Vector6d& p, const Vector6d& pd) {
  if (Status s = inverseKinematics(m, p, pd, d.kin); !s.ok()) return s;
  fullCoordinates(d.kin, p, pd, d.X, d.Xd);
  massMatrix(m.param, d.X, d.M);
  coriolisForce(m.param, d.X, d.Xd, d.h);
  gravityForce(m.param, d.X, d.P);
  return Status::success();
}

}  // namespace

Status forwardDynamicsKKT(const StageModel& m, StageKktData& data, const Vector6d& p, const Vector6d& pd,
                          const Vector6d& U, Vector6d& pdd, const Vector6d& Q_plate, Vector18d* lambda) {
  if (!U.allFinite() || !Q_plate.allFinite()) return Status::failure(StatusCode::not_finite);
  if (Status s = full_coordinates_at(m, data, p, pd); !s.ok()) return s;
  constraintJacobian(m.param, data.X, data.G);
  constraintBias(m.param, data.X, data.Xd, data.gamma);
  full_coordinate_forces(m, data, Q_plate, data.Q);
  data.kkt.setZero();
  data.kkt.topLeftCorner<24, 24>() = data.M;
  data.kkt.topRightCorner<24, 18>() = -data.G.transpose();
  data.kkt.bottomLeftCorner<18, 24>() = data.G;
  data.kkt_rhs.head<24>() = data.Q - data.h - data.P;
  data.kkt_rhs.head<6>() += U;
  data.kkt_rhs.tail<18>() = data.gamma;
  data.kkt_lu.compute(data.kkt);
  if (!(std::abs(data.kkt_lu.determinant()) > 0)) return Status::failure(StatusCode::singular_matrix);
  data.kkt_rhs = data.kkt_lu.solve(data.kkt_rhs);
  data.Xdd = data.kkt_rhs.head<24>();
  pdd = data.Xdd.tail<6>();
  if (lambda) *lambda = data.kkt_rhs.tail<18>();
  return Status::success();
}

Status jointReactions(const StageModel& m, StageKktData& data, const Vector6d& p, const Vector6d& pd,
                      const Vector6d& pdd, Vector6d& U, Vector18d& lambda, const Vector6d& Q_plate) {
  if (!pdd.allFinite() || !Q_plate.allFinite()) return Status::failure(StatusCode::not_finite);
  if (Status s = full_coordinates_at(m, data, p, pd); !s.ok()) return s;
  constraintJacobian(m.param, data.X, data.G);
  Vector18d qdd;
  jointAccelerations(data.kin, pdd, qdd);
  data.Xdd << qdd, pdd;
  full_coordinate_forces(m, data, Q_plate, data.Q);
  // [B G^T] (U, lambda) = M X'' + h + P - Q (paper eq. 28-29).
  data.reaction.setZero();
  data.reaction.topLeftCorner<6, 6>().setIdentity();
  data.reaction.rightCols<18>() = data.G.transpose();
  Vector24d rhs = data.h + data.P - data.Q;
  rhs.noalias() += data.M * data.Xdd;
  data.reaction_lu.compute(data.reaction);
  if (!(std::abs(data.reaction_lu.determinant()) > 0)) return Status::failure(StatusCode::singular_matrix);
  const Vector24d y = data.reaction_lu.solve(rhs);
  U = y.head<6>();
  lambda = y.tail<18>();
  return Status::success();
}

Status coupledForwardDynamicsKKT(const DualStageModel& m, DualStageKktData& d, const Vector12d& p, const Vector12d& pd,
                                 const Vector12d& U, Vector12d& pdd) {
  if (!p.allFinite() || !pd.allFinite() || !U.allFinite()) return Status::failure(StatusCode::not_finite);
  StageKktData& s1 = d.lower;
  StageKktData& s2 = d.upper;
  if (Status s = inverseKinematics(m.lower, p.head<6>(), pd.head<6>(), s1.kin); !s.ok()) return s;
  if (Status s = inverseKinematics(m.upper, p.tail<6>(), pd.tail<6>(), s2.kin); !s.ok()) return s;
  fullCoordinates(s1.kin, p.head<6>(), pd.head<6>(), s1.X, s1.Xd);
  fullCoordinates(s2.kin, p.tail<6>(), pd.tail<6>(), s2.X, s2.Xd);
  d.X << s1.X, s2.X;
  d.Xd << s1.Xd, s2.Xd;

  // Stage 1 on the fixed world base in X1 (0..23); stage 2 over (p1, X2) from
  // the moving-base kernels: p1 is X1[18..23], X2 is 24..47.
  massMatrix(m.lower.param, s1.X, s1.M);
  coriolisForce(m.lower.param, s1.X, s1.Xd, s1.h);
  gravityForce(m.lower.param, s1.X, s1.P);
  Vector30d x2, x2d, h2, P2;
  x2 << p.head<6>(), s2.X;
  x2d << pd.head<6>(), s2.Xd;
  Matrix30d M2;
  movingMassMatrix(m.upper.param, x2, M2);
  movingCoriolisForce(m.upper.param, x2, x2d, h2);
  movingGravityForce(m.upper.param, x2, P2);
  int map[30];
  for (int k = 0; k < 6; ++k)
    map[k] = 18 + k;
  for (int k = 0; k < 24; ++k)
    map[6 + k] = 24 + k;
  d.M.setZero();
  d.M.topLeftCorner<24, 24>() = s1.M;
  d.h << s1.h, Vector24d::Zero();
  d.P << s1.P, Vector24d::Zero();
  for (int r = 0; r < 30; ++r) {
    d.h[map[r]] += h2[r];
    d.P[map[r]] += P2[r];
    for (int c = 0; c < 30; ++c)
      d.M(map[r], map[c]) += M2(r, c);
  }
  constraintJacobian(m.lower.param, s1.X, s1.G);
  constraintJacobian(m.upper.param, s2.X, s2.G);
  constraintBias(m.lower.param, s1.X, s1.Xd, s1.gamma);
  constraintBias(m.upper.param, s2.X, s2.Xd, s2.gamma);

  // [M -G^T; G 0] [X''; lambda] = [B U + Q - h - P; gamma]
  d.kkt.setZero();
  d.kkt.topLeftCorner<48, 48>() = d.M;
  d.kkt.block<24, 18>(0, 48) = -s1.G.transpose();
  d.kkt.block<24, 18>(24, 66) = -s2.G.transpose();
  d.kkt.block<18, 24>(48, 0) = s1.G;
  d.kkt.block<18, 24>(66, 24) = s2.G;
  d.rhs = -d.h - d.P;
  d.rhs.segment<6>(0) += U.head<6>() - m.lower.leg_damping * s1.Xd.head<6>();
  d.rhs.segment<6>(24) += U.tail<6>() - m.upper.leg_damping * s2.Xd.head<6>();
  d.kkt_rhs << d.rhs, s1.gamma, s2.gamma;
  d.kkt_lu.compute(d.kkt);
  if (!(std::abs(d.kkt_lu.determinant()) > 0)) return Status::failure(StatusCode::singular_matrix);
  d.kkt_rhs = d.kkt_lu.solve(d.kkt_rhs);
  pdd << d.kkt_rhs.segment<6>(18), d.kkt_rhs.segment<6>(42);
  return Status::success();
}

}  // namespace gsp
