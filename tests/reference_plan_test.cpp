// The reference plan's fit: its scales, the limits it names and where a
// plan fails. The goldens are the fit of the release before the plan's
// one-pass search (a bisection over whole passes of the samples, then backed
// off by 2 %), printed to 17 digits; the search must find the same scale to
// 1e-9 and name the same limits at the same samples.
#include "test_robots.h"

#include "gsp/scenario.h"
#include "gsp/ship_motion.h"

#include <cmath>
#include <optional>

namespace gsp::test {
namespace {

struct Limit {
  int code = 0, stage = 0, leg = -1;
  double time = 0;
};

struct Case {
  const char* name;
  int sea_state;
  std::uint64_t seed;
  double duration;
  bool deck;
  std::optional<double> rotation_scale, scale_cap;
  // The release before's fit:
  double translation_scale, rotation_scale_fitted;
  Limit full_scale, above, failure;  // failure: the plan's own, when it fails
  double heading_deg = 180;
};

void expectLimit(const Status& s, double time, const Limit& want, const char* what) {
  EXPECT_EQ(int(s.code), want.code) << what;
  EXPECT_EQ(s.stage, want.stage) << what;
  EXPECT_EQ(s.leg, want.leg) << what;
  EXPECT_NEAR(time, want.time, 1e-12) << what;
}

void expectSameFit(const Case& c) {
  SCOPED_TRACE(c.name);
  ShipMotionOptions o;
  o.sea_state = c.sea_state;
  o.seed = c.seed;
  o.heading = c.heading_deg * M_PI / 180;
  const ShipMotion sea(o);
  ReferencePlan plan;
  plan.duration = c.duration;
  plan.rotation_scale = c.rotation_scale;
  plan.scale_cap = c.scale_cap;
  const DualStageModel deck = makeDeckModel(m600(), Transform{});
  if (c.deck) plan.plate2_goal = deckGoal(deck);
  PlateReference r;
  double t = 0;
  const Status s = fitPlateReference(c.deck ? deck : dual(), sea, plan, r, t);
  expectLimit(s, s.ok() ? 0.0 : t, c.failure, "the plan's outcome");
  if (!s.ok()) return;
  EXPECT_NEAR(r.translation_scale, c.translation_scale, 1e-9 * c.translation_scale);
  EXPECT_NEAR(r.rotation_scale, c.rotation_scale_fitted, 1e-9 * c.rotation_scale_fitted);
  expectLimit(r.full_scale_limit, r.full_scale_limit_time, c.full_scale, "the full-scale limit");
  expectLimit(r.scale_limit, r.scale_limit_time, c.above, "the limit just above the scale");
}

constexpr int kTooLong = int(StatusCode::leg_too_long), kTooShort = int(StatusCode::leg_too_short);

// Fitted (sea states 4 to 7, other seeds, the rotations fixed, capped below
// and above the fit, a plan past kPlanSamplesHeld) and on the deck (ok, and
// a sea too much for the M600 at full scale).
TEST(ReferencePlan, FitsTheScaleOfTheBisectionItReplaces) {
  const Limit none, stage1_leg1{kTooLong, 1, 0, 0};
  for (const Case& c : {
           Case{"main job", 6, 1, 60, false, {}, {}, 0.11139597285538912, 0.11139597285538912, stage1_leg1, none, none},
           Case{"ss5 seed 2",
                5,
                2,
                60,
                false,
                {},
                {},
                0.2763236223347485,
                0.2763236223347485,
                Limit{kTooShort, 2, 0, 0},
                none,
                none},
           Case{"ss7 seed 3, rotations 1",
                7,
                3,
                30,
                false,
                1.0,
                {},
                0.099804370664060116,
                1.0,
                Limit{kTooLong, 2, 0, 0},
                none,
                none},
           Case{"capped below", 6, 1, 60, false, {}, 0.05, 0.05, 0.05, stage1_leg1, none, none},
           Case{"capped above",
                6,
                1,
                60,
                false,
                {},
                0.5,
                0.11139597331173717,
                0.11139597331173717,
                stage1_leg1,
                none,
                none},
           Case{"ss4 seed 4, full scale", 4, 4, 60, false, {}, {}, 1.0, 1.0, none, none, none},
           Case{"300 s, sampled again per pass",
                6,
                5,
                300,
                false,
                {},
                {},
                0.11307671014219522,
                0.11307671014219522,
                Limit{kTooLong, 2, 1, 10.321},
                Limit{kTooLong, 2, 1, 203.301},
                none},
           Case{"deck ss3", 3, 1, 60, true, {}, {}, 1.0, 1.0, none, none, none},
           // Limits just above the scale in 60 s (the last pass checks
           // those strokes only where the scale's own leave too little
           // room): from the release before that, which checked every
           // sample at both scales; 192 plans (sea states 4 to 7, seeds 1
           // to 8, three headings, rotations fitted or fixed) agreed.
           Case{"ss5 seed 5, beam seas",
                5,
                5,
                60,
                false,
                {},
                {},
                0.11386245302855968,
                0.11386245302855968,
                stage1_leg1,
                Limit{kTooLong, 2, 3, 32.655},
                none,
                90},
           Case{"ss4 seed 8, bow quartering",
                4,
                8,
                60,
                false,
                {},
                {},
                0.87678549624979496,
                0.87678549624979496,
                Limit{kTooShort, 2, 0, 30.944},
                Limit{kTooShort, 2, 0, 31.496},
                none,
                135},
           Case{"ss5 seed 7, bow quartering, rotations 1",
                5,
                7,
                60,
                false,
                1.0,
                {},
                0.22343059070408344,
                1.0,
                Limit{kTooLong, 1, 3, 0},
                Limit{kTooLong, 2, 3, 5.432},
                none,
                135},
           Case{"deck ss6", 6, 1, 60, true, {}, {}, 1.0, 1.0, none, none, Limit{kTooLong, 2, 1, 0}},
       })
    expectSameFit(c);
}

}  // namespace
}  // namespace gsp::test
