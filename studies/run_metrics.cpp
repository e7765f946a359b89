#include "run_metrics.h"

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
  j["saturated_commands"] = r.saturated_commands;
  j["controller_faults"] = r.controller_faults;
  return j;
}

}  // namespace gsp::studies
