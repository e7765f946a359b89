// Measurements as the machines make them (gsp/sensing.h, gsp/core/
// plate_estimator.h): forward kinematics from the encoders against inverse
// kinematics to the encoder's resolution; the estimator against closed-form
// limits and against the simulator's exact state (bias-free, its errors
// consistent with the covariance it claims); both laws on estimated state at
// the default sensor model against the targets.
#include "test_robots.h"

#include "gsp/scenario.h"
#include "gsp/ship_motion.h"
#include "gsp/simulation.h"

#include <cmath>

namespace gsp::test {
namespace {

const Vector6d kGoal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();

// The main job's first seconds at a scale every law keeps inside the strokes.
const PlateReference& seaReference(double duration) {
  static PlateReference ref;
  static double planned = 0;
  if (planned != duration) {
    ShipMotion ship;
    ReferencePlan plan;
    plan.duration = duration;
    plan.translation_scale = 0.01;
    plan.rotation_scale = 1.0;
    double t = 0;
    EXPECT_TRUE(planPlateReference(dual(), ship, plan, ref, t).ok());
    planned = duration;
  }
  return ref;
}

SimulationResult run(ControlLaw law, StateSource state, double duration, const SensorModel& sensors = {}) {
  SimulationOptions o;
  o.duration = duration;
  o.law = law;
  o.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  o.state = state;
  o.sensors = sensors;
  o.output_period = o.control_period;
  const PlateReference& ref = seaReference(duration);
  SimulationResult r;
  const Status s = simulate(dual(), ref.samples, ref.home1, o, r);
  EXPECT_TRUE(s.ok()) << describe(s);
  return r;
}

TEST(Sensing, ForwardKinematicsFromTheEncodersIsInverseKinematicsToTheResolution) {
  Rng rng(23);
  const DualStageModel& m = dual();
  SensorModel sensors;
  const double res = sensors.encoders[0].resolution;
  for (int n = 0; n < 20; ++n) {
    Vector12d p = dualHome(m, kGoal);
    p.head<6>() += randomVector6(rng, 0.08);
    p.tail<6>() += randomVector6(rng, 0.04);
    Vector12d legs;
    RowMatrix6d J[2];
    for (int k = 0; k < 2; ++k) {
      StageKinematics kin;
      ASSERT_TRUE(inverseKinematics(k ? m.upper : m.lower, p.segment<6>(6 * k), Vector6d::Zero(), kin).ok());
      legs.segment<6>(6 * k) = (kin.lengths / res).array().round() * res;  // the counts
      J[k] = kin.Jd;
    }
    // Warm-started from a pose a tick's travel away (1 mm, 1 mrad).
    Vector12d seed = p + Vector12d::Constant(1e-3);
    Vector12d back;
    ASSERT_TRUE(platesFromLegs(m, legs, seed, sensors.kinematics_iterations, back).ok());
    for (int k = 0; k < 2; ++k) {
      // Each coordinate within what half a count on every leg can move it.
      const Vector6d bound = J[k].inverse().cwiseAbs() * Vector6d::Constant(res / 2);
      const Vector6d error = (back - p).segment<6>(6 * k).cwiseAbs();
      EXPECT_TRUE((error.array() <= bound.array() * (1 + 1e-6) + 1e-12).all())
          << "stage " << k + 1 << ": error " << error.transpose() << " bound " << bound.transpose();
    }
  }
}

TEST(Sensing, ForwardKinematicsThatCannotConvergeInItsStepsIsAFaultNamingTheStage) {
  const DualStageModel& m = dual();
  const Vector12d p = dualHome(m, kGoal);
  Vector12d legs;
  for (int k = 0; k < 2; ++k) {
    StageKinematics kin;
    ASSERT_TRUE(inverseKinematics(k ? m.upper : m.lower, p.segment<6>(6 * k), Vector6d::Zero(), kin).ok());
    legs.segment<6>(6 * k) = kin.lengths;
  }
  Vector12d seed = p;
  seed.tail<6>() += Vector6d::Constant(0.05);  // far from the solution: one step is not enough
  Vector12d out;
  const Status s = platesFromLegs(m, legs, seed, 1, out);
  EXPECT_EQ(s.code, StatusCode::no_convergence);
  EXPECT_EQ(s.stage, 2);
}

TEST(Sensing, TheSteadyStateEstimatorHasItsCornerWhereItsTuningSetsIt) {
  // From the measurement to the estimate, in the continuous limit,
  // H = (2 w s^2 + 2 w^2 s + w^3) / (s^3 + 2 w s^2 + 2 w^2 s + w^3): its
  // gain is 1 at a tenth of the corner, sqrt(5/2) at it, 0.2 at ten times it.
  core::EstimatorTuning<double> t;
  t.period = 1e-4;  // well above the corner: the discrete filter near its continuous limit
  const double corner = 2 * M_PI * 20;
  t.corner.setConstant(corner);
  const auto gain = [&](double w) {
    core::PlateEstimator<double> e;
    core::startEstimator(t, e, Vector12d(Vector12d::Zero()));
    double peak = 0;
    const int n = static_cast<int>(40 * 2 * M_PI / w / t.period);
    for (int k = 1; k <= n; ++k) {
      Vector12d z = Vector12d::Constant(std::sin(w * k * t.period));
      core::estimatorStep(t, e, z);
      if (k > n / 2) peak = std::max(peak, std::abs(e.x[0][0]));
    }
    return peak;
  };
  EXPECT_NEAR(gain(corner / 10), 1, 1e-3);
  EXPECT_NEAR(gain(corner), std::sqrt(2.5), 0.02);
  EXPECT_NEAR(gain(10 * corner), 0.2, 0.01);
}

TEST(Sensing, TheEstimateIsBiasFreeAndItsErrorsAreWhatItsCovarianceSays) {
  // After its start-up (the first 0.1 s, sixty of its time constants: it
  // starts knowing the rates but not the accelerations), every tick of a
  // run on the sea: the mean error well inside the sigma the filter claims,
  // and the normalised squared error of (p, p') at its mean of 2 or below
  // (above would be a filter claiming more than it knows).
  const SimulationResult r = run(ControlLaw::computed_torque, StateSource::estimated, 10);
  ASSERT_GT(r.samples.size(), 9000u);
  Vector12d mean = Vector12d::Zero(), sigma = Vector12d::Zero();
  double nees = 0, n = 0;
  for (const SimulationSample& s : r.samples) {
    if (s.t < 0.1) continue;
    mean += s.estimation_error;
    sigma += s.estimation_sigma;
    nees += s.estimation_nees;
    ++n;
  }
  mean /= n;
  sigma /= n;
  nees /= n;
  EXPECT_GT(nees, 0.5);
  EXPECT_LT(nees, 2.5);
  for (int i = 0; i < 12; ++i)
    EXPECT_LT(std::abs(mean[i]), 0.1 * sigma[i]) << "coordinate " << i;
}

// The smallest static leg force of each stage holding the scenario's home.
Eigen::Vector2d staticLegForce() {
  auto d = std::make_unique<DualStageData>();
  Vector12d U;
  EXPECT_TRUE(
      coupledInverseDynamics(dual(), *d, dualHome(dual(), kGoal), Vector12d::Zero(), Vector12d::Zero(), U).ok());
  return {U.head<6>().cwiseAbs().minCoeff(), U.tail<6>().cwiseAbs().minCoeff()};
}

TEST(Sensing, AtTheDefaultSensorsBothLawsHoldPlateTwoWithLittleForceNoise) {
  const Eigen::Vector2d hold = staticLegForce();  // 923.9 N and 105.6 N
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    const SimulationResult r = run(law, StateSource::estimated, 10);
    const SimulationResult exact = run(law, StateSource::exact, 10);
    EXPECT_EQ(r.controller_faults, 0);
    // Plate 2 within micrometres: 2.7 um for the paper's law (2.6 on
    // exact state), 0.18 um for computed torque (0.014).
    EXPECT_LT(r.stage[1].max_position_error, 1.1 * exact.stage[1].max_position_error + 2e-7);
    // The target, 1 % of the static force: 0.006 % and 0.67 % for the
    // paper's law, 0.36 % and 0.90 % for computed torque.
    EXPECT_LT(r.stage[0].leg_force_noise, 0.01 * hold[0]);
    EXPECT_LT(r.stage[1].leg_force_noise, 0.01 * hold[1]);
    EXPECT_LT(exact.stage[1].leg_force_noise, 1e-3 * hold[1]) << "exact state: no noise to pass on";
  }
}

TEST(Sensing, PredictionOverTheLatencyKeepsComputedTorqueCloseToNoLatency) {
  // 5 ms late, computed torque's plate 2 error stays within the target of
  // twice the error without latency (1.6 times), and the prediction is what
  // keeps it there (2.0 times without it). The paper's law does not
  // survive 1 ms at the default corner (its M600 angular damping loop runs
  // at K_D / I ~ 700 rad/s): the README's sensitivity.
  SensorModel none;
  none.latency = 0;
  SensorModel late;
  late.latency = 0.005;
  SensorModel unpredicted = late;
  unpredicted.predict_latency = false;
  const SimulationResult base = run(ControlLaw::computed_torque, StateSource::estimated, 10, none);
  const SimulationResult predicted = run(ControlLaw::computed_torque, StateSource::estimated, 10, late);
  const SimulationResult plain = run(ControlLaw::computed_torque, StateSource::estimated, 10, unpredicted);
  EXPECT_LT(predicted.stage[1].max_position_error, 2 * base.stage[1].max_position_error);
  EXPECT_LT(predicted.stage[1].max_position_error, plain.stage[1].max_position_error);
}

}  // namespace
}  // namespace gsp::test
