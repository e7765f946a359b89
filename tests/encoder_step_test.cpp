// The C interface's encoder-input step (gsp_controller_step_legs): held
// against the pose-input step on the same motion, its refusals named as the
// host names them, float against double, and the reference cases the
// emulated firmware replays (firmware_reference/encoder_cases.h).
#include "test_robots.h"

#include "firmware_reference/c_abi_precision.h"
#include "firmware_reference/deck_job_recording.h"
#include "firmware_reference/encoder_inputs.h"
#include "firmware_reference/main_job_recording.h"
#include "firmware_reference/write_encoder_cases.h"

#include "gsp/core/leg_encoders.h"

#include <cstdlib>
#include <fstream>
#include <limits>

#if __has_include("firmware_reference/encoder_cases.h")
#include "firmware_reference/encoder_cases.h"
#define GSP_HAVE_ENCODER_CASES 1
#endif

namespace gsp::test {
namespace {

constexpr int kGoodTicks = 40;  // consecutive ticks per law in the reference cases

// Both laws' main job over its first 2 s.
const std::vector<MainJobRecording>& recordings() {
  static const std::vector<MainJobRecording> r = [] {
    const double duration = 2.0;
    const PlateReference reference = mainJobReference(dual(), duration);
    std::vector<MainJobRecording> out;
    for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque})
      out.push_back(recordMainJob(dual(), reference, law, duration));
    return out;
  }();
  return r;
}

// Both laws' deck job over 2 s.
const std::vector<MainJobRecording>& deckRecordings() {
  static const std::vector<MainJobRecording> r = [] {
    std::vector<MainJobRecording> out;
    for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque})
      out.push_back(recordDeckJob(law, 2.0));
    return out;
  }();
  return r;
}

const char* lawName(ControlLaw law) { return law == ControlLaw::paper_pd ? "paper's law" : "computed torque"; }

// Largest |a - b| / max(|b|, 1 N) over the legs.
template <class A>
double relativeDifference(const A& a, const Vector12d& b) {
  double worst = 0;
  for (int k = 0; k < 12; ++k)
    worst = std::max(worst, std::abs(static_cast<double>(a[k]) - b[k]) / std::max(std::abs(b[k]), 1.0));
  return worst;
}

// The interface's structs and calls in one precision.
template <class real>
using Steps = firmware_cases::CAbi<real>;

// The encoder step over the recording's first `ticks` ticks, from the
// plates' exact leg lengths; each tick's forces into `forces`.
template <class real>
void runOnLengths(const MainJobRecording& r, const EncoderCaseSettings& settings, int ticks,
                  std::vector<Eigen::Matrix<real, 12, 1>>& forces) {
  using S = Steps<real>;
  const auto config = cAbiConfig<typename S::Config>(dual(), r.law, r.gains);
  const auto encoders = cAbiEncoders<typename S::Encoders>(settings, std::is_same_v<real, float>);
  const auto hold = cAbiLegs<typename S::EncoderMeasurement>(legLengthsOf(dual(), r.ticks[0].measurement));
  const auto guess = cAbiMeasurement<typename S::Measurement>(r.ticks[0].measurement);
  auto state = std::make_unique<typename S::EncoderState>();
  ASSERT_EQ(S::init_legs(&config, &encoders, &hold, &guess, state.get()), GSP_OK);
  forces.clear();
  for (int k = 1; k <= ticks; ++k) {
    const auto legs = cAbiLegs<typename S::EncoderMeasurement>(legLengthsOf(dual(), r.ticks[k].measurement));
    const auto ref = cAbiReference<typename S::Reference>(r.ticks[k].reference1, r.goal2);
    Eigen::Matrix<real, 12, 1> U;
    ASSERT_EQ(S::step_legs(&config, &encoders, state.get(), &legs, &ref, U.data()), GSP_OK) << "tick " << k;
    forces.push_back(U);
  }
}

