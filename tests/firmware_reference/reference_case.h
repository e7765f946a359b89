// The layout of the firmware reference cases (controller_cases.h, written on
// the host by tests/controller_core_test.cpp from the host runtime): both
// stages' parameters (and stage 2's on the deck), then per law and mounting
// a sequence of controller steps from gsp_controller_init, each with the
// status, leg forces and fault the host computed.
// Plain constexpr data, so a bare-metal test image can embed it.
#pragma once

#include <limits>

namespace firmware_cases {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Step {
  double measurement[30];      // gsp_measurement's order: p1, p1_rate, p2, p2_rate (world), p1_accel
  double reference[24];        // gsp_reference's order: p1, p1_rate, p1_accel, p2_goal (world)
  int status;                  // gsp_status the host returned
  double leg_forces[12];       // N, what the host wrote (the safe output on a refused step)
  int fault_stage, fault_leg;  // the state's fault after the step (gsp_fault)
  double fault_value, fault_limit;
  int precision;  // kBothPrecisions, kDoubleOnly or kFloatOnly: which images replay the step
};

// A measured value beyond float's range is infinite in a float image (a bad
// measurement there), so only double replays it; a float-only step
// overflows at float's range, and its status and fault are the host's float
// interface's (its forces double's held ones: float refuses it too).
constexpr int kBothPrecisions = 0, kDoubleOnly = 1, kFloatOnly = 2;

// Whether an image in that precision replays the step.
constexpr bool replays(const Step& s, bool single_precision) {
  return s.precision == kBothPrecisions || (s.precision == kFloatOnly) == single_precision;
}

struct Sequence {
  int law;           // gsp_law
  int mounting;      // gsp_mounting: on the deck stage 2's parameters are kDeckUpperParam
  double gains[4];   // kp1, kd1, kp2, kd2
  double limits[8];  // gsp_stage_limits of stage 1, then stage 2: leg_min, leg_max, force_limit, max_condition
  // kg per leg, stage 1's six then stage 2's: the configuration's reflected
  // masses (zero: ideal legs).
  double reflected_mass[12];
  double hold[30];  // the measurement gsp_controller_init was given
  int init_status;
  double init_forces[12];      // the safe output init left
  int first_step, step_count;  // the sequence's steps in kSteps
};

}  // namespace firmware_cases
