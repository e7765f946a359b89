#include "gsp/leg_drives.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <memory>

namespace gsp {

double frictionForce(const LegActuator& a, double v) {
  if (!a.hasFriction()) return 0.0;
  // Sliding costs no transcendental call, bit for bit the same: past 20
  // bands tanh is 1 to the last bit, and past r^2 = 50 the Stribeck term
  // (below 2e-22 of its height) is under half an ulp of the Coulomb level
  // whenever that level is at least 3.5e-6 of the height.
  double level = a.coulomb;
  const double r = v / a.stribeck_speed, height = a.breakaway - a.coulomb;
  if (height > 0 && !(r * r > 50 && height < 2.9e5 * a.coulomb)) level += height * std::exp(-r * r);
  const double x = v / a.friction_band;
  return level * (std::abs(x) < 20 ? std::tanh(x) : std::copysign(1.0, x)) + a.viscous * v;
}

double breakawayForce(const LegActuator& a) {
  if (!a.hasFriction()) return 0.0;
  // f is unimodal on v > 0 up to its peak, which lies within a few bands
  // of rest when the band is narrow against the Stribeck speed, and at
  // large v only through the viscous term (then f grows without bound and
  // no finite force holds the leg: infinity is not what is asked; the peak
  // before the Stribeck dip is). Golden-section search on [0, v_hi].
  const double v_hi = std::max(a.friction_band * 20, a.stribeck_speed > 0 ? a.stribeck_speed : a.friction_band);
  double lo = 0, hi = v_hi;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 200; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (frictionForce(a, x1) < frictionForce(a, x2))
      lo = x1;
    else
      hi = x2;
  }
  return frictionForce(a, 0.5 * (lo + hi));
}

double availableForce(const LegActuator& a, double v, double force) {
  double cap = a.peak_force;
  if (force * v > 0 && std::isfinite(a.no_load_speed)) {
    const double speed = std::abs(v);
    if (speed > a.knee_speed) cap *= std::max(0.0, (a.no_load_speed - speed) / (a.no_load_speed - a.knee_speed));
  }
  return std::clamp(force, -cap, cap);
}

namespace {

bool has_dynamics(const LegActuator& a) {
  return a.hasFriction() || a.force_bandwidth > 0 || std::isfinite(a.peak_force) || std::isfinite(a.no_load_speed);
}

}  // namespace

LegDrives::LegDrives(const DualStageModel& plant) {
  for (int i = 0; i < 12; ++i) {
    const int stage = i / 6;
    if (stage == 0 && plant.mounting == Mounting::deck) continue;  // no lower stage
    const StageModel& s = stage == 0 ? plant.lower : plant.upper;
    drive_[i] = s.robot.actuators[i % 6];
    if (!has_dynamics(drive_[i])) continue;
    stage_[stage] = true;
    ideal_ = false;
    if (drive_[i].force_bandwidth > 0) time_constant_[i] = 1 / (2 * M_PI * drive_[i].force_bandwidth);
  }
}

void LegDrives::command(const Vector12d& U) {
  if (!started_) state_ = U;
  started_ = true;
  command_ = U;
}

Vector12d LegDrives::loopForce(double s) const {
  Vector12d f = command_;
  for (int i = 0; i < 12; ++i)
    if (time_constant_[i] > 0) f[i] += (state_[i] - command_[i]) * std::exp(-s / time_constant_[i]);
  return f;
}

void LegDrives::advance(double h) { state_ = loopForce(h); }

Vector12d LegDrives::legForces(const Vector12d& loop_force, const Vector12d& leg_rates, Vector12d* friction) const {
  Vector12d net = loop_force;
  if (friction) friction->setZero();
  for (int i = 0; i < 12; ++i) {
    if (!stage_[i / 6]) continue;
    const double f = frictionForce(drive_[i], leg_rates[i]);
    net[i] = availableForce(drive_[i], leg_rates[i], loop_force[i]) - f;
    if (friction) (*friction)[i] = f;
  }
  return net;
}

double frictionStepLimit(const DualStageModel& plant, double dt, int& leg) {
  leg = -1;
  const bool deck = plant.mounting == Mounting::deck;
  Vector12d slope = Vector12d::Zero();
  for (int i = deck ? 6 : 0; i < 12; ++i) {
    const LegActuator& a = (i < 6 ? plant.lower : plant.upper).robot.actuators[i % 6];
    if (a.hasFriction()) slope[i] = std::max(a.coulomb, a.breakaway) / a.friction_band + a.viscous;
  }
  if (slope.isZero()) return 0.0;
  // The leg-space mass J^-T Mbar J^-1 at the home pose (plate 1 level at
  // its home, stage 2 at its home), over the stages that move.
  auto d = std::make_unique<DualStageData>();
  Vector12d p, pd = Vector12d::Zero();
  p << plant.lower.home, plant.upper.home;
  if (!(deck ? core::computeMountedModel(plant.view(), *d, p, pd) : computeCoupledModel(plant, *d, p, pd)).ok())
    return INFINITY;
  const int first = deck ? 6 : 0, n = deck ? 6 : 12;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  if (!deck) J.topLeftCorner(6, 6) = d->model.Jd1;
  J.bottomRightCorner(6, 6) = d->model.Jd2;
  const Eigen::MatrixXd Jinv = J.inverse();
  const Eigen::MatrixXd M = Jinv.transpose() * d->model.Mbar.bottomRightCorner(n, n) * Jinv;
  const Eigen::MatrixXd C = slope.tail(n).asDiagonal();
  // The friction's stiffest rate: the largest lambda of C x = lambda M x.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(C, M);
  Eigen::Index worst = 0;
  const double lambda = eig.eigenvalues().maxCoeff(&worst);
  eig.eigenvectors().col(worst).cwiseAbs().maxCoeff(&worst);
  leg = first + static_cast<int>(worst);
  return lambda * dt;
}

Status drivenAccelerations(const DualStageModel& m, DualStageData& d, PlantEquations equations, const LegDrives& drives,
                           const Vector12d& p, const Vector12d& pd, const Vector6d& p1dd, const Vector12d& loop_force,
                           Vector12d& pdd, Vector12d* leg_rates, Vector12d* friction) {
  const core::DualStageParameters<double> view = m.view();
  Status s = equations == PlantEquations::coupled     ? core::computeCoupledModel(view, d, p, pd)
             : equations == PlantEquations::decoupled ? core::computeDecoupledModel(view, d, p, pd)
                                                      : core::computeMountedModel(view, d, p, pd);
  if (!s.ok()) return s;
  Vector12d rates;
  rates.head<6>().noalias() = d.model.Jd1 * pd.head<6>();  // zero on the deck: Jd1 is
  rates.tail<6>().noalias() = d.model.Jd2 * pd.tail<6>();
  const Vector12d U = drives.legForces(loop_force, rates, friction);
  if (leg_rates) *leg_rates = rates;
  if (equations == PlantEquations::deck) return core::solveDeckAccelerations(d, p1dd, U, pdd);
  return core::solveAccelerations(d, U, pdd);
}

}  // namespace gsp
