// The legs' drives (docs/model.md section 5, "Leg drives"): the reflected
// inertia against the kinematics kernel and the model's own terms, the
// energy balance with friction and the torque-speed curve, and one stage
// against closed forms (breakaway, the force loop's step and -3 dB point,
// the reflected mass in a free oscillation's frequency).
#include "test_robots.h"

#include "gsp/stage_dynamics.h"

#include <gsp_kernels.h>
#include "gsp/kinematics.h"
#include "gsp/leg_drives.h"
#include "gsp/robot_file.h"
#include "gsp/simulation.h"

#include <iostream>
#include <memory>

namespace gsp::test {
namespace {

using State = Eigen::Matrix<double, 24, 1>;

using fixtures::drivenDual;  // the shipped robots with their assumed drives

// The M600 alone on a still deck (the world), with `drive` on every leg, gravity as given.
DualStageModel stillDeck(const LegActuator& drive, const Eigen::Vector3d& gravity) {
  RobotDescription r = withoutDrives(loadRobot("M600"));
  r.gravity = gravity;
  r.has_actuators = true;
  r.actuators.fill(drive);
  return makeDeckModel(makeStageModel(r), Transform{});
}

// The models' s_d (the task-space kernels' leg_bias, on a fixed base and on
// a base moving with any twist) against the kinematics kernel's bias s.
TEST(ReflectedInertia, LegLengthBiasMatchesTheKinematicsKernel) {
  Rng rng(11);
  for (const NamedRobot& robot : bothRobots())
    for (int trial = 0; trial < 50; ++trial) {
      const Vector6d p = randomPose(*robot.model, rng), pd = randomVector6(rng, 0.6), twist = randomVector6(rng, 0.6);
      StageKinematics k;
      ASSERT_TRUE(inverseKinematics(*robot.model, p, pd, k).ok());
      StageData fixed;
      ASSERT_TRUE(computeTaskSpaceModel(*robot.model, fixed, p, pd).ok());
      ASSERT_TRUE(CompareMatrices(fixed.task.leg_bias, k.s.head<6>(), 1e-12, robot.name + " fixed base"));
      double Jd[36], mbar[78], cbar[12], pbar[12];
      Vector6d moving;
      gen::moving_task_space(p.data(), pd.data(), twist.data(), robot.model->param.data(), Jd, mbar, cbar, pbar,
                             moving.data());
      ASSERT_TRUE(CompareMatrices(moving, k.s.head<6>(), 1e-12, robot.name + " moving base"));
    }
}

// Mbar and Cbar p' of the driven dual stage are the ideal one's plus
// J_d^T diag(m_r) J_d and J_d^T diag(m_r) s_d in each stage's block.
TEST(ReflectedInertia, AddsTheReflectedMassToEachStagesBlock) {
  Rng rng(12);
  auto ideal = std::make_unique<DualStageData>(), driven = std::make_unique<DualStageData>();
  for (int trial = 0; trial < 20; ++trial) {
    Vector12d p, pd;
    p << randomPose(dual().lower, rng), randomPose(dual().upper, rng);
    pd << randomVector6(rng, 0.4), randomVector6(rng, 0.4);
    ASSERT_TRUE(computeCoupledModel(dual(), *ideal, p, pd).ok());
    ASSERT_TRUE(computeCoupledModel(drivenDual(), *driven, p, pd).ok());
    Matrix12d added = Matrix12d::Zero();
    Vector12d added_c = Vector12d::Zero();
    for (int stage = 0; stage < 2; ++stage) {
      const StageModel& s = stage == 0 ? drivenDual().lower : drivenDual().upper;
      StageKinematics k;
      ASSERT_TRUE(inverseKinematics(s, p.segment<6>(6 * stage), pd.segment<6>(6 * stage), k).ok());
      const Vector6d m_r = Eigen::Map<const Vector6d>(s.reflected_mass.data());
      added.block<6, 6>(6 * stage, 6 * stage) = k.Jd.transpose() * m_r.asDiagonal() * k.Jd;
      added_c.segment<6>(6 * stage) = k.Jd.transpose() * m_r.cwiseProduct(k.s.head<6>());
    }
    ASSERT_TRUE(CompareMatrices(driven->model.Mbar, ideal->model.Mbar + added, 1e-12, "Mbar"));
    ASSERT_TRUE(CompareMatrices(driven->model.Cbar_pd, ideal->model.Cbar_pd + added_c, 1e-12, "Cbar p'"));
    ASSERT_TRUE(CompareMatrices(driven->model.Pbar, ideal->model.Pbar, 0, "Pbar"));
  }
  EXPECT_NEAR(drivenDual().lower.reflected_mass[0], 2.5e-3 * std::pow(2 * M_PI / 0.020, 2), 1e-12);
}

TEST(Friction, IsOddDissipativeAndTendsToCoulombPlusViscous) {
  const LegActuator& a = drivenDual().lower.robot.actuators[0];
  for (double v : {1e-5, 3e-4, 1e-3, 4e-3, 0.02, 0.3}) {
    EXPECT_EQ(frictionForce(a, -v), -frictionForce(a, v));
    EXPECT_GT(frictionForce(a, v) * v, 0);
  }
  EXPECT_EQ(frictionForce(a, 0), 0);
  const double v = 0.4;  // 400 bands, 40 Stribeck speeds past rest
  EXPECT_NEAR(frictionForce(a, v), a.coulomb + a.viscous * v, 1e-9);
  // The band takes a little off the breakaway force, no more than 6 %.
  for (const StageModel* s : {&drivenDual().lower, &drivenDual().upper}) {
    const LegActuator& d = s->robot.actuators[0];
    EXPECT_LE(breakawayForce(d), d.breakaway);
    EXPECT_GT(breakawayForce(d), 0.94 * d.breakaway) << s->robot.name;
    std::cout << "[ info ] " << s->robot.name << "'s drive breaks loose at " << breakawayForce(d) << " N of "
              << d.breakaway << " N\n";
  }
}

TEST(TorqueSpeed, PeakToTheKneeFallingToZeroAtNoLoadAndBrakingAtPeak) {
  const LegActuator& a = drivenDual().lower.robot.actuators[0];  // 12 kN, knee 0.5 m/s, no load 0.8 m/s
  EXPECT_EQ(availableForce(a, 0.3, 20000), 12000);
  EXPECT_EQ(availableForce(a, 0.3, -20000), -12000);
  EXPECT_NEAR(availableForce(a, 0.65, 20000), 6000, 1e-9);
  EXPECT_EQ(availableForce(a, 0.9, 20000), 0);
  EXPECT_EQ(availableForce(a, 0.9, -20000), -12000);  // braking
  EXPECT_EQ(availableForce(a, 0.65, 100), 100);
}

TEST(ForceLoop, StepResponseIsTheFirstOrderExponentialAcrossTicks) {
  LegActuator drive;
  drive.force_bandwidth = 20;  // Hz
  const DualStageModel m = stillDeck(drive, Eigen::Vector3d::Zero());
  LegDrives drives(m);
  ASSERT_FALSE(drives.ideal());
  drives.command(Vector12d::Zero());
  const Vector12d U = Vector12d::Constant(1000);
  const double tau = 1 / (2 * M_PI * 20), h = 1e-3;
  for (int k = 0; k < 200; ++k) {
    drives.command(U);
    for (double s : {0.0, 0.3e-3, 1e-3}) {
      const double t = k * h + s;
      EXPECT_NEAR(drives.loopForce(s)[7], 1000 * (1 - std::exp(-t / tau)), 1e-9) << t;
    }
    drives.advance(h);
  }
}

// A sine command at the corner, held per tick at 100 kHz: the loop's
// steady amplitude is 1/sqrt(2) of it (-3 dB), within the hold's own loss.
TEST(ForceLoop, ThreeDecibelsDownAtItsCorner) {
  LegActuator drive;
  drive.force_bandwidth = 50;
  const DualStageModel m = stillDeck(drive, Eigen::Vector3d::Zero());
  LegDrives drives(m);
  const double h = 1e-5, f = 50;
  double peak = 0;
  for (int k = 0; k < 20000; ++k) {  // 0.2 s: ten periods, five time constants settle in 16 ms
    drives.command(Vector12d::Constant(std::sin(2 * M_PI * f * (k + 0.5) * h)));
    if (k > 10000) peak = std::max(peak, drives.loopForce(0)[6]);
    drives.advance(h);
  }
  EXPECT_NEAR(peak, 1 / std::sqrt(2.0), 2e-4);
}

// Mechanical energy of a plant state, the drives' spin 1/2 m_r d'^2 included.
double mechanicalEnergy(const DualStageModel& m, const Vector12d& p, const Vector12d& pd) {
  const bool deck = m.mounting == Mounting::deck;
  StageKinematics a, b;
  EXPECT_TRUE(inverseKinematics(m.upper, p.tail<6>(), pd.tail<6>(), b).ok());
  Vector24d X2, X2d;
  fullCoordinates(b, p.tail<6>(), pd.tail<6>(), X2, X2d);
  Vector30d x2, x2d;
  x2 << p.head<6>(), X2;
  x2d << pd.head<6>(), X2d;
  double T1 = 0, V1 = 0, T2, V2;
  movingEnergy(m.upper.param, x2, x2d, T2, V2);
  double spin = 0;
  for (int i = 0; i < 6; ++i)
    spin += 0.5 * m.upper.reflected_mass[i] * b.qd[i] * b.qd[i];
  if (!deck) {
    EXPECT_TRUE(inverseKinematics(m.lower, p.head<6>(), pd.head<6>(), a).ok());
    Vector24d X1, X1d;
    fullCoordinates(a, p.head<6>(), pd.head<6>(), X1, X1d);
    energy(m.lower.param, X1, X1d, T1, V1);
    for (int i = 0; i < 6; ++i)
      spin += 0.5 * m.lower.reflected_mass[i] * a.qd[i] * a.qd[i];
  }
  return T1 + V1 + T2 + V2 + spin;
}

// Springy legs about the home through the drives (friction, the
// torque-speed curve): the change of T + V equals the work of the drives'
// forces minus the friction's dissipation, both integrated with the state.
void checkEnergyBalance(const DualStageModel& m, const Vector12d& v0, double seconds, double dt) {
  const bool deck = m.mounting == Mounting::deck;
  const PlantEquations equations = deck ? PlantEquations::deck : PlantEquations::coupled;
  auto d = std::make_unique<DualStageData>();
  LegDrives drives(m);
  Vector12d home = Vector12d::Zero(), zero = Vector12d::Zero(), U_static;
  if (deck)
    home.tail<6>() = m.upper.home;
  else
    home = dualHome(m, (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished());
  ASSERT_TRUE((deck ? deckInverseDynamics(m, *d, home, zero, zero, U_static)
                    : coupledInverseDynamics(m, *d, home, zero, zero, U_static))
                  .ok());
  const auto lengths = [&](const Vector12d& p) {
    Vector12d l = Vector12d::Zero();
    StageKinematics k;
    EXPECT_TRUE(inverseKinematics(m.upper, p.tail<6>(), Vector6d::Zero(), k).ok());
    l.tail<6>() = k.lengths;
    if (!deck) {
      EXPECT_TRUE(inverseKinematics(m.lower, p.head<6>(), Vector6d::Zero(), k).ok());
      l.head<6>() = k.lengths;
    }
    return l;
  };
  const Vector12d d_home = lengths(home);
  const double k_leg = 2e5;                        // N/m on every leg
  using Augmented = Eigen::Matrix<double, 26, 1>;  // p, p', work, dissipation
  double power_peak = 0;
  const auto rhs = [&](const Augmented& y) {
    const Vector12d p = y.head<12>(), pd = y.segment<12>(12);
    const Vector12d F = U_static - k_leg * (lengths(p) - d_home);
    Vector12d pdd, rates, friction;
    EXPECT_TRUE(drivenAccelerations(m, *d, equations, drives, p, pd, Vector6d::Zero(), F, pdd, &rates, &friction).ok());
    double work = 0, loss = 0;
    for (int i = deck ? 6 : 0; i < 12; ++i) {
      work += availableForce(drives.actuator(i), rates[i], F[i]) * rates[i];
      loss += friction[i] * rates[i];
    }
    power_peak = std::max(power_peak, std::abs(loss));
    Augmented dy;
    dy << pd, pdd, work, loss;
    if (deck) dy.segment<6>(12).setZero();
    return dy;
  };
  Augmented y;
  y << home, v0, 0, 0;
  const double E0 = mechanicalEnergy(m, home, v0);
  double worst = 0, scale = 0;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int step = 0; step < steps; ++step) {
    const Augmented k1 = rhs(y), k2 = rhs(y + 0.5 * dt * k1), k3 = rhs(y + 0.5 * dt * k2), k4 = rhs(y + dt * k3);
    y += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (step % 200 == 199) {
      const double change = mechanicalEnergy(m, y.head<12>(), y.segment<12>(12)) - E0;
      worst = std::max(worst, std::abs(change - (y[24] - y[25])));
      scale = std::max({scale, std::abs(y[24]), std::abs(y[25])});
    }
  }
  std::cout << "[ info ] " << (deck ? "M600 on a still deck" : "dual stage") << ": over " << seconds
            << " s the drives did " << y[24] << " J, friction took " << y[25] << " J; balance off by " << worst
            << " J\n";
  EXPECT_GT(y[25], 1.0);  // the friction did work
  EXPECT_LT(worst, 1e-9 * scale);
}

TEST(LegDrivesEnergy, BalancesOnTheDualStage) {
  Vector12d v0;
  v0 << 0.03, -0.02, 0.02, 0.02, -0.03, 0.03, -0.02, 0.03, 0.01, 0.03, 0.02, -0.02;
  checkEnergyBalance(drivenDual(), v0, 10.0, 1e-4);
}

TEST(LegDrivesEnergy, BalancesOnOneStage) {
  const DualStageModel m = makeDeckModel(makeStageModel(loadRobot("M600")), Transform{});
  Vector12d v0 = Vector12d::Zero();
  v0.tail<6>() << 0.1, -0.15, 0.2, 0.25, -0.2, 0.15;
  checkEnergyBalance(m, v0, 10.0, 5e-5);
}

// Stage 2 in zero gravity on a still deck, every leg's drive force ramped
// alike: the plate heaves once the force passes the friction law's peak.
TEST(Breakaway, ALegBreaksLooseAtTheFrictionsPeak) {
  LegActuator drive;
  drive.coulomb = 60;
  drive.breakaway = 90;
  drive.stribeck_speed = 0.01;
  drive.friction_band = 5e-4;
  drive.viscous = 100;
  const DualStageModel m = stillDeck(drive, Eigen::Vector3d::Zero());
  LegDrives drives(m);
  auto d = std::make_unique<DualStageData>();
  Vector12d p = Vector12d::Zero(), pd = Vector12d::Zero();
  p.tail<6>() = m.upper.home;
  const double ramp = 50;  // N/s
  const double dt = 1e-4;
  double t = 0, broke_at = -1, creep = 0;
  for (int step = 0; step < 40000 && broke_at < 0; ++step, t += dt) {
    const auto f = [&](double time, const Vector12d& q, const Vector12d& qd, Vector12d& a) {
      Vector12d rates;
      EXPECT_TRUE(drivenAccelerations(m, *d, PlantEquations::deck, drives, q, qd, Vector6d::Zero(),
                                      Vector12d::Constant(ramp * time), a, &rates)
                      .ok());
      return rates;
    };
    Vector12d a1, a2, a3, a4;
    const Vector12d r = f(t, p, pd, a1);
    if (ramp * t < 0.8 * breakawayForce(drive)) creep = std::max(creep, r.tail<6>().cwiseAbs().maxCoeff());
    if (r.tail<6>().minCoeff() > 10 * drive.friction_band) broke_at = t;
    f(t + dt / 2, p + dt / 2 * pd, pd + dt / 2 * a1, a2);
    f(t + dt / 2, p + dt / 2 * (pd + dt / 2 * a1), pd + dt / 2 * a2, a3);
    f(t + dt, p + dt * (pd + dt / 2 * a2), pd + dt * a3, a4);
    p += dt / 6 * (pd + 2 * (pd + dt / 2 * a1) + 2 * (pd + dt / 2 * a2) + (pd + dt * a3));
    pd += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  ASSERT_GT(broke_at, 0) << "the legs never broke loose";
  const double force = ramp * broke_at;
  std::cout << "[ info ] broke loose at " << force << " N (the law's peak " << breakawayForce(drive) << " N, breakaway "
            << drive.breakaway << " N); creep below 80 % of it at most " << creep << " m/s\n";
  EXPECT_NEAR(force, breakawayForce(drive), 0.02 * breakawayForce(drive));
  EXPECT_GT(breakawayForce(drive), 0.97 * drive.breakaway);
  EXPECT_LT(creep, 2 * drive.friction_band);  // held: the band's creep, not sliding
}

// A small heave oscillation on springy legs in zero gravity: heave is a
// mode of the symmetric M600, so omega^2 = k sum c_i^2 / (Mbar_zz + m_r
// sum c_i^2), c_i = dd_i/dz; measured by zero crossings with and without
// the reflected mass.
TEST(ReflectedInertia, LowersAFreeOscillationsFrequencyAsItsClosedForm) {
  for (double rotor : {0.0, 2.4e-4}) {
    LegActuator drive;
    drive.rotor_inertia = rotor;
    drive.screw_lead = 0.016;
    const DualStageModel m = stillDeck(drive, Eigen::Vector3d::Zero());
    auto d = std::make_unique<DualStageData>();
    Vector12d p = Vector12d::Zero(), pd = Vector12d::Zero();
    p.tail<6>() = m.upper.home;
    StageKinematics k;
    ASSERT_TRUE(inverseKinematics(m.upper, m.upper.home, Vector6d::Zero(), k).ok());
    const Vector6d d_home = k.lengths, c = k.Jd.col(2);
    ASSERT_TRUE(core::computeMountedModel(m.view(), *d, p, pd).ok());
    const double k_leg = 1e6, m_r = m.upper.reflected_mass[0];
    const double M_zz = d->model.Mbar(8, 8) - m_r * c.squaredNorm();  // the mechanism's own
    const double omega = std::sqrt(k_leg * c.squaredNorm() / (M_zz + m_r * c.squaredNorm()));
    p[8] += 1e-6;
    const auto accel = [&](const Vector12d& q, const Vector12d& qd) {
      StageKinematics kk;
      EXPECT_TRUE(inverseKinematics(m.upper, q.tail<6>(), Vector6d::Zero(), kk).ok());
      Vector12d U = Vector12d::Zero(), a;
      U.tail<6>() = -k_leg * (kk.lengths - d_home);
      EXPECT_TRUE(deckForwardDynamics(m, *d, q, qd, Vector6d::Zero(), U, a).ok());
      return a;
    };
    const double period = 2 * M_PI / omega, dt = period / 2000;
    std::vector<double> crossings;
    double t = 0, last = p[8] - m.upper.home[2];
    for (int step = 0; step < 2000 * 6; ++step, t += dt) {
      const Vector12d a1 = accel(p, pd), a2 = accel(p + dt / 2 * pd, pd + dt / 2 * a1),
                      a3 = accel(p + dt / 2 * (pd + dt / 2 * a1), pd + dt / 2 * a2),
                      a4 = accel(p + dt * (pd + dt / 2 * a2), pd + dt * a3);
      p += dt / 6 * (pd + 2 * (pd + dt / 2 * a1) + 2 * (pd + dt / 2 * a2) + (pd + dt * a3));
      pd += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      const double now = p[8] - m.upper.home[2];
      if ((last < 0) != (now < 0)) crossings.push_back(t + dt * last / (last - now));
      last = now;
    }
    ASSERT_GE(crossings.size(), 10u);
    const double measured = 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    std::cout << "[ info ] heave period with m_r = " << m_r << " kg: " << measured << " s, closed form " << period
              << " s\n";
    EXPECT_NEAR(measured, period, 1e-4 * period);
  }
}

// A drive table of zeros is ideal legs: the same run bit for bit.
TEST(LegDrives, AnAllZeroTableIsTheIdealLegsBitForBit) {
  RobotDescription lower = withoutDrives(loadRobot("E1500")), upper = withoutDrives(loadRobot("M600"));
  lower.has_actuators = upper.has_actuators = true;
  const DualStageModel zeros = makeDualStageModel(makeStageModel(lower), makeStageModel(upper));
  ASSERT_TRUE(LegDrives(zeros).ideal());
  SimulationOptions o;
  o.duration = 2;
  o.law = ControlLaw::computed_torque;
  o.state = StateSource::exact;
  const PoseMotion still = stillPose(Vector6d(dualHome(dual(), o.plate2_goal).head<6>()));
  const std::vector<PoseMotion> reference(2001, still);
  SimulationResult a, b;
  ASSERT_TRUE(simulate(dual(), reference, still.p, o, a).ok());
  ASSERT_TRUE(simulate(zeros, reference, still.p, o, b).ok());
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i)
    ASSERT_EQ(a.samples[i].U, b.samples[i].U) << i;
}

// The shipped drives run at the default 1 ms step.
TEST(LegDrives, TheShippedDrivesFitTheDefaultStep) {
  int leg = -1;
  const double lab = frictionStepLimit(drivenDual(), 1e-3, leg);
  const DualStageModel deck = makeDeckModel(makeStageModel(loadRobot("M600")), Transform{});
  const double on_deck = frictionStepLimit(deck, 1e-3, leg);
  std::cout << "[ info ] the friction's stiffest rate times the 1 ms step: " << lab << " in the lab, " << on_deck
            << " on the deck (RK4 allows 2.78)\n";
  EXPECT_GT(lab, 0.1);
  EXPECT_LT(lab, 2);
  EXPECT_LT(on_deck, 2);
}

// Computed torque on the driven plant, plate 1 heaving 3 cm at 0.25 Hz:
// friction feedforward at the desired leg rates takes most of plate 2's error away.
TEST(FrictionCompensation, CutsComputedTorquesErrorOnTheDrivenPlant) {
  SimulationOptions o;
  o.duration = 4;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  o.state = StateSource::exact;
  const Vector6d home1 = dualHome(drivenDual(), o.plate2_goal).head<6>();
  std::vector<PoseMotion> reference(4001);
  for (size_t k = 0; k < reference.size(); ++k) {
    const double t = 1e-3 * static_cast<double>(k), w = 2 * M_PI * 0.25;
    reference[k] = stillPose(home1);
    reference[k].p[2] += 0.03 * std::sin(w * t);
    reference[k].pd[2] = 0.03 * w * std::cos(w * t);
    reference[k].pdd[2] = -0.03 * w * w * std::sin(w * t);
  }
  double mean[3];
  for (FrictionCompensation f :
       {FrictionCompensation::none, FrictionCompensation::desired, FrictionCompensation::measured}) {
    o.friction_compensation = f;
    SimulationResult r;
    ASSERT_TRUE(simulate(drivenDual(), reference, home1, o, r).ok());
    mean[static_cast<int>(f)] = r.stage[1].mean_position_error;
  }
  std::cout << "[ info ] plate 2's mean error: " << mean[0] << " m uncompensated, " << mean[1]
            << " m with friction feedforward, " << mean[2] << " m on the measured rates\n";
  EXPECT_LT(mean[1], 0.1 * mean[0]);
  EXPECT_LT(mean[2], 0.5 * mean[0]);
}

// The drives' friction too steep for the step is refused, naming the leg and the band it needs.
TEST(LegDrives, AFrictionBandTooNarrowForTheStepIsRefused) {
  LegActuator drive;
  drive.coulomb = 90;
  drive.friction_band = 1e-6;
  const DualStageModel m = stillDeck(drive, Eigen::Vector3d(0, 0, -9.81));
  SimulationOptions o;
  o.duration = 0.01;
  const PoseMotion still = stillPose(Vector6d(Vector6d::Zero()));
  SimulationResult r;
  try {
    simulate(m, std::vector<PoseMotion>(11, still), still.p, o, r);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("widen actuator.friction_band to at least"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gsp::test
