// The encoder-input step's C structs (gsp_controller.h) for the host tests:
// the configuration the reference cases run with, and the twelve leg
// lengths of the plates as a measurement states them.
#pragma once

#include "c_abi_inputs.h"

#include "gsp/kinematics.h"

#include <gtest/gtest.h>

namespace gsp::test {

// The encoders of the reference cases: the runtime's defaults (a 1 kHz
// tick, 0.5 ms old, 0.05 um noise, a 100 Hz corner), to 1e-10 m in double and
// 1e-5 m in float, whose lengths round at 2.4e-7 m; two Newton steps, which a
// warm start at 1 kHz needs at most.
struct EncoderCaseSettings {
  double period = 1e-3, latency = 5e-4, noise = 5e-8, corner_hz = 100;
  double tolerance = 1e-10, tolerance_float = 1e-5;
  int iterations = 2;
};

template <class Encoders>
Encoders cAbiEncoders(const EncoderCaseSettings& e, bool single_precision = false) {
  using real = std::remove_reference_t<decltype(Encoders{}.period)>;
  Encoders c{};
  c.period = static_cast<real>(e.period);
  c.latency = static_cast<real>(e.latency);
  c.encoder_noise[0] = c.encoder_noise[1] = static_cast<real>(e.noise);
  c.corner_hz = static_cast<real>(e.corner_hz);
  c.kinematics_tolerance = static_cast<real>(single_precision ? e.tolerance_float : e.tolerance);
  c.kinematics_iterations = e.iterations;
  return c;
}

// Both stages' leg lengths (lower, then upper) with the plates where `meas`
// says, by inverse kinematics.
inline Vector12d legLengthsOf(const DualStageModel& m, const PlateMeasurement& meas) {
  Vector12d p, pd;
  measuredPlateState(m, meas, p, pd);
  Vector12d legs;
  StageKinematics k;
  EXPECT_TRUE(inverseKinematics(m.lower, p.head<6>(), Vector6d::Zero(), k).ok());
  legs.head<6>() = k.lengths;
  EXPECT_TRUE(inverseKinematics(m.upper, p.tail<6>(), Vector6d::Zero(), k).ok());
  legs.tail<6>() = k.lengths;
  return legs;
}

template <class Legs>
Legs cAbiLegs(const Vector12d& legs) {
  Legs l;
  fill(l.legs, legs);
  return l;
}

}  // namespace gsp::test
