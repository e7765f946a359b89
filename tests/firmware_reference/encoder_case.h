// The layout of the encoder-input reference cases (encoder_cases.h, written
// on the host by tests/encoder_step_test.cpp through the host's C ABI): per
// law and mounting a sequence of consecutive control ticks from
// gsp_controller_init_legs, each with the measured leg lengths (and on the
// deck the unit's deck motion), the reference and what the host returned.
// The parameters are controller_cases.h's. Plain constexpr data, for a
// bare-metal test image.
#pragma once

namespace firmware_cases {

struct EncoderStep {
  double legs[12];             // m, gsp_encoder_measurement's order
  double deck[18];             // gsp_encoder_measurement's deck, deck_rate, deck_accel (zero in the lab)
  double reference[24];        // gsp_reference's order: p1, p1_rate, p1_accel, p2_goal (world)
  int status;                  // gsp_status the host returned
  double leg_forces[12];       // N, what the host wrote
  int fault_stage, fault_leg;  // the state's fault after the step
  double fault_value, fault_limit;
};

struct EncoderSequence {
  int law;           // gsp_law
  int mounting;      // gsp_mounting: on the deck stage 2's parameters are kDeckUpperParam
  double gains[4];   // kp1, kd1, kp2, kd2
  double limits[8];  // gsp_stage_limits of stage 1, then stage 2
  // gsp_encoder_config: period, latency, encoder_noise[2], corner_hz, then
  // kinematics_tolerance in double and in float (which a float image takes),
  // kinematics_iterations, then deck_latency, deck_corner_hz, deck_noise[6],
  // deck_rate_noise[6].
  double encoders[7];
  int kinematics_iterations;
  double deck_unit[14];
  double hold[30];   // what gsp_controller_init_legs was given: the lengths, then the deck's motion
  double guess[30];  // its guess, gsp_measurement's order
  int init_status;
  double init_forces[12];
  int first_step, step_count;  // the sequence's steps in kEncoderSteps
};

}  // namespace firmware_cases
