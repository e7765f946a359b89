#include "gsp/printable_text.h"
#include "provenance.h"

#include "scenario_file.h"
#include "version.h"

#include "gsp/motion_csv.h"
#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace gsp::app {

using studies::gspVersion;
using studies::kernelsGeneratorVersion;
using studies::kernelsGinacVersion;
using studies::kernelsInputsHash;
using studies::referenceScaleText;
using studies::scenarioJson;

namespace {

using Json = nlohmann::ordered_json;

Json robot_json(const RobotDescription& r) {
  return {{"name", r.name}, {"source", r.source}, {"content", r.text_sha256}};
}

Json motion_json(const MotionSource& motion) {
  if (const auto* recorded = dynamic_cast<const RecordedMotion*>(&motion))
    return {{"kind", "recorded"},
            {"content", recorded->record().text_sha256},
            {"start_s", recorded->startTime()},
            {"end_s", recorded->endTime()}};
  if (const auto* sea = dynamic_cast<const ShipMotion*>(&motion)) {
    const ShipMotionOptions& s = sea->options();
    Json j = {{"kind", s.vessel ? "generated sea (Bretschneider spectrum, a vessel's RAO table)"
                                : "generated sea (Bretschneider spectrum, closed-form ship responses)"},
              {"sea_state", s.sea_state},
              {"significant_height_m", sea->significantHeight()},
              {"peak_period_s", sea->peakPeriod()},
              {"heading_deg", s.heading * kRadToDeg},
              {"crests", s.crests == Crests::short_crested ? "short" : "long"},
              {"spreading_exponent", s.spreading_exponent},
              {"components", s.components},
              {"seed", s.seed}};
    if (s.vessel)
      j["vessel"] = {{"name", s.vessel->name},
                     {"raos", s.vessel->source},
                     {"content", s.vessel->content_sha256},
                     {"energy_beyond_table", sea->energyBeyondRaos()}};
    else
      j["ship"] = {{"length_m", s.ship.length},
                   {"beam_m", s.ship.beam},
                   {"depth_m", s.ship.depth},
                   {"draft_m", s.ship.draft},
                   {"block_coefficient", s.ship.block_coefficient},
                   {"speed_m_s", s.ship.speed},
                   {"roll_period_s", s.ship.roll_period},
                   {"roll_damping_ratio", s.ship.roll_damping_ratio}};
    return j;
  }
  return {{"kind", "other"}};
}

Json peaks_json(const Vector6d& peak) {
  return {{"surge_m", peak[0]},
          {"sway_m", peak[1]},
          {"heave_m", peak[2]},
          {"roll_deg", peak[3] * kRadToDeg},
          {"pitch_deg", peak[4] * kRadToDeg},
          {"yaw_deg", peak[5] * kRadToDeg}};
}

Json reference_json(const SimulateOptions& o, const PlateReference& r) {
  Json j = {{"translation_scale", r.translation_scale},
            {"rotation_scale", r.rotation_scale},
            {"scale_asked", referenceScaleText(o.translation_scale, o.rotation_scale)},
            {"stroke_margin", o.margin},
            {"sea_duration_s", o.sea_duration}};
  if (!r.scale_limit.ok()) j["scale_limit"] = {{"time_s", r.scale_limit_time}, {"cause", describe(r.scale_limit)}};
  if (!r.full_scale_limit.ok())
    j["full_scale_limit"] = {{"time_s", r.full_scale_limit_time}, {"cause", describe(r.full_scale_limit)}};
  Vector6d scaled = r.motion_peak;
  scaled.head<3>() *= r.translation_scale;
  scaled.tail<3>() *= r.rotation_scale;
  j["motion_peak"] = peaks_json(r.motion_peak);
  j["reference_peak_about_home"] = peaks_json(scaled);
  return j;
}

}  // namespace

std::string provenanceJson(const SimulateOptions& o, const DualStageModel& m, const DualStageModel* plant,
                           const MotionSource& motion, const PlateReference& reference, const SimulateRun& run) {
  Json j;
  j["produced_by"] = {{"gsp", gspVersion()},
                      {"kernels", kernelsInputsHash()},
                      {"generator", kernelsGeneratorVersion()},
                      {"ginac", kernelsGinacVersion()}};
  j["run"] = {{"key", studies::runKey(run.run)}, {"label", run.label}};
  if (m.mounting == Mounting::deck)
    j["robots"] = {{"upper", robot_json(m.upper.robot)},
                   {"mounting", "deck"},
                   {"lever_arm_m", {m.mount.t[0], m.mount.t[1], m.mount.t[2]}}};
  else
    j["robots"] = {{"lower", robot_json(m.lower.robot)}, {"upper", robot_json(m.upper.robot)}, {"mounting", "lab"}};
  // The simulated plant where it is not the controllers' robots.
  if (plant && m.mounting == Mounting::deck) j["plant"] = {{"upper", robot_json(plant->upper.robot)}};
  if (plant && m.mounting != Mounting::deck)
    j["plant"] = {{"lower", robot_json(plant->lower.robot)}, {"upper", robot_json(plant->upper.robot)}};
  j["motion"] = motion_json(motion);
  j["reference"] = reference_json(o, reference);
  j["scenario"] = Json::parse(scenarioJson(o));
  return j.dump(2) + "\n";
}

}  // namespace gsp::app
