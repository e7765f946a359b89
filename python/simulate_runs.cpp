#include "simulate_runs.h"

#include "errors.h"
#include "interrupts.h"

#include "simulate_motion.h"
#include "simulate_report.h"
#include "simulate_run.h"

#include "gsp/robot_file.h"
#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

namespace gsp::python {

namespace {

using app::SimulateOptions;

StageModel loadStage(const std::string& name, std::vector<std::string>& warnings) {
  const RobotDescription r = loadRobot(name);
  for (const std::string& w : r.warnings)
    warnings.push_back(w);
  return makeStageModel(r);
}

// The lab's two stages, or the upper one on the deck at the lever arm.
DualStageModel makeModel(const SimulateOptions& o, std::vector<std::string>& warnings) {
  if (o.mounting != "deck") return makeDualStageModel(loadStage(o.lower, warnings), loadStage(o.upper, warnings));
  Transform lever;
  lever.t << o.lever_arm[0], o.lever_arm[1], o.lever_arm[2];
  return makeDeckModel(loadStage(o.upper, warnings), lever);
}

Vector6d goalPose(const SimulateOptions& o) {
  Vector6d g;
  g << o.goal[0], o.goal[1], o.goal[2], o.goal[3] * kDegToRad, o.goal[4] * kDegToRad, o.goal[5] * kDegToRad;
  return g;
}

// One run: a law on a plant, its options as gsp simulate sets them.
KeptRun makeRun(const std::string& key, const SimulateOptions& o) {
  KeptRun r;
  r.key = key;
  SimulationOptions& s = r.options;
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

ReferencePlan makePlan(const SimulateOptions& o, const MotionSource& motion) {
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

void checkMotionSpan(const SimulateOptions& o, const MotionSource& motion, const ReferencePlan& plan) {
  if (o.motion_file.empty()) return;
  const double needed = std::lround(plan.duration / plan.period) * plan.period;
  const double end = plan.start_time + needed;
  if (motion.endTime() < end)
    throw app::RunInputError(fmt::format(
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
      100 * o.margin, app::referenceScaleText(o.translation_scale, o.rotation_scale));
}

// A reference the plan refuses: bad input (a goal that cannot be held), the
// CLI's exit 3 in the lab, a warning on the deck (the runs go on). Returns
// whether the runs may still hold the planned samples.
bool handlePlanFailure(const SimulateOptions& o, const DualStageModel& m, const ReferencePlan& plan, const Status& s,
                       double failure_time, std::vector<std::string>& warnings) {
  const std::string motion_time =
      plan.start_time != 0 ? fmt::format(" (motion time {:.3f} s)", plan.start_time + failure_time) : "";
  if (!plan.translation_scale && !plan.rotation_scale && m.mounting == Mounting::lab)
    throw app::RunInputError(
        fmt::format("plate 2's goal cannot be held even with plate 1 at its home: {}{} (--goal, goal.plate2)",
                    describe(s), workspaceHint(o, s)));
  if (m.mounting == Mounting::lab)
    throw WorkspaceFailure(fmt::format("the commanded motion leaves the workspace at t = {:.3f} s{}: {}{}",
                                       failure_time, motion_time, describe(s), workspaceHint(o, s)),
                           s);
  warnings.push_back(fmt::format(
      "on the deck the ship's motion asks more than stage 2's strokes at t = {:.3f} s{}: {}{}; the runs go on to the "
      "limit they reach",
      failure_time, motion_time, describe(s), workspaceHint(o, s)));
  return false;
}

}  // namespace

KeptSimulation runSimulation(const SimulateOptions& asked) {
  KeptSimulation k;
  DualStageModel m = makeModel(asked, k.robot_warnings);
  m.lower.max_condition = m.upper.max_condition = asked.max_condition;
  SimulateOptions& o = k.options = asked;
  k.on_deck = m.mounting == Mounting::deck;
  if (o.goal.empty()) {  // on the deck a goal not given is over the mount
    const Vector6d g = deckGoal(m);
    for (int i = 0; i < 6; ++i)
      o.goal.push_back(g[i] * (i < 3 ? 1 : kRadToDeg) + 0.0);
  }
  if (o.force_limits)
    for (const StageModel* s : {&m.lower, &m.upper})
      if (!std::isfinite(s->force_limit))
        k.warnings.push_back("--force-limits: " + s->robot.name +
                             "'s robot file sets no legs.force_limit, so its leg forces are not limited");
  const std::unique_ptr<MotionSource> motion = app::makeMotion(o, k.motion);
  for (const std::string& key : o.runs)
    k.runs.push_back(makeRun(key, o));
  const ReferencePlan plan = makePlan(o, *motion);
  checkMotionSpan(o, *motion, plan);
  bool hold = std::lround(plan.duration / plan.period) + 1 <= static_cast<long>(kPlanSamplesHeld);
  double failure_time = 0;
  const auto plan_reference = hold ? planPlateReference : fitPlateReference;
  if (Status s = plan_reference(m, *motion, plan, k.reference, failure_time); !s.ok())
    hold = handlePlanFailure(o, m, plan, s, failure_time, k.warnings);
  k.reference_description = app::describeReference(o, k.reference);

  for (KeptRun& r : k.runs) {
    PlateReferenceStream stream(*motion, plan, k.reference);
    const ReferenceAt reference_at = [&](long i, PoseMotion& p) {
      if (hold)
        p = k.reference.samples[static_cast<size_t>(i)];
      else
        stream.next(p);
    };
    r.rows.reserve(static_cast<size_t>(std::lround(o.duration / o.output_period)) + 1);
    simulate(
        m, reference_at, k.reference.home1, r.options, r.result,
        [&](const SimulationSample& row) { r.rows.push_back(row); }, [](double) { stopOnInterrupt(); });
  }
  k.reference.samples = {};
  return k;
}

}  // namespace gsp::python
