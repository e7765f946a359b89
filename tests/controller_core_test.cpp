// The numerical core (gsp/core) in float against double, the firmware's C
// ABI (gsp_controller.h) against the runtime's controllerStep, and the
// committed reference cases the emulated firmware test replays. The single
// precision step on the whole main job: float_main_job_test.cpp.
#include "test_robots.h"

#include "firmware_reference/c_abi_inputs.h"
#include "firmware_reference/deck_job_recording.h"
#include "firmware_reference/limit_cases.h"
#include "firmware_reference/main_job_recording.h"
#include "firmware_reference/write_cases.h"

#include "gsp/core/control_laws.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>

#if __has_include("firmware_reference/controller_cases.h")
#include "firmware_reference/controller_cases.h"
#define GSP_HAVE_FIRMWARE_CASES 1
#endif

namespace gsp::test {
namespace {

const Vector6d kGoal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();

// Both stages' parameters in float, and the core's view of them.
struct FloatModel {
  std::array<float, layout::kParam> lower, upper;
  core::DualStageParameters<float> view() const {
    core::DualStageParameters<float> v;
    v.lower_param = lower.data();
    v.upper_param = upper.data();
    v.mount = core::mountOf(upper.data());
    v.gravity = dual().lower.robot.gravity.cast<float>();
    return v;
  }
};

FloatModel floatModel() {
  FloatModel f;
  for (int k = 0; k < layout::kParam; ++k) {
    f.lower[k] = static_cast<float>(dual().lower.param[k]);
    f.upper[k] = static_cast<float>(dual().upper.param[k]);
  }
  return f;
}

core::DualStageParameters<double> doubleView() {
  const DualStageModel& m = dual();
  return {m.lower.param.data(), m.upper.param.data(), {m.mount.R, m.mount.t}, m.lower.robot.gravity, 0, 0};
}

// A state near the dual home: +-0.05 m and rad, rates +-0.3.
void randomState(Rng& rng, Vector12d& p, Vector12d& pd) {
  p = dualHome(dual(), kGoal);
  for (int k = 0; k < 12; ++k) {
    p[k] += uniform(rng, -0.05, 0.05);
    pd[k] = uniform(rng, -0.3, 0.3);
  }
}

template <class V>
auto asFloat(const V& v) {
  return v.template cast<float>().eval();
}

// Largest |a - b| / max(|b|, 1 N) over the legs.
double relativeDifference(const Vector12d& a, const Vector12d& b) {
  return ((a - b).cwiseAbs().array() / b.cwiseAbs().cwiseMax(1.0).array()).maxCoeff();
}

TEST(CoreFloat, CoupledModelAgreesWithDouble) {
  const FloatModel fm = floatModel();
  Rng rng(71);
  for (int n = 0; n < 20; ++n) {
    Vector12d p, pd;
    randomState(rng, p, pd);
    // Both precisions see the same (float-rounded) numbers.
    p = asFloat(p).cast<double>();
    pd = asFloat(pd).cast<double>();
    core::DualStageParameters<double> dv = doubleView();
    std::array<double, layout::kParam> lower, upper;
    std::copy(fm.lower.begin(), fm.lower.end(), lower.begin());
    std::copy(fm.upper.begin(), fm.upper.end(), upper.begin());
    dv.lower_param = lower.data();
    dv.upper_param = upper.data();
    core::ModelData<double> d;
    core::ModelData<float> f;
    ASSERT_TRUE(core::computeCoupledModel(dv, d, p, pd).ok());
    ASSERT_TRUE(core::computeCoupledModel(fm.view(), f, asFloat(p), asFloat(pd)).ok());
    // eps = 6e-8, as the kernels' own float test (2e-5 of each output's
    // largest entry), plus the 6 x 6 mappings through A.
    const core::CoupledModel<double>& c = d.model;
    const core::CoupledModel<float>& cf = f.model;
    EXPECT_TRUE(CompareToScale(cf.Mbar.cast<double>(), c.Mbar, 2e-5, "Mbar"));
    EXPECT_TRUE(CompareToScale(cf.Cbar_pd.cast<double>(), c.Cbar_pd, 2e-5, "Cbar_pd"));
    EXPECT_TRUE(CompareToScale(cf.Pbar.cast<double>(), c.Pbar, 2e-5, "Pbar"));
    EXPECT_TRUE(CompareToScale(cf.Jd1.cast<double>(), c.Jd1, 2e-5, "Jd1"));
    EXPECT_TRUE(CompareToScale(cf.Jd2.cast<double>(), c.Jd2, 2e-5, "Jd2"));
  }
}

TEST(CoreFloat, ControllerStepAgreesWithDouble) {
  const FloatModel fm = floatModel();
  Rng rng(72);
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    const ControllerGains g =
        law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
    const ControlLaw core_law = law;
    double worst = 0;
    for (int n = 0; n < 20; ++n) {
      Vector12d p, pd;
      randomState(rng, p, pd);
      // Measurements of that state, rounded to float for both precisions.
      core::PlateMeasurement<double> md;
      md.p1 = asFloat(Vector6d(p.head<6>())).cast<double>();
      md.p1d = asFloat(Vector6d(pd.head<6>())).cast<double>();
      md.p2_world = asFloat(Vector6d(kGoal + 0.01 * randomVector6(rng, 1.0))).cast<double>();
      md.p2d_world = asFloat(randomVector6(rng, 0.05)).cast<double>();
      const core::PoseMotion<double> ref{md.p1 + Vector6d::Constant(1e-3), md.p1d, Vector6d::Constant(0.1)};
      const Vector6d goal = asFloat(kGoal).cast<double>();
      core::PlateMeasurement<float> mf{asFloat(md.p1), asFloat(md.p1d), asFloat(md.p2_world), asFloat(md.p2d_world)};
      const core::PoseMotion<float> ref_f{asFloat(ref.p), asFloat(ref.pd), asFloat(ref.pdd)};

      core::ControllerData<double> dd;
      core::ControllerData<float> df;
      Vector12d U;
      core::Vec12<float> Uf;
      ASSERT_TRUE(core::controllerStep(doubleView(), core_law, g, dd, md, ref, goal, U).ok());
      ASSERT_TRUE(
          core::controllerStep(fm.view(), core_law,
                               core::ControllerGains<float>{float(g.kp1), float(g.kd1), float(g.kp2), float(g.kd2)}, df,
                               mf, ref_f, asFloat(goal), Uf)
              .ok());
      worst = std::max(worst, relativeDifference(Uf.cast<double>(), U));
    }
    std::cout << "[ info ] " << (law == ControlLaw::paper_pd ? "paper_pd" : "computed_torque")
              << ": worst relative float/double leg-force difference " << worst << "\n";
    // Rounding the parameters to float alone moves the forces by ~1e-6;
    // the gains multiply float-sized pose errors (~2e-7 m at 2 m).
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(CAbi, InitHoldsWhatInitControllerHolds) {
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    const Vector12d home = dualHome(dual(), kGoal);
    auto runtime = std::make_unique<ControllerData>();
    ASSERT_TRUE(initController(dual(), *runtime, home).ok());
    const gsp_controller_config config = cAbiConfig<gsp_controller_config>(dual(), law, ControllerGains::paper());
    PlateMeasurement hold;
    hold.p1 = home.head<6>();
    hold.p2_world = kGoal;
    const gsp_measurement hold_c = cAbiMeasurement<gsp_measurement>(hold);
    gsp_controller_state state;
    ASSERT_EQ(gsp_controller_init(&config, &hold_c, &state), GSP_OK);
    // The C ABI derives p2 from the world poses; the round trip costs ~1e-16.
    EXPECT_TRUE(
        CompareMatrices(Eigen::Map<const Vector12d>(state.safe_output), runtime->last_output, 1e-12, "safe output"));
  }
}

// The configuration's reflected masses are the runtime's drives: the C
// ABI's computed torque on the driven robots is the runtime's controller
// step on their model, in double and (to float's rounding) in float, and
// the masses matter (the forces move by far more than that agreement).
TEST(CAbi, ComputedTorqueCarriesTheDrivesReflectedMass) {
  const DualStageModel& driven = fixtures::drivenDual();
  ASSERT_TRUE(driven.lower.hasReflectedInertia() && driven.upper.hasReflectedInertia());
  const ControllerGains g = ControllerGains::computedTorque();
  const gsp_controller_config config = cAbiConfig<gsp_controller_config>(driven, ControlLaw::computed_torque, g);
  const gsp_controller_config ideal = cAbiConfig<gsp_controller_config>(dual(), ControlLaw::computed_torque, g);
  const gsp_controller_config_f config_f = cAbiConfig<gsp_controller_config_f>(driven, ControlLaw::computed_torque, g);
  EXPECT_EQ(config.lower_reflected_mass[0], driven.lower.reflected_mass[0]);
  const Vector12d home = dualHome(driven, kGoal);
  PlateMeasurement hold;
  hold.p1 = home.head<6>();
  hold.p2_world = kGoal;
  const gsp_measurement hold_c = cAbiMeasurement<gsp_measurement>(hold);
  const gsp_measurement_f hold_f = cAbiMeasurement<gsp_measurement_f>(hold);
  auto state = std::make_unique<gsp_controller_state>(), ideal_state = std::make_unique<gsp_controller_state>();
  auto state_f = std::make_unique<gsp_controller_state_f>();
  ASSERT_EQ(gsp_controller_init(&config, &hold_c, state.get()), GSP_OK);
  ASSERT_EQ(gsp_controller_init(&ideal, &hold_c, ideal_state.get()), GSP_OK);
  ASSERT_EQ(gsp_controller_init_f(&config_f, &hold_f, state_f.get()), GSP_OK);
  auto runtime = std::make_unique<ControllerData>();
  ASSERT_TRUE(initController(driven, *runtime, home).ok());
  Rng rng(26);
  double worst = 0, worst_f = 0, smallest_effect = 1e300;
  for (int n = 0; n < 20; ++n) {
    Vector12d p, pd;
    randomState(rng, p, pd);
    PlateMeasurement meas;
    meas.p1 = p.head<6>();
    meas.p1d = pd.head<6>();
    meas.p2_world = kGoal + 0.01 * randomVector6(rng, 1.0);
    meas.p2d_world = randomVector6(rng, 0.05);
    const PoseMotion ref1{meas.p1 + Vector6d::Constant(1e-3), meas.p1d, Vector6d::Constant(0.1)};
    Vector12d expected, U, U_ideal;
    Eigen::Matrix<float, 12, 1> U_f;
    ASSERT_TRUE(controllerStep(driven, ControlLaw::computed_torque, g, *runtime, meas, ref1, kGoal, expected).ok());
    const gsp_measurement mc = cAbiMeasurement<gsp_measurement>(meas);
    const gsp_reference rc = cAbiReference<gsp_reference>(ref1, kGoal);
    const gsp_measurement_f mf = cAbiMeasurement<gsp_measurement_f>(meas);
    const gsp_reference_f rf = cAbiReference<gsp_reference_f>(ref1, kGoal);
    ASSERT_EQ(gsp_controller_step(&config, state.get(), &mc, &rc, U.data()), GSP_OK);
    ASSERT_EQ(gsp_controller_step(&ideal, ideal_state.get(), &mc, &rc, U_ideal.data()), GSP_OK);
    ASSERT_EQ(gsp_controller_step_f(&config_f, state_f.get(), &mf, &rf, U_f.data()), GSP_OK);
    worst = std::max(worst, relativeDifference(U, expected));
    worst_f = std::max(worst_f, relativeDifference(U_f.cast<double>(), expected));
    smallest_effect = std::min(smallest_effect, relativeDifference(U_ideal, expected));
  }
  std::cout << "[ info ] with the drives: C ABI against the runtime, double " << worst << ", float " << worst_f
            << "; the ideal model's forces off by at least " << smallest_effect << "\n";
  EXPECT_LE(worst, 1e-12);
  // Float's measurements round at 2e-7 m and rad (unrounded for double
  // here), which the masses' 0.3 m/s rates and the gains carry into the forces.
  EXPECT_LT(worst_f, 1e-2);
  EXPECT_GT(smallest_effect, 0.1) << "the reflected masses change the forces";

  // A negative, NaN or infinite mass is refused; on the deck stage 1's are not read.
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    gsp_controller_config c = config;
    c.upper_reflected_mass[3] = bad;
    EXPECT_EQ(gsp_controller_init(&c, &hold_c, state.get()), GSP_BAD_ARGUMENT) << bad;
    c = config;
    c.lower_reflected_mass[5] = bad;
    EXPECT_EQ(gsp_controller_init(&c, &hold_c, state.get()), GSP_BAD_ARGUMENT) << bad;
  }
  gsp_controller_config on_deck = cAbiConfig<gsp_controller_config>(deckJobModel(), ControlLaw::computed_torque, g);
  on_deck.lower_reflected_mass[0] = -1;
  const MainJobRecording r = recordDeckJob(ControlLaw::computed_torque, 0.01);
  const gsp_measurement deck_hold = cAbiMeasurement<gsp_measurement>(r.start);
  EXPECT_EQ(gsp_controller_init(&on_deck, &deck_hold, state.get()), GSP_OK);
}

TEST(CAbi, RefusedInputsHoldTheSafeOutput) {
  gsp_controller_config config =
      cAbiConfig<gsp_controller_config>(dual(), ControlLaw::computed_torque, ControllerGains::computedTorque());
  const Vector12d home = dualHome(dual(), kGoal);
  PlateMeasurement meas;
  meas.p1 = home.head<6>();
  meas.p2_world = kGoal;
  const gsp_measurement good = cAbiMeasurement<gsp_measurement>(meas);
  const gsp_reference ref = cAbiReference<gsp_reference>(stillPose(Vector6d(home.head<6>())), kGoal);
  gsp_controller_state state;
  double U[GSP_LEG_FORCES];

  gsp_controller_state unprepared{};
  EXPECT_EQ(gsp_controller_step(&config, &unprepared, &good, &ref, U), GSP_BAD_ARGUMENT);
  ASSERT_EQ(gsp_controller_init(&config, &good, &state), GSP_OK);
  const Vector12d safe = Eigen::Map<const Vector12d>(state.safe_output);

  const auto expect_held = [&](gsp_status expected, const gsp_measurement& m, const gsp_reference& r,
                               const char* what) {
    std::fill(U, U + GSP_LEG_FORCES, -1.0);
    EXPECT_EQ(gsp_controller_step(&config, &state, &m, &r, U), expected) << what;
    EXPECT_EQ(Eigen::Map<const Vector12d>(U), safe) << what;
  };
  gsp_measurement bad = good;
  bad.p2[2] = NAN;
  expect_held(GSP_BAD_MEASUREMENT, bad, ref, "NaN measurement");
  bad = good;
  bad.p1_rate[4] = INFINITY;
  expect_held(GSP_BAD_MEASUREMENT, bad, ref, "infinite measurement");
  gsp_reference bad_ref = ref;
  bad_ref.p1_accel[0] = NAN;
  expect_held(GSP_BAD_REFERENCE, good, bad_ref, "NaN reference");
  config.law = 7;
  expect_held(GSP_BAD_ARGUMENT, good, ref, "unknown law");
  config.law = GSP_LAW_COMPUTED_TORQUE;
  EXPECT_EQ(gsp_controller_step(&config, &state, nullptr, &ref, U), GSP_BAD_ARGUMENT);
  EXPECT_EQ(gsp_controller_step(&config, &state, &good, &ref, U), GSP_OK);

  config.upper_param[3] = NAN;
  EXPECT_EQ(gsp_controller_init(&config, &good, &state), GSP_BAD_ARGUMENT);
  EXPECT_NE(state.ready, GSP_STATE_READY) << "a refused init leaves the state unprepared";
  EXPECT_STREQ(gsp_status_name(GSP_BAD_REFERENCE), "bad_reference");
}

// Overflow inside a step is refused in either precision at its own range:
// in double a plate 1e200 m away and a rate of 1e306 m/s (infinite in
// float), in float a plate 1e36 m away and a rate of 1e37 m/s, which double
// serves; the committed cases carry both, each for its own image.
TEST(CAbi, FloatRefusesOverflowAtItsOwnRange) {
  const Vector12d home = dualHome(dual(), kGoal);
  const PlateMeasurement still = stillPlates(home.head<6>(), kGoal);
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    SCOPED_TRACE(law == ControlLaw::paper_pd ? "paper_pd" : "computed_torque");
    const ControllerGains g =
        law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
    const gsp_controller_config_f config = cAbiConfig<gsp_controller_config_f>(dual(), law, g);
    const gsp_measurement_f hold = cAbiMeasurement<gsp_measurement_f>(still);
    const gsp_reference_f ref = cAbiReference<gsp_reference_f>(stillPose(Vector6d(home.head<6>())), kGoal);
    gsp_controller_state_f state;
    ASSERT_EQ(gsp_controller_init_f(&config, &hold, &state), GSP_OK);
    using Vector12f = Eigen::Matrix<float, 12, 1>;
    const Vector12f safe = Eigen::Map<const Vector12f>(state.safe_output);
    float U[GSP_LEG_FORCES];
    gsp_measurement_f far = hold, fast = hold;
    far.p2[0] = 1e36f;
    fast.p1_rate[0] = 1e37f;
    const gsp_status far_status = law == ControlLaw::paper_pd ? GSP_SINGULAR : GSP_UNREACHABLE;
    const gsp_status fast_status = law == ControlLaw::paper_pd ? GSP_NOT_FINITE : GSP_UNREACHABLE;
    EXPECT_EQ(gsp_controller_step_f(&config, &state, &far, &ref, U), far_status);
    EXPECT_EQ(Eigen::Map<const Vector12f>(U), safe);
    EXPECT_EQ(gsp_controller_step_f(&config, &state, &fast, &ref, U), fast_status);
    EXPECT_EQ(Eigen::Map<const Vector12f>(U), safe);
  }
}

