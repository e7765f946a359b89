// Both controller steps (pose and encoder input) linked alone, for its size (arm-none-eabi-size) and its
// worst stack depth (stack_depth.py): main calls each init and step once, on
// caller buffers at a RAM address the compiler cannot see into, so nothing
// is folded away and the image holds no buffers of its own. It is measured,
// never run.
#include "gsp/gsp_controller.h"

#include <cstdint>

namespace {

template <class T>
T* at(std::uintptr_t address) {
  return reinterpret_cast<T*>(address);
}

constexpr std::uintptr_t kBuffers = 0x20100000;  // the integrator's, somewhere in RAM

}  // namespace

int main() {
#if GSP_FIRMWARE_FLOAT
  const auto* config = at<const gsp_controller_config_f>(kBuffers);
  auto* state = at<gsp_controller_state_f>(kBuffers + 0x2000);
  const auto* measurement = at<const gsp_measurement_f>(kBuffers + 0x2100);
  const auto* reference = at<const gsp_reference_f>(kBuffers + 0x2200);
  float* leg_forces = at<float>(kBuffers + 0x2300);
  gsp_status s = gsp_controller_init_f(config, measurement, state);
  s |= gsp_controller_step_f(config, state, measurement, reference, leg_forces);
  const auto* encoders = at<const gsp_encoder_config_f>(kBuffers + 0x2400);
  const auto* legs = at<const gsp_encoder_measurement_f>(kBuffers + 0x2500);
  auto* encoder_state = at<gsp_encoder_state_f>(kBuffers + 0x4000);
  s |= gsp_controller_init_legs_f(config, encoders, legs, measurement, encoder_state);
  s |= gsp_controller_step_legs_f(config, encoders, encoder_state, legs, reference, leg_forces);
#else
  const auto* config = at<const gsp_controller_config>(kBuffers);
  auto* state = at<gsp_controller_state>(kBuffers + 0x2000);
  const auto* measurement = at<const gsp_measurement>(kBuffers + 0x2100);
  const auto* reference = at<const gsp_reference>(kBuffers + 0x2200);
  double* leg_forces = at<double>(kBuffers + 0x2300);
  gsp_status s = gsp_controller_init(config, measurement, state);
  s |= gsp_controller_step(config, state, measurement, reference, leg_forces);
  const auto* encoders = at<const gsp_encoder_config>(kBuffers + 0x2400);
  const auto* legs = at<const gsp_encoder_measurement>(kBuffers + 0x2500);
  auto* encoder_state = at<gsp_encoder_state>(kBuffers + 0x4000);
  s |= gsp_controller_init_legs(config, encoders, legs, measurement, encoder_state);
  s |= gsp_controller_step_legs(config, encoders, encoder_state, legs, reference, leg_forces);
#endif
  return s;
}
