#include "simulate_report.h"

#include "printable_text.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

namespace gsp::app {

namespace {

// The paper's section 5 figures (docs/model.md section 8).
struct Published {
  double mean_p_cm, mean_a_deg, max_p_cm, max_a_deg, max_force;
};
constexpr Published kPaper[2] = {{0.2201, 0.0705, 0.2432, 0.0754, 881.1206},
                                 {0.0056, 0.0006, 0.0120, 0.0021, 103.2423}};

// Four decimals like the paper, or four significant digits below 1e-3.
std::string figure(double v) { return v >= 1e-3 || v == 0 ? fmt::format("{:.4f}", v) : fmt::format("{:.3e}", v); }

// Saturation is --force-limits' documented behaviour; it is never silent:
// the count, and the first recorded row where a leg sat at its limit.
void report_saturation(const SimulateRun& r) {
  const SimulationResult& res = r.result;
  if (res.saturated_commands == 0) return;
  std::string first = "between the recorded rows";
  if (const SaturatedRow& row = res.first_saturated_row; row.leg >= 0)
    first = fmt::format("first recorded at t = {:.3f} s, stage {} leg {} at {:.1f} N", row.t, row.leg / 6 + 1,
                        row.leg % 6 + 1, row.force);
  std::cerr << fmt::format("warning: {}: {} leg force commands saturated at the force limits (--force-limits; {})\n",
                           r.label, res.saturated_commands, first);
}

}  // namespace

void warnMissingForceLimits(const SimulateOptions& o, const DualStageModel& m) {
  if (!o.force_limits) return;
  for (const StageModel* s : {&m.lower, &m.upper})
    if (!std::isfinite(s->force_limit))
      std::cerr << fmt::format(
          "warning: --force-limits: {}'s robot file sets no legs.force_limit, so its leg forces "
          "are not limited\n",
          printable(s->robot.name));
}

void printPlan(const SimulateOptions& o, const DualStageModel& m, const std::string& motion_description,
               const ReferencePlan& plan, const PlateReference& reference) {
  fmt::print("gsp simulate: {:.0f} s of {}\n", o.duration, printable(motion_description));
  if (m.mounting == Mounting::deck) {
    fmt::print(
        "{} on the deck, its base at ({:g}, {:g}, {:g}) m in the ship frame; plate 2 held at ({:.3f}, {:.3f}, {:.3f}) "
        "m in the world; control {:.0f} Hz, RK4 {:.3g} ms\n",
        printable(m.upper.robot.name), o.lever_arm[0], o.lever_arm[1], o.lever_arm[2], plan.plate2_goal[0],
        plan.plate2_goal[1], plan.plate2_goal[2], o.control_rate, o.dt * 1e3);
  } else {
    fmt::print(
        "{} below, {} above; plate 2 held at ({:.3f}, {:.3f}, {:.3f}) m in the world; control {:.0f} Hz, "
        "RK4 {:.3g} ms\n",
        printable(m.lower.robot.name), printable(m.upper.robot.name), plan.plate2_goal[0], plan.plate2_goal[1],
        plan.plate2_goal[2], o.control_rate, o.dt * 1e3);
  }
  fmt::print("{}\n", describeReference(o, reference));
  fmt::print("{}\n", describeMeasurement(o));
}

std::string describeMeasurement(const SimulateOptions& o) {
  if (o.state == "exact") {
    const bool noisy = o.noise_position > 0 || o.noise_angle_deg > 0 || o.noise_velocity > 0 || o.noise_rate_deg > 0;
    return fmt::format("the controllers see the exact state{}{}", noisy ? ", with white noise" : "",
                       o.delay > 0 ? fmt::format(", {:g} ms late", o.delay * 1e3) : "");
  }
  const auto um = [](double m) { return fmt::format("{:g}", m * 1e6); };
  if (o.mounting == "deck")
    return fmt::format(
        "the controllers see stage 2's leg encoders (count {} um, noise {} um) through forward kinematics and the "
        "estimator ({:g} Hz corner), {:g} ms late and predicted;\nthe deck's motion from its motion reference unit "
        "(angles {:g} deg rms wandering over {:g} s, gyros {:g} deg/s noise and {:g} deg/s bias, heave from "
        "accelerometers of {:g} m/s^2 noise through a {:g} s high-pass), {:g} ms late, estimated at {:g} Hz",
        um(o.encoder_resolution[1]), um(o.encoder_noise[1]), o.estimator_corner, o.latency * 1e3, o.mru_angle_noise_deg,
        o.mru_angle_noise_time, o.mru_rate_noise_deg, o.mru_rate_bias_deg, o.mru_acceleration_noise, o.mru_heave_period,
        o.mru_latency * 1e3, o.deck_estimator_corner);
  return fmt::format(
      "the controllers see the leg encoders (count {} / {} um, noise {} / {} um) through forward kinematics and the "
      "estimator ({:g} Hz corner), {:g} ms late and predicted",
      um(o.encoder_resolution[0]), um(o.encoder_resolution[1]), um(o.encoder_noise[0]), um(o.encoder_noise[1]),
      o.estimator_corner, o.latency * 1e3);
}

std::string describeReference(const SimulateOptions& o, const PlateReference& reference) {
  const Vector6d& peak = reference.motion_peak;
  std::string text = fmt::format(
      "the motion's peaks: surge {:.3f} m, sway {:.3f} m, heave {:.3f} m, roll {:.2f} deg, pitch {:.2f} deg, yaw "
      "{:.2f} deg\n",
      peak[0], peak[1], peak[2], peak[3] * kRadToDeg, peak[4] * kRadToDeg, peak[5] * kRadToDeg);
  if (o.mounting == "deck")
    return text + fmt::format(
                      "the deck moves with the ship's motion at full scale; each stroke kept {:.0f} % clear "
                      "at both ends in the check of that motion",
                      100 * o.margin);
  const double ts = reference.translation_scale, rs = reference.rotation_scale;
  text += ts == 1 && rs == 1 ? std::string("plate 1's reference: the motion at full scale")
                             : fmt::format("plate 1's reference: translations x {:.4f}, rotations x {:.4f}", ts, rs);
  const bool fitted = std::isnan(o.translation_scale) || std::isnan(o.rotation_scale);
  if (fitted && !reference.full_scale_limit.ok())
    text += fmt::format(", the largest feasible (at full scale, at t = {:.3f} s: {})", reference.full_scale_limit_time,
                        describe(reference.full_scale_limit));
  else if (!fitted)
    text += " (--scale)";
  text += fmt::format("; each stroke kept {:.0f} % clear at both ends", 100 * o.margin);
  return text;
}

std::string runOutcome(const SimulationResult& r) {
  if (r.status.ok()) return "workable";
  return fmt::format("not workable: {} at t = {:.3f} s", describe(r.status), r.failure_time);
}

void reportRunProblems(const SimulateRun& r) {
  if (!r.result.status.ok()) std::cerr << fmt::format("gsp simulate: {}: {}\n", r.label, runOutcome(r.result));
  report_saturation(r);
  if (r.result.controller_faults)
    std::cerr << fmt::format("warning: {}: the controller refused {} measurements and held its last output\n", r.label,
                             r.result.controller_faults);
}

bool isPapersScenario(const SimulateOptions& o) {
  const SimulateOptions paper;
  return o.mounting == paper.mounting && o.lower == paper.lower && o.upper == paper.upper && o.motion_file.empty() &&
         o.sea_state == paper.sea_state && std::isnan(o.hs) && std::isnan(o.tp) && o.heading_deg == paper.heading_deg &&
         o.short_crested == paper.short_crested && o.components == paper.components && o.seed == paper.seed &&
         o.duration == paper.duration && o.goal == paper.goal;
}

void printResults(const std::vector<SimulateRun>& runs, const DualStageModel& m, bool paper_scenario) {
  fmt::print("\n{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9}\n", "stage", "", "mean |e_p|", "mean e_R",
             "max |e_p|", "max e_R", "max |U|", "U noise");
  fmt::print("{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9}\n", "", "", "(cm)", "(deg)", "(cm)", "(deg)", "(N)",
             "(N rms)");
  for (int s = m.mounting == Mounting::deck ? 1 : 0; s < 2; ++s) {
    const std::string name = printable(s == 0 ? m.lower.robot.name : m.upper.robot.name);
    const Published& p = kPaper[s];
    if (paper_scenario)
      fmt::print("{:<7} {:<34} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.4f} {:>11.4f}\n", name, "the paper (published)",
                 p.mean_p_cm, p.mean_a_deg, p.max_p_cm, p.max_a_deg, p.max_force);
    for (const SimulateRun& r : runs) {
      if (!r.result.status.ok()) {
        fmt::print("{:<7} {:<34} {}\n", name, r.label, runOutcome(r.result));
        continue;
      }
      const StageMetrics& sm = r.result.stage[s];
      fmt::print("{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11.4f} {:>9.3f}\n", name, r.label,
                 figure(sm.mean_position_error * 100), figure(sm.mean_angle_error / kDegToRad),
                 figure(sm.max_position_error * 100), figure(sm.max_angle_error / kDegToRad), sm.max_leg_force,
                 sm.leg_force_noise);
    }
  }
  fmt::print("\ncompensation rate (1 - rms of plate 2's world motion / rms of {}):\n",
             m.mounting == Mounting::deck ? "the deck's" : "plate 1's");
  for (const SimulateRun& r : runs)
    if (r.result.status.ok())
      fmt::print(
          "  {:<34} position {:8.4f} %   orientation {:8.4f} %{}\n", r.label, 100 * r.result.compensation_position,
          100 * r.result.compensation_angle,
          r.result.saturated_commands ? fmt::format("   ({} saturated commands)", r.result.saturated_commands) : "");
}

void printFiles(const std::string& scenario_file, const std::vector<SimulateRun>& runs, double duration,
                double wall_seconds) {
  fmt::print("\nfiles:\n  {}\n", printable(scenario_file));
  for (const SimulateRun& r : runs)
    for (const std::string& f : r.files)
      fmt::print("  {}\n", printable(f));
  fmt::print("wall time {:.2f} s for {} runs of {:.0f} s\n", wall_seconds, runs.size(), duration);
}

}  // namespace gsp::app
