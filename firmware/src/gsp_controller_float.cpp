// gsp_controller.h in single precision (a Cortex-M4F's FPU): the core and the
// kernels instantiated for float; the firmware build compiles this file with
// -Wdouble-promotion -Werror and checks the image for double arithmetic.
#include "controller_abi.h"

extern "C" gsp_status gsp_controller_init_f(const gsp_controller_config_f* config, const gsp_measurement_f* hold,
                                            gsp_controller_state_f* state) {
  return gsp::firmware::init<float>(config, hold, state);
}

extern "C" gsp_status gsp_controller_step_f(const gsp_controller_config_f* config, gsp_controller_state_f* state,
                                            const gsp_measurement_f* measurement, const gsp_reference_f* reference,
                                            float leg_forces[GSP_LEG_FORCES]) {
  return gsp::firmware::step<float>(config, state, measurement, reference, leg_forces);
}

extern "C" gsp_status gsp_controller_init_legs_f(const gsp_controller_config_f* config,
                                                 const gsp_encoder_config_f* encoders,
                                                 const gsp_encoder_measurement_f* hold, const gsp_measurement_f* guess,
                                                 gsp_encoder_state_f* state) {
  return gsp::firmware::initLegs<float>(config, encoders, hold, guess, state);
}

extern "C" gsp_status gsp_controller_step_legs_f(const gsp_controller_config_f* config,
                                                 const gsp_encoder_config_f* encoders, gsp_encoder_state_f* state,
                                                 const gsp_encoder_measurement_f* measurement,
                                                 const gsp_reference_f* reference, float leg_forces[GSP_LEG_FORCES]) {
  return gsp::firmware::stepLegs<float>(config, encoders, state, measurement, reference, leg_forces);
}
