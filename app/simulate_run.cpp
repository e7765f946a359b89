#include "simulate_run.h"

#include "atomic_file.h"
#include "named_model.h"
#include "printable_text.h"
#include "progress_bar.h"
#include "provenance.h"
#include "run_files.h"
#include "scenario_writer.h"
#include "simulate_motion.h"
#include "simulate_report.h"
#include "simulate_setup.h"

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

SimulateRun make_run(const std::string& key, const SimulateOptions& o) {
  SimulateRun r;
  r.key = key;
  r.label = runLabel(key, o);
  r.options = simulationOptions(key, o);
  return r;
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

// The named robots, their files' warnings said first.
DualStageModel make_model(const SimulateOptions& o) {
  std::vector<std::string> warnings;
  DualStageModel m = namedModel(o.mounting, o.lower, o.upper, o.lever_arm, warnings);
  for (const std::string& w : warnings)
    std::cerr << "warning: " << w << "\n";
  return m;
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
  const ReferencePlan plan = referencePlan(o, *motion);
  checkMotionSpan(o, *motion, plan);
  // A short run holds its reference, planned once for all runs; a longer
  // one (past kPlanSamplesHeld) samples it from the motion as each run goes.
  bool hold = std::lround(plan.duration / plan.period) + 1 <= static_cast<long>(kPlanSamplesHeld);
  PlateReference reference;
  double failure_time = 0;
  const auto plan_reference = hold ? planPlateReference : fitPlateReference;
  if (Status s = plan_reference(m, *motion, plan, reference, failure_time, {}); !s.ok()) {
    const std::string motion_time =
        plan.start_time != 0 ? fmt::format(" (motion time {:.3f} s)", plan.start_time + failure_time) : "";
    // Both scales fitted fail only when plate 2's goal cannot be held over
    // plate 1's home: the goal (or the robots) is the bad input.
    if (!plan.translation_scale && !plan.rotation_scale && m.mounting == Mounting::lab)
      throw RunInputError(
          fmt::format("plate 2's goal cannot be held even with plate 1 at its home: {}{} (--goal, "
                      "goal.plate2)",
                      describe(s), workspaceHint(o, s)));
    if (m.mounting == Mounting::lab) {
      std::cerr << fmt::format("gsp simulate: the commanded motion leaves the workspace at t = {:.3f} s{}: {}{}\n",
                               failure_time, motion_time, describe(s), workspaceHint(o, s));
      return 3;
    }
    // On the deck nothing can scale the ship's motion down: the runs go to
    // the limit they reach, each its own result. The reference (the deck's
    // motion, home at the origin, full scale) is then sampled as they go.
    std::cerr << fmt::format(
        "warning: on the deck the ship's motion asks more than stage 2's strokes at t = {:.3f} s{}: {}{}; the runs "
        "go on to the limit they reach\n",
        failure_time, motion_time, describe(s), workspaceHint(o, s));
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