// The configuration's limits, tripped one by one: the C ABI refuses each
// step as the host's core does with the same limits (the robot files'
// strokes and force limits, a condition limit), with the same stage, leg,
// value and limit in the state's fault, and holds the last good forces.
TEST(CAbi, EachLimitTripsAsOnTheHost) {
  const auto c_status = [](StatusCode c) -> gsp_status {
    switch (c) {
      case StatusCode::ok: return GSP_OK;
      case StatusCode::leg_too_short: return GSP_LEG_TOO_SHORT;
      case StatusCode::leg_too_long: return GSP_LEG_TOO_LONG;
      case StatusCode::near_singularity: return GSP_NEAR_SINGULAR;
      case StatusCode::force_limit: return GSP_FORCE_LIMIT;
      default: return -1;
    }
  };
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    SCOPED_TRACE(law == ControlLaw::paper_pd ? "paper_pd" : "computed_torque");
    const ControllerGains g =
        law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
    const LimitSequence seq = limitSequence(dual(), law, g, kGoal);
    const DualStageModel& m = seq.model;
    gsp_controller_config config = cAbiConfig<gsp_controller_config>(m, law, g);
    config.lower_limits = cAbiLimits<gsp_stage_limits>(m.lower);
    config.upper_limits = cAbiLimits<gsp_stage_limits>(m.upper);
    core::ControllerLimits<double> limits = m.limits();
    limits.lower.force_limit = m.lower.force_limit;
    limits.upper.force_limit = m.upper.force_limit;

    const Vector12d home = dualHome(m, kGoal);
    auto host = std::make_unique<ControllerData>();
    ASSERT_TRUE(initController(m, *host, home).ok());
    const gsp_measurement hold = cAbiMeasurement<gsp_measurement>(stillPlates(home.head<6>(), kGoal));
    gsp_controller_state state;
    ASSERT_EQ(gsp_controller_init(&config, &hold, &state), GSP_OK);
    for (const LimitStep& step : seq.steps) {
      SCOPED_TRACE(step.what);
      Vector12d Uh;
      const Status s =
          core::controllerStep(m.view(), limits, law, g, *host, step.measurement, step.reference1, step.goal2, Uh);
      EXPECT_EQ(s.code, step.expected) << describe(s);
      const gsp_measurement meas = cAbiMeasurement<gsp_measurement>(step.measurement);
      const gsp_reference ref = cAbiReference<gsp_reference>(step.reference1, step.goal2);
      double U[GSP_LEG_FORCES];
      EXPECT_EQ(gsp_controller_step(&config, &state, &meas, &ref, U), c_status(s.code));
      EXPECT_EQ(state.fault.status, c_status(s.code));
      EXPECT_EQ(state.fault.stage, s.stage);
      EXPECT_EQ(state.fault.leg, s.leg + 1);
      EXPECT_NEAR(state.fault.value, s.value, 1e-12 * std::max(1.0, std::abs(s.value)));
      EXPECT_EQ(state.fault.limit, s.limit);
      EXPECT_TRUE(CompareMatrices(Eigen::Map<const Vector12d>(U), Uh, 1e-12, "leg forces"));
      if (!s.ok()) {
        EXPECT_TRUE(Eigen::Map<const Vector12d>(U) == host->last_output) << "the last good forces held";
      }
    }
  }
  gsp_controller_config bad = cAbiConfig<gsp_controller_config>(dual(), ControlLaw::paper_pd, ControllerGains::paper());
  bad.upper_limits.leg_min = 0.9;
  bad.upper_limits.leg_max = 0.8;
  gsp_controller_state state;
  const gsp_measurement hold = cAbiMeasurement<gsp_measurement>(stillPlates(dualHome(dual(), kGoal).head<6>(), kGoal));
  EXPECT_EQ(gsp_controller_init(&bad, &hold, &state), GSP_BAD_ARGUMENT) << "a stroke with leg_min >= leg_max";
  bad.upper_limits = {};
  bad.lower_limits.max_condition = 0.5;
  EXPECT_EQ(gsp_controller_init(&bad, &hold, &state), GSP_BAD_ARGUMENT) << "a condition limit below 1";
}

