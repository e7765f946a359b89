#include "gsp/stage_dynamics.h"

#include "gsp/core/coupled_model.h"
#include "gsp/core/fast_kernels.h"

namespace gsp {

Status computeTaskSpaceModel(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                             const Vector6d& Q_plate) {
  if (!p.allFinite() || !pd.allFinite() || !Q_plate.allFinite()) return Status::failure(StatusCode::not_finite);
  TaskSpaceModel& t = data.task;
  double mbar[21];
  core::taskSpace(p.data(), pd.data(), m.param.data(), t.Jd.data(), mbar, t.Cbar_pd.data(), t.Pbar.data(),
                  t.leg_bias.data());
  t.Mbar = core::symmetricFromLower<6>(mbar);
  if (!t.Jd.allFinite() || !t.Mbar.allFinite()) return Status::failure(StatusCode::unreachable);
  // Leg damping -c d' on each leg, mapped by J_d^T.
  t.Qbar.noalias() = t.Jd.transpose() * (-m.leg_damping * (t.Jd * pd));
  t.Qbar += Q_plate;
  return Status::success();
}

Status forwardDynamics(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd, const Vector6d& U,
                       Vector6d& pdd, const Vector6d& Q_plate) {
  if (!U.allFinite()) return Status::failure(StatusCode::not_finite);
  if (Status s = computeTaskSpaceModel(m, data, p, pd, Q_plate); !s.ok()) return s;
  const TaskSpaceModel& t = data.task;
  if (!data.mbar_factor.compute(t.Mbar)) return Status::failure(StatusCode::singular_matrix);
  pdd.noalias() = t.Jd.transpose() * U;
  pdd += t.Qbar - t.Cbar_pd - t.Pbar;
  data.mbar_factor.solveInPlace(pdd);
  return Status::success();
}

Status inverseDynamics(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd,
                       Vector6d& U, const Vector6d& Q_plate) {
  if (!pdd.allFinite()) return Status::failure(StatusCode::not_finite);
  if (Status s = computeTaskSpaceModel(m, data, p, pd, Q_plate); !s.ok()) return s;
  const TaskSpaceModel& t = data.task;
  Vector6d wrench = t.Cbar_pd + t.Pbar - t.Qbar;
  wrench.noalias() += t.Mbar * pdd;
  data.jd_lu.compute(t.Jd.transpose());
  if (!(std::abs(data.jd_lu.determinant()) > 0)) return Status::failure(StatusCode::singular_matrix);
  U = data.jd_lu.solve(wrench);
  return Status::success();
}

}  // namespace gsp
