#include "gsp/sensing.h"

#include "gsp/core/leg_encoders.h"

#include <algorithm>
#include <cmath>

namespace gsp {

const char* toString(StateSource s) { return s == StateSource::exact ? "exact" : "estimated"; }

Status platesFromLegs(const DualStageModel& m, const Vector12d& legs, const Vector12d& seed, int iterations,
                      Vector12d& p) {
  Vector12d solved = seed;
  const Status s = core::platesFromLegs(m.view(), m.limits(), legs, iterations, kKinematicsTolerance, solved);
  if (s.ok()) p = solved;
  return s;
}

namespace {

// The stationary variances of the unit's heave (and surge, sway) and of its
// rate: its high-pass driven by white acceleration noise of density
// sigma_a^2 T, var y' = S / (4 zeta w_h), var y = var y' / w_h^2.
double integratedVariance(const MruModel& u, double period, bool of_rate) {
  const double w = 2 * M_PI / u.heave_period, zeta = std::sqrt(0.5);
  const double v = u.acceleration_noise * u.acceleration_noise * period / (4 * zeta * w);
  return std::max(of_rate ? v : v / (w * w), 1e-14);
}

}  // namespace

Vector12d plateVariance(const DualStageModel& m, const SensorModel& s, const Vector12d& p, double period) {
  Vector12d r = Vector12d::Zero();
  if (m.mounting == Mounting::deck) {
    r.head<3>().setConstant(integratedVariance(s.mru, period, false));
    r.segment<3>(3).setConstant(std::max(s.mru.angle_noise * s.mru.angle_noise, 1e-14));
  }
  const StageModel* stages[2] = {&m.lower, &m.upper};
  for (int k = m.mounting == Mounting::deck ? 1 : 0; k < 2; ++k) {
    Vector6d v;
    // A pose the encoders cannot resolve (singular J_d) keeps a zero variance.
    if (core::encoderPoseVariance(stages[k]->param.data(), Vector6d(p.segment<6>(6 * k)), s.encoders[k].variance(), v))
      r.segment<6>(6 * k) = v;
  }
  return r;
}

core::EstimatorTuning<double> estimatorTuning(const DualStageModel& m, const SensorModel& s, double period,
                                              const Vector12d& p) {
  core::EstimatorTuning<double> t;
  t.period = period;
  t.latency.setConstant(s.predict_latency ? s.latency : 0);
  t.corner.setConstant(2 * M_PI * s.estimator_corner_hz);
  t.variance = plateVariance(m, s, p, period);
  if (m.mounting == Mounting::deck) {
    t.latency.head<6>().setConstant(s.predict_latency ? s.mru.latency : 0);
    t.corner.head<6>().setConstant(2 * M_PI * s.deck_corner_hz);
    t.rate_variance.head<3>().setConstant(integratedVariance(s.mru, period, true));
    // The gyros' bias is not estimated: counted as noise, so that a quiet
    // but biased gyro is not trusted to integrate its bias.
    t.rate_variance.segment<3>(3).setConstant(
        std::max(s.mru.rate_noise * s.mru.rate_noise + s.mru.rate_bias * s.mru.rate_bias, 1e-14));
  }
  return t;
}

}  // namespace gsp
