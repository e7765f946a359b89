#include "simulate_runs.h"

#include "errors.h"
#include "interrupts.h"

#include "named_model.h"
#include "simulate_motion.h"
#include "simulate_report.h"
#include "simulate_run.h"
#include "simulate_setup.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

namespace gsp::python {

namespace {

using app::SimulateOptions;

// One run: a law on a plant, its options as gsp simulate sets them.
KeptRun makeRun(const std::string& key, const SimulateOptions& o) {
  KeptRun r;
  r.key = key;
  r.label = app::runLabel(key, o);
  r.options = app::simulationOptions(key, o);
  return r;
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
                    describe(s), app::workspaceHint(o, s)));
  if (m.mounting == Mounting::lab)
    throw WorkspaceFailure(fmt::format("the commanded motion leaves the workspace at t = {:.3f} s{}: {}{}",
                                       failure_time, motion_time, describe(s), app::workspaceHint(o, s)),
                           s);
  warnings.push_back(fmt::format(
      "on the deck the ship's motion asks more than stage 2's strokes at t = {:.3f} s{}: {}{}; the runs go on to the "
      "limit they reach",
      failure_time, motion_time, describe(s), app::workspaceHint(o, s)));
  return false;
}

}  // namespace

KeptSimulation runSimulation(const SimulateOptions& asked) {
  KeptSimulation k;
  DualStageModel m = app::namedModel(asked.mounting, asked.lower, asked.upper, asked.lever_arm, k.robot_warnings);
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
  const ReferencePlan plan = app::referencePlan(o, *motion);
  app::checkMotionSpan(o, *motion, plan);
  bool hold = std::lround(plan.duration / plan.period) + 1 <= static_cast<long>(kPlanSamplesHeld);
  double failure_time = 0;
  const auto plan_reference = hold ? planPlateReference : fitPlateReference;
  // Planning a long run takes seconds: Ctrl-C stops it too.
  if (Status s = plan_reference(m, *motion, plan, k.reference, failure_time, stopOnInterrupt); !s.ok())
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