// On the deck (GSP_MOUNTING_DECK) the C ABI's pose step is the runtime's
// controllerStep on the deck model (makeDeckModel): over the deck's job,
// in double to 1e-12 of max(|U|, 1 N) (the same code on the same
// measurements: measured 0), stage 1's forces zero. In float 1.1e-2
// (computed torque) and 8e-4 (paper's law), against the lab's 3e-5: the
// deck's base is 40 m from the unit's reference point, where float
// resolves world positions to 2.4e-6 m, 20 times the lab's 2 m.
TEST(CAbi, OnTheDeckThePoseStepIsTheRuntimes) {
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    SCOPED_TRACE(law == ControlLaw::paper_pd ? "paper_pd" : "computed_torque");
    const MainJobRecording r = recordDeckJob(law, 2.0);
    ASSERT_EQ(r.ticks.size(), 2001u);
    const gsp_controller_config config = cAbiConfig<gsp_controller_config>(deckJobModel(), law, r.gains);
    const gsp_controller_config_f config_f = cAbiConfig<gsp_controller_config_f>(deckJobModel(), law, r.gains);
    EXPECT_EQ(config.mounting, GSP_MOUNTING_DECK);
    const gsp_measurement hold = cAbiMeasurement<gsp_measurement>(r.start);
    const gsp_measurement_f hold_f = cAbiMeasurement<gsp_measurement_f>(r.start);
    auto state = std::make_unique<gsp_controller_state>();
    auto state_f = std::make_unique<gsp_controller_state_f>();
    ASSERT_EQ(gsp_controller_init(&config, &hold, state.get()), GSP_OK);
    ASSERT_EQ(gsp_controller_init_f(&config_f, &hold_f, state_f.get()), GSP_OK);
    double worst = 0, worst_f = 0;
    for (size_t k = 0; k < r.ticks.size(); ++k) {
      const ControllerTick& t = r.ticks[k];
      ASSERT_TRUE(t.status.ok()) << "tick " << k;
      const gsp_measurement meas = cAbiMeasurement<gsp_measurement>(t.measurement);
      const gsp_reference ref = cAbiReference<gsp_reference>(t.reference1, r.goal2);
      const gsp_measurement_f meas_f = cAbiMeasurement<gsp_measurement_f>(t.measurement);
      const gsp_reference_f ref_f = cAbiReference<gsp_reference_f>(t.reference1, r.goal2);
      Vector12d U;
      Eigen::Matrix<float, 12, 1> U_f;
      ASSERT_EQ(gsp_controller_step(&config, state.get(), &meas, &ref, U.data()), GSP_OK) << "tick " << k;
      ASSERT_EQ(gsp_controller_step_f(&config_f, state_f.get(), &meas_f, &ref_f, U_f.data()), GSP_OK) << "tick " << k;
      EXPECT_EQ(U.head<6>(), Vector6d::Zero()) << "no stage 1 on the deck";
      worst = std::max(worst, relativeDifference(U, t.U));
      worst_f = std::max(worst_f, relativeDifference(U_f.cast<double>(), t.U));
    }
    EXPECT_LE(worst, 1e-12);
    EXPECT_LT(worst_f, 3e-2);
    std::cout << "[ info ] on the deck, C ABI against the runtime over 2 s: double " << worst << ", float " << worst_f
              << " of max(|U|, 1 N)\n";
  }
}

