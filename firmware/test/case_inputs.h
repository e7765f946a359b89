// The host reference cases (tests/firmware_reference/controller_cases.h) as
// the C interface's structs in this image's precision, for the test images
// that replay them (emulated_controller_test.cpp, step_instruction_count.cpp).
#pragma once

#include "controller_cases.h"
#include "encoder_cases.h"
#include "gsp/gsp_controller.h"

namespace firmware_test {

#if GSP_FIRMWARE_FLOAT
using real = float;
using Config = gsp_controller_config_f;
using Measurement = gsp_measurement_f;
using Reference = gsp_reference_f;
using State = gsp_controller_state_f;
using Encoders = gsp_encoder_config_f;
using Legs = gsp_encoder_measurement_f;
using EncoderState = gsp_encoder_state_f;
constexpr auto init = gsp_controller_init_f;
constexpr auto step = gsp_controller_step_f;
constexpr auto init_legs = gsp_controller_init_legs_f;
constexpr auto step_legs = gsp_controller_step_legs_f;
#else
using real = double;
using Config = gsp_controller_config;
using Measurement = gsp_measurement;
using Reference = gsp_reference;
using State = gsp_controller_state;
using Encoders = gsp_encoder_config;
using Legs = gsp_encoder_measurement;
using EncoderState = gsp_encoder_state;
constexpr auto init = gsp_controller_init;
constexpr auto step = gsp_controller_step;
constexpr auto init_legs = gsp_controller_init_legs;
constexpr auto step_legs = gsp_controller_step_legs;
#endif

template <int N>
void put(real (&to)[N], const double* from) {
  for (int k = 0; k < N; ++k)
    to[k] = static_cast<real>(from[k]);
}

// gsp_measurement's order: p1, p1_rate, p2, p2_rate, p1_accel.
inline Measurement measurementOf(const double* v) {
  Measurement m;
  put(m.p1, v);
  put(m.p1_rate, v + 6);
  put(m.p2, v + 12);
  put(m.p2_rate, v + 18);
  put(m.p1_accel, v + 24);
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

// The configuration's fixed part for a mounting: both stages' parameters
// (on the deck stage 2's there), gravity, damping.
inline void setModel(Config& c, int mounting = GSP_MOUNTING_LAB) {
  using namespace firmware_cases;
  c.mounting = mounting;
  put(c.lower_param, kLowerParam);
  put(c.upper_param, mounting == GSP_MOUNTING_DECK ? kDeckUpperParam : kUpperParam);
  put(c.gravity, kGravity);
  c.lower_leg_damping = static_cast<real>(kLowerLegDamping);
  c.upper_leg_damping = static_cast<real>(kUpperLegDamping);
}

// Whether a sequence sets any limit (the lab's limit sequences; the deck's
// run under stage 2's strokes).
inline bool setsLimits(const firmware_cases::Sequence& s) {
  for (double v : s.limits)
    if (v != 0) return true;
  return false;
}

// The lengths and the deck's motion (pose, rate, acceleration; read on the deck only).
inline Legs legsOf(const double* legs, const double* deck) {
  Legs l;
  put(l.legs, legs);
  put(l.deck, deck);
  put(l.deck_rate, deck + 6);
  put(l.deck_accel, deck + 12);
  return l;
}

// An encoder sequence's configuration: its law, gains and limits, and its
// encoders with the tolerance for this image's precision.
inline void setEncoderSequence(Config& c, Encoders& e, const firmware_cases::EncoderSequence& seq) {
  c.law = seq.law;
  c.kp1 = static_cast<real>(seq.gains[0]);
  c.kd1 = static_cast<real>(seq.gains[1]);
  c.kp2 = static_cast<real>(seq.gains[2]);
  c.kd2 = static_cast<real>(seq.gains[3]);
  setLimits(c.lower_limits, seq.limits);
  setLimits(c.upper_limits, seq.limits + 4);
  e.period = static_cast<real>(seq.encoders[0]);
  e.latency = static_cast<real>(seq.encoders[1]);
  e.encoder_noise[0] = static_cast<real>(seq.encoders[2]);
  e.encoder_noise[1] = static_cast<real>(seq.encoders[3]);
  e.corner_hz = static_cast<real>(seq.encoders[4]);
  e.kinematics_tolerance = static_cast<real>(seq.encoders[GSP_FIRMWARE_FLOAT ? 6 : 5]);
  e.kinematics_iterations = seq.kinematics_iterations;
  e.deck_latency = static_cast<real>(seq.deck_unit[0]);
  e.deck_corner_hz = static_cast<real>(seq.deck_unit[1]);
  put(e.deck_noise, seq.deck_unit + 2);
  put(e.deck_rate_noise, seq.deck_unit + 8);
}

}  // namespace firmware_test
