// Stage 2 on a ship's deck (makeDeckModel): its plant against the coupled
// model's stage 2 rows, against a still base in closed form (a base at rest
// but turned, one accelerating in a straight line: gravity changed), forward
// against inverse dynamics; the interpolated deck motion; runs on a calm and
// a heaving deck; an operability case of each outcome.
#include "deck_swell.h"
#include "test_robots.h"

#include "operability_case.h"

#include "gsp/motion_source.h"
#include "gsp/operability.h"
#include "gsp/simulation.h"
#include "gsp/stage_dynamics.h"

#include <cmath>
#include <memory>

namespace gsp::test {
namespace {

DualStageModel deck() { return makeDeckModel(m600(), aftDeck()); }

Vector12d deckState(const DualStageModel& m, const Vector6d& p1, const Vector6d& p2_offset) {
  Vector12d p;
  p << p1, m.upper.home + p2_offset;
  return p;
}

TEST(DeckStage, ItsPlantIsTheCoupledModelsStageTwoWithPlateOnesAccelerationGiven) {
  // The dual stage's coupled model (checked against the 84 x 84 KKT system
  // in dual_stage_test) with its own mount: its p1'' put into the deck's
  // plant gives back its p2''.
  Rng rng(7);
  const DualStageModel& lab = dual();
  const DualStageModel on_deck = makeDeckModel(m600(), lab.mount);
  auto d = std::make_unique<DualStageData>();
  for (int n = 0; n < 5; ++n) {
    Vector12d p = dualHome(lab, (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished());
    p.head<6>() += randomVector6(rng, 0.08);
    p.tail<6>() += randomVector6(rng, 0.04);
    Vector12d pd;
    pd << randomVector6(rng, 0.3), randomVector6(rng, 0.3);
    Vector12d U;
    U << randomVector6(rng, 1500) + Vector6d::Constant(900), randomVector6(rng, 150) + Vector6d::Constant(100);
    Vector12d coupled, on;
    ASSERT_TRUE(coupledForwardDynamics(lab, *d, p, pd, U, coupled).ok());
    ASSERT_TRUE(deckForwardDynamics(on_deck, *d, p, pd, coupled.head<6>(), U, on).ok());
    EXPECT_TRUE(CompareToScale(on, coupled, 1e-10, "p''"));
  }
}

// The M600 alone on a still base whose gravity (in base axes) is `g_base`.
Vector6d stillBaseAcceleration(const Eigen::Vector3d& g_base, const Vector6d& p2, const Vector6d& p2d,
                               const Vector6d& U2) {
  StageModel still = m600();
  setBaseGravity(still.param, g_base);
  StageData data;
  Vector6d a;
  EXPECT_TRUE(forwardDynamics(still, data, p2, p2d, U2, a).ok());
  return a;
}

TEST(DeckStage, OnADeckAtRestButTurnedGravityTurnsWithTheBase) {
  const DualStageModel m = deck();
  Rng rng(11);
  auto d = std::make_unique<DualStageData>();
  for (int n = 0; n < 4; ++n) {
    Vector6d p1 = Vector6d::Zero();
    p1.tail<3>() = randomVector6(rng, 0.15).head<3>();  // roll, pitch, yaw of the ship
    p1.head<3>() = randomVector6(rng, 2).head<3>();
    const Vector12d p = deckState(m, p1, randomVector6(rng, 0.03));
    Vector12d pd = Vector12d::Zero();
    pd.tail<6>() = randomVector6(rng, 0.2);
    Vector12d U = Vector12d::Zero();
    U.tail<6>() = randomVector6(rng, 150) + Vector6d::Constant(100);
    Vector12d a;
    ASSERT_TRUE(deckForwardDynamics(m, *d, p, pd, Vector6d::Zero(), U, a).ok());
    const Eigen::Matrix3d R_base = poseTransform(p1).R * m.mount.R;
    const Vector6d expected =
        stillBaseAcceleration(R_base.transpose() * m600().robot.gravity, p.tail<6>(), pd.tail<6>(), U.tail<6>());
    EXPECT_TRUE(CompareToScale(Vector6d(a.tail<6>()), expected, 1e-11, "p2''"));
    EXPECT_EQ(Vector6d(a.head<6>()), Vector6d::Zero());
  }
}

TEST(DeckStage, OnADeckInUniformMotionAndStraightAccelerationGravityLessTheAccelerationActs) {
  // A base translating at any velocity (Galilean) and accelerating at b
  // without turning is a still base in gravity g - b.
  const DualStageModel m = deck();
  Rng rng(13);
  auto d = std::make_unique<DualStageData>();
  for (int n = 0; n < 4; ++n) {
    const Vector12d p = deckState(m, Vector6d::Zero(), randomVector6(rng, 0.03));
    Vector12d pd = Vector12d::Zero();
    pd.head<3>() = randomVector6(rng, 3).head<3>();
    pd.tail<6>() = randomVector6(rng, 0.2);
    Vector6d p1dd = Vector6d::Zero();
    p1dd.head<3>() = randomVector6(rng, 4).head<3>();
    Vector12d U = Vector12d::Zero();
    U.tail<6>() = randomVector6(rng, 150) + Vector6d::Constant(100);
    Vector12d a;
    ASSERT_TRUE(deckForwardDynamics(m, *d, p, pd, p1dd, U, a).ok());
    const Eigen::Vector3d g_base = m.mount.R.transpose() * (m600().robot.gravity - p1dd.head<3>());
    const Vector6d expected = stillBaseAcceleration(g_base, p.tail<6>(), pd.tail<6>(), U.tail<6>());
    EXPECT_TRUE(CompareToScale(Vector6d(a.tail<6>()), expected, 1e-11, "p2''"));
  }
}

TEST(DeckStage, InverseDynamicsUndoesForwardDynamicsOnARollingDeck) {
  const DualStageModel m = deck();
  Rng rng(17);
  auto d = std::make_unique<DualStageData>();
  for (int n = 0; n < 4; ++n) {
    Vector6d p1 = randomVector6(rng, 0.1);
    const Vector12d p = deckState(m, p1, randomVector6(rng, 0.03));
    Vector12d pd;
    pd << randomVector6(rng, 0.5), randomVector6(rng, 0.2);
    Vector12d pdd;
    pdd << randomVector6(rng, 1), randomVector6(rng, 0.5);
    Vector12d U, back;
    ASSERT_TRUE(deckInverseDynamics(m, *d, p, pd, pdd, U).ok());
    EXPECT_EQ(Vector6d(U.head<6>()), Vector6d::Zero());
    ASSERT_TRUE(deckForwardDynamics(m, *d, p, pd, pdd.head<6>(), U, back).ok());
    EXPECT_TRUE(CompareToScale(back, pdd, 1e-10, "p''"));
  }
}

TEST(DeckStage, NonFiniteInputIsRefusedNotPropagated) {
  const DualStageModel m = deck();
  auto d = std::make_unique<DualStageData>();
  const Vector12d p = deckState(m, Vector6d::Zero(), Vector6d::Zero());
  Vector12d U = Vector12d::Zero(), a = Vector12d::Constant(7);
  Vector6d p1dd = Vector6d::Zero();
  p1dd[2] = NAN;
  EXPECT_EQ(deckForwardDynamics(m, *d, p, Vector12d::Zero(), p1dd, U, a).code, StatusCode::not_finite);
  EXPECT_EQ(a, Vector12d::Constant(7));
}

TEST(DeckStage, TheInterpolatedMotionIsExactForAQuintic) {
  // p(t) = sum c_j t^j per component, j <= 5: the interpolant between its
  // values at 0 and h is p itself.
  Rng rng(19);
  Eigen::Matrix<double, 6, 6> c;
  for (int j = 0; j < 6; ++j)
    c.col(j) = randomVector6(rng, 1.0 / (j + 1));
  const auto at = [&](double t) {
    PoseMotion r;
    r.p.setZero();
    r.pd.setZero();
    r.pdd.setZero();
    for (int j = 0; j < 6; ++j) {
      r.p += c.col(j) * std::pow(t, j);
      if (j >= 1) r.pd += j * c.col(j) * std::pow(t, j - 1);
      if (j >= 2) r.pdd += j * (j - 1) * c.col(j) * std::pow(t, j - 2);
    }
    return r;
  };
  const double h = 0.7;
  for (double t : {0.0, 0.1, 0.35, 0.6, 0.7}) {
    const PoseMotion got = interpolateMotion(at(0), at(h), h, t), want = at(t);
    EXPECT_TRUE(CompareToScale(got.p, want.p, 1e-13, "p"));
    EXPECT_TRUE(CompareToScale(got.pd, want.pd, 1e-12, "p'"));
    EXPECT_TRUE(CompareToScale(got.pdd, want.pdd, 1e-11, "p''"));
  }
}

SimulationResult runOnDeck(const DualStageModel& m, const Swell& swell, ControlLaw law, double duration) {
  SimulationOptions o;
  o.duration = duration;
  o.law = law;
  o.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  o.plate2_goal = deckGoal(m);
  SimulationResult r;
  const Status s = simulate(
      m, [&](long k, PoseMotion& p) { p = swell.at(k * o.control_period); }, Vector6d::Zero(), o, r,
      [](const SimulationSample&) {});
  EXPECT_TRUE(s.ok()) << describe(s);
  return r;
}

TEST(DeckStage, OnACalmDeckPlateTwoStaysAtItsGoal) {
  const DualStageModel m = deck();
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    const SimulationResult r = runOnDeck(m, Swell{}, law, 2);
    EXPECT_LT(r.stage[1].max_position_error, 1e-12);
    EXPECT_LT(r.stage[1].max_angle_error, 1e-12);
    EXPECT_EQ(r.stage[0].max_leg_force, 0) << "no stage 1 on the deck";
    EXPECT_EQ(r.controller_faults, 0);
  }
}

TEST(DeckStage, OnAHeavingRollingDeckComputedTorqueHoldsPlateTwoAndThePaperLawLags) {
  // 3 cm of heave and 0.5 deg of roll at 1 rad/s, 40 m from the roll axis:
  // the base moves by centimetres. With the deck's acceleration fed forward
  // on the exact model, the computed-torque law's error is only the 1 ms
  // hold of its forces (a sign slip in the base's inertial load alone
  // would be 2e-5 m); the paper's law, which does not compensate the base's
  // motion, trails by orders of magnitude more (7e-5 m).
  const DualStageModel m = deck();
  const Swell swell{0.03, 0.5 * M_PI / 180, 1.0, M_PI / 2};  // heave as a cosine
  const SimulationResult ct = runOnDeck(m, swell, ControlLaw::computed_torque, 6);
  const SimulationResult pd = runOnDeck(m, swell, ControlLaw::paper_pd, 6);
  EXPECT_LT(ct.stage[1].max_position_error, 1e-6);  // 2.2e-7 m here
  EXPECT_LT(ct.stage[1].max_angle_error, 1e-6);     // 3.1e-7 rad
  EXPECT_GT(pd.stage[1].max_position_error, 10 * ct.stage[1].max_position_error);
  EXPECT_GT(ct.compensation_position, 0.99);
}

TEST(DeckStage, TheDecoupledPlantHasNoMeaningOnTheDeck) {
  SimulationOptions o;
  o.coupled_plant = false;
  SimulationResult r;
  EXPECT_THROW(simulate(
                   deck(), [](long, PoseMotion& p) { p = Swell{}.at(0); }, Vector6d::Zero(), o, r,
                   [](const SimulationSample&) {}),
               std::invalid_argument);
}

TEST(DeckStage, AnOperabilityCaseOnTheDeckNamesOnlyStageTwo) {
  studies::OperabilityOptions setup;
  setup.duration = 5;
  setup.mounting = Mounting::deck;
  setup.lever_arm = {aftDeck().t[0], aftDeck().t[1], aftDeck().t[2]};  // a sweep's mount has no yaw
  // Exact state: 40 m from the motion reference unit its 0.02 deg of angle
  // error alone moves plate 2's goal by more than the 1 cm limit.
  setup.state = StateSource::exact;
  const CaseOutcome calm = studies::runOperabilityCase(setup, {0.05, 8, 180, 1});
  EXPECT_TRUE(calm.workable()) << calm.cause;
  EXPECT_GT(calm.max_leg_force, 0);
  const CaseOutcome rough = studies::runOperabilityCase(setup, {4, 9, 90, 1});
  EXPECT_FALSE(rough.workable());
  EXPECT_EQ(rough.stage, 2) << rough.cause;
}

// A sweep's controllers are fed what gsp simulate's are by default: on the
// deck the motion reference unit's heave and angles, whose errors plate 2
// follows. Midships at Hs 2 m, Tp 6 s, head seas: within the 1 cm limit on
// exact state, past it on the sensors (the 4.4e-7 m against 2 cm).
TEST(DeckStage, AnOperabilityCaseRunsOnTheSensorsUnlessToldExact) {
  studies::OperabilityOptions setup;
  setup.duration = 8;
  setup.mounting = Mounting::deck;
  setup.lever_arm = {0, 0, 10.5};
  ASSERT_EQ(setup.state, StateSource::estimated);
  const CaseOutcome sensed = studies::runOperabilityCase(setup, {2, 6, 180, 1});
  EXPECT_EQ(sensed.limit, OperabilityLimit::plate2_position) << sensed.cause;
  EXPECT_GT(sensed.time, 1);
  setup.state = StateSource::exact;
  const CaseOutcome exact = studies::runOperabilityCase(setup, {2, 6, 180, 1});
  EXPECT_TRUE(exact.workable()) << exact.cause;
  EXPECT_LT(exact.max_position_error, 1e-5);
}

}  // namespace
}  // namespace gsp::test
