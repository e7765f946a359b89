// What the machines measure (docs/model.md section 7, "Measurements and
// estimation"): each stage's leg length encoders, the plates' poses from
// forward kinematics of the measured legs, and their poses, rates and
// accelerations estimated from those (gsp/core/plate_estimator.h), the
// measurements' latency compensated by prediction.
#pragma once

#include "gsp/core/plate_estimator.h"
#include "gsp/dual_stage.h"
#include "gsp/status.h"
#include "gsp/units.h"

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

// The ship's motion as a motion reference unit at the deck's reference
// point (plate 1) gives it, of the class of Kongsberg Seatex's MRU 5 (its
// data sheet: roll and pitch 0.02 deg rms, heave 5 cm or 5 % for wave
// periods up to 25 s, accelerations 0.01 m/s^2, 200 Hz output).
//  - The angles (the heading the unit's or the ship's gyrocompass) with an
//    error of the data sheet's rms that wanders as a first-order Gauss-
//    Markov process of correlation time angle_noise_time (0: white): the
//    unit's own filter makes it slow, not sample-to-sample jitter. Their
//    rates from the gyros, with white noise and a bias (+b on every axis).
//  - Surge, sway and heave from the unit's own integration of its
//    accelerometers (white noise) through a second-order high-pass of
//    corner period heave_period (w_h = 2 pi / heave_period):
//        y'' + sqrt(2) w_h y' + w_h^2 y = a_measured,
//    that is H(s) = s^2 / (s^2 + sqrt(2) w_h s + w_h^2) on the true motion.
//    At a wave period T its error is |H - 1| ~ sqrt(2) T / heave_period,
//    mostly phase (4.7 % of the heave at 10 s), and the accelerometers'
//    noise integrates to sigma_a (T_s / (2 sqrt(2) w_h^3))^(1/2) of slow
//    drift at a control period T_s (6 cm at the defaults): the data sheet's
//    "5 cm or 5 %".
//  - Read at the control rate (the unit gives 200 Hz), `latency` s old.
// The defaults marked (assumed) are of that class, not from a data sheet.
struct MruModel {
  double angle_noise = 0.02 * kDegToRad;  // rad, standard deviation
  double angle_noise_time = 1;            // s, its correlation time (assumed)
  double rate_noise = 0.01 * kDegToRad;   // rad/s, standard deviation (assumed)
  double rate_bias = 0.005 * kDegToRad;   // rad/s (assumed)
  double acceleration_noise = 0.01;       // m/s^2, standard deviation
  double heave_period = 300;              // s, the corner of its integration's high-pass (assumed)
  double latency = 2e-3;                  // s (assumed: a datagram on a serial line)
};

struct SensorModel {
  EncoderModel encoders[2];  // stage 1's legs, stage 2's
  MruModel mru;              // the ship's motion, when stage 2 is on the deck
  // s: how old every measurement is when the controller reads it (sampling,
  // transport, computation); any time, not only whole control periods.
  // The default: sampled at the start of a 1 kHz tick and used within it.
  double latency = 5e-4;
  // The estimator's steady-state corner (gsp/core/plate_estimator.h): the
  // paper's law needs 100 Hz (docs/model.md section 7).
  double estimator_corner_hz = 100;
  // The corner for the deck's coordinates: slow, since the unit's rates and
  // accelerations carry the motion, and each hertz more passes more of its
  // gyros' noise through the lever arm into the laws (tests/mru_test.cpp).
  double deck_corner_hz = 0.5;
  int kinematics_iterations = 6;  // Newton steps of forward kinematics per stage and tick, at most
  bool predict_latency = true;    // false: the estimate is used as old as the measurements
};

// What the controller is fed: the simulator's exact state (with optional
// white noise and delay, SimulationOptions::noise and ::delay), or what the
// sensors give through the estimator.
enum class StateSource { exact, estimated };

const char* toString(StateSource s);  // "exact", "estimated"

// Forward kinematics' tolerance on the largest leg-length residual (m): far
// below the encoders' 0.05 um noise, and a warm start reaches it in two
// Newton steps at a 1 kHz tick.
constexpr double kKinematicsTolerance = 1e-10;

// Both plates' plate coordinates (p1 in the world, p2 relative to stage 2's
// base) from the 12 measured leg lengths: forward kinematics of each stage
// warm-started from `seed`, at most `iterations` Newton steps each, to
// kKinematicsTolerance (gsp/core/leg_encoders.h). On the deck stage 1 has no legs and p1 is taken from the seed. Fails
// naming the stage: a length past a stroke, no convergence in the steps
// allowed, a singular J_d.
Status platesFromLegs(const DualStageModel& m, const Vector12d& legs, const Vector12d& seed, int iterations,
                      Vector12d& p);

// The variance each plate coordinate inherits from its stage's encoders at
// `p`: sigma^2 diag((J_d^T J_d)^-1), sigma^2 the encoders' variance. On the
// deck plate 1's are the motion reference unit's.
Vector12d plateVariance(const DualStageModel& m, const SensorModel& s, const Vector12d& p, double period);

// The estimator's tuning for these sensors at the control period: on the
// deck plate 1's coordinates are measured in pose and rate, with the unit's
// latency and the deck's corner.
core::EstimatorTuning<double> estimatorTuning(const DualStageModel& m, const SensorModel& s, double period,
                                              const Vector12d& p);

}  // namespace gsp