// The pose step's forces on the same ticks' exact world poses and rates.
std::vector<Vector12d> poseStepForces(const MainJobRecording& r, int ticks) {
  const auto config = cAbiConfig<gsp_controller_config>(dual(), r.law, r.gains);
  const auto hold = cAbiMeasurement<gsp_measurement>(r.ticks[0].measurement);
  auto state = std::make_unique<gsp_controller_state>();
  EXPECT_EQ(gsp_controller_init(&config, &hold, state.get()), GSP_OK);
  std::vector<Vector12d> forces;
  for (int k = 1; k <= ticks; ++k) {
    const auto meas = cAbiMeasurement<gsp_measurement>(r.ticks[k].measurement);
    const auto ref = cAbiReference<gsp_reference>(r.ticks[k].reference1, r.goal2);
    Vector12d U;
    EXPECT_EQ(gsp_controller_step(&config, state.get(), &meas, &ref, U.data()), GSP_OK);
    forces.push_back(U);
  }
  return forces;
}

// On exact lengths, fresh (no latency), the estimator follows the plates'
// motion (it is exact on polynomials of degree 2; the sea's jerk is what
// it lags), so once its start has passed, the forces are the pose step's on
// the exact poses and rates. Measured: 8.6e-8 (paper's law), 3.7e-7
// (computed torque) of max(|U|, 1 N).
TEST(EncoderStep, OnExactLengthsGivesThePoseStepsForces) {
  EncoderCaseSettings fresh;
  fresh.latency = 0;
  const int ticks = 1500, settled = 200;
  for (const MainJobRecording& r : recordings()) {
    std::vector<Vector12d> from_legs;
    runOnLengths<double>(r, fresh, ticks, from_legs);
    const std::vector<Vector12d> from_poses = poseStepForces(r, ticks);
    double worst = 0;
    for (int k = settled; k < ticks; ++k)
      worst = std::max(worst, relativeDifference(from_legs[k], from_poses[k]));
    EXPECT_LT(worst, r.law == ControlLaw::paper_pd ? 1e-6 : 2e-6) << lawName(r.law);
    std::cout << "[ info ] " << lawName(r.law) << ": encoder step against the pose step, ticks " << settled << "-"
              << ticks << ": " << worst << " of max(|U|, 1 N)\n";
  }
}

// The same ticks in float: the float step against the double step.
// Measured: at most 1.4e-2 (paper's law) and 3.8e-2 (computed torque) of
// max(|U|, 1 N). Float is what bounds it: the lengths round at 2.4e-7 m,
// so forward kinematics resolves the plates to a few um (cond J_d ~ 14),
// and the 100 Hz estimator's rates carry that through K_D, some 60 times
// the encoders' own 0.05 um noise. (Before forward kinematics took at least
// one Newton step from its prediction, a prediction within float's
// tolerance came back as the measurement: 0.37 and 1.9.)
TEST(EncoderStep, FloatFollowsDouble) {
  const EncoderCaseSettings settings;
  for (const MainJobRecording& r : recordings()) {
    std::vector<Vector12d> in_double;
    std::vector<Eigen::Matrix<float, 12, 1>> in_float;
    runOnLengths<double>(r, settings, 1000, in_double);
    runOnLengths<float>(r, settings, 1000, in_float);
    ASSERT_EQ(in_float.size(), in_double.size());
    double worst = 0;
    double sum2 = 0;
    for (size_t k = 0; k < in_double.size(); ++k) {
      const double d = relativeDifference(in_float[k], in_double[k]);
      worst = std::max(worst, d);
      sum2 += d * d;
    }
    EXPECT_LT(worst, 0.1) << lawName(r.law);
    std::cout << "[ info ] " << lawName(r.law) << ": float against double over 1000 ticks: at most " << worst
              << ", rms " << std::sqrt(sum2 / static_cast<double>(in_double.size())) << " of max(|U|, 1 N)\n";
  }
}

