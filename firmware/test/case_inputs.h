// The host reference cases (tests/firmware_reference/controller_cases.h) as
// the C interface's structs in this image's precision, for the test images
// that replay them (emulated_controller_test.cpp, step_instruction_count.cpp).
#pragma once

#include "controller_cases.h"
#include "gsp/gsp_controller.h"

namespace firmware_test {

#if GSP_FIRMWARE_FLOAT
using real = float;
using Config = gsp_controller_config_f;
using Measurement = gsp_measurement_f;
using Reference = gsp_reference_f;
using State = gsp_controller_state_f;
constexpr auto init = gsp_controller_init_f;
constexpr auto step = gsp_controller_step_f;
#else
using real = double;
using Config = gsp_controller_config;
using Measurement = gsp_measurement;
using Reference = gsp_reference;
using State = gsp_controller_state;
constexpr auto init = gsp_controller_init;
constexpr auto step = gsp_controller_step;
#endif

template <int N>
void put(real (&to)[N], const double* from) {
  for (int k = 0; k < N; ++k)
    to[k] = static_cast<real>(from[k]);
}

// gsp_measurement's order: p1, p1_rate, p2, p2_rate.
inline Measurement measurementOf(const double* v) {
  Measurement m;
  put(m.p1, v);
  put(m.p1_rate, v + 6);
  put(m.p2, v + 12);
  put(m.p2_rate, v + 18);
  return m;
}

// gsp_reference's order: p1, p1_rate, p1_accel, p2_goal.
inline Reference referenceOf(const double* v) {
  Reference r;
  put(r.p1, v);
  put(r.p1_rate, v + 6);
  put(r.p1_accel, v + 12);
  put(r.p2_goal, v + 18);
  return r;
}

// leg_min, leg_max, force_limit, max_condition.
template <class Limits>
void setLimits(Limits& l, const double* from) {
  l.leg_min = static_cast<real>(from[0]);
  l.leg_max = static_cast<real>(from[1]);
  l.force_limit = static_cast<real>(from[2]);
  l.max_condition = static_cast<real>(from[3]);
}

// The configuration's fixed part: both stages' parameters, gravity, damping.
inline void setModel(Config& c) {
  using namespace firmware_cases;
  put(c.lower_param, kLowerParam);
  put(c.upper_param, kUpperParam);
  put(c.gravity, kGravity);
  c.lower_leg_damping = static_cast<real>(kLowerLegDamping);
  c.upper_leg_damping = static_cast<real>(kUpperLegDamping);
}

// Whether a sequence sets any limit.
inline bool setsLimits(const firmware_cases::Sequence& s) {
  for (double v : s.limits)
    if (v != 0) return true;
  return false;
}

}  // namespace firmware_test
