// The controller on bad measurements: NaN, Inf, a pose outside the
// workspace, a pose too close to a singularity. Each must give an error
// status and the documented safe output, the last good U held bit for bit
// (controller.h), never a NaN or Inf force; a good measurement afterwards
// must be served again.
#include "test_robots.h"

#include "gsp/controller.h"

#include <cmath>
#include <limits>
#include <memory>

namespace gsp::test {
namespace {

const Vector6d kGoal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();

DualStageModel dual_model() { return makeDualStageModel(e1500(), m600()); }

struct Law {
  const char* name;
  ControlLaw law;
  ControllerGains gains;
};
const Law kLaws[] = {{"paper_pd", ControlLaw::paper_pd, ControllerGains::paper()},
                     {"computed_torque", ControlLaw::computed_torque, ControllerGains::computedTorque()}};

// Both plates at home and still: what the motion reference units report.
PlateMeasurement home_measurement(const DualStageModel& m) {
  PlateMeasurement meas;
  meas.p1 = dualHome(m, kGoal).head<6>();
  meas.p2_world = kGoal;
  return meas;
}

// A controller that has served one good measurement, slightly off home so
// its output differs from the initial hold.
struct Served {
  std::unique_ptr<ControllerData> data = std::make_unique<ControllerData>();
  PoseMotion ref1;
  Vector12d good_U;
};

Served serve_one_good(const DualStageModel& m, const Law& law) {
  Served s;
  const Vector12d home = dualHome(m, kGoal);
  EXPECT_TRUE(initController(m, *s.data, home).ok());
  s.ref1 = stillPose(Vector6d(home.head<6>()));
  PlateMeasurement meas = home_measurement(m);
  meas.p1[0] += 1e-3;
  meas.p2d_world[2] = 1e-3;
  const Status st = controllerStep(m, law.law, law.gains, *s.data, meas, s.ref1, kGoal, s.good_U);
  EXPECT_TRUE(st.ok()) << law.name << ": " << describe(st);
  EXPECT_TRUE(s.good_U.allFinite()) << law.name;
  return s;
}

// The step on `bad` fails with one of `codes`, holds the last good U bit for
// bit, and the next good measurement is served again.
void expect_refused_and_held(const DualStageModel& m, const Law& law, const PlateMeasurement& bad,
                             std::initializer_list<StatusCode> codes, const std::string& what) {
  SCOPED_TRACE(std::string(law.name) + ", " + what);
  Served s = serve_one_good(m, law);
  Vector12d U = Vector12d::Constant(-12345.0);  // overwritten by the step
  const Status st = controllerStep(m, law.law, law.gains, *s.data, bad, s.ref1, kGoal, U);
  EXPECT_FALSE(st.ok()) << "accepted; U = " << U.transpose();
  bool expected_code = false;
  for (StatusCode c : codes)
    expected_code |= st.code == c;
  EXPECT_TRUE(expected_code) << "status " << toString(st.code) << ": " << describe(st);
  EXPECT_TRUE(U.allFinite()) << U.transpose();
  // Held, not recomputed: exact equality is the contract.
  EXPECT_TRUE(U == s.good_U) << "U " << U.transpose() << "\nlast good " << s.good_U.transpose();
  EXPECT_TRUE(s.data->last_output == s.good_U);

  Vector12d again;
  const Status recovered = controllerStep(m, law.law, law.gains, *s.data, home_measurement(m), s.ref1, kGoal, again);
  EXPECT_TRUE(recovered.ok()) << describe(recovered);
  EXPECT_TRUE(again.allFinite());
}

// The step on the state in plate coordinates (an estimator's) is the step
// on world measurements of the same state: the same forces to round-off,
// the same faults, the same hold.
TEST(ControllerFaults, ThePlateStateStepIsTheWorldStepOnTheSameState) {
  const DualStageModel m = dual_model();
  Rng rng(31);
  for (const Law& law : kLaws) {
    SCOPED_TRACE(law.name);
    for (int n = 0; n < 10; ++n) {
      PlateMeasurement meas = home_measurement(m);
      meas.p1 += randomVector6(rng, 0.02);
      meas.p1d = randomVector6(rng, 0.1);
      meas.p2_world += randomVector6(rng, 0.01);
      meas.p2d_world = randomVector6(rng, 0.05);
      PlateState state;
      measuredPlateState(m, meas, state.p, state.pd);
      Served world = serve_one_good(m, law), plates = serve_one_good(m, law);
      Vector12d Uw, Up;
      ASSERT_TRUE(controllerStep(m, law.law, law.gains, *world.data, meas, world.ref1, kGoal, Uw).ok());
      ASSERT_TRUE(controllerStep(m, law.law, law.gains, *plates.data, state, plates.ref1, kGoal, Up).ok());
      EXPECT_LT((Uw - Up).norm(), 1e-9 * Uw.norm()) << Uw.transpose() << "\n" << Up.transpose();
    }
    // A NaN and a stroke past its end: refused as on world measurements,
    // the last good output held.
    Served s = serve_one_good(m, law);
    PlateState bad;
    measuredPlateState(m, home_measurement(m), bad.p, bad.pd);
    bad.pd[7] = std::numeric_limits<double>::quiet_NaN();
    Vector12d U;
    EXPECT_EQ(controllerStep(m, law.law, law.gains, *s.data, bad, s.ref1, kGoal, U).code, StatusCode::bad_measurement);
    EXPECT_TRUE(U == s.good_U);
    measuredPlateState(m, home_measurement(m), bad.p, bad.pd);
    bad.p[8] += 0.3;  // plate 2 raised 0.3 m on its base
    const Status past = controllerStep(m, law.law, law.gains, *s.data, bad, s.ref1, kGoal, U);
    EXPECT_EQ(past.code, StatusCode::leg_too_long);
    EXPECT_EQ(past.stage, 2);
    EXPECT_TRUE(U == s.good_U);
  }
}

TEST(ControllerFaults, NanOrInfInAnyMeasuredComponentIsRefusedAndTheLastOutputHeld) {
  const DualStageModel m = dual_model();
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  for (const Law& law : kLaws)
    for (double bad : bad_values)
      for (int field = 0; field < 4; ++field)
        for (int k : {0, 2, 5}) {  // a position, the height, an angle
          PlateMeasurement meas = home_measurement(m);
          Vector6d* fields[] = {&meas.p1, &meas.p1d, &meas.p2_world, &meas.p2d_world};
          (*fields[field])[k] = bad;
          const char* names[] = {"p1", "p1d", "p2_world", "p2d_world"};
          expect_refused_and_held(m, law, meas, {StatusCode::bad_measurement},
                                  std::string(names[field]) + "[" + std::to_string(k) + "] = " + std::to_string(bad));
        }
}

// The measured poses are checked against the workspace before the law runs
// (strokes every tick; the condition number on the J_d the law computes):
// without it the controller served them, e.g. 30.9 MN leg forces at the
// near-singular pose below.
TEST(ControllerFaults, PlateOnePastItsStrokesIsRefused) {
  const DualStageModel m = dual_model();
  for (const Law& law : kLaws) {
    PlateMeasurement meas = home_measurement(m);
    meas.p1[2] += 0.6;        // the E1500's legs are ~1.9 m at home, 2.256 m at most
    meas.p2_world[2] += 0.6;  // plate 2 rides along, so stage 2 stays at home
    expect_refused_and_held(m, law, meas, {StatusCode::leg_too_long}, "plate 1 raised 0.6 m");
  }
}

TEST(ControllerFaults, PlateTwoPastItsStrokesIsRefused) {
  const DualStageModel m = dual_model();
  for (const Law& law : kLaws) {
    PlateMeasurement meas = home_measurement(m);
    meas.p2_world[2] += 0.3;  // the M600's legs are 0.64 m at home, 0.814 m at most
    expect_refused_and_held(m, law, meas, {StatusCode::leg_too_long}, "plate 2 raised 0.3 m");
  }
}

// Plate 1 lowered almost into its base plane: the legs lie nearly flat and
// J_d loses its rank in z. The strokes are widened so that the singularity,
// not a stroke, is what the controller has to notice.
TEST(ControllerFaults, APoseNearASingularityIsRefused) {
  DualStageModel m = dual_model();
  m.lower.leg_min = 0.01;
  PlateMeasurement meas = home_measurement(m);
  meas.p1[2] = 1e-4;
  meas.p2_world[2] = 1e-4 + (kGoal[2] - home_measurement(m).p1[2]);
  StageKinematics k;
  ASSERT_TRUE(inverseKinematics(m.lower, meas.p1, Vector6d::Zero(), k).ok());
  ASSERT_GT(conditionNumber(k.Jd), m.lower.max_condition) << "the pose is not near a singularity";
  for (const Law& law : kLaws)
    expect_refused_and_held(m, law, meas,
                            {StatusCode::near_singularity, StatusCode::singular_matrix, StatusCode::unreachable},
                            "legs nearly flat");
}

// The limit is the model's StageModel::max_condition (gsp simulate
// --max-condition): the home pose itself (cond 3.6 for the E1500) is refused
// under a limit of 3.
TEST(ControllerFaults, TheSingularityLimitIsTheModelsMaxCondition) {
  DualStageModel m = dual_model();
  m.lower.max_condition = 3.0;
  for (const Law& law : kLaws) {
    SCOPED_TRACE(law.name);
    auto data = std::make_unique<ControllerData>();
    ASSERT_TRUE(initController(m, *data, dualHome(m, kGoal)).ok());
    Vector12d U;
    const Status st = controllerStep(m, law.law, law.gains, *data, home_measurement(m),
                                     stillPose(Vector6d(dualHome(m, kGoal).head<6>())), kGoal, U);
    EXPECT_EQ(st.code, StatusCode::near_singularity) << describe(st);
    EXPECT_EQ(st.stage, 1);
    EXPECT_TRUE(U == data->last_output);
    EXPECT_TRUE(U.allFinite());
  }
}

// Stage 2's own limit: the M600 at home (cond 13.6) under a limit of 10;
// the status names stage 2 and the exact condition number.
TEST(ControllerFaults, StageTwosSingularityLimitIsItsOwn) {
  DualStageModel m = dual_model();
  m.upper.max_condition = 10.0;
  for (const Law& law : kLaws) {
    SCOPED_TRACE(law.name);
    auto data = std::make_unique<ControllerData>();
    ASSERT_TRUE(initController(m, *data, dualHome(m, kGoal)).ok());
    Vector12d U;
    const Status st = controllerStep(m, law.law, law.gains, *data, home_measurement(m),
                                     stillPose(Vector6d(dualHome(m, kGoal).head<6>())), kGoal, U);
    EXPECT_EQ(st.code, StatusCode::near_singularity) << describe(st);
    EXPECT_EQ(st.stage, 2);
    EXPECT_NEAR(st.value, 13.60, 0.01);
    EXPECT_EQ(describe(st), "stage 2: too close to a singularity: cond(J_d) = 13.6 exceeds the limit 10");
    EXPECT_TRUE(U == data->last_output);
  }
}

// A stroke fault names the stage, the leg, the length and the bound.
TEST(ControllerFaults, StrokeFaultsNameStageLegAndBound) {
  const DualStageModel m = dual_model();
  for (const Law& law : kLaws) {
    SCOPED_TRACE(law.name);
    Served s = serve_one_good(m, law);
    PlateMeasurement low = home_measurement(m);
    low.p1[2] -= 0.75;  // the E1500's legs ~1.2 m, below 1.306 m
    low.p2_world[2] -= 0.75;
    Vector12d U;
    Status st = controllerStep(m, law.law, law.gains, *s.data, low, s.ref1, kGoal, U);
    EXPECT_EQ(st.code, StatusCode::leg_too_short);
    EXPECT_EQ(st.stage, 1);
    EXPECT_EQ(st.leg, 0);
    EXPECT_DOUBLE_EQ(st.limit, m.lower.leg_min);
    EXPECT_LT(st.value, st.limit);
    EXPECT_NE(describe(st).find("stage 1 leg 1 is "), std::string::npos) << describe(st);
    EXPECT_NE(describe(st).find("below its stroke (min 1.30614 m)"), std::string::npos) << describe(st);
    EXPECT_TRUE(U == s.good_U);

    PlateMeasurement sunk = home_measurement(m);
    sunk.p2_world[2] -= 0.25;  // the M600's legs ~0.40 m, below 0.4636 m
    st = controllerStep(m, law.law, law.gains, *s.data, sunk, s.ref1, kGoal, U);
    EXPECT_EQ(st.code, StatusCode::leg_too_short) << describe(st);
    EXPECT_EQ(st.stage, 2);
    EXPECT_EQ(st.leg, 0);
    EXPECT_NE(describe(st).find("stage 2 leg 1 is "), std::string::npos) << describe(st);
    EXPECT_TRUE(U == s.good_U);
  }
}

}  // namespace
}  // namespace gsp::test
