// gsp_controller.h in double precision (a Cortex-M7's FPU, or the host).
#include "controller_abi.h"

extern "C" gsp_status gsp_controller_init(const gsp_controller_config* config, const gsp_measurement* hold,
                                          gsp_controller_state* state) {
  return gsp::firmware::init<double>(config, hold, state);
}

extern "C" gsp_status gsp_controller_step(const gsp_controller_config* config, gsp_controller_state* state,
                                          const gsp_measurement* measurement, const gsp_reference* reference,
                                          double leg_forces[GSP_LEG_FORCES]) {
  return gsp::firmware::step<double>(config, state, measurement, reference, leg_forces);
}

extern "C" gsp_status gsp_controller_init_legs(const gsp_controller_config* config, const gsp_encoder_config* encoders,
                                               const gsp_encoder_measurement* hold, const gsp_measurement* guess,
                                               gsp_encoder_state* state) {
  return gsp::firmware::initLegs<double>(config, encoders, hold, guess, state);
}

extern "C" gsp_status gsp_controller_step_legs(const gsp_controller_config* config, const gsp_encoder_config* encoders,
                                               gsp_encoder_state* state, const gsp_encoder_measurement* measurement,
                                               const gsp_reference* reference, double leg_forces[GSP_LEG_FORCES]) {
  return gsp::firmware::stepLegs<double>(config, encoders, state, measurement, reference, leg_forces);
}