struct EncoderFixture : ::testing::Test {
  const MainJobRecording& r = recordings()[1];
  gsp_controller_config config = cAbiConfig<gsp_controller_config>(dual(), r.law, r.gains);
  gsp_encoder_config encoders = cAbiEncoders<gsp_encoder_config>(EncoderCaseSettings{});
  gsp_measurement guess = cAbiMeasurement<gsp_measurement>(r.ticks[0].measurement);
  std::unique_ptr<gsp_encoder_state> state = std::make_unique<gsp_encoder_state>();
  int tick = 0;

  void SetUp() override {
    config.lower_limits = cAbiLimits<gsp_stage_limits>(dual().lower);
    config.upper_limits = cAbiLimits<gsp_stage_limits>(dual().upper);
    const gsp_encoder_measurement hold =
        cAbiLegs<gsp_encoder_measurement>(legLengthsOf(dual(), r.ticks[0].measurement));
    ASSERT_EQ(gsp_controller_init_legs(&config, &encoders, &hold, &guess, state.get()), GSP_OK);
  }
  Vector12d nextLegs() { return legLengthsOf(dual(), r.ticks[++tick].measurement); }
  gsp_reference reference() const { return cAbiReference<gsp_reference>(r.ticks[tick].reference1, r.goal2); }
  gsp_status step(const Vector12d& legs, Vector12d& U) {
    const gsp_encoder_measurement l = cAbiLegs<gsp_encoder_measurement>(legs);
    const gsp_reference ref = reference();
    return gsp_controller_step_legs(&config, &encoders, state.get(), &l, &ref, U.data());
  }
};

