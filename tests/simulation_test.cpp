// The closed loop: RK4's order, the still-base limit, determinism, the
// computed-torque law against the paper's law, and failures with their time.
#include "test_robots.h"

#include "gsp/simulation.h"

#include <cmath>

namespace gsp::test {
namespace {

const Vector6d kGoal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();

Vector6d home1() { return dualHome(dual(), kGoal).head<6>(); }

// Plate 1 swaying about home: a few sinusoids in every axis.
std::vector<PoseMotion> swaying_reference(double duration, double period, double scale) {
  std::vector<PoseMotion> ref;
  const Vector6d amp = scale * (Vector6d() << 0.05, 0.04, 0.06, 0.04, 0.05, 0.03).finished();
  const Vector6d w = (Vector6d() << 0.9, 1.3, 1.1, 0.7, 0.8, 1.7).finished();
  for (int k = 0; k * period <= duration + 1e-12; ++k) {
    const double t = k * period;
    PoseMotion m;
    m.p = home1();
    for (int i = 0; i < 6; ++i) {
      m.p[i] += amp[i] * std::sin(w[i] * t);
      m.pd[i] = amp[i] * w[i] * std::cos(w[i] * t);
      m.pdd[i] = -amp[i] * w[i] * w[i] * std::sin(w[i] * t);
    }
    ref.push_back(m);
  }
  return ref;
}

TEST(Simulation, Rk4ConvergesAtFourthOrder) {
  auto d = std::make_unique<DualStageData>();
  Vector12d U;
  const Vector12d home = dualHome(dual(), kGoal);
  ASSERT_TRUE(coupledInverseDynamics(dual(), *d, home, Vector12d::Zero(), Vector12d::Zero(), U).ok());
  U *= 1.02;  // a little more than the static load: the plates accelerate and tilt
  U[7] *= 1.05;
  const auto final_state = [&](double dt) {
    Eigen::Matrix<double, 24, 1> x;
    x << home, Vector12d::Zero();
    for (int n = 0; n < static_cast<int>(std::lround(0.2 / dt)); ++n)
      EXPECT_TRUE(plantStep(dual(), *d, true, U, dt, x).ok());
    return x;
  };
  const auto reference = final_state(0.2 / 512);
  double previous = 0;
  for (double dt : {0.2 / 16, 0.2 / 32, 0.2 / 64}) {
    const double error = (final_state(dt) - reference).norm();
    if (previous > 0) {
      const double order = std::log2(previous / error);
      std::cout << "[ info ] dt " << dt << ": error " << error << ", observed order " << order << "\n";
      EXPECT_NEAR(order, 4.0, 0.3);
    }
    previous = error;
  }
}

// A still, level base: the M600 holds plate 2 at its goal to integration
// accuracy, with either law (the paper's compensates stage 2's own gravity
// exactly when plate 1 does not move).
TEST(Simulation, StillBaseHoldsPlateTwoExactly) {
  const std::vector<PoseMotion> still(2001, stillPose(home1()));
  for (ControlLaw law : {ControlLaw::computed_torque, ControlLaw::paper_pd}) {
    SimulationOptions o;
    o.duration = 2.0;
    o.law = law;
    o.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
    o.coupled_plant = law == ControlLaw::computed_torque;
    SimulationResult r;
    const Status s = simulate(dual(), still, home1(), o, r);
    ASSERT_TRUE(s.ok()) << describe(s);
    EXPECT_LT(r.stage[1].max_position_error, 1e-10) << "m";
    EXPECT_LT(r.stage[1].max_angle_error, 1e-10) << "rad";
  }
}

TEST(Simulation, SameSeedSameRunBitForBit) {
  const auto ref = swaying_reference(1.0, 1e-3, 1.0);
  SimulationOptions o;
  o.duration = 1.0;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  o.noise = {1e-4, 1e-4, 1e-3, 1e-3};
  o.delay = 0.002;
  o.seed = 7;
  SimulationResult a, b, c;
  ASSERT_TRUE(simulate(dual(), ref, home1(), o, a).ok());
  ASSERT_TRUE(simulate(dual(), ref, home1(), o, b).ok());
  o.seed = 8;
  ASSERT_TRUE(simulate(dual(), ref, home1(), o, c).ok());
  ASSERT_EQ(a.samples.size(), b.samples.size());
  bool same = true, differs = false;
  for (size_t i = 0; i < a.samples.size(); ++i) {
    same = same && a.samples[i].p2_world == b.samples[i].p2_world && a.samples[i].U == b.samples[i].U;
    differs = differs || a.samples[i].U != c.samples[i].U;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs) << "another seed should give other noise";
}

// On the coupled plant the paper's law leaves the M600's weight (~1.2 kN)
// uncompensated on the E1500, which sags ~0.12 m; the sway is kept small so
// the M600's legs can still make up for it.
TEST(Simulation, ComputedTorqueBeatsThePapersLawTenfoldOnBothStages) {
  const auto ref = swaying_reference(4.0, 1e-3, 0.3);
  SimulationOptions paper, ct;
  paper.duration = ct.duration = 4.0;
  ct.law = ControlLaw::computed_torque;
  ct.gains = ControllerGains::computedTorque();
  SimulationResult rp, rc;
  ASSERT_TRUE(simulate(dual(), ref, home1(), paper, rp).ok());
  ASSERT_TRUE(simulate(dual(), ref, home1(), ct, rc).ok());
  for (int s = 0; s < 2; ++s) {
    std::cout << "[ info ] stage " << s + 1 << " mean position error: paper " << rp.stage[s].mean_position_error
              << " m, computed torque " << rc.stage[s].mean_position_error << " m\n";
    EXPECT_LT(10 * rc.stage[s].mean_position_error, rp.stage[s].mean_position_error);
    EXPECT_LT(10 * rc.stage[s].mean_angle_error, rp.stage[s].mean_angle_error);
  }
  EXPECT_GT(rc.compensation_position, 0.99);
}

TEST(Simulation, ALegPastItsStrokeStopsTheRunWithItsTime) {
  auto ref = swaying_reference(2.0, 1e-3, 0.3);
  for (size_t k = 1000; k < ref.size(); ++k) {  // plate 1 sinks from t = 1 s at 0.6 m/s
    ref[k].p[2] -= 0.6 * (k - 1000) * 1e-3;
    ref[k].pd[2] -= 0.6;
  }
  SimulationOptions o;
  o.duration = 2.0;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  SimulationResult r;
  const Status s = simulate(dual(), ref, home1(), o, r);
  // The M600 extends to hold plate 2 up until a leg runs out of stroke
  // (0.175 m of extension left at home).
  EXPECT_EQ(s.code, StatusCode::leg_too_long) << describe(s);
  EXPECT_EQ(s.stage, 2);
  EXPECT_GT(r.failure_time, 1.2);
  EXPECT_LT(r.failure_time, 1.4);
  EXPECT_NE(describe(s).find("stage 2 leg"), std::string::npos) << describe(s);
}

}  // namespace
}  // namespace gsp::test
