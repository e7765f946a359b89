// The encoder-input step's C structs (gsp_controller.h) for the host tests:
// the configuration the reference cases run with, and what the encoders
// (and on the deck the ship's motion reference unit) measure of the plates.
#pragma once

#include "c_abi_inputs.h"
#include "case_structs.h"

#include "gsp/kinematics.h"
#include "gsp/sensing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gsp::test {

// The encoders of the reference cases: the runtime's defaults (a 1 kHz
// tick, 0.5 ms old, 0.05 um noise, a 100 Hz corner), to 1e-10 m in double and
// 1e-5 m in float, whose lengths round at 2.4e-7 m; two Newton steps, which a
// warm start at 1 kHz needs at most. On the deck, the motion reference
// unit's tuning as the runtime derives it from its MruModel (`deck_unit`).
struct EncoderCaseSettings {
  double period = 1e-3, latency = 5e-4, noise = 5e-8, corner_hz = 100;
  double tolerance = 1e-10, tolerance_float = 1e-5;
  int iterations = 2;
  // gsp_encoder_config's deck_latency, deck_corner_hz, deck_noise[6], deck_rate_noise[6].
  double deck_unit[14] = {};
};

// The runtime's estimator tuning for the deck's plate 1 coordinates
// (estimatorTuning: pose variances from the unit's model, its rates
// measured, its latency, the deck's corner) as the C ABI's deck fields.
inline void setDeckUnit(const DualStageModel& m, const SensorModel& s, EncoderCaseSettings& e) {
  const core::EstimatorTuning<double> t = estimatorTuning(m, s, e.period, Vector12d::Zero());
  e.deck_unit[0] = t.latency[0];
  e.deck_unit[1] = t.corner[0] / (2 * M_PI);
  for (int i = 0; i < 6; ++i) {
    e.deck_unit[2 + i] = std::sqrt(t.variance[i]);
    e.deck_unit[8 + i] = std::sqrt(t.rate_variance[i]);
  }
}

// The settings in an encoder sequence's arrays (encoder_case.h's layout),
// which the reference cases record and replay.
inline firmware_cases::EncoderSequence encoderArrays(const EncoderCaseSettings& e) {
  firmware_cases::EncoderSequence s{};
  const double encoders[7] = {e.period, e.latency, e.noise, e.noise, e.corner_hz, e.tolerance, e.tolerance_float};
  std::copy(encoders, encoders + 7, s.encoders);
  s.kinematics_iterations = e.iterations;
  std::copy(e.deck_unit, e.deck_unit + 14, s.deck_unit);
  return s;
}

template <class Encoders>
Encoders cAbiEncoders(const EncoderCaseSettings& e, bool single_precision = false) {
  return firmware_cases::encodersOf<Encoders>(encoderArrays(e), single_precision);
}

// Both stages' leg lengths (lower, then upper) with the plates where `meas`
// says, by inverse kinematics; on the deck stage 1's are NaN (there are no
// such legs, and the step must not read them).
inline Vector12d legLengthsOf(const DualStageModel& m, const PlateMeasurement& meas) {
  Vector12d p, pd;
  measuredPlateState(m, meas, p, pd);
  Vector12d legs;
  StageKinematics k;
  if (m.mounting == Mounting::deck) {
    legs.head<6>().setConstant(std::numeric_limits<double>::quiet_NaN());
  } else {
    EXPECT_TRUE(inverseKinematics(m.lower, p.head<6>(), Vector6d::Zero(), k).ok());
    legs.head<6>() = k.lengths;
  }
  EXPECT_TRUE(inverseKinematics(m.upper, p.tail<6>(), Vector6d::Zero(), k).ok());
  legs.tail<6>() = k.lengths;
  return legs;
}

// The encoders' lengths and, on the deck, the unit's deck motion (plate 1's
// pose, rate and acceleration in `meas`).
template <class EncoderMeasurement>
EncoderMeasurement cAbiLegs(const Vector12d& legs, const PlateMeasurement& meas = {}) {
  EncoderMeasurement l;
  fill(l.legs, legs);
  fill(l.deck, meas.p1);
  fill(l.deck_rate, meas.p1d);
  fill(l.deck_accel, meas.p1dd);
  return l;
}

}  // namespace gsp::test