// Each refusal names what the host would name, holds the last good forces
// bit for bit, and the next good tick is served.
TEST_F(EncoderFixture, RefusalsNameTheLegAndHoldTheForces) {
  Vector12d good, U;
  for (int k = 0; k < 20; ++k)
    ASSERT_EQ(step(nextLegs(), good), GSP_OK);
  const gsp_fault& f = state->controller.fault;

  Vector12d legs = nextLegs();
  legs[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(step(legs, U), GSP_BAD_MEASUREMENT);
  EXPECT_EQ(f.stage, 1);
  EXPECT_EQ(f.leg, 4);
  EXPECT_EQ(U, good);

  legs = nextLegs();
  legs[8] = dual().upper.leg_max + 0.01;
  EXPECT_EQ(step(legs, U), GSP_LEG_TOO_LONG);
  EXPECT_EQ(f.stage, 2);
  EXPECT_EQ(f.leg, 3);
  EXPECT_EQ(f.value, legs[8]);
  EXPECT_EQ(f.limit, dual().upper.leg_max);
  EXPECT_EQ(U, good);

  legs = nextLegs();
  legs[1] = dual().lower.leg_min - 0.01;
  EXPECT_EQ(step(legs, U), GSP_LEG_TOO_SHORT);
  EXPECT_EQ(f.stage, 1);
  EXPECT_EQ(f.leg, 2);
  EXPECT_EQ(U, good);

  // A 10 cm jump: two Newton steps leave a residual far above the tolerance.
  legs = nextLegs();
  legs[0] += 0.1;
  EXPECT_EQ(step(legs, U), GSP_NO_CONVERGENCE);
  EXPECT_EQ(f.stage, 1);
  EXPECT_GT(f.value, encoders.kinematics_tolerance);
  EXPECT_EQ(f.limit, encoders.kinematics_tolerance);
  EXPECT_EQ(U, good);

  // The estimator only predicted over the four refused ticks: the next good
  // lengths are served.
  EXPECT_EQ(step(nextLegs(), U), GSP_OK);
  EXPECT_EQ(f.status, GSP_OK);
  EXPECT_LT(relativeDifference(U, good), 0.05);
}

TEST_F(EncoderFixture, BadConfigurationsAreRefused) {
  Vector12d U;
  ASSERT_EQ(step(nextLegs(), U), GSP_OK);
  const Vector12d good = U;
  const gsp_encoder_config ok = encoders;
  const auto refused = [&](auto&& spoil) {
    encoders = ok;
    spoil(encoders);
    Vector12d out = Vector12d::Constant(-1);
    EXPECT_EQ(step(nextLegs(), out), GSP_BAD_ARGUMENT);
    EXPECT_EQ(out, good);  // the safe output
    const gsp_encoder_measurement hold =
        cAbiLegs<gsp_encoder_measurement>(legLengthsOf(dual(), r.ticks[0].measurement));
    gsp_encoder_state fresh;
    EXPECT_EQ(gsp_controller_init_legs(&config, &encoders, &hold, &guess, &fresh), GSP_BAD_ARGUMENT);
  };
  refused([](gsp_encoder_config& e) { e.period = 0; });
  refused([](gsp_encoder_config& e) { e.latency = -1e-3; });
  refused([](gsp_encoder_config& e) { e.encoder_noise[1] = 0; });
  refused([](gsp_encoder_config& e) { e.corner_hz = std::numeric_limits<double>::infinity(); });
  refused([](gsp_encoder_config& e) { e.kinematics_tolerance = std::numeric_limits<double>::quiet_NaN(); });
  refused([](gsp_encoder_config& e) { e.kinematics_iterations = 0; });
  refused([](gsp_encoder_config& e) { e.kinematics_iterations = 31; });
  encoders = ok;
  EXPECT_EQ(gsp_controller_step_legs(&config, nullptr, state.get(), nullptr, nullptr, U.data()), GSP_BAD_ARGUMENT);
  EXPECT_EQ(gsp_controller_step_legs(&config, &encoders, nullptr, nullptr, nullptr, U.data()), GSP_BAD_ARGUMENT);
}

// Lengths no pose of the stage takes within the strokes' limits are never
// solved into a pose: an init from lengths past a stroke is refused.
TEST_F(EncoderFixture, InitRefusesLengthsPastAStroke) {
  Vector12d legs = legLengthsOf(dual(), r.ticks[0].measurement);
  legs[7] = dual().upper.leg_min - 1e-3;
  const gsp_encoder_measurement hold = cAbiLegs<gsp_encoder_measurement>(legs);
  gsp_encoder_state fresh;
  EXPECT_EQ(gsp_controller_init_legs(&config, &encoders, &hold, &guess, &fresh), GSP_LEG_TOO_SHORT);
  Vector12d U;
  const gsp_encoder_measurement l = cAbiLegs<gsp_encoder_measurement>(legs);
  const gsp_reference ref = reference();
  EXPECT_EQ(gsp_controller_step_legs(&config, &encoders, &fresh, &l, &ref, U.data()), GSP_BAD_ARGUMENT);
}

// ---- on the deck ----

// The deck's encoder step from its lengths and the unit's exact deck motion
// (plate 1's pose, rate and acceleration in each tick's measurement).
struct DeckRun {
  const MainJobRecording& r;
  gsp_controller_config config;
  gsp_encoder_config encoders;
  std::unique_ptr<gsp_encoder_state> state = std::make_unique<gsp_encoder_state>();
  int tick = 0;

  DeckRun(const MainJobRecording& recording, const EncoderCaseSettings& settings)
      : r(recording),
        config(cAbiConfig<gsp_controller_config>(deckJobModel(), r.law, r.gains)),
        encoders(cAbiEncoders<gsp_encoder_config>(settings)) {
    config.upper_limits = cAbiLimits<gsp_stage_limits>(deckJobModel().upper);
    config.upper_limits.force_limit = 0;  // the runtime's limits() check strokes and the condition only
  }
  gsp_encoder_measurement measured(int k) const {
    const PlateMeasurement& meas = r.ticks[k].measurement;
    return cAbiLegs<gsp_encoder_measurement>(legLengthsOf(deckJobModel(), meas), meas);
  }
  gsp_status init() {
    const gsp_encoder_measurement hold = measured(0);
    const gsp_measurement guess = cAbiMeasurement<gsp_measurement>(r.ticks[0].measurement);
    return gsp_controller_init_legs(&config, &encoders, &hold, &guess, state.get());
  }
  gsp_status step(const gsp_encoder_measurement& m, Vector12d& U) {
    const gsp_reference ref = cAbiReference<gsp_reference>(r.ticks[tick].reference1, r.goal2);
    return gsp_controller_step_legs(&config, &encoders, state.get(), &m, &ref, U.data());
  }
  gsp_status next(Vector12d& U) { return step(measured(++tick), U); }
};

EncoderCaseSettings deckSettings(const SensorModel& sensors) {
  EncoderCaseSettings e;
  e.noise = std::sqrt(sensors.encoders[1].variance());
  e.latency = sensors.latency;
  e.corner_hz = sensors.estimator_corner_hz;
  e.iterations = sensors.kinematics_iterations;
  e.tolerance = kKinematicsTolerance;
  setDeckUnit(deckJobModel(), sensors, e);
  return e;
}

// The C ABI's deck fields give the estimator the runtime's tuning
// (estimatorTuning for the same SensorModel: the unit's pose and rate
// variances, its latency, the deck's corner; stage 2's encoder variances at
// the init pose), and each encoder step is then the runtime's sensing chain
// (core::plateStateFromLegs on the runtime's tuning, then its controllerStep
// on the estimate) over 2 s, to 1e-9 of max(|U|, 1 N): the deck fields
// carry the runtime's variances through a square root and back and its
// corner through 2 pi, last bits which the estimator's differentiation
// carries into the forces (measured: 3.4e-11, 7.2e-11).
TEST(EncoderStep, OnTheDeckIsTheRuntimesSensingChain) {
  const SensorModel sensors;
  const DualStageModel& m = deckJobModel();
  for (const MainJobRecording& r : deckRecordings()) {
    SCOPED_TRACE(lawName(r.law));
    DeckRun run(r, deckSettings(sensors));
    ASSERT_EQ(run.init(), GSP_OK);
    Vector12d p0;
    for (int i = 0; i < 12; ++i)
      p0[i] = run.state->estimate[i][0];
    const core::EstimatorTuning<double> t = estimatorTuning(m, sensors, 1e-3, p0);
    for (int i = 0; i < 12; ++i)
      EXPECT_NEAR(run.state->variance[i], t.variance[i], 1e-12 * t.variance[i]) << "coordinate " << i;
    // The runtime's chain, started where the C ABI's estimator stands.
    core::PlateEstimator<double> e;
    for (int i = 0; i < 12; ++i)
      for (int k = 0; k < 6; ++k) {
        if (k < 3) e.x[i][k] = run.state->estimate[i][k];
        e.P[i][k] = run.state->covariance[i][k];
      }
    e.started = true;
    auto host = std::make_unique<ControllerData>();
    ASSERT_TRUE(initController(m, *host, p0).ok());
    double worst = 0;
    for (int k = 1; k < static_cast<int>(r.ticks.size()); ++k) {
      const PlateMeasurement& meas = r.ticks[k].measurement;
      PlateState estimate;
      ASSERT_TRUE(core::plateStateFromLegs(m.view(), m.limits(), t, sensors.kinematics_iterations, kKinematicsTolerance,
                                           e, legLengthsOf(m, meas), meas.p1, meas.p1d, estimate)
                      .ok());
      Vector12d U_host, U;
      ASSERT_TRUE(controllerStep(m, r.law, r.gains, *host, estimate, r.ticks[k].reference1, r.goal2, U_host).ok());
      ASSERT_EQ(run.next(U), GSP_OK) << "tick " << k;
      worst = std::max(worst, relativeDifference(U, U_host));
    }
    EXPECT_LE(worst, 1e-9);
    std::cout << "[ info ] " << lawName(r.law)
              << " on the deck: C ABI encoder step against the runtime's chain: " << worst << " of max(|U|, 1 N)\n";
  }
}

// With fresh measurements (no latency) of exact lengths and the exact deck
// motion, and the deck's corner as fast as the plates' (100 Hz), the
// encoder step on the deck follows the pose step on the exact poses, rates
// and deck acceleration once the start (stage 2 at rest) has passed: the
// estimator is exact on polynomials of degree 2 and lags only the swell's
// jerk (measured over ticks 200-2000: 2.7e-6 for the paper's law, 1.5e-5
// for computed torque, of max(|U|, 1 N)). At the runtime's 0.5 Hz deck
// corner, chosen for the unit's noise, the estimate lags this 6.3 s swell
// by enough to move the forces 1.8 % and 10 % (the base is 40 m from the
// unit: a lagging roll is a lagging base).
TEST(EncoderStep, OnTheDeckOnExactMotionGivesThePoseStepsForces) {
  SensorModel fresh;
  fresh.latency = 0;
  fresh.mru.latency = 0;
  fresh.deck_corner_hz = 100;
  const int settled = 200;
  for (const MainJobRecording& r : deckRecordings()) {
    DeckRun run(r, deckSettings(fresh));
    ASSERT_EQ(run.init(), GSP_OK);
    const gsp_measurement hold = cAbiMeasurement<gsp_measurement>(r.start);
    auto pose_state = std::make_unique<gsp_controller_state>();
    ASSERT_EQ(gsp_controller_init(&run.config, &hold, pose_state.get()), GSP_OK);
    double worst = 0;
    for (int k = 1; k < static_cast<int>(r.ticks.size()); ++k) {
      Vector12d U, U_pose;
      ASSERT_EQ(run.next(U), GSP_OK) << "tick " << k;
      const gsp_measurement meas = cAbiMeasurement<gsp_measurement>(r.ticks[k].measurement);
      const gsp_reference ref = cAbiReference<gsp_reference>(r.ticks[k].reference1, r.goal2);
      ASSERT_EQ(gsp_controller_step(&run.config, pose_state.get(), &meas, &ref, U_pose.data()), GSP_OK);
      EXPECT_EQ(U.head<6>(), Vector6d::Zero()) << "no stage 1 on the deck";
      if (k >= settled) worst = std::max(worst, relativeDifference(U, U_pose));
    }
    EXPECT_LT(worst, r.law == ControlLaw::paper_pd ? 1e-5 : 5e-5) << lawName(r.law);
    std::cout << "[ info ] " << lawName(r.law) << " on the deck: encoder step against the pose step over 2 s: " << worst
              << " of max(|U|, 1 N)\n";
  }
}

// The deck's encoder step in float against double over the deck's job at
// the default sensors. Measured: at most 1.9e-2 (paper's law) and 3.9e-2
// (computed torque) of max(|U|, 1 N): float's forward kinematics (a few um)
// as in the lab, and the deck's world poses, 40 m from the unit's reference
// point, round at 2.4e-6 m.
TEST(EncoderStep, OnTheDeckFloatFollowsDouble) {
  const EncoderCaseSettings settings = deckSettings(SensorModel{});
  const DualStageModel& m = deckJobModel();
  const auto run = [&](const MainJobRecording& r, auto precision, std::vector<Vector12d>& forces) {
    using real = decltype(precision);
    using S = Steps<real>;
    auto config = cAbiConfig<typename S::Config>(m, r.law, r.gains);
    const auto encoders = cAbiEncoders<typename S::Encoders>(settings, std::is_same_v<real, float>);
    const auto measured = [&](int k) {
      const PlateMeasurement& meas = r.ticks[k].measurement;
      return cAbiLegs<typename S::EncoderMeasurement>(legLengthsOf(m, meas), meas);
    };
    const auto hold = measured(0);
    const auto guess = cAbiMeasurement<typename S::Measurement>(r.ticks[0].measurement);
    auto state = std::make_unique<typename S::EncoderState>();
    ASSERT_EQ(S::init_legs(&config, &encoders, &hold, &guess, state.get()), GSP_OK);
    for (int k = 1; k < static_cast<int>(r.ticks.size()); ++k) {
      const auto legs = measured(k);
      const auto ref = cAbiReference<typename S::Reference>(r.ticks[k].reference1, r.goal2);
      Eigen::Matrix<real, 12, 1> U;
      ASSERT_EQ(S::step_legs(&config, &encoders, state.get(), &legs, &ref, U.data()), GSP_OK) << "tick " << k;
      forces.push_back(U.template cast<double>());
    }
  };
  for (const MainJobRecording& r : deckRecordings()) {
    std::vector<Vector12d> in_double, in_float;
    run(r, 0.0, in_double);
    run(r, 0.0f, in_float);
    ASSERT_EQ(in_float.size(), in_double.size());
    double worst = 0;
    for (size_t k = 0; k < in_double.size(); ++k)
      worst = std::max(worst, relativeDifference(in_float[k], in_double[k]));
    EXPECT_LT(worst, 0.1) << lawName(r.law);
    std::cout << "[ info ] " << lawName(r.law) << " on the deck: float against double over 2 s: at most " << worst
              << " of max(|U|, 1 N)\n";
  }
}

// A NaN from the unit is refused as the encoders' NaN is (naming stage 1,
// no leg), the forces held bit for bit, and the estimator, which only
// predicted, serves the next good tick; stage 1's lengths are never read
// (legLengthsOf gives NaN there on every tick).
TEST(EncoderStep, OnTheDeckANaNDeckMotionIsRefusedAndTheNextTickServed) {
  DeckRun run(deckRecordings()[1], deckSettings(SensorModel{}));
  ASSERT_EQ(run.init(), GSP_OK);
  Vector12d good, U;
  for (int k = 0; k < 20; ++k)
    ASSERT_EQ(run.next(good), GSP_OK);
  const gsp_fault& f = run.state->controller.fault;
  for (int spoil : {0, 1}) {
    gsp_encoder_measurement m = run.measured(++run.tick);
    (spoil == 0 ? m.deck[4] : m.deck_rate[2]) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(run.step(m, U), GSP_BAD_MEASUREMENT);
    EXPECT_EQ(f.stage, 1);
    EXPECT_EQ(f.leg, 0);
    EXPECT_EQ(U, good);
  }
  EXPECT_EQ(run.next(U), GSP_OK);
  EXPECT_LT(relativeDifference(U, good), 0.05);
  for (int i = 0; i < 12; ++i)
    EXPECT_TRUE(std::isfinite(run.state->estimate[i][0]) && std::isfinite(run.state->estimate[i][1]));
}

TEST(EncoderStep, OnTheDeckBadUnitConfigurationsAreRefused) {
  DeckRun run(deckRecordings()[1], deckSettings(SensorModel{}));
  run.encoders.encoder_noise[0] = 0;  // stage 1's encoders are not read on the deck
  ASSERT_EQ(run.init(), GSP_OK);
  Vector12d U;
  ASSERT_EQ(run.next(U), GSP_OK);
  const Vector12d good = U;
  const gsp_encoder_config ok = run.encoders;
  const auto refused = [&](auto&& spoil) {
    run.encoders = ok;
    spoil(run.encoders);
    Vector12d out = Vector12d::Constant(-1);
    EXPECT_EQ(run.next(out), GSP_BAD_ARGUMENT);
    EXPECT_EQ(out, good);
    DeckRun fresh(run.r, deckSettings(SensorModel{}));
    fresh.encoders = run.encoders;
    EXPECT_EQ(fresh.init(), GSP_BAD_ARGUMENT);
  };
  refused([](gsp_encoder_config& e) { e.deck_noise[2] = 0; });
  refused([](gsp_encoder_config& e) { e.deck_rate_noise[3] = -1e-4; });
  refused([](gsp_encoder_config& e) { e.deck_corner_hz = 0; });
  refused([](gsp_encoder_config& e) { e.deck_latency = std::numeric_limits<double>::quiet_NaN(); });
  refused([](gsp_encoder_config& e) { e.encoder_noise[1] = 0; });
  run.encoders = ok;
  run.config.mounting = GSP_MOUNTING_LAB;
  EXPECT_EQ(run.next(U), GSP_BAD_ARGUMENT) << "a state prepared on the deck is not stepped in the lab";
  EXPECT_EQ(U, good);
  run.config.mounting = GSP_MOUNTING_DECK;
  // At init, a NaN in the unit's motion is a bad measurement.
  DeckRun fresh(run.r, deckSettings(SensorModel{}));
  gsp_encoder_measurement hold = fresh.measured(0);
  hold.deck_accel[5] = std::numeric_limits<double>::quiet_NaN();
  const gsp_measurement guess = cAbiMeasurement<gsp_measurement>(run.r.ticks[0].measurement);
  EXPECT_EQ(gsp_controller_init_legs(&fresh.config, &fresh.encoders, &hold, &guess, fresh.state.get()),
            GSP_BAD_MEASUREMENT);
}

TEST(EncoderReference, CommittedCasesMatchTheHost) {
  if (const char* path = std::getenv("GSP_WRITE_ENCODER_CASES")) {
    std::ofstream(path) << encoderCasesHeader(dual(), recordings(), deckRecordings(), kGoodTicks);
    std::cout << "[ info ] wrote " << path << "\n";
    return;
  }
#ifndef GSP_HAVE_ENCODER_CASES
  FAIL() << "tests/firmware_reference/encoder_cases.h is missing; write it with "
            "GSP_WRITE_ENCODER_CASES=tests/firmware_reference/encoder_cases.h "
            "<build>/tests/encoder_step_test --gtest_filter=EncoderReference.*";
#else
  using namespace firmware_cases;
  for (const EncoderSequence& seq : kEncoderSequences) {
    // The model's parameters, then the sequence's law, gains and limits.
    gsp_controller_config c = cAbiConfig<gsp_controller_config>(
        seq.mounting == GSP_MOUNTING_DECK ? deckJobModel() : dual(), ControlLaw::paper_pd, ControllerGains{});
    setSequence(c, seq);
    const gsp_encoder_config e = encodersOf<gsp_encoder_config>(seq, false);
    const gsp_encoder_measurement hold = encoderMeasurementOf<gsp_encoder_measurement>(seq.hold, seq.hold + 12);
    const gsp_measurement g0 = firmware_cases::measurementOf<gsp_measurement>(seq.guess);
    auto s = std::make_unique<gsp_encoder_state>();
    ASSERT_EQ(gsp_controller_init_legs(&c, &e, &hold, &g0, s.get()), seq.init_status);
    EXPECT_TRUE(CompareMatrices(Eigen::Map<const Vector12d>(s->controller.safe_output),
                                Eigen::Map<const Vector12d>(seq.init_forces), 1e-12, "init"));
    for (int i = seq.first_step; i < seq.first_step + seq.step_count; ++i) {
      const EncoderStep& step = kEncoderSteps[i];
      const auto legs = encoderMeasurementOf<gsp_encoder_measurement>(step.legs, step.deck);
      const gsp_reference ref = firmware_cases::referenceOf<gsp_reference>(step.reference);
      double U[GSP_LEG_FORCES];
      EXPECT_EQ(gsp_controller_step_legs(&c, &e, s.get(), &legs, &ref, U), step.status) << "step " << i;
      EXPECT_EQ(s->controller.fault.stage, step.fault_stage) << "step " << i;
      EXPECT_EQ(s->controller.fault.leg, step.fault_leg) << "step " << i;
      // 1e-9, not the pose cases' 1e-12: the estimator differentiates the
      // poses forward kinematics gives, so another compiler's last bits
      // (clang in the sanitizer build, newlib on the target) reach the
      // forces through K_D (4.5e-11 on the Cortex-M7).
      EXPECT_TRUE(CompareMatrices(Eigen::Map<const Vector12d>(U), Eigen::Map<const Vector12d>(step.leg_forces), 1e-9,
                                  "step " + std::to_string(i)));
    }
  }
#endif
}

}  // namespace
}  // namespace gsp::test