// Why the deck's cases have their own tolerance: one ulp of every world
// pose (plate 1 up, plate 2 down) moves the forces by far more on the
// deck, whose poses lie 40 m from the unit's reference point, than in the
// lab (2 m). Measured: deck 1.3e-12 (paper's law) and 1.8e-11 (computed
// torque), lab 8.2e-15 and 1.3e-13, of max(|U|, 1 N), at every 50th tick of
// half a second of each job.
TEST(CAbi, OnTheDeckALastBitOfThePosesCostsMore) {
  const PlateReference reference = mainJobReference(dual(), 0.5);
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    SCOPED_TRACE(law == ControlLaw::paper_pd ? "paper_pd" : "computed_torque");
    double sensitivity[2] = {0, 0};  // lab, deck
    for (int deck = 0; deck < 2; ++deck) {
      const MainJobRecording r = deck ? recordDeckJob(law, 0.5) : recordMainJob(dual(), reference, law, 0.5);
      const gsp_controller_config config =
          cAbiConfig<gsp_controller_config>(deck ? deckJobModel() : dual(), law, r.gains);
      const gsp_measurement hold = cAbiMeasurement<gsp_measurement>(r.start);
      for (size_t k = 1; k < r.ticks.size(); k += 50) {
        gsp_measurement meas = cAbiMeasurement<gsp_measurement>(r.ticks[k].measurement);
        const gsp_reference ref = cAbiReference<gsp_reference>(r.ticks[k].reference1, r.goal2);
        gsp_controller_state a, b;
        ASSERT_EQ(gsp_controller_init(&config, &hold, &a), GSP_OK);
        ASSERT_EQ(gsp_controller_init(&config, &hold, &b), GSP_OK);
        Vector12d U, V;
        ASSERT_EQ(gsp_controller_step(&config, &a, &meas, &ref, U.data()), GSP_OK);
        for (int i = 0; i < 6; ++i) {
          meas.p1[i] = std::nextafter(meas.p1[i], INFINITY);
          meas.p2[i] = std::nextafter(meas.p2[i], -INFINITY);
        }
        ASSERT_EQ(gsp_controller_step(&config, &b, &meas, &ref, V.data()), GSP_OK);
        sensitivity[deck] = std::max(sensitivity[deck], relativeDifference(V, U));
      }
    }
    EXPECT_GT(sensitivity[1], 10 * sensitivity[0]);
    EXPECT_LT(sensitivity[1], 1e-10 / 4) << "the deck's tolerance keeps a few ulps of room";
    std::cout << "[ info ] one ulp of the poses: lab " << sensitivity[0] << ", deck " << sensitivity[1]
              << " of max(|U|, 1 N)\n";
  }
}

