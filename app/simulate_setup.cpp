#include "simulate_setup.h"

#include "simulate_motion.h"
#include "simulate_run.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::app {

Vector6d goalPose(const SimulateOptions& o) {
  Vector6d g;
  g << o.goal[0], o.goal[1], o.goal[2], o.goal[3] * kDegToRad, o.goal[4] * kDegToRad, o.goal[5] * kDegToRad;
  return g;
}

SimulationOptions simulationOptions(const std::string& key, const SimulateOptions& o) {
  SimulationOptions s;
  s.duration = o.duration;
  s.dt = o.dt;
  s.control_period = 1.0 / o.control_rate;
  s.output_period = o.output_period;
  s.plate2_goal = goalPose(o);
  s.noise = {o.noise_position, o.noise_angle_deg * kDegToRad, o.noise_velocity, o.noise_rate_deg * kDegToRad};
  s.delay = o.delay;
  s.state = o.state == "exact" ? StateSource::exact : StateSource::estimated;
  for (int k = 0; k < 2; ++k) {
    s.sensors.encoders[k].resolution = o.encoder_resolution[k];
    s.sensors.encoders[k].noise = o.encoder_noise[k];
  }
  s.sensors.latency = o.latency;
  s.sensors.estimator_corner_hz = o.estimator_corner;
  MruModel& mru = s.sensors.mru;
  mru.angle_noise = o.mru_angle_noise_deg * kDegToRad;
  mru.angle_noise_time = o.mru_angle_noise_time;
  mru.rate_noise = o.mru_rate_noise_deg * kDegToRad;
  mru.rate_bias = o.mru_rate_bias_deg * kDegToRad;
  mru.acceleration_noise = o.mru_acceleration_noise;
  mru.heave_period = o.mru_heave_period;
  mru.latency = o.mru_latency;
  s.sensors.deck_corner_hz = o.deck_estimator_corner;
  s.seed = o.seed;
  s.limit_forces = o.force_limits;
  if (key == "computed-torque") {
    s.law = ControlLaw::computed_torque;
    s.gains = {o.ct_kp, o.ct_kd, o.ct_kp, o.ct_kd};
  } else {
    s.law = ControlLaw::paper_pd;
    s.gains = {o.kp1, o.kd1, o.kp2, o.kd2};
    s.coupled_plant = key == "paper";
  }
  return s;
}

std::string runLabel(const std::string& key, const SimulateOptions& o) {
  const bool deck = o.mounting == "deck";
  if (key == "computed-torque") return deck ? "computed torque, on the deck" : "computed torque, coupled plant";
  return deck             ? "paper's law, on the deck"
         : key == "paper" ? "paper's law, coupled plant"
                          : "paper's law, decoupled plant";
}

ReferencePlan referencePlan(const SimulateOptions& o, const MotionSource& motion) {
  ReferencePlan plan;
  plan.duration = o.duration;
  plan.period = 1.0 / o.control_rate;
  plan.start_time = std::isfinite(motion.startTime()) ? motion.startTime() : 0.0;
  plan.plate2_goal = goalPose(o);
  if (!std::isnan(o.translation_scale)) plan.translation_scale = o.translation_scale;
  if (!std::isnan(o.rotation_scale)) plan.rotation_scale = o.rotation_scale;
  plan.stroke_margin = o.margin;
  return plan;
}

// A recorded motion must cover the whole run; the span check of
// fitPlateReference would otherwise stop it with a less helpful message.
void checkMotionSpan(const SimulateOptions& o, const MotionSource& motion, const ReferencePlan& plan) {
  if (o.motion_file.empty()) return;
  const double needed = std::lround(plan.duration / plan.period) * plan.period;
  const double end = plan.start_time + needed;
  if (motion.endTime() < end)
    throw RunInputError(fmt::format(
        "the recorded motion {} ends at t = {:.3f} s ({:.3f} s after its start at {:.3f} s); the run needs {:.3f} s, "
        "to t = {:.3f} s: shorten the run (--duration, time.duration) or record more",
        o.motion_file, motion.endTime(), motion.endTime() - plan.start_time, plan.start_time, needed, end));
}

std::string workspaceHint(const SimulateOptions& o, const Status& s) {
  if (s.code == StatusCode::near_singularity) return " (the limit is --max-condition, limits.max_condition)";
  if (s.code != StatusCode::leg_too_short && s.code != StatusCode::leg_too_long) return "";
  if (o.mounting == "deck")
    return fmt::format(
        " (each stroke kept {:.0f} % clear at both ends: --margin, motion.margin; the ship's motion at the mount: "
        "--lever-arm, a calmer sea)",
        100 * o.margin);
  return fmt::format(
      " (each stroke kept {:.0f} % clear at both ends: --margin, motion.margin; the scale {}: --scale, "
      "motion.scale)",
      100 * o.margin, referenceScaleText(o.translation_scale, o.rotation_scale));
}

}  // namespace gsp::app
