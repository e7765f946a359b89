// The run in memory independent of its duration: the fitted reference
// streamed as the run goes equals the planned one sample for sample, the
// streamed rows equal the stored ones, and a failed run keeps the metrics of
// the ticks it ran.
#include "test_robots.h"

#include "gsp/scenario.h"
#include "gsp/ship_motion.h"
#include "gsp/simulation.h"

#include <algorithm>
#include <cmath>

namespace gsp::test {
namespace {

const Vector6d kGoal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();

ReferencePlan main_job_plan(double duration) {
  ReferencePlan plan;
  plan.duration = duration;
  plan.plate2_goal = kGoal;
  return plan;
}

bool same_row(const SimulationSample& a, const SimulationSample& b) {
  return a.t == b.t && a.p1 == b.p1 && a.p1_ref == b.p1_ref && a.p2_world == b.p2_world && a.legs == b.legs &&
         a.leg_rates == b.leg_rates && a.leg_accelerations == b.leg_accelerations && a.U == b.U &&
         a.error1_position == b.error1_position && a.error2_angle == b.error2_angle;
}

// Sample k at random (plateReferenceAt: ShipMotion::sample) is within 1e-12
// of each component's peak of the planned samples, which step through the
// sea as ShipMotionSampler does.
TEST(StreamingSimulation, TheFittedReferenceEqualsThePlannedSamples) {
  const ShipMotion sea{ShipMotionOptions{}};
  const ReferencePlan plan = main_job_plan(3.0);
  PlateReference planned, fitted;
  double t1 = 0, t2 = 0;
  ASSERT_TRUE(planPlateReference(dual(), sea, plan, planned, t1).ok());
  ASSERT_TRUE(fitPlateReference(dual(), sea, plan, fitted, t2).ok());
  EXPECT_TRUE(fitted.samples.empty());
  EXPECT_EQ(fitted.translation_scale, planned.translation_scale);
  EXPECT_EQ(fitted.home1, planned.home1);
  ASSERT_EQ(planned.samples.size(), 3001u);
  double worst = 0;
  for (long k = 0; k < 3001; ++k) {
    const PoseMotion r = plateReferenceAt(sea, plan, fitted, k);
    const PoseMotion& p = planned.samples[static_cast<size_t>(k)];
    worst = std::max({worst, (r.p - p.p).cwiseAbs().maxCoeff(), (r.pd - p.pd).cwiseAbs().maxCoeff(),
                      (r.pdd - p.pdd).cwiseAbs().maxCoeff()});
  }
  EXPECT_LT(worst, 1e-12);
}

// A long run's stream and a short run's planned samples are the same
// numbers: both step through the sea with ShipMotionSampler.
TEST(StreamingSimulation, TheReferenceStreamIsThePlannedSamples) {
  const ShipMotion sea{ShipMotionOptions{}};
  const ReferencePlan plan = main_job_plan(3.0);
  PlateReference planned;
  double t = 0;
  ASSERT_TRUE(planPlateReference(dual(), sea, plan, planned, t).ok());
  PlateReferenceStream stream(sea, plan, planned);
  for (const PoseMotion& p : planned.samples) {
    PoseMotion r;
    stream.next(r);
    ASSERT_TRUE(r.p == p.p && r.pd == p.pd && r.pdd == p.pdd);
  }
  EXPECT_GT(planned.samples.back().pd.norm(), 0) << "a moving reference";
}

TEST(StreamingSimulation, StreamedRowsEqualTheStoredOnes) {
  const ShipMotion sea{ShipMotionOptions{}};
  const ReferencePlan plan = main_job_plan(2.0);
  PlateReference ref;
  double t = 0;
  ASSERT_TRUE(planPlateReference(dual(), sea, plan, ref, t).ok());
  SimulationOptions o;
  o.duration = 2.0;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  SimulationResult stored, streamed;
  ASSERT_TRUE(simulate(dual(), ref.samples, ref.home1, o, stored).ok());
  std::vector<SimulationSample> rows;
  long asked = 0;
  PlateReferenceStream stream(sea, plan, ref);
  const Status s = simulate(
      dual(),
      [&](long k, PoseMotion& r) {
        EXPECT_EQ(k, asked++) << "the reference is asked for in order";
        stream.next(r);
      },
      ref.home1, o, streamed, [&](const SimulationSample& row) { rows.push_back(row); });
  ASSERT_TRUE(s.ok()) << describe(s);
  EXPECT_EQ(asked, 2001);
  EXPECT_TRUE(streamed.samples.empty());
  ASSERT_EQ(rows.size(), stored.samples.size());
  ASSERT_EQ(rows.size(), 201u);
  for (size_t i = 0; i < rows.size(); ++i)
    ASSERT_TRUE(same_row(rows[i], stored.samples[i])) << "row " << i;
  for (int st = 0; st < 2; ++st) {
    EXPECT_EQ(streamed.stage[st].mean_position_error, stored.stage[st].mean_position_error);
    EXPECT_EQ(streamed.stage[st].max_leg_force, stored.stage[st].max_leg_force);
  }
  EXPECT_EQ(streamed.compensation_angle, stored.compensation_angle);
}

// Plate 1 sinks from t = 1 s until the M600 runs out of stroke (about
// 1.3 s): the means and rates cover the ticks before, not zero.
TEST(StreamingSimulation, AFailedRunKeepsTheMetricsOfTheTicksItRan) {
  const Vector6d home1 = dualHome(dual(), kGoal).head<6>();
  SimulationOptions o;
  o.duration = 2.0;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  SimulationResult r;
  const Status s = simulate(dual(),
                            [&](long k, PoseMotion& ref) {
                              ref = stillPose(home1);
                              if (k > 1000) {
                                ref.p[2] -= 0.6 * (k - 1000) * 1e-3;
                                ref.pd[2] = -0.6;
                              }
                            },
                            home1, o, r, {});
  EXPECT_EQ(s.code, StatusCode::leg_too_long) << describe(s);
  EXPECT_GT(r.failure_time, 1.2);
  EXPECT_GT(r.stage[0].mean_position_error, 0);
  EXPECT_TRUE(std::isfinite(r.stage[0].mean_position_error));
  EXPECT_GT(r.stage[1].mean_position_error, 0);
  EXPECT_NE(r.compensation_position, 0);
}

TEST(StreamingSimulation, TheFirstSaturatedRowIsKept) {
  const Vector6d home1 = dualHome(dual(), kGoal).head<6>();
  DualStageModel m = dual();
  m.lower.force_limit = 500;  // below the static load of the lower legs
  m.upper.force_limit = 1e9;
  SimulationOptions o;
  o.duration = 0.2;
  o.limit_forces = true;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  SimulationResult r;
  std::vector<SimulationSample> rows;
  simulate(
      m, [&](long, PoseMotion& ref) { ref = stillPose(home1); }, home1, o, r,
      [&](const SimulationSample& row) { rows.push_back(row); });
  ASSERT_GT(r.saturated_commands, 0);
  ASSERT_GE(r.first_saturated_row.leg, 0);
  EXPECT_LT(r.first_saturated_row.leg, 6);
  EXPECT_EQ(std::abs(r.first_saturated_row.force), 500);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(r.first_saturated_row.t, rows.front().t) << "saturated from the first row on";
}

}  // namespace
}  // namespace gsp::test
