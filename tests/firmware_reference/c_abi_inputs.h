// The C ABI's plain structs (firmware/include/gsp_controller.h) filled from
// the runtime's types, in either precision, for the host tests.
#pragma once

#include "gsp/controller.h"
#include "gsp/gsp_controller.h"

#include <type_traits>

namespace gsp::test {

template <class real, int N, class Source>
void fill(real (&to)[N], const Source& from) {
  for (int k = 0; k < N; ++k)
    to[k] = static_cast<real>(from[k]);
}

// Config is gsp_controller_config or gsp_controller_config_f.
template <class Config>
Config cAbiConfig(const DualStageModel& m, ControlLaw law, const ControllerGains& g) {
  using real = std::remove_reference_t<decltype(Config{}.kp1)>;
  Config c{};
  fill(c.lower_param, m.lower.param);
  fill(c.upper_param, m.upper.param);
  fill(c.gravity, m.lower.robot.gravity);
  c.lower_leg_damping = static_cast<real>(m.lower.leg_damping);
  c.upper_leg_damping = static_cast<real>(m.upper.leg_damping);
  c.law = law == ControlLaw::paper_pd ? GSP_LAW_PAPER_PD : GSP_LAW_COMPUTED_TORQUE;
  c.kp1 = static_cast<real>(g.kp1);
  c.kd1 = static_cast<real>(g.kd1);
  c.kp2 = static_cast<real>(g.kp2);
  c.kd2 = static_cast<real>(g.kd2);
  c.mounting = m.mounting == Mounting::deck ? GSP_MOUNTING_DECK : GSP_MOUNTING_LAB;
  fill(c.lower_reflected_mass, m.lower.reflected_mass);
  fill(c.upper_reflected_mass, m.upper.reflected_mass);
  return c;
}

template <class Measurement>
Measurement cAbiMeasurement(const PlateMeasurement& from) {
  Measurement m;
  fill(m.p1, from.p1);
  fill(m.p1_rate, from.p1d);
  fill(m.p2, from.p2_world);
  fill(m.p2_rate, from.p2d_world);
  fill(m.p1_accel, from.p1dd);
  return m;
}

template <class Reference>
Reference cAbiReference(const PoseMotion& ref1, const Vector6d& goal2) {
  Reference r;
  fill(r.p1, ref1.p);
  fill(r.p1_rate, ref1.pd);
  fill(r.p1_accel, ref1.pdd);
  fill(r.p2_goal, goal2);
  return r;
}

// The runtime's statuses as the C ABI reports them (a refused measurement and
// a non-finite result are both StatusCode::not_finite there).
inline bool sameOutcome(gsp_status c, const Status& s) {
  switch (s.code) {
    case StatusCode::ok: return c == GSP_OK;
    case StatusCode::not_finite: return c == GSP_BAD_MEASUREMENT || c == GSP_BAD_REFERENCE || c == GSP_NOT_FINITE;
    case StatusCode::singular_matrix: return c == GSP_SINGULAR;
    case StatusCode::unreachable: return c == GSP_UNREACHABLE;
    default: return false;
  }
}

}  // namespace gsp::test
