// The C ABI of gsp_controller.h over the numerical core, once for both
// precisions: gsp_controller_double.cpp and gsp_controller_float.cpp
// instantiate it, so a single-precision build compiles no double code of its
// own.
#pragma once

#include "gsp/gsp_controller.h"

#include "gsp/core/control_laws.h"
#include "gsp/core/leg_encoders.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>

namespace gsp::firmware {

// A workspace of type T made fresh in a state's scratch at the alignment it
// asks for (64 bytes on a host with AVX-512, 8 on the targets): nothing in
// it outlives a call.
template <typename T, typename real, std::size_t N>
T& freshIn(real (&scratch)[N]) {
  static_assert(sizeof(T) + alignof(T) - 1 <= sizeof(scratch),
                "gsp_controller.h's scratch size is too small for the core's workspace");
  constexpr std::uintptr_t align = alignof(T);
  unsigned char* base = reinterpret_cast<unsigned char*>(scratch);
  const std::uintptr_t misalignment = reinterpret_cast<std::uintptr_t>(base) % align;
  return *new (base + (misalignment ? align - misalignment : 0)) T;
}

// The pose step's workspace; only last_output matters across calls, and it
// lives in the state's safe output.
template <typename real, typename State>
core::ControllerData<real>& freshWorkspace(State& state) {
  return freshIn<core::ControllerData<real>>(state.scratch);
}

// The encoder step's: the estimator's tuning and state, and the estimate the
// law runs on. The estimator itself persists in the state's named arrays.
template <typename real>
struct EncoderWorkspace {
  core::EstimatorTuning<real> tuning;
  core::PlateEstimator<real> estimator;
  core::PlateState<real> plates;
};

template <typename real, int N>
bool finite(const real (&v)[N]) {
  for (int k = 0; k < N; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

template <typename real>
bool finite(real v) {
  return std::isfinite(v);
}

template <typename real>
Eigen::Map<const core::Vec6<real>> vec6(const real (&v)[6]) {
  return Eigen::Map<const core::Vec6<real>>(v);
}

// A stage's limits as gsp_controller.h defines them: finite, none negative,
// a stroke with leg_min < leg_max, a condition limit of 1 or more.
template <typename Limits>
bool limitsValid(const Limits& l) {
  const bool stroke = l.leg_max == 0 || (l.leg_min >= 0 && l.leg_min < l.leg_max);
  const bool condition = l.max_condition == 0 || l.max_condition >= 1;
  return finite(l.leg_min) && finite(l.leg_max) && finite(l.force_limit) && finite(l.max_condition) && l.leg_max >= 0 &&
         l.force_limit >= 0 && stroke && condition;
}

// What every step checks: cheap, so a configuration changed after init (new
// gains) is still refused when it is bad. The parameter arrays are checked
// by init only (512 numbers).
template <typename Config>
bool stepConfigurationValid(const Config& c) {
  return (c.law == GSP_LAW_PAPER_PD || c.law == GSP_LAW_COMPUTED_TORQUE) &&
         (c.mounting == GSP_MOUNTING_LAB || c.mounting == GSP_MOUNTING_DECK) && finite(c.gravity) &&
         finite(c.lower_leg_damping) && finite(c.upper_leg_damping) && finite(c.kp1) && finite(c.kd1) &&
         finite(c.kp2) && finite(c.kd2) && limitsValid(c.lower_limits) && limitsValid(c.upper_limits);
}

// The core's limits from the configuration's: a zero is no limit.
template <typename real, typename Limits>
core::StageLimits<real> stageLimits(const Limits& l) {
  core::StageLimits<real> s;
  if (l.leg_max > 0) {
    s.leg_min = l.leg_min;
    s.leg_max = l.leg_max;
  }
  if (l.force_limit > 0) s.force_limit = l.force_limit;
  if (l.max_condition > 0) s.max_condition = l.max_condition;
  return s;
}

template <typename real, typename Config>
core::ControllerLimits<real> controllerLimits(const Config& c) {
  return {stageLimits<real>(c.lower_limits), stageLimits<real>(c.upper_limits)};
}

// A stage's reflected masses for the model: none (ideal legs, no terms to
// add) when all are zero.
template <typename real>
const real* reflectedMass(const real (&m)[6]) {
  for (real v : m)
    if (v != 0) return m;
  return nullptr;
}

template <typename real, typename Config>
core::DualStageParameters<real> parameters(const Config& c) {
  core::DualStageParameters<real> m;
  m.lower_param = c.lower_param;
  m.upper_param = c.upper_param;
  m.mount = core::mountOf(c.upper_param);
  m.gravity = Eigen::Map<const core::Vec3<real>>(c.gravity);
  m.lower_leg_damping = c.lower_leg_damping;
  m.upper_leg_damping = c.upper_leg_damping;
  m.lower_reflected_mass = reflectedMass(c.lower_reflected_mass);
  m.upper_reflected_mass = reflectedMass(c.upper_reflected_mass);
  m.mounting = c.mounting == GSP_MOUNTING_DECK ? core::Mounting::deck : core::Mounting::lab;
  return m;
}

template <typename real, typename Measurement>
core::PlateMeasurement<real> plateMeasurement(const Measurement& m) {
  return {vec6(m.p1), vec6(m.p1_rate), vec6(m.p2), vec6(m.p2_rate), vec6(m.p1_accel)};
}

// The core's Status as the C interface reports it: the one place where the
// codes meet.
template <typename real>
gsp_status statusOf(const core::Status<real>& s) {
  switch (s.code) {
    case core::StatusCode::ok: return GSP_OK;
    case core::StatusCode::bad_measurement: return GSP_BAD_MEASUREMENT;
    case core::StatusCode::not_finite: return GSP_NOT_FINITE;
    case core::StatusCode::no_convergence: return GSP_NO_CONVERGENCE;
    case core::StatusCode::singular_matrix: return GSP_SINGULAR;
    case core::StatusCode::near_singularity: return GSP_NEAR_SINGULAR;
    case core::StatusCode::unreachable: return GSP_UNREACHABLE;
    case core::StatusCode::leg_too_short: return GSP_LEG_TOO_SHORT;
    case core::StatusCode::leg_too_long: return GSP_LEG_TOO_LONG;
    case core::StatusCode::force_limit: return GSP_FORCE_LIMIT;
  }
  return GSP_NOT_FINITE;
}

// The state's account of the step: its status, and for a limit the stage,
// the leg (1-based), the value and the limit.
template <typename State, typename real>
gsp_status recordFault(State& state, gsp_status status, const core::Status<real>& s) {
  state.fault.status = status;
  state.fault.stage = s.stage;
  state.fault.leg = s.leg >= 0 ? s.leg + 1 : 0;
  state.fault.value = s.value;
  state.fault.limit = s.limit;
  return status;
}

template <typename real, typename State>
void writeSafeOutput(const State& state, real* leg_forces) {
  for (int k = 0; k < GSP_LEG_FORCES; ++k)
    leg_forces[k] = state.safe_output[k];
}

// The state prepared on the plates `p` (plate coordinates): its safe
// output the forces that hold them still on the coupled model.
template <typename real, typename State>
gsp_status prepare(const core::DualStageParameters<real>& m, const core::Vec12<real>& p, State& state) {
  core::ControllerData<real>& data = freshWorkspace<real>(state);
  if (const gsp_status s = statusOf(core::initController(m, data, p)); s != GSP_OK) return s;
  if (!data.last_output.allFinite()) return GSP_NOT_FINITE;
  for (int k = 0; k < GSP_LEG_FORCES; ++k)
    state.safe_output[k] = data.last_output[k];
  state.mounting = m.mounting == core::Mounting::deck ? GSP_MOUNTING_DECK : GSP_MOUNTING_LAB;
  state.ready = GSP_STATE_READY;
  return recordFault(state, GSP_OK, core::Status<real>{});
}

template <typename real>
bool massesValid(const real (&m)[6]) {
  for (real v : m)
    if (!(v >= 0 && std::isfinite(v))) return false;
  return true;
}

// On the deck the lower stage's parameters are not read.
template <typename Config>
bool initConfigurationValid(const Config& c) {
  return stepConfigurationValid(c) &&
         (c.mounting == GSP_MOUNTING_DECK || (finite(c.lower_param) && massesValid(c.lower_reflected_mass))) &&
         finite(c.upper_param) && massesValid(c.upper_reflected_mass);
}

// The poses of `meas` (plate 1's replaced by `deck` when given) held still,
// in plate coordinates; false when one is not finite. Not inlined: its
// temporaries leave the stack before the model runs.
template <typename real, typename Measurement>
GSP_NOINLINE bool stillPlates(const core::DualStageParameters<real>& m, const Measurement& meas, const real* deck,
                              core::Vec12<real>& p) {
  core::PlateMeasurement<real> still = plateMeasurement<real>(meas);
  if (deck) still.p1 = Eigen::Map<const core::Vec6<real>>(deck);
  if (!still.p1.allFinite() || !still.p2_world.allFinite()) return false;
  still.p1d.setZero();
  still.p2d_world.setZero();
  core::Vec12<real> pd;
  core::measuredPlateState(m, still, p, pd);
  return true;
}

template <typename real, typename Config, typename Measurement, typename State>
gsp_status init(const Config* config, const Measurement* hold, State* state) {
  if (!config || !hold || !state) return GSP_BAD_ARGUMENT;
  state->ready = 0;
  if (!initConfigurationValid(*config)) return GSP_BAD_ARGUMENT;
  const core::DualStageParameters<real> m = parameters<real>(*config);
  core::Vec12<real> p;
  if (!stillPlates<real>(m, *hold, nullptr, p)) return GSP_BAD_MEASUREMENT;
  return prepare(m, p, *state);
}

template <typename Reference>
bool referenceFinite(const Reference& r) {
  return finite(r.p1) && finite(r.p1_rate) && finite(r.p1_accel) && finite(r.p2_goal);
}

// The law on the world measurement `world` or, when that is null, on the
// plate state an estimator gives, checked and reported as the host checks
// them. One function for both inputs: the image holds it once.
template <typename real, typename Config, typename Reference, typename State>
gsp_status runLaw(const Config& config, State& state, const core::PlateMeasurement<real>* world,
                  const core::PlateState<real>* plates, const Reference& reference, real* leg_forces) {
  core::ControllerData<real>& data = freshWorkspace<real>(state);
  data.last_output = Eigen::Map<const core::Vec12<real>>(state.safe_output);
  const core::ControlLaw law =
      config.law == GSP_LAW_PAPER_PD ? core::ControlLaw::paper_pd : core::ControlLaw::computed_torque;
  const core::ControllerGains<real> gains{config.kp1, config.kd1, config.kp2, config.kd2};
  const core::PoseMotion<real> ref1{vec6(reference.p1), vec6(reference.p1_rate), vec6(reference.p1_accel)};
  core::Vec12<real> U;
  const core::DualStageParameters<real> m = parameters<real>(config);
  const core::ControllerLimits<real> limits = controllerLimits<real>(config);
  const core::Vec6<real> goal2 = vec6(reference.p2_goal);
  const core::Status<real> s = world ? core::controllerStep(m, limits, law, gains, data, *world, ref1, goal2, U)
                                     : core::controllerStep(m, limits, law, gains, data, *plates, ref1, goal2, U);
  for (int k = 0; k < GSP_LEG_FORCES; ++k) {
    state.safe_output[k] = data.last_output[k];
    leg_forces[k] = U[k];
  }
  return recordFault(state, statusOf(s), s);
}

template <typename real, typename Config, typename Measurement, typename Reference, typename State>
gsp_status step(const Config* config, State* state, const Measurement* measurement, const Reference* reference,
                real* leg_forces) {
  if (!state || !leg_forces || state->ready != GSP_STATE_READY) return GSP_BAD_ARGUMENT;
  if (!config || !measurement || !reference || !stepConfigurationValid(*config) ||
      config->mounting != state->mounting) {
    writeSafeOutput(*state, leg_forces);
    return recordFault(*state, GSP_BAD_ARGUMENT, core::Status<real>{});
  }
  if (!referenceFinite(*reference)) {
    writeSafeOutput(*state, leg_forces);
    return recordFault(*state, GSP_BAD_REFERENCE, core::Status<real>{});
  }
  const core::PlateMeasurement<real> world = plateMeasurement<real>(*measurement);
  return runLaw<real>(*config, *state, &world, nullptr, *reference, leg_forces);
}

// ---- encoder input ----

// The motion reference unit's tuning, read on the deck only.
template <typename Encoders>
bool deckUnitValid(const Encoders& e) {
  bool ok = finite(e.deck_latency) && e.deck_latency >= 0 && finite(e.deck_corner_hz) && e.deck_corner_hz > 0;
  for (int i = 0; i < 6; ++i)
    ok = ok && finite(e.deck_noise[i]) && e.deck_noise[i] > 0 && finite(e.deck_rate_noise[i]) &&
         e.deck_rate_noise[i] >= 0;
  return ok;
}

// On the deck stage 1's encoder noise is not read.
template <typename Config, typename Encoders>
bool encodersValid(const Config& c, const Encoders& e) {
  const bool deck = c.mounting == GSP_MOUNTING_DECK;
  return finite(e.period) && e.period > 0 && finite(e.latency) && e.latency >= 0 &&
         (deck || (finite(e.encoder_noise[0]) && e.encoder_noise[0] > 0)) && finite(e.encoder_noise[1]) &&
         e.encoder_noise[1] > 0 && finite(e.corner_hz) && e.corner_hz > 0 && finite(e.kinematics_tolerance) &&
         e.kinematics_tolerance > 0 && e.kinematics_iterations >= 1 && e.kinematics_iterations <= 30 &&
         (!deck || deckUnitValid(e));
}

// The estimator's tuning: the configuration's, and the variances init
// derived from the encoders at its pose (on the deck plate 1's from the
// unit, whose rates are measured too).
template <typename real, typename Config, typename Encoders, typename EncoderState>
void setTuning(const Config& c, const Encoders& e, const EncoderState& state, core::EstimatorTuning<real>& t) {
  constexpr real two_pi = real(2 * 3.14159265358979323846);
  t.period = e.period;
  t.latency.setConstant(e.latency);
  t.corner.setConstant(two_pi * e.corner_hz);
  t.variance = Eigen::Map<const core::Vec12<real>>(state.variance);
  t.rate_variance.setZero();
  if (c.mounting != GSP_MOUNTING_DECK) return;
  for (int i = 0; i < 6; ++i) {
    t.latency[i] = e.deck_latency;
    t.corner[i] = two_pi * e.deck_corner_hz;
    t.rate_variance[i] = e.deck_rate_noise[i] * e.deck_rate_noise[i];
  }
}

template <typename real, typename EncoderState>
void loadEstimator(const EncoderState& state, core::PlateEstimator<real>& e) {
  for (int i = 0; i < 12; ++i) {
    for (int k = 0; k < 3; ++k)
      e.x[i][k] = state.estimate[i][k];
    for (int k = 0; k < 6; ++k)
      e.P[i][k] = state.covariance[i][k];
  }
  e.started = true;
}

template <typename real, typename EncoderState>
void storeEstimator(const core::PlateEstimator<real>& e, EncoderState& state) {
  for (int i = 0; i < 12; ++i) {
    for (int k = 0; k < 3; ++k)
      state.estimate[i][k] = e.x[i][k];
    for (int k = 0; k < 6; ++k)
      state.covariance[i][k] = e.P[i][k];
  }
}

// The lengths' status as the C interface reports it: a NaN or infinite
// length is a bad measurement (naming its stage and leg).
template <typename real>
gsp_status sensingStatusOf(const core::Status<real>& s) {
  if (s.code == core::StatusCode::not_finite) return GSP_BAD_MEASUREMENT;
  return statusOf(s);
}

template <typename real, typename Config, typename Encoders, typename EncoderMeasurement, typename Measurement,
          typename EncoderState>
gsp_status initLegs(const Config* config, const Encoders* encoders, const EncoderMeasurement* hold,
                    const Measurement* guess, EncoderState* state) {
  if (!config || !encoders || !hold || !guess || !state) return GSP_BAD_ARGUMENT;
  state->controller.ready = 0;
  if (!initConfigurationValid(*config) || !encodersValid(*config, *encoders)) return GSP_BAD_ARGUMENT;
  const bool deck = config->mounting == GSP_MOUNTING_DECK;
  // On the deck plate 1 is the ship, where its unit says.
  if (deck && (!finite(hold->deck) || !finite(hold->deck_rate) || !finite(hold->deck_accel)))
    return GSP_BAD_MEASUREMENT;
  const core::DualStageParameters<real> m = parameters<real>(*config);
  core::Vec12<real> p;
  if (!stillPlates<real>(m, *guess, deck ? hold->deck : nullptr, p)) return GSP_BAD_ARGUMENT;
  // From the guess to the tolerance, then two steps more: a float
  // tolerance stops short of what float resolves.
  const core::Vec12<real> legs = Eigen::Map<const core::Vec12<real>>(hold->legs);
  const core::ControllerLimits<real> limits = controllerLimits<real>(*config);
  core::Status<real> solved = core::platesFromLegs(m, limits, legs, 30, encoders->kinematics_tolerance, p);
  if (solved.ok()) solved = core::platesFromLegs(m, limits, legs, 30, encoders->kinematics_tolerance, p, 2);
  if (!solved.ok()) return sensingStatusOf(solved);
  const real* params[2] = {m.lower_param, m.upper_param};
  for (int i = 0; deck && i < 6; ++i)
    state->variance[i] = encoders->deck_noise[i] * encoders->deck_noise[i];
  for (int k = deck ? 1 : 0; k < 2; ++k) {
    core::Vec6<real> v;
    const real sigma = encoders->encoder_noise[k];
    if (!core::encoderPoseVariance(params[k], core::Vec6<real>(p.template segment<6>(6 * k)), sigma * sigma, v))
      return GSP_SINGULAR;
    for (int i = 0; i < 6; ++i)
      state->variance[6 * k + i] = v[i];
  }
  EncoderWorkspace<real>& w = freshIn<EncoderWorkspace<real>>(state->scratch);
  setTuning(*config, *encoders, *state, w.tuning);
  core::startEstimator(w.tuning, w.estimator, p);
  // The deck moves: its estimate starts at the unit's rate and acceleration.
  for (int i = 0; deck && i < 6; ++i) {
    w.estimator.x[i][1] = hold->deck_rate[i];
    w.estimator.x[i][2] = hold->deck_accel[i];
  }
  storeEstimator(w.estimator, *state);
  return prepare(m, p, state->controller);
}

// The plates from the lengths, into w.plates, the estimator stepped. Not
// inlined: its temporaries leave the stack before the law runs.
template <typename real, typename Config, typename Encoders, typename EncoderState, typename EncoderMeasurement>
GSP_NOINLINE core::Status<real> sense(const Config& config, const Encoders& encoders, EncoderState& state,
                                      const EncoderMeasurement& measured, EncoderWorkspace<real>& w) {
  setTuning(config, encoders, state, w.tuning);
  loadEstimator(state, w.estimator);
  const core::Status<real> s = core::plateStateFromLegs(
      parameters<real>(config), controllerLimits<real>(config), w.tuning, encoders.kinematics_iterations,
      encoders.kinematics_tolerance, w.estimator, core::Vec12<real>(Eigen::Map<const core::Vec12<real>>(measured.legs)),
      core::Vec6<real>(vec6(measured.deck)), core::Vec6<real>(vec6(measured.deck_rate)), w.plates);
  storeEstimator(w.estimator, state);
  return s;
}

template <typename real, typename Config, typename Encoders, typename EncoderState, typename EncoderMeasurement,
          typename Reference>
gsp_status stepLegs(const Config* config, const Encoders* encoders, EncoderState* state,
                    const EncoderMeasurement* measured, const Reference* reference, real* leg_forces) {
  if (!state || !leg_forces || state->controller.ready != GSP_STATE_READY) return GSP_BAD_ARGUMENT;
  auto& controller = state->controller;
  if (!config || !encoders || !measured || !reference || !stepConfigurationValid(*config) ||
      config->mounting != controller.mounting || !encodersValid(*config, *encoders)) {
    writeSafeOutput(controller, leg_forces);
    return recordFault(controller, GSP_BAD_ARGUMENT, core::Status<real>{});
  }
  // The estimator steps on every tick with lengths, whatever the reference.
  EncoderWorkspace<real>& w = freshIn<EncoderWorkspace<real>>(state->scratch);
  const core::Status<real> sensed = sense(*config, *encoders, *state, *measured, w);
  if (!sensed.ok()) {
    writeSafeOutput(controller, leg_forces);
    return recordFault(controller, sensingStatusOf(sensed), sensed);
  }
  if (!referenceFinite(*reference)) {
    writeSafeOutput(controller, leg_forces);
    return recordFault(controller, GSP_BAD_REFERENCE, core::Status<real>{});
  }
  return runLaw<real>(*config, controller, nullptr, &w.plates, *reference, leg_forces);
}

}  // namespace gsp::firmware
