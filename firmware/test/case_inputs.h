// The host reference cases (tests/firmware_reference/controller_cases.h) as
// the C interface's structs in this image's precision, for the test images
// that replay them (emulated_controller_test.cpp, step_instruction_count.cpp).
#pragma once

#include "case_structs.h"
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

using firmware_cases::put;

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

inline Measurement measurementOf(const double* v) { return firmware_cases::measurementOf<Measurement>(v); }
inline Reference referenceOf(const double* v) { return firmware_cases::referenceOf<Reference>(v); }
inline Legs legsOf(const double* legs, const double* deck) {
  return firmware_cases::encoderMeasurementOf<Legs>(legs, deck);
}

// A sequence's model, law, gains and limits, and (encoder sequences) its
// encoders with the tolerance for this image's precision.
template <class Sequence>
void setSequence(Config& c, const Sequence& seq) {
  setModel(c, seq.mounting);
  firmware_cases::setSequence(c, seq);
}

inline void setEncoderSequence(Config& c, Encoders& e, const firmware_cases::EncoderSequence& seq) {
  setSequence(c, seq);
  e = firmware_cases::encodersOf<Encoders>(seq, GSP_FIRMWARE_FLOAT);
}

}  // namespace firmware_test
