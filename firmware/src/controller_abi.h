// The C ABI of gsp_controller.h over the numerical core, once for both
// precisions: gsp_controller_double.cpp and gsp_controller_float.cpp
// instantiate it, so a single-precision build compiles no double code of its
// own.
#pragma once

#include "gsp/gsp_controller.h"

#include "gsp/core/control_laws.h"

#include <cmath>
#include <cstdint>
#include <new>

namespace gsp::firmware {

// The step's workspace, made fresh in the state's scratch at the alignment
// the core's types ask for (64 bytes on a host with AVX-512, 8 on the
// targets); only last_output matters across calls, and it lives in the
// state's safe output.
template <typename real, typename State>
core::ControllerData<real>& freshWorkspace(State& state) {
  using Data = core::ControllerData<real>;
  static_assert(sizeof(Data) + alignof(Data) - 1 <= sizeof(state.scratch),
                "gsp_controller.h's GSP_SCRATCH_SIZE is too small for the core's workspace");
  constexpr std::uintptr_t align = alignof(Data);
  unsigned char* base = reinterpret_cast<unsigned char*>(state.scratch);
  const std::uintptr_t misalignment = reinterpret_cast<std::uintptr_t>(base) % align;
  return *new (base + (misalignment ? align - misalignment : 0)) Data;
}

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
  return (c.law == GSP_LAW_PAPER_PD || c.law == GSP_LAW_COMPUTED_TORQUE) && finite(c.gravity) &&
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
core::DualStageParameters<real> parameters(const Config& c) {
  core::DualStageParameters<real> m;
  m.lower_param = c.lower_param;
  m.upper_param = c.upper_param;
  m.mount = core::mountOf(c.upper_param);
  m.gravity = Eigen::Map<const core::Vec3<real>>(c.gravity);
  m.lower_leg_damping = c.lower_leg_damping;
  m.upper_leg_damping = c.upper_leg_damping;
  return m;
}

template <typename real, typename Measurement>
core::PlateMeasurement<real> plateMeasurement(const Measurement& m) {
  return {vec6(m.p1), vec6(m.p1_rate), vec6(m.p2), vec6(m.p2_rate)};
}

// The core's Status as the C interface reports it: the one place where the
// codes meet.
template <typename real>
gsp_status statusOf(const core::Status<real>& s) {
  switch (s.code) {
    case core::StatusCode::ok: return GSP_OK;
    case core::StatusCode::bad_measurement: return GSP_BAD_MEASUREMENT;
    case core::StatusCode::not_finite:
    case core::StatusCode::no_convergence: return GSP_NOT_FINITE;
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

template <typename real, typename Config, typename Measurement, typename State>
gsp_status init(const Config* config, const Measurement* hold, State* state) {
  if (!config || !hold || !state) return GSP_BAD_ARGUMENT;
  state->ready = 0;
  if (!stepConfigurationValid(*config) || !finite(config->lower_param) || !finite(config->upper_param))
    return GSP_BAD_ARGUMENT;
  core::PlateMeasurement<real> meas = plateMeasurement<real>(*hold);
  if (!meas.p1.allFinite() || !meas.p2_world.allFinite()) return GSP_BAD_MEASUREMENT;
  meas.p1d.setZero();
  meas.p2d_world.setZero();

  const core::DualStageParameters<real> m = parameters<real>(*config);
  core::ControllerData<real>& data = freshWorkspace<real>(*state);
  core::Vec12<real> p, pd;
  core::measuredPlateState(m, meas, p, pd);
  if (const gsp_status s = statusOf(core::initController(m, data, p)); s != GSP_OK) return s;
  if (!data.last_output.allFinite()) return GSP_NOT_FINITE;
  for (int k = 0; k < GSP_LEG_FORCES; ++k)
    state->safe_output[k] = data.last_output[k];
  state->ready = GSP_STATE_READY;
  return recordFault(*state, GSP_OK, core::Status<real>{});
}

template <typename real, typename Config, typename Measurement, typename Reference, typename State>
gsp_status step(const Config* config, State* state, const Measurement* measurement, const Reference* reference,
                real* leg_forces) {
  if (!state || !leg_forces || state->ready != GSP_STATE_READY) return GSP_BAD_ARGUMENT;
  if (!config || !measurement || !reference || !stepConfigurationValid(*config)) {
    writeSafeOutput(*state, leg_forces);
    return recordFault(*state, GSP_BAD_ARGUMENT, core::Status<real>{});
  }
  if (!finite(reference->p1) || !finite(reference->p1_rate) || !finite(reference->p1_accel) ||
      !finite(reference->p2_goal)) {
    writeSafeOutput(*state, leg_forces);
    return recordFault(*state, GSP_BAD_REFERENCE, core::Status<real>{});
  }

  core::ControllerData<real>& data = freshWorkspace<real>(*state);
  data.last_output = Eigen::Map<const core::Vec12<real>>(state->safe_output);
  const core::ControlLaw law =
      config->law == GSP_LAW_PAPER_PD ? core::ControlLaw::paper_pd : core::ControlLaw::computed_torque;
  const core::ControllerGains<real> gains{config->kp1, config->kd1, config->kp2, config->kd2};
  const core::PoseMotion<real> ref1{vec6(reference->p1), vec6(reference->p1_rate), vec6(reference->p1_accel)};
  const core::ControllerLimits<real> limits{stageLimits<real>(config->lower_limits),
                                            stageLimits<real>(config->upper_limits)};
  core::Vec12<real> U;
  const core::Status<real> s =
      core::controllerStep(parameters<real>(*config), limits, law, gains, data, plateMeasurement<real>(*measurement),
                           ref1, core::Vec6<real>(vec6(reference->p2_goal)), U);
  for (int k = 0; k < GSP_LEG_FORCES; ++k) {
    state->safe_output[k] = data.last_output[k];
    leg_forces[k] = U[k];
  }
  return recordFault(*state, statusOf(s), s);
}

}  // namespace gsp::firmware