// On the deck the acceleration is a measurement like the poses; the lower
// stage's parameters are not read; a state prepared on the deck is not
// stepped in the lab, and a mounting other than the two is refused.
TEST(CAbi, OnTheDeckRefusesANaNAccelerationAndReadsNoLowerStage) {
  const MainJobRecording r = recordDeckJob(ControlLaw::computed_torque, 0.01);
  gsp_controller_config config = cAbiConfig<gsp_controller_config>(deckJobModel(), r.law, r.gains);
  config.lower_param[0] = NAN;
  const gsp_measurement hold = cAbiMeasurement<gsp_measurement>(r.start);
  gsp_controller_state state;
  ASSERT_EQ(gsp_controller_init(&config, &hold, &state), GSP_OK) << "stage 1's parameters are not read";
  const gsp_reference ref = cAbiReference<gsp_reference>(r.ticks[1].reference1, r.goal2);
  gsp_measurement meas = cAbiMeasurement<gsp_measurement>(r.ticks[1].measurement);
  double U[GSP_LEG_FORCES];
  ASSERT_EQ(gsp_controller_step(&config, &state, &meas, &ref, U), GSP_OK);
  const Vector12d good = Eigen::Map<const Vector12d>(U);
  meas.p1_accel[2] = NAN;
  EXPECT_EQ(gsp_controller_step(&config, &state, &meas, &ref, U), GSP_BAD_MEASUREMENT);
  EXPECT_EQ(Eigen::Map<const Vector12d>(U), good) << "the last good forces held";
  config.mounting = GSP_MOUNTING_LAB;
  EXPECT_EQ(gsp_controller_step(&config, &state, &meas, &ref, U), GSP_BAD_ARGUMENT)
      << "a state prepared on the deck is not stepped in the lab";
  EXPECT_EQ(Eigen::Map<const Vector12d>(U), good);
  config.mounting = 2;
  EXPECT_EQ(gsp_controller_step(&config, &state, &meas, &ref, U), GSP_BAD_ARGUMENT);
  EXPECT_EQ(gsp_controller_init(&config, &hold, &state), GSP_BAD_ARGUMENT);
  config.mounting = GSP_MOUNTING_LAB;
  EXPECT_EQ(gsp_controller_init(&config, &hold, &state), GSP_BAD_ARGUMENT) << "in the lab stage 1's are read";
}

