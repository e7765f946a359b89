#include "run_metrics.h"

#include <fmt/format.h>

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

}  // namespace gsp::studies
