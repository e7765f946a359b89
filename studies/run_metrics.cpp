#include "run_metrics.h"

#include "gsp/printable_text.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::studies {

nlohmann::ordered_json metricsJson(const SimulationResult& r, bool on_deck) {
  nlohmann::ordered_json j;
  // A run that reached a limit is a result: "not workable", with the first
  // limit it reached (the means and maxima cover the ticks before it).
  j["status"] = r.status.ok() ? "workable" : "not workable";
  if (!r.status.ok()) {
    const Status& s = r.status;
    nlohmann::ordered_json limit = {{"time_s", r.failure_time}, {"cause", describe(s)}, {"code", toString(s.code)}};
    if (s.stage > 0) limit["stage"] = s.stage;
    if (s.leg >= 0) limit["leg"] = s.leg + 1;
    if (s.value != 0 || s.limit != 0) {
      limit["value"] = s.value;
      limit["limit"] = s.limit;
    }
    j["limit"] = limit;
  }
  const char* const names[2] = {"stage1", "stage2"};
  for (int s = on_deck ? 1 : 0; s < 2; ++s) {
    const StageMetrics& m = r.stage[s];
    j[names[s]] = {{"mean_position_error_m", m.mean_position_error},
                   {"mean_orientation_error_rad", m.mean_angle_error},
                   {"max_position_error_m", m.max_position_error},
                   {"max_orientation_error_rad", m.max_angle_error},
                   {"max_leg_force_N", m.max_leg_force},
                   {"leg_force_noise_N", m.leg_force_noise}};
    if (m.rated_force_use > 0) j[names[s]]["rated_force_use"] = m.rated_force_use;
  }
  j["compensation_rate_position"] = r.compensation_position;
  j["compensation_rate_orientation"] = r.compensation_angle;
  // Per axis of plate 2's goal frame, against its motion uncompensated (stage 2 at its home on the moving base).
  nlohmann::ordered_json axes;
  for (int k = 0; k < 6; ++k) {
    const char* unit = k < 3 ? "m" : "rad";
    const double u = r.uncompensated_rms[k], a = r.plate2_rms[k];
    nlohmann::ordered_json e = {{fmt::format("rms_{}", unit), a}, {fmt::format("uncompensated_rms_{}", unit), u}};
    // A base that does not move along an axis leaves nothing to compensate there.
    e["motion_ratio"] = u > 0 ? nlohmann::ordered_json(a / u) : nlohmann::ordered_json(nullptr);
    axes[kGoalAxisNames[k]] = e;
  }
  j["compensation_per_axis"] = axes;
  j["saturated_commands"] = r.saturated_commands;
  j["controller_faults"] = r.controller_faults;
  return j;
}

std::string compensationWords(double rms, double uncompensated_rms, const char* unit) {
  if (!(uncompensated_rms > 0))
    return *unit == 0 ? std::string("no motion") : fmt::format("no motion to compensate ({:.2g} {} rms)", rms, unit);
  const double ratio = rms / uncompensated_rms;
  if (ratio <= 1) return fmt::format("{:.4f} %", 100 * (1 - ratio));
  if (*unit == 0) return fmt::format("amplified {:.3g} times", ratio);
  return fmt::format("amplified {:.3g} times ({:.2g} {} rms against {:.2g})", ratio, rms, unit, uncompensated_rms);
}

std::string describeDrive(const StageModel& s) {
  const LegActuator& a = s.robot.actuators[0];
  std::string w = ":";
  const auto add = [&](const std::string& part) { w += (w.back() == ':' ? " " : ", ") + part; };
  if (s.reflected_mass[0] > 0) add(fmt::format("{:.4g} kg reflected on each leg", s.reflected_mass[0]));
  if (a.hasFriction())
    add(fmt::format("friction {:g} N sliding, {:g} N at rest, {:g} N s/m (band {:g} mm/s)", a.coulomb, a.breakaway,
                    a.viscous, a.friction_band * 1e3));
  if (a.force_bandwidth > 0) add(fmt::format("force loop {:g} Hz", a.force_bandwidth));
  if (std::isfinite(a.peak_force)) add(fmt::format("{:g} N peak", a.peak_force));
  if (std::isfinite(a.no_load_speed))
    add(fmt::format("falling from {:g} m/s to none at {:g} m/s", a.knee_speed, a.no_load_speed));
  if (std::isfinite(a.rated_force)) add(fmt::format("{:g} N rated", a.rated_force));
  bool differ = false;
  for (const LegActuator& other : s.robot.actuators)
    differ = differ || other != a;
  if (differ) w += " (leg 1's; the legs differ)";
  if (w.back() == ':') w += " ideal";
  return w.substr(2);
}

std::string describeDrives(const DualStageModel& plant) {
  const bool deck = plant.mounting == Mounting::deck;
  if (!(plant.upper.robot.has_actuators || (!deck && plant.lower.robot.has_actuators)))
    return "legs: ideal force sources (--actuators none: the paper's legs)";
  std::string w = "legs: the robots' drives (--actuators robot): ";
  if (!deck) w += printable(plant.lower.robot.name) + ": " + describeDrive(plant.lower) + "; ";
  return w + printable(plant.upper.robot.name) + ": " + describeDrive(plant.upper);
}

}  // namespace gsp::studies
