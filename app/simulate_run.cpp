#include "simulate_run.h"

#include "atomic_file.h"
#include "printable_text.h"
#include "progress_bar.h"
#include "provenance.h"
#include "run_files.h"
#include "scenario_writer.h"
#include "simulate_motion.h"
#include "simulate_report.h"

#include "gsp/robot_file.h"
#include "gsp/scenario.h"
#include "gsp/ship_motion.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace gsp::app {

namespace {

StageModel load_stage(const std::string& name) {
  const RobotDescription r = loadRobot(name);
  for (const std::string& w : r.warnings)
    std::cerr << "warning: " << w << "\n";
  return makeStageModel(r);
}

Vector6d goal_pose(const SimulateOptions& o) {
  Vector6d g;
  g << o.goal[0], o.goal[1], o.goal[2], o.goal[3] * kDegToRad, o.goal[4] * kDegToRad, o.goal[5] * kDegToRad;
  return g;
}

SimulateRun make_run(const std::string& key, const SimulateOptions& o) {
  SimulateRun r;
  r.key = key;
  SimulationOptions& s = r.options;
  s.duration = o.duration;
  s.dt = o.dt;
  s.control_period = 1.0 / o.control_rate;
  s.output_period = o.output_period;
  s.plate2_goal = goal_pose(o);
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
  const bool deck = o.mounting == "deck";
  if (key == "computed-torque") {
    r.label = deck ? "computed torque, on the deck" : "computed torque, coupled plant";
    s.law = ControlLaw::computed_torque;
    s.gains = {o.ct_kp, o.ct_kd, o.ct_kp, o.ct_kd};
  } else {
    r.label = deck             ? "paper's law, on the deck"
              : key == "paper" ? "paper's law, coupled plant"
                               : "paper's law, decoupled plant";
    s.law = ControlLaw::paper_pd;
    s.gains = {o.kp1, o.kd1, o.kp2, o.kd2};
    s.coupled_plant = key == "paper";
  }
  return r;
}

// One plan for every run: the motion and the robots alone set it.
ReferencePlan make_plan(const SimulateOptions& o, const MotionSource& motion) {
  ReferencePlan plan;
  plan.duration = o.duration;
  plan.period = 1.0 / o.control_rate;
  plan.start_time = std::isfinite(motion.startTime()) ? motion.startTime() : 0.0;
  plan.plate2_goal = goal_pose(o);
  if (!std::isnan(o.translation_scale)) plan.translation_scale = o.translation_scale;
  if (!std::isnan(o.rotation_scale)) plan.rotation_scale = o.rotation_scale;
  plan.stroke_margin = o.margin;
  return plan;
}

// A recorded motion must cover the whole run; the span check of
// fitPlateReference would otherwise stop it with a less helpful message.
void check_motion_span(const SimulateOptions& o, const MotionSource& motion, const ReferencePlan& plan) {
  if (o.motion_file.empty()) return;
  const double needed = std::lround(plan.duration / plan.period) * plan.period;
  const double end = plan.start_time + needed;
  if (motion.endTime() < end)
    throw RunInputError(fmt::format(
        "the recorded motion {} ends at t = {:.3f} s ({:.3f} s after its start at {:.3f} s); the run needs {:.3f} s, "
        "to t = {:.3f} s: shorten the run (--duration, time.duration) or record more",
        o.motion_file, motion.endTime(), motion.endTime() - plan.start_time, plan.start_time, needed, end));
}

// What a refused reference means, and which option changes it.
std::string workspace_hint(const SimulateOptions& o, const Status& s) {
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

// The sea (or the record), the heading and the scale, short enough for a title.
std::string setting(const SimulateOptions& o, const MotionSource& motion, const PlateReference& reference) {
  std::string sea = "recorded motion " + std::filesystem::path(o.motion_file).filename().string();
  if (const auto* ship = dynamic_cast<const ShipMotion*>(&motion))
    sea = fmt::format("sea state {}, Hs {:.2f} m, Tp {:.1f} s, heading {:g} deg", o.sea_state,
                      ship->significantHeight(), ship->peakPeriod(), o.heading_deg);
  if (o.mounting == "deck")
    return fmt::format("{}; on the deck at ({:g}, {:g}, {:g}) m", sea, o.lever_arm[0], o.lever_arm[1], o.lever_arm[2]);
  return fmt::format("{}; reference x {:.4g} / x {:.4g} (translations / rotations)", sea, reference.translation_scale,
                     reference.rotation_scale);
}

RunPlotContext plot_context(const SimulateRun& r, const DualStageModel& m, const ReferencePlan& plan,
                            const PlateReference& reference, const std::string& setting_text) {
  RunPlotContext c;
  c.title = r.label;
  c.setting = setting_text;
  c.lower_name = m.lower.robot.name;
  c.upper_name = m.upper.robot.name;
  c.on_deck = m.mounting == Mounting::deck;
  c.home1 = reference.home1;
  c.goal2 = plan.plate2_goal;
  c.translation_scale = reference.translation_scale;
  c.rotation_scale = reference.rotation_scale;
  const StageModel* stages[2] = {&m.lower, &m.upper};
  for (int k = 0; k < 2; ++k) {
    c.leg_min[k] = stages[k]->leg_min;
    c.leg_max[k] = stages[k]->leg_max;
    c.force_limit[k] = stages[k]->force_limit;
  }
  return c;
}

// The lab's two stages, or the upper one on the deck at the lever arm.
DualStageModel make_model(const SimulateOptions& o) {
  if (o.mounting != "deck") return makeDualStageModel(load_stage(o.lower), load_stage(o.upper));
  Transform lever;
  lever.t << o.lever_arm[0], o.lever_arm[1], o.lever_arm[2];
  return makeDeckModel(load_stage(o.upper), lever);
}

}  // namespace

int runSimulate(const SimulateOptions& asked) {
  const auto t0 = std::chrono::steady_clock::now();
  DualStageModel m = make_model(asked);
  m.lower.max_condition = m.upper.max_condition = asked.max_condition;
  // The options as run: on the deck a goal not given is over the mount.
  SimulateOptions o = asked;
  if (o.goal.empty()) {
    const Vector6d g = deckGoal(m);
    for (int k = 0; k < 6; ++k)
      o.goal.push_back(g[k] * (k < 3 ? 1 : kRadToDeg) + 0.0);  // + 0.0: no "-0" in the scenario written
  }
  warnMissingForceLimits(o, m);
  std::string description;
  const std::unique_ptr<MotionSource> motion = makeMotion(o, description);

  std::vector<SimulateRun> runs;
  for (const std::string& key : o.runs)
    runs.push_back(make_run(key, o));
  const ReferencePlan plan = make_plan(o, *motion);
  check_motion_span(o, *motion, plan);
  // A short run holds its reference, planned once for all runs; a longer
  // one (past kPlanSamplesHeld) samples it from the motion as each run goes.
  bool hold = std::lround(plan.duration / plan.period) + 1 <= static_cast<long>(kPlanSamplesHeld);
  PlateReference reference;
  double failure_time = 0;
  const auto plan_reference = hold ? planPlateReference : fitPlateReference;
  if (Status s = plan_reference(m, *motion, plan, reference, failure_time); !s.ok()) {
    const std::string motion_time =
        plan.start_time != 0 ? fmt::format(" (motion time {:.3f} s)", plan.start_time + failure_time) : "";
    // Both scales fitted fail only when plate 2's goal cannot be held over
    // plate 1's home: the goal (or the robots) is the bad input.
    if (!plan.translation_scale && !plan.rotation_scale && m.mounting == Mounting::lab)
      throw RunInputError(
          fmt::format("plate 2's goal cannot be held even with plate 1 at its home: {}{} (--goal, "
                      "goal.plate2)",
                      describe(s), workspace_hint(o, s)));
    if (m.mounting == Mounting::lab) {
      std::cerr << fmt::format("gsp simulate: the commanded motion leaves the workspace at t = {:.3f} s{}: {}{}\n",
                               failure_time, motion_time, describe(s), workspace_hint(o, s));
      return 3;
    }
    // On the deck nothing can scale the ship's motion down: the runs go to
    // the limit they reach, each its own result. The reference (the deck's
    // motion, home at the origin, full scale) is then sampled as they go.
    std::cerr << fmt::format(
        "warning: on the deck the ship's motion asks more than stage 2's strokes at t = {:.3f} s{}: {}{}; the runs "
        "go on to the limit they reach\n",
        failure_time, motion_time, describe(s), workspace_hint(o, s));
    hold = false;
  }
  printPlan(o, m, description, plan, reference);
  const std::string scenario_file = (std::filesystem::path(o.out) / "scenario.toml").string();

  // Each row streams to its CSV: nothing held grows with the duration. A
  // run that reaches a limit is a result (not workable), and the others go on.
  try {
    // The scenario as run, every key: `gsp simulate --scenario` repeats it.
    writeFileAtomically(scenario_file, scenarioText(o,
                                                    "The scenario of the runs in this folder, every key as run; "
                                                    "repeat them with\ngsp simulate --scenario " +
                                                        scenario_file));
    for (SimulateRun& r : runs) {
      PlateReferenceStream stream(*motion, plan, reference);
      const ReferenceAt reference_at = [&](long k, PoseMotion& p) {
        if (hold)
          p = reference.samples[static_cast<size_t>(k)];
        else
          stream.next(p);  // simulate() asks for k = 0, 1, ... in order
      };
      RunFiles files((std::filesystem::path(o.out) / r.key).string());
      simulate(
          m, reference_at, reference.home1, r.options, r.result, [&](const SimulationSample& row) { files.add(row); },
          progressBar(r.label));
      reportRunProblems(r);
      r.files =
          files.finish(r.result, plot_context(r, m, plan, reference, setting(o, *motion, reference)), !o.no_plots);
      const std::string provenance = (std::filesystem::path(o.out) / r.key / "provenance.json").string();
      writeFileAtomically(provenance, provenanceJson(o, m, *motion, reference, r));
      r.files.push_back(provenance);
    }
  } catch (const OutputFileError& e) {
    // A file that could not be written is never listed as written.
    std::cerr << "gsp simulate: " << printable(e.what()) << "\n";
    return 3;
  }
  printResults(runs, m, isPapersScenario(o));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printFiles(scenario_file, runs, o.duration, wall);
  return 0;
}

}  // namespace gsp::app