// The emulated firmware test replays tests/firmware_reference/controller_cases.h;
// its outputs must still be the host's. With GSP_WRITE_FIRMWARE_CASES=<path>
// this test writes the file instead (a fresh recording of the main job).
TEST(FirmwareReference, CommittedCasesMatchTheHost) {
  if (const char* path = std::getenv("GSP_WRITE_FIRMWARE_CASES")) {
    const PlateReference reference = mainJobReference(dual(), 60.0);
    ASSERT_FALSE(reference.samples.empty());
    std::vector<MainJobRecording> recordings, on_deck;
    for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
      recordings.push_back(recordMainJob(dual(), reference, law, 60.0));
      on_deck.push_back(recordDeckJob(law, 2.0));
    }
    std::ofstream(path) << casesHeader(dual(), recordings, on_deck, fixtures::drivenDual());
    std::cout << "[ info ] wrote " << path << "\n";
    return;
  }
#ifndef GSP_HAVE_FIRMWARE_CASES
  FAIL() << "tests/firmware_reference/controller_cases.h is missing; write it with "
            "GSP_WRITE_FIRMWARE_CASES=tests/firmware_reference/controller_cases.h "
            "<build>/tests/controller_core_test --gtest_filter=FirmwareReference.*";
#else
  using namespace firmware_cases;
  // The parameters are derived from the robot files in double; a build with
  // fused multiply-adds (GSP_ARCH) rounds their last bits differently, while
  // a changed robot moves them by far more than 1e-14.
  for (int k = 0; k < layout::kParam; ++k) {
    ASSERT_NEAR(kLowerParam[k], dual().lower.param[k], 1e-14 * std::max(1.0, std::abs(kLowerParam[k])))
        << "the E1500's parameters changed; refresh the cases";
    ASSERT_NEAR(kUpperParam[k], dual().upper.param[k], 1e-14 * std::max(1.0, std::abs(kUpperParam[k])))
        << "the M600's parameters changed; refresh the cases";
  }
  for (int k = 0; k < layout::kParam; ++k)
    ASSERT_NEAR(kDeckUpperParam[k], deckJobModel().upper.param[k], 1e-14 * std::max(1.0, std::abs(kDeckUpperParam[k])))
        << "the M600's parameters on the deck changed; refresh the cases";
  for (const Sequence& seq : kSequences) {
    // The model's parameters, then the sequence's law, gains and limits.
    const DualStageModel& model = seq.mounting == GSP_MOUNTING_DECK ? deckJobModel() : dual();
    gsp_controller_config config = cAbiConfig<gsp_controller_config>(model, ControlLaw::paper_pd, ControllerGains{});
    setSequence(config, seq);
    const gsp_measurement hold = firmware_cases::measurementOf<gsp_measurement>(seq.hold);
    gsp_controller_state state;
    ASSERT_EQ(gsp_controller_init(&config, &hold, &state), seq.init_status);
    // Same code on the same kind of host: only libm's last bits and another
    // compiler's contractions may differ (the sanitizer build is clang's).
    // On the deck, 40 m from the unit, a pose's last bit costs some 140
    // times the lab's (CAbi.OnTheDeckALastBitOfThePosesCostsMore; clang
    // measured 1.4e-12): 1e-10 there, as on the target.
    const double tolerance = seq.mounting == GSP_MOUNTING_DECK ? 1e-10 : 1e-12;
    EXPECT_TRUE(CompareMatrices(Eigen::Map<const Vector12d>(state.safe_output),
                                Eigen::Map<const Vector12d>(seq.init_forces), tolerance, "init"));
    for (int i = seq.first_step; i < seq.first_step + seq.step_count; ++i) {
      if (kSteps[i].precision == kFloatOnly) {
        // Float's overflow, which double computes: the float interface's verdict from the hold.
        gsp_controller_config_f config_f =
            cAbiConfig<gsp_controller_config_f>(model, ControlLaw::paper_pd, ControllerGains{});
        setSequence(config_f, seq);
        const gsp_measurement_f hold_f = firmware_cases::measurementOf<gsp_measurement_f>(seq.hold);
        gsp_controller_state_f state_f;
        ASSERT_EQ(gsp_controller_init_f(&config_f, &hold_f, &state_f), GSP_OK);
        const gsp_measurement_f m = firmware_cases::measurementOf<gsp_measurement_f>(kSteps[i].measurement);
        const gsp_reference_f ref = firmware_cases::referenceOf<gsp_reference_f>(kSteps[i].reference);
        float U[GSP_LEG_FORCES];
        EXPECT_EQ(gsp_controller_step_f(&config_f, &state_f, &m, &ref, U), kSteps[i].status) << "step " << i;
        EXPECT_EQ(state_f.fault.stage, kSteps[i].fault_stage) << "step " << i;
        EXPECT_EQ(state_f.fault.leg, kSteps[i].fault_leg) << "step " << i;
        continue;
      }
      const gsp_measurement m = firmware_cases::measurementOf<gsp_measurement>(kSteps[i].measurement);
      const gsp_reference ref = firmware_cases::referenceOf<gsp_reference>(kSteps[i].reference);
      double U[GSP_LEG_FORCES];
      EXPECT_EQ(gsp_controller_step(&config, &state, &m, &ref, U), kSteps[i].status) << "step " << i;
      EXPECT_EQ(state.fault.stage, kSteps[i].fault_stage) << "step " << i;
      EXPECT_EQ(state.fault.leg, kSteps[i].fault_leg) << "step " << i;
      EXPECT_TRUE(CompareMatrices(Eigen::Map<const Vector12d>(U), Eigen::Map<const Vector12d>(kSteps[i].leg_forces),
                                  tolerance, "step " + std::to_string(i)));
    }
  }
#endif
}

}  // namespace
}  // namespace gsp::test
