#include "simulate_description.h"

#include "simulate_motion.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include "gsp/sea_screening.h"
#include "gsp/ship_motion.h"

#include <algorithm>

#include <cmath>

namespace gsp::studies {

std::string runLabel(RunKind run, const SimulateOptions& o) {
  const bool deck = o.mounting == Mounting::deck;
  if (run == RunKind::computed_torque) return deck ? "computed torque, on the deck" : "computed torque, coupled plant";
  return deck                    ? "paper's law, on the deck"
         : run == RunKind::paper ? "paper's law, coupled plant"
                                 : "paper's law, decoupled plant";
}

std::string describeIntegralAction(const SimulateOptions& o) {
  std::string w;
  const bool paper = std::any_of(o.runs.begin(), o.runs.end(), [](RunKind r) { return r != RunKind::computed_torque; });
  const bool ct = std::find(o.runs.begin(), o.runs.end(), RunKind::computed_torque) != o.runs.end();
  if (paper && (o.ki1 > 0 || o.ki2 > 0)) w += fmt::format("paper's law K_I {:g}, {:g} N/(m s)", o.ki1, o.ki2);
  if (ct && o.ct_ki > 0) w += fmt::format("{}computed torque K_I {:g} 1/s^3", w.empty() ? "" : "; ", o.ct_ki);
  return w.empty() ? w : "integral action: " + w;
}

std::string describeMeasurement(const SimulateOptions& o) {
  // As the runs are set up (their sensors are the same whatever the law).
  const SimulationOptions s = simulationOptions(RunKind::computed_torque, o);
  if (s.state == StateSource::exact) {
    const bool noisy = s.noise.position > 0 || s.noise.angle > 0 || s.noise.velocity > 0 || s.noise.rate > 0;
    return fmt::format("the controllers see the exact state{}{}", noisy ? ", with white noise" : "",
                       s.delay > 0 ? fmt::format(", {:g} ms late", s.delay * 1e3) : "");
  }
  const auto um = [](double m) { return fmt::format("{:g}", m * 1e6); };
  const SensorModel& m = s.sensors;
  if (o.mounting == Mounting::deck) {
    const MruModel& u = m.mru;
    return fmt::format(
        "the controllers see stage 2's leg encoders (count {} um, noise {} um) through forward kinematics and the "
        "estimator ({:g} Hz corner), {:g} ms late and predicted;\nthe deck's motion from its motion reference unit "
        "(angles {:g} deg rms wandering over {:g} s, gyros {:g} deg/s noise and {:g} deg/s bias, heave from "
        "accelerometers of {:g} m/s^2 noise through a {:g} s high-pass), {:g} ms late, estimated at {:g} Hz",
        um(m.encoders[1].resolution), um(m.encoders[1].noise), m.estimator_corner_hz, m.latency * 1e3,
        u.angle_noise * kRadToDeg, u.angle_noise_time, u.rate_noise * kRadToDeg, u.rate_bias * kRadToDeg,
        u.acceleration_noise, u.heave_period, u.latency * 1e3, m.deck_corner_hz);
  }
  return fmt::format(
      "the controllers see the leg encoders (count {} / {} um, noise {} / {} um) through forward kinematics and the "
      "estimator ({:g} Hz corner), {:g} ms late and predicted",
      um(m.encoders[0].resolution), um(m.encoders[1].resolution), um(m.encoders[0].noise), um(m.encoders[1].noise),
      m.estimator_corner_hz, m.latency * 1e3);
}

std::string describeReference(const SimulateOptions& o, const ReferencePlan& plan, const PlateReference& reference) {
  const Vector6d& peak = reference.motion_peak;
  std::string text = fmt::format(
      "the motion's peaks: surge {:.3f} m, sway {:.3f} m, heave {:.3f} m, roll {:.2f} deg, pitch {:.2f} deg, yaw "
      "{:.2f} deg\n",
      peak[0], peak[1], peak[2], peak[3] * kRadToDeg, peak[4] * kRadToDeg, peak[5] * kRadToDeg);
  if (o.mounting == Mounting::deck)
    return text + fmt::format(
                      "the deck moves with the ship's motion at full scale; each stroke kept {:.0f} % clear "
                      "at both ends in the check of that motion",
                      100 * o.margin);
  const double ts = reference.translation_scale, rs = reference.rotation_scale;
  text += ts == 1 && rs == 1 ? std::string("plate 1's reference: the motion at full scale")
                             : fmt::format("plate 1's reference: translations x {:.4f}, rotations x {:.4f}", ts, rs);
  const bool fitted = std::isnan(o.translation_scale) || std::isnan(o.rotation_scale);
  const bool capped = plan.scale_cap && plan.scale_cap_source && reference.scale_limit.ok() &&
                      std::abs(ts - *plan.scale_cap) <= 1e-12 * std::max(1.0, ts);
  if (fitted && capped) {
    const ReferencePlan::CapSource& c = *plan.scale_cap_source;
    text += fmt::format(
        ", the sea state's: stage {} leg {}'s most probable largest excursion over {:g} h fills its {:.4g} m of room "
        "at this scale ({:.4g} m at full scale, linearised; --sea-duration: the same for any run of this sea state)",
        c.stage, c.leg, c.duration / 3600, c.room, c.excursion);
  } else if (fitted && !reference.scale_limit.ok()) {
    text += fmt::format(", the largest this run's motion allows (just above it, at t = {:.3f} s: {})",
                        reference.scale_limit_time, describe(reference.scale_limit));
  } else if (fitted && !reference.full_scale_limit.ok()) {
    text += fmt::format(", the largest feasible (at full scale, at t = {:.3f} s: {})", reference.full_scale_limit_time,
                        describe(reference.full_scale_limit));
  } else if (!fitted) {
    text += " (--scale)";
  }
  text += fmt::format("; each stroke kept {:.0f} % clear at both ends", 100 * o.margin);
  return text;
}

std::string runOutcome(const SimulationResult& r) {
  if (r.status.ok()) return "workable";
  return fmt::format("not workable: {} at t = {:.3f} s", describe(r.status), r.failure_time);
}

bool isPapersScenario(const SimulateOptions& o) {
  const SimulateOptions paper;
  return o.mounting == paper.mounting && o.lower == paper.lower && o.upper == paper.upper && o.motion_file.empty() &&
         o.sea_state == paper.sea_state && std::isnan(o.hs) && std::isnan(o.tp) && o.heading_deg == paper.heading_deg &&
         o.crests == paper.crests && o.components == paper.components && o.seed == paper.seed &&
         o.duration == paper.duration && o.goal == paper.goal;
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

void capBySeaState(const SimulateOptions& o, const DualStageModel& m, const MotionSource& motion, ReferencePlan& plan) {
  const auto* sea = dynamic_cast<const ShipMotion*>(&motion);
  if (!sea || o.mounting == Mounting::deck || o.sea_duration <= 0 || plan.translation_scale || plan.rotation_scale)
    return;
  if (sea->significantHeight() == 0) return;
  LinearLegModel lin;
  try {
    lin = linearLegModel(m, plan.plate2_goal, plan.stroke_margin);
  } catch (const std::invalid_argument&) {
    return;  // home outside a stroke: the plan's own check says where
  }
  const ShipMotionOptions& s = sea->options();
  const LegScreening legs =
      legScreening(legMoments(lin, s, sea->peakPeriod(), s.heading, s.crests, s.spreading_exponent),
                   sea->significantHeight(), o.sea_duration);
  const StrokeUse u = largestStrokeUse(lin, legs);
  if (u.leg < 0) return;
  const int worst = u.leg;
  plan.scale_cap = std::min(1.0, 1 / u.use);
  plan.scale_cap_source = ReferencePlan::CapSource{worst / 6 + 1, worst % 6 + 1, legs.excursion_mpm[worst],
                                                   lin.room[worst], o.sea_duration};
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
  if (o.mounting == Mounting::deck)
    return fmt::format(
        " (each stroke kept {:.0f} % clear at both ends: --margin, motion.margin; the ship's motion at the mount: "
        "--lever-arm, a calmer sea)",
        100 * o.margin);
  return fmt::format(
      " (each stroke kept {:.0f} % clear at both ends: --margin, motion.margin; the scale {}: --scale, "
      "motion.scale)",
      100 * o.margin, referenceScaleText(o.translation_scale, o.rotation_scale));
}

}  // namespace gsp::studies
