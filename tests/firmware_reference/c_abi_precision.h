// gsp_controller.h's structs and calls by precision: CAbi<double> the
// interface's double path, CAbi<float> its _f path. The host tests that run
// both and the test images that run one (firmware/test/case_inputs.h) name
// them through this.
#pragma once

#include "gsp/gsp_controller.h"

namespace firmware_cases {

template <class real>
struct CAbi;

template <>
struct CAbi<double> {
  using Config = gsp_controller_config;
  using Measurement = gsp_measurement;
  using Reference = gsp_reference;
  using State = gsp_controller_state;
  using Encoders = gsp_encoder_config;
  using EncoderMeasurement = gsp_encoder_measurement;
  using EncoderState = gsp_encoder_state;
  static constexpr auto init = gsp_controller_init;
  static constexpr auto step = gsp_controller_step;
  static constexpr auto init_legs = gsp_controller_init_legs;
  static constexpr auto step_legs = gsp_controller_step_legs;
};

template <>
struct CAbi<float> {
  using Config = gsp_controller_config_f;
  using Measurement = gsp_measurement_f;
  using Reference = gsp_reference_f;
  using State = gsp_controller_state_f;
  using Encoders = gsp_encoder_config_f;
  using EncoderMeasurement = gsp_encoder_measurement_f;
  using EncoderState = gsp_encoder_state_f;
  static constexpr auto init = gsp_controller_init_f;
  static constexpr auto step = gsp_controller_step_f;
  static constexpr auto init_legs = gsp_controller_init_legs_f;
  static constexpr auto step_legs = gsp_controller_step_legs_f;
};

}  // namespace firmware_cases
