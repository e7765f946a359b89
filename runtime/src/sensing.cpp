#include "gsp/sensing.h"

#include "gsp/kinematics.h"

#include <Eigen/LU>

namespace gsp {

const char* toString(StateSource s) { return s == StateSource::exact ? "exact" : "estimated"; }

Status platesFromLegs(const DualStageModel& m, const Vector12d& legs, const Vector12d& seed, int iterations,
                      Vector12d& p) {
  ForwardKinematicsOptions fk;
  fk.max_iterations = iterations;
  fk.tolerance = 1e-10;
  const StageModel* stages[2] = {&m.lower, &m.upper};
  Vector12d out = seed;
  for (int k = m.mounting == Mounting::deck ? 1 : 0; k < 2; ++k) {
    ForwardKinematicsResult r;
    Status s = forwardKinematics(*stages[k], legs.segment<6>(6 * k), seed.segment<6>(6 * k), r, fk);
    if (!s.ok()) {
      s.stage = k + 1;
      return s;
    }
    out.segment<6>(6 * k) = r.p;
  }
  p = out;
  return Status::success();
}

Vector12d plateVariance(const DualStageModel& m, const SensorModel& s, const Vector12d& p, double deck_variance) {
  Vector12d r = Vector12d::Constant(deck_variance);
  const StageModel* stages[2] = {&m.lower, &m.upper};
  for (int k = m.mounting == Mounting::deck ? 1 : 0; k < 2; ++k) {
    StageKinematics kin;
    if (!inverseKinematics(*stages[k], p.segment<6>(6 * k), Vector6d::Zero(), kin).ok()) continue;
    const Matrix6d JtJ = kin.Jd.transpose() * kin.Jd;
    r.segment<6>(6 * k) = s.encoders[k].variance() * JtJ.inverse().diagonal();
  }
  return r;
}

core::EstimatorTuning<double> estimatorTuning(const DualStageModel& m, const SensorModel& s, double period,
                                              const Vector12d& p) {
  core::EstimatorTuning<double> t;
  t.period = period;
  t.latency = s.predict_latency ? s.latency : 0;
  t.corner = 2 * M_PI * s.estimator_corner_hz;
  t.variance = plateVariance(m, s, p);
  return t;
}

}  // namespace gsp
