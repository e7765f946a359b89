// The C interface's structs (gsp_controller.h) filled from the reference
// cases' plain arrays (reference_case.h, encoder_case.h), in either
// precision: the one set of fillers for the host tests that write and check
// the cases and the test images that replay them on the target. No Eigen,
// no heap: a bare-metal image includes it.
#pragma once

#include "encoder_case.h"
#include "reference_case.h"

#include <type_traits>

namespace firmware_cases {

template <class real, int N>
void put(real (&to)[N], const double* from) {
  for (int k = 0; k < N; ++k)
    to[k] = static_cast<real>(from[k]);
}

// gsp_measurement's order: p1, p1_rate, p2, p2_rate, p1_accel.
template <class Measurement>
Measurement measurementOf(const double* v) {
  Measurement m;
  put(m.p1, v);
  put(m.p1_rate, v + 6);
  put(m.p2, v + 12);
  put(m.p2_rate, v + 18);
  put(m.p1_accel, v + 24);
  return m;
}

// gsp_reference's order: p1, p1_rate, p1_accel, p2_goal.
template <class Reference>
Reference referenceOf(const double* v) {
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
  using real = decltype(l.leg_min);
  l.leg_min = static_cast<real>(from[0]);
  l.leg_max = static_cast<real>(from[1]);
  l.force_limit = static_cast<real>(from[2]);
  l.max_condition = static_cast<real>(from[3]);
}

// A sequence's law, gains (kp1, kd1, kp2, kd2), mounting, both stages' limits and (pose-input
// sequences) reflected masses.
template <class Config, class Sequence>
void setSequence(Config& c, const Sequence& seq) {
  using real = decltype(c.kp1);
  c.law = seq.law;
  c.mounting = seq.mounting;
  c.kp1 = static_cast<real>(seq.gains[0]);
  c.kd1 = static_cast<real>(seq.gains[1]);
  c.kp2 = static_cast<real>(seq.gains[2]);
  c.kd2 = static_cast<real>(seq.gains[3]);
  setLimits(c.lower_limits, seq.limits);
  setLimits(c.upper_limits, seq.limits + 4);
  if constexpr (std::is_same_v<Sequence, firmware_cases::Sequence>) {
    put(c.lower_reflected_mass, seq.reflected_mass);
    put(c.upper_reflected_mass, seq.reflected_mass + 6);
  } else {  // an encoder sequence's legs are ideal, whatever a configuration held before
    for (int i = 0; i < 6; ++i)
      c.lower_reflected_mass[i] = c.upper_reflected_mass[i] = 0;
  }
}

// The lengths and the deck's motion (pose, rate, acceleration; read on the deck only).
template <class EncoderMeasurement>
EncoderMeasurement encoderMeasurementOf(const double* legs, const double* deck) {
  EncoderMeasurement m;
  put(m.legs, legs);
  put(m.deck, deck);
  put(m.deck_rate, deck + 6);
  put(m.deck_accel, deck + 12);
  return m;
}

// An encoder sequence's encoders, with the tolerance for the precision.
template <class Encoders>
Encoders encodersOf(const EncoderSequence& seq, bool single_precision) {
  using real = decltype(Encoders{}.period);
  Encoders e{};
  e.period = static_cast<real>(seq.encoders[0]);
  e.latency = static_cast<real>(seq.encoders[1]);
  e.encoder_noise[0] = static_cast<real>(seq.encoders[2]);
  e.encoder_noise[1] = static_cast<real>(seq.encoders[3]);
  e.corner_hz = static_cast<real>(seq.encoders[4]);
  e.kinematics_tolerance = static_cast<real>(seq.encoders[single_precision ? 6 : 5]);
  e.kinematics_iterations = seq.kinematics_iterations;
  e.deck_latency = static_cast<real>(seq.deck_unit[0]);
  e.deck_corner_hz = static_cast<real>(seq.deck_unit[1]);
  put(e.deck_noise, seq.deck_unit + 2);
  put(e.deck_rate_noise, seq.deck_unit + 8);
  return e;
}

}  // namespace firmware_cases
