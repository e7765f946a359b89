#include "plate_sensing.h"

#include "gsp/core/leg_encoders.h"

#include <algorithm>
#include <cmath>

namespace gsp {

namespace {

// Cubic Hermite between y0 (rate v0) and y1 (rate v1) a period h apart, at
// the fraction s of the way.
template <class V>
V hermite(const V& y0, const V& v0, const V& y1, const V& v1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * v0 + (3 * s2 - 2 * s3) * y1 + (s3 - s2) * h * v1;
}

template <class V>
V linear(const V& a, const V& b, double s) {
  return (1 - s) * a + s * b;
}

int first_stage(const DualStageModel& m) { return m.mounting == Mounting::deck ? 1 : 0; }

}  // namespace

PlateSensing::PlateSensing(const DualStageModel& m, const SimulationOptions& o, const State& x0)
    : m_(m), o_(o), period_(o.control_period), rng_(o.seed) {
  double age = o.state == StateSource::exact ? o.delay : o.sensors.latency;
  if (o.state == StateSource::estimated && m.mounting == Mounting::deck) age = std::max(age, o.sensors.mru.latency);
  ring_.resize(static_cast<size_t>(std::ceil(age / period_ - 1e-9)) + 2);
  tuning_ = estimatorTuning(m, o.sensors, period_, x0.head<12>());
}

void PlateSensing::record(const State& x, const PlateMeasurement& world, const Vector12d& legs,
                          const Vector12d& leg_rates) {
  Record& r = ring_[static_cast<size_t>(count_) % ring_.size()];
  r.x = x;
  r.world = world;
  r.legs = legs;
  r.leg_rates = leg_rates;
  if (m_.mounting == Mounting::deck) integrate_heave(r);
  // A run starts in motion, as if it had been running before t = 0: older
  // times see the state at t = 0.
  if (count_ == 0) first_ = r;
  ++count_;
}

void PlateSensing::integrate_heave(Record& r) {
  const MruModel& u = o_.sensors.mru;
  Eigen::Vector3d a = r.world.p1dd.head<3>();
  for (int i = 0; i < 3; ++i)
    a[i] += u.acceleration_noise * normal_(rng_);
  if (count_ == 0) {
    // Settled before t = 0: the unit gives the motion as it is.
    heave_ = r.x.head<3>();
    heave_rate_ = r.x.segment<3>(12);
  } else {
    // Heun's step of y'' = a - sqrt(2) w y' - w^2 y, the accelerometers
    // linear between the ticks; w T ~ 1e-5, so its error is far below the
    // noise's.
    const double w = 2 * M_PI / u.heave_period, c = std::sqrt(2.0) * w, T = period_;
    const auto f = [&](const Eigen::Vector3d& accel, const Eigen::Vector3d& y, const Eigen::Vector3d& v) {
      return Eigen::Vector3d(accel - c * v - w * w * y);
    };
    const Eigen::Vector3d f0 = f(heave_accel_, heave_, heave_rate_);
    const Eigen::Vector3d y1 = heave_ + T * heave_rate_, v1 = heave_rate_ + T * f0;
    const Eigen::Vector3d f1 = f(a, y1, v1);
    heave_ += T / 2 * (heave_rate_ + v1);
    heave_rate_ += T / 2 * (f0 + f1);
  }
  heave_accel_ = a;
  r.mru_pose << heave_, r.x.segment<3>(3);
  r.mru_rate << heave_rate_, r.x.segment<3>(15);
  r.mru_accel << a, r.world.p1dd.tail<3>();
}

PlateSensing::Record PlateSensing::delayed(double age) const {
  const double steps = age / period_;
  long whole = static_cast<long>(std::floor(steps + 1e-9));
  double frac = steps - static_cast<double>(whole);
  if (frac < 1e-9) frac = 0;
  const auto at = [&](long back) -> const Record& {
    const long i = count_ - 1 - back;
    return i < 0 ? first_ : ring_[static_cast<size_t>(i) % ring_.size()];
  };
  const Record& newer = at(whole);
  if (frac == 0) return newer;
  const Record& older = at(whole + 1);
  const double s = 1 - frac;  // from the older record towards the newer one
  const double h = period_;
  Record r = newer;
  r.x.head<12>() =
      hermite<Vector12d>(older.x.head<12>(), older.x.tail<12>(), newer.x.head<12>(), newer.x.tail<12>(), h, s);
  r.x.tail<12>() = linear<Vector12d>(older.x.tail<12>(), newer.x.tail<12>(), s);
  r.world.p1 = hermite<Vector6d>(older.world.p1, older.world.p1d, newer.world.p1, newer.world.p1d, h, s);
  r.world.p1d = linear<Vector6d>(older.world.p1d, newer.world.p1d, s);
  r.world.p2_world =
      hermite<Vector6d>(older.world.p2_world, older.world.p2d_world, newer.world.p2_world, newer.world.p2d_world, h, s);
  r.world.p2d_world = linear<Vector6d>(older.world.p2d_world, newer.world.p2d_world, s);
  r.legs = hermite<Vector12d>(older.legs, older.leg_rates, newer.legs, newer.leg_rates, h, s);
  r.leg_rates = linear<Vector12d>(older.leg_rates, newer.leg_rates, s);
  r.world.p1dd = linear<Vector6d>(older.world.p1dd, newer.world.p1dd, s);
  r.mru_pose = hermite<Vector6d>(older.mru_pose, older.mru_rate, newer.mru_pose, newer.mru_rate, h, s);
  r.mru_rate = linear<Vector6d>(older.mru_rate, newer.mru_rate, s);
  r.mru_accel = linear<Vector6d>(older.mru_accel, newer.mru_accel, s);
  return r;
}

void PlateSensing::add_noise(PlateMeasurement& meas) {
  const MeasurementNoise& n = o_.noise;
  if (n.position == 0 && n.angle == 0 && n.velocity == 0 && n.rate == 0) return;
  const auto add = [&](Vector6d& v, double linear_sd, double angular_sd) {
    for (int k = 0; k < 6; ++k)
      v[k] += (k < 3 ? linear_sd : angular_sd) * normal_(rng_);
  };
  add(meas.p1, n.position, n.angle);
  add(meas.p2_world, n.position, n.angle);
  add(meas.p1d, n.velocity, n.rate);
  add(meas.p2d_world, n.velocity, n.rate);
}

Status PlateSensing::measure(PlateState& seen) {
  if (o_.state == StateSource::exact) {
    PlateMeasurement world = delayed(o_.delay).world;
    add_noise(world);
    measuredPlateState(m_, world, seen.p, seen.pd);
    seen.p1dd = world.p1dd;
    return Status::success();
  }
  const Record r = delayed(o_.sensors.latency);
  // The encoders: each length rounded to its count, plus noise.
  Vector12d legs = r.legs;
  for (int k = first_stage(m_); k < 2; ++k) {
    const EncoderModel& e = o_.sensors.encoders[k];
    for (int i = 6 * k; i < 6 * k + 6; ++i) {
      if (e.resolution > 0) legs[i] = std::round(legs[i] / e.resolution) * e.resolution;
      legs[i] += e.noise * normal_(rng_);
    }
  }
  // On the deck plate 1 is the ship, measured by its motion reference unit:
  // its angles' wandering error, its gyros' white noise and bias. Its
  // accelerometers only start the estimate's acceleration.
  Vector6d deck_p = Vector6d::Zero(), deck_pd = Vector6d::Zero(), deck_pdd = Vector6d::Zero();
  if (m_.mounting == Mounting::deck) {
    const MruModel& u = o_.sensors.mru;
    const Record unit = delayed(u.latency);
    deck_p = unit.mru_pose;
    deck_pd = unit.mru_rate;
    deck_pdd = unit.mru_accel;
    const double keep = u.angle_noise_time > 0 ? std::exp(-period_ / u.angle_noise_time) : 0;
    for (int i = 0; i < 3; ++i) {
      // Aligned at t = 0 (the controller holds plate 2 where the unit then
      // says), the error wanders from there.
      const double fresh = u.angle_noise * normal_(rng_);
      angle_error_[i] = keep * angle_error_[i] + std::sqrt(1 - keep * keep) * fresh;
      deck_p[3 + i] += angle_error_[i];
      deck_pd[3 + i] += u.rate_bias + u.rate_noise * normal_(rng_);
    }
  }
  const int iterations = o_.sensors.kinematics_iterations;
  if (estimator_.started) {
    // Forward kinematics from the estimate one period on, then the estimator.
    PlateState estimate;
    const Status s = core::plateStateFromLegs(m_.view(), m_.limits(), tuning_, iterations, kKinematicsTolerance,
                                              estimator_, legs, deck_p, deck_pd, estimate, estimate_P_);
    estimate_p_ = seen.p = estimate.p;
    estimate_pd_ = seen.pd = estimate.pd;
    seen.p1dd = estimate.p1dd;
    return s;
  }
  // The first tick: converged on the run's start, as if it had been running
  // before it.
  Vector12d z = r.x.head<12>();
  if (m_.mounting == Mounting::deck) z.head<6>() = deck_p;
  const Status s = core::platesFromLegs(m_.view(), m_.limits(), legs, iterations, kKinematicsTolerance, z);
  if (!s.ok()) return s;
  Vector12d zdd = Vector12d::Zero();
  zdd.head<6>() = deck_pdd;
  core::startEstimator(tuning_, estimator_, z, Vector12d(r.x.tail<12>()), zdd);
  Vector12d pdd;
  core::estimateNow(tuning_, estimator_, estimate_p_, estimate_pd_, pdd, estimate_P_);
  seen.p = estimate_p_;
  seen.pd = estimate_pd_;
  seen.p1dd = pdd.head<6>();
  return s;
}

void PlateSensing::compareWithTruth(SimulationSample& row) const {
  if (o_.state != StateSource::estimated || !estimator_.started || count_ == 0) return;
  const State& x = ring_[static_cast<size_t>(count_ - 1) % ring_.size()].x;
  double nees = 0;
  int coordinates = 0;
  for (int i = 0; i < 12; ++i) {
    const double* P = estimate_P_[i];
    const double ep = estimate_p_[i] - x[i], ev = estimate_pd_[i] - x[12 + i];
    row.estimation_error[i] = ep;
    row.estimation_sigma[i] = std::sqrt(P[0]);
    if (i < 6 * first_stage(m_)) continue;  // the deck's pose is taken exact
    const double det = P[0] * P[3] - P[1] * P[1];
    nees += (P[3] * ep * ep - 2 * P[1] * ep * ev + P[0] * ev * ev) / det;
    ++coordinates;
  }
  row.estimation_nees = nees / coordinates;
}

}  // namespace gsp
