#include "replay_scene.h"

#include "simulate_options.h"
#include "simulate_study.h"

#include "gsp/ship_motion.h"

#include "gsp/dual_stage.h"
#include "gsp/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <cmath>

namespace gsp::replay {

ReplayStage replayStage(const RobotDescription& r) {
  ReplayStage s;
  s.name = r.name;
  s.base_joints = r.base_joints;
  s.plate_joints = r.plate_joints;
  s.leg_min = r.leg_min;
  s.leg_max = r.leg_max;
  s.force_limit = r.force_limit;
  return s;
}

int replayStride(double duration, double period) {
  if (!(period > 0) || !std::isfinite(duration)) return 1;
  const double display_period = std::max(1.0 / 50, duration / kMaxReplaySamples);
  // ceil, less a rounding's worth: 0.02 s over 0.01 s rows is 2, not 3.
  const double rows = std::ceil(display_period / period - 1e-9);
  return static_cast<int>(std::clamp(rows, 1.0, 1e9));
}

}  // namespace gsp::replay

namespace gsp::replay {

namespace {

double as_text(double x, const char* spec) {
  const std::string text = fmt::format(fmt::runtime(spec), x);
  double y = x;
  std::from_chars(text.data(), text.data() + text.size(), y);
  return y;
}

std::string setting_text(const studies::SimulateOptions& o, const ReplaySea& sea, double ts, double rs) {
  std::string text = sea.generated ? fmt::format("sea state {}, Hs {:.2f} m, Tp {:.1f} s, heading {:g} deg",
                                                 sea.sea_state, sea.hs, sea.tp, sea.heading_deg)
                                   : "recorded motion " + sea.record;
  if (o.mounting == Mounting::deck)
    return fmt::format("{}; on the deck at ({:g}, {:g}, {:g}) m", text, o.lever_arm[0], o.lever_arm[1], o.lever_arm[2]);
  return fmt::format("{}; plate 1's reference x {:.4g} / x {:.4g} of the ship's motion (translations / rotations)",
                     text, ts, rs);
}

}  // namespace

ReplayScene sceneOfRun(const studies::SimulateOptions& o, const DualStageModel& m, double translation_scale,
                       double rotation_scale, const ReplaySea& sea, const std::optional<ReplayShip>& ship,
                       const std::string& label, const std::string& outcome) {
  ReplayScene s;
  s.label = label;
  s.outcome = outcome;
  s.on_deck = m.mounting == Mounting::deck;
  s.setting = setting_text(o, sea, translation_scale, rotation_scale);
  if (!s.on_deck) s.lower = replayStage(m.lower.robot);
  s.upper = replayStage(m.upper.robot);
  s.mount = m.mount;
  if (o.goal.size() == 6)
    for (int i = 0; i < 6; ++i)
      s.goal2[i] = i < 3 ? o.goal[i] : o.goal[i] * kDegToRad;
  s.home1 = s.on_deck ? Vector6d::Zero() : Vector6d(dualHome(m, s.goal2).head<6>());
  s.translation_scale = translation_scale;
  s.rotation_scale = rotation_scale;
  if (s.on_deck) s.ship = ship;
  s.stride = replayStride(o.duration, o.output_period);
  return s;
}

ReplaySample asWritten(const ReplaySample& s) {
  ReplaySample r = s;
  r.t = as_text(s.t, "{:.6f}");
  for (Vector6d* p : {&r.p1, &r.p1_ref, &r.p2_world})
    for (int i = 0; i < 6; ++i)
      (*p)[i] = as_text((*p)[i], "{:.10g}");
  for (int i = 0; i < 12; ++i)
    r.U[i] = as_text(s.U[i], "{:.9g}");
  r.error2_position = as_text(s.error2_position, "{:.6g}");
  r.error2_angle = as_text(s.error2_angle, "{:.6g}");
  return r;
}

ReplayScene sceneOfPlan(const studies::ScenarioPlan& p, const std::string& label, const std::string& outcome) {
  // As provenance.json holds them (app/simulate/provenance.cpp).
  ReplaySea sea;
  std::optional<ReplayShip> ship;
  if (const auto* generated = dynamic_cast<const ShipMotion*>(p.motion.get())) {
    const ShipMotionOptions& s = generated->options();
    sea.sea_state = s.sea_state;
    sea.hs = generated->significantHeight();
    sea.tp = generated->peakPeriod();
    sea.heading_deg = s.heading * kRadToDeg;
    if (!s.vessel) ship = ReplayShip{s.ship.length, s.ship.beam, s.ship.depth, s.ship.draft};
  } else {
    sea.generated = false;
    sea.record = std::filesystem::path(p.options.motion_file).filename().string();
  }
  ReplayScene scene = sceneOfRun(p.options, p.model, p.reference.translation_scale, p.reference.rotation_scale, sea,
                                 ship, label, outcome);
  addSea(scene, *p.motion);
  return scene;
}

void addSea(ReplayScene& scene, const MotionSource& motion) {
  const auto* generated = dynamic_cast<const ShipMotion*>(&motion);
  if (!scene.on_deck || !generated) return;
  constexpr double g = 9.81;  // deep water's dispersion, as ship_motion.cpp's
  for (const WaveComponent& c : generated->components())
    scene.sea.push_back({c.amplitude, c.frequency * c.frequency / g, c.heading, c.phase, c.encounter_frequency});
}

}  // namespace gsp::replay
