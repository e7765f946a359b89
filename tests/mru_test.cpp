// The deck's motion as a motion reference unit gives it (gsp/sensing.h,
// MruModel): its heave against the closed form of its high-pass, its
// angles' error against its data sheet, plate 2's world error against what
// the unit's error alone makes of it, and both laws on the deck at the
// default sensors.
#include "deck_swell.h"
#include "test_robots.h"

#include "gsp/pose.h"
#include "gsp/simulation.h"
#include "gsp/stage_dynamics.h"

#include <cmath>
#include <complex>
#include <vector>

namespace gsp::test {
namespace {

// Midships on the upper deck, as the README's deck runs.
DualStageModel midships() {
  Transform t;
  t.t << 0, 0, 10.5;
  return makeDeckModel(m600(), t);
}

// 10 cm of heave and 0.3 deg of roll at an 8 s period: inside the M600's
// strokes 10.5 m above the roll axis.
const Swell kSwell{0.1, 0.3 * M_PI / 180, 2 * M_PI / 8};

SimulationResult runOnDeck(const Swell& swell, ControlLaw law, double duration, const SensorModel& sensors,
                           std::vector<SimulationSample>* rows = nullptr, StateSource state = StateSource::estimated) {
  const DualStageModel m = midships();
  SimulationOptions o;
  o.duration = duration;
  o.law = law;
  o.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  o.plate2_goal = deckGoal(m);
  o.state = state;
  o.sensors = sensors;
  o.output_period = o.control_period;
  SimulationResult r;
  const Status s = simulate(
      m, [&](long k, PoseMotion& p) { p = swell.at(k * o.control_period); }, Vector6d::Zero(), o, r,
      [&](const SimulationSample& row) {
        if (rows) rows->push_back(row);
      });
  EXPECT_TRUE(s.ok()) << describe(s);
  return r;
}

// A unit with no noise, no bias and no latency: only its heave filter.
SensorModel noiselessUnit(double heave_period) {
  SensorModel s;
  s.mru = MruModel{0, 0, 0, 0, 0, heave_period, 0};
  return s;
}

TEST(Mru, TheUnitsHeaveIsTheTrueHeaveThroughItsHighPass) {
  // A corner period of 20 s so its start-up (time constant 1 / (zeta w_h),
  // 4.5 s) is over within the run: from 30 s on, the deck's estimated heave
  // minus the true heave is Im{(H(jw) - 1) a e^(jwt)} with
  // H = s^2 / (s^2 + sqrt(2) w_h s + w_h^2), 58 % of the heave at 8 s.
  const Swell heave{0.1, 0, 2 * M_PI / 8};
  std::vector<SimulationSample> rows;
  runOnDeck(heave, ControlLaw::computed_torque, 40, noiselessUnit(20), &rows);
  const double wh = 2 * M_PI / 20;
  const std::complex<double> s(0, heave.w);
  const std::complex<double> H = s * s / (s * s + std::sqrt(2.0) * wh * s + wh * wh);
  EXPECT_NEAR(std::abs(H - 1.0), 0.58, 0.01);
  double worst = 0;
  for (const SimulationSample& row : rows) {
    if (row.t < 30) continue;
    const double want = std::imag((H - 1.0) * heave.heave * std::exp(std::complex<double>(0, heave.w * row.t)));
    worst = std::max(worst, std::abs(row.estimation_error[2] - want));
  }
  EXPECT_LT(worst, 1e-3 * heave.heave) << "the heave filter's error against its closed form";
}

TEST(Mru, ItsAnglesAreWrongByWhatItsDataSheetSays) {
  // Its angles wander by 0.02 deg rms (the data sheet's figure) and its
  // gyros' bias adds a little: the estimate's roll and pitch errors over a
  // run, after the first correlation time, are of that size, neither
  // hidden nor multiplied by the estimator.
  const SensorModel s;
  std::vector<SimulationSample> rows;
  runOnDeck(kSwell, ControlLaw::computed_torque, 20, s, &rows);
  for (int axis : {3, 4}) {
    double sq = 0;
    long n = 0;
    for (const SimulationSample& row : rows) {
      if (row.t < 1) continue;
      sq += row.estimation_error[axis] * row.estimation_error[axis];
      ++n;
    }
    const double rms = std::sqrt(sq / n);
    EXPECT_GT(rms, 0.3 * s.mru.angle_noise) << "axis " << axis;  // 0.92 and 0.69 here
    EXPECT_LT(rms, 2.0 * s.mru.angle_noise) << "axis " << axis;
  }
}

TEST(Mru, PlateTwoIsWrongInTheWorldByWhatTheUnitGetsWrong) {
  // The controller holds plate 2 at the goal as seen from where the unit
  // says the deck is: in the world it sits at T1 T1_est^-1 goal, T1 the
  // deck's true pose and T1_est the estimate the controller used. Against
  // that prediction plate 2 is within a twentieth of its world error (2.5
  // cm here, the unit's drifting heave and its angles times the 10.5 m
  // lever arm).
  const SensorModel s;
  std::vector<SimulationSample> rows;
  runOnDeck(kSwell, ControlLaw::computed_torque, 20, s, &rows);
  const Transform goal = poseTransform(deckGoal(midships()));
  double error = 0, miss = 0;
  for (const SimulationSample& row : rows) {
    const Vector6d p1_est = row.p1 + row.estimation_error.head<6>();
    const Transform T1 = poseTransform(row.p1), T1_est = poseTransform(p1_est);
    const Eigen::Vector3d predicted = T1.R * (T1_est.R.transpose() * (goal.t - T1_est.t)) + T1.t;
    const Eigen::Vector3d actual = poseTransform(row.p2_world).t;
    error = std::max(error, (actual - goal.t).norm());
    miss = std::max(miss, (actual - predicted).norm());
  }
  EXPECT_GT(error, 5e-3) << "the unit's errors reach plate 2";
  EXPECT_LT(miss, 0.05 * error);
}

TEST(Mru, OnTheDeckBothLawsRunAtTheDefaultSensors) {
  // Neither law unstable nor faulted at the default unit. The leg-force
  // noise meets the 1 % target for the paper's law (0.8 % of the 105.6 N
  // static force) and misses it for computed torque: 2.3 % here; with a
  // perfect unit 1.6 % (the encoders' 0.5 ms latency, fed through the
  // deck's motion) and on exact state 0.3 %.
  const SensorModel s;
  const double hold = 105.6;
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    const SimulationResult r = runOnDeck(kSwell, law, 20, s);
    EXPECT_EQ(r.controller_faults, 0);
    EXPECT_LT(r.stage[1].max_position_error, 0.05);
    EXPECT_LT(r.stage[1].leg_force_noise, 0.03 * hold);
  }
  const SimulationResult perfect = runOnDeck(kSwell, ControlLaw::computed_torque, 20, noiselessUnit(1e9));
  const SimulationResult exact = runOnDeck(kSwell, ControlLaw::computed_torque, 20, s, nullptr, StateSource::exact);
  const SimulationResult unit = runOnDeck(kSwell, ControlLaw::computed_torque, 20, s);
  EXPECT_LT(exact.stage[1].leg_force_noise, perfect.stage[1].leg_force_noise);
  EXPECT_LT(perfect.stage[1].leg_force_noise, unit.stage[1].leg_force_noise);
}

}  // namespace
}  // namespace gsp::test
