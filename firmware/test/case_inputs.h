// The host reference cases (tests/firmware_reference/controller_cases.h) as
// the C interface's structs in this image's precision, for the test images
// that replay them (emulated_controller_test.cpp, step_instruction_count.cpp).
#pragma once

#include "c_abi_precision.h"
#include "case_structs.h"
#include "controller_cases.h"
#include "encoder_cases.h"
#include "gsp/gsp_controller.h"

namespace firmware_test {

#if GSP_FIRMWARE_FLOAT
using real = float;
#else
using real = double;
#endif
using Abi = firmware_cases::CAbi<real>;
using Config = Abi::Config;
using Measurement = Abi::Measurement;
using Reference = Abi::Reference;
using State = Abi::State;
using Encoders = Abi::Encoders;
using Legs = Abi::EncoderMeasurement;
using EncoderState = Abi::EncoderState;
constexpr auto init = Abi::init;
constexpr auto step = Abi::step;
constexpr auto init_legs = Abi::init_legs;
constexpr auto step_legs = Abi::step_legs;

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
