// What the machines measure (docs/model.md section 7, "Measurements and
// estimation"): each stage's leg length encoders, the plates' poses from
// forward kinematics of the measured legs, and their poses, rates and
// accelerations estimated from those (gsp/core/plate_estimator.h), the
// measurements' latency compensated by prediction.
#pragma once

#include "gsp/core/plate_estimator.h"
#include "gsp/dual_stage.h"
#include "gsp/status.h"

namespace gsp {

// A leg's length as its actuator's position encoder gives it, the class of
// device of both shipped robots' electric actuators: a servo motor's
// multi-turn absolute encoder read through the ball screw (2^20 counts a
// turn on a 10 mm lead is 9.5 nm a count). Rounded to the nearest count,
// plus white noise for the few counts of jitter the drive samples. The
// defaults are assumptions of that class, not a data sheet's.
struct EncoderModel {
  double resolution = 1e-8;  // m per count
  double noise = 5e-8;       // m, standard deviation
  // The length's error variance: the noise's plus a count's uniform rounding.
  double variance() const { return noise * noise + resolution * resolution / 12; }
};

struct SensorModel {
  EncoderModel encoders[2];  // stage 1's legs, stage 2's
  // s: how old every measurement is when the controller reads it (sampling,
  // transport, computation); any time, not only whole control periods.
  // The default: sampled at the start of a 1 kHz tick and used within it.
  double latency = 5e-4;
  // The estimator's steady-state corner (gsp/core/plate_estimator.h): the
  // paper's law needs 100 Hz (docs/model.md section 7).
  double estimator_corner_hz = 100;
  int kinematics_iterations = 6;  // Newton steps of forward kinematics per stage and tick, at most
  bool predict_latency = true;    // false: the estimate is used as old as the measurements
};

// What the controller is fed: the simulator's exact state (with optional
// white noise and delay, SimulationOptions::noise and ::delay), or what the
// sensors give through the estimator.
enum class StateSource { exact, estimated };

const char* toString(StateSource s);  // "exact", "estimated"

// Both plates' plate coordinates (p1 in the world, p2 relative to stage 2's
// base) from the 12 measured leg lengths: forward kinematics of each stage
// warm-started from `seed`, at most `iterations` Newton steps each, to 1e-10
// m. On the deck stage 1 has no legs and p1 is taken from the seed. Fails
// naming the stage: a length past a stroke, no convergence in the steps
// allowed, a singular J_d.
Status platesFromLegs(const DualStageModel& m, const Vector12d& legs, const Vector12d& seed, int iterations,
                      Vector12d& p);

// The variance each plate coordinate inherits from its stage's encoders at
// `p`: sigma^2 diag((J_d^T J_d)^-1), sigma^2 the encoders' variance.
// `deck_variance` stands for plate 1's on the deck (its motion is not yet
// measured through a sensor model: it is taken exact).
Vector12d plateVariance(const DualStageModel& m, const SensorModel& s, const Vector12d& p,
                        double deck_variance = 1e-14);

// The estimator's tuning for these sensors at the control period.
core::EstimatorTuning<double> estimatorTuning(const DualStageModel& m, const SensorModel& s, double period,
                                              const Vector12d& p);

}  // namespace gsp
