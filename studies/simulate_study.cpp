#include "simulate_study.h"

#include "gsp/motion_csv.h"

#include "gsp/tolerances.h"

#include "named_model.h"
#include "simulate_motion.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::studies {

namespace {

// A reference the plan refuses: bad input (a goal that cannot be held), a
// WorkspaceError in the lab, a warning on the deck (the runs go on, the
// reference then sampled as they go).
void handle_plan_failure(const ScenarioPlan& p, const Status& s, double failure_time, ScenarioObserver& observer) {
  const SimulateOptions& o = p.options;
  const std::string motion_time =
      p.plan.start_time != 0 ? fmt::format(" (motion time {:.3f} s)", p.plan.start_time + failure_time) : "";
  // Both scales fitted fail only when plate 2's goal cannot be held over
  // plate 1's home: the goal (or the robots) is the bad input.
  if (!p.plan.translation_scale && !p.plan.rotation_scale && p.model.mounting == Mounting::lab)
    throw RunInputError(
        fmt::format("plate 2's goal cannot be held even with plate 1 at its home: {}{} (--goal, goal.plate2)",
                    describe(s), workspaceHint(o, s)));
  if (p.model.mounting == Mounting::lab)
    throw WorkspaceError(fmt::format("the commanded motion leaves the workspace at t = {:.3f} s{}: {}{}", failure_time,
                                     motion_time, describe(s), workspaceHint(o, s)),
                         s);
  // On the deck nothing can scale the ship's motion down: each run goes to
  // the limit it reaches, its own result.
  observer.warning(fmt::format("on the deck the ship's motion asks more than stage 2's strokes at t = {:.3f} s{}: "
                               "{}{}; the runs go on to the limit they reach",
                               failure_time, motion_time, describe(s), workspaceHint(o, s)),
                   false);
}

}  // namespace

ScenarioOutcome runScenario(const SimulateOptions& asked, ScenarioObserver& observer) {
  ScenarioOutcome out;
  ScenarioPlan& p = out.plan;
  std::vector<std::string> robot_warnings;
  p.model = namedModel(asked.mounting, asked.lower, asked.upper, asked.lever_arm, asked.strict_inertia, asked.robots,
                       robot_warnings, asked.actuators);
  for (const std::string& w : robot_warnings)
    observer.warning(w, true);
  const size_t warnings_said = robot_warnings.size();
  DualStageModel& m = p.model;
  m.lower.max_condition = m.upper.max_condition = asked.max_condition;
  Vector12d encoder_offset = Vector12d::Zero();
  if (!asked.plant_lower.empty() || !asked.plant_upper.empty() || asked.plant_robots.lower ||
      asked.plant_robots.upper || !asked.plant_tolerances.empty()) {
    // The plant's robots, each the controllers' where not given, drawn
    // from the tolerances when there are some.
    GivenRobots plant_given = asked.plant_robots;
    const auto pick = [](const std::string& plant, const std::string& nominal) {
      return plant.empty() ? nominal : plant;
    };
    if (!plant_given.lower && asked.plant_lower.empty()) plant_given.lower = asked.robots.lower;
    if (!plant_given.upper && asked.plant_upper.empty()) plant_given.upper = asked.robots.upper;
    const bool deck = asked.mounting == Mounting::deck;
    if (!asked.plant_tolerances.empty()) {
      const PlantTolerances tolerances = readToleranceFile(asked.plant_tolerances);
      if (deck && !tolerances.lower.empty())
        throw ToleranceFileError(tolerances.source + ": [lower.*]: on the deck there is no lower stage");
      ToleranceDraws draws(asked.plant_seed);
      const auto drawn = [&](std::shared_ptr<const RobotDescription>& given, const std::string& name,
                             const StageTolerances& t, const char* stage, int offset) {
        const RobotDescription r = given ? *given : loadNamedRobot(name, asked.strict_inertia, robot_warnings);
        Vector6d legs;
        given = std::make_shared<const RobotDescription>(drawRobot(r, t, draws, tolerances.source, stage, legs));
        encoder_offset.segment<6>(offset) = legs;
      };
      if (!deck) drawn(plant_given.lower, pick(asked.plant_lower, asked.lower), tolerances.lower, "lower", 0);
      drawn(plant_given.upper, pick(asked.plant_upper, asked.upper), tolerances.upper, "upper", 6);
    }
    DualStageModel plant =
        namedModel(asked.mounting, pick(asked.plant_lower, asked.lower), pick(asked.plant_upper, asked.upper),
                   asked.lever_arm, asked.strict_inertia, plant_given, robot_warnings, asked.actuators);
    plant.lower.max_condition = plant.upper.max_condition = asked.max_condition;
    p.plant = std::make_shared<const DualStageModel>(std::move(plant));
    for (size_t k = warnings_said; k < robot_warnings.size(); ++k)
      observer.warning(robot_warnings[k], true);
  }
  SimulateOptions& o = p.options = asked;
  if (o.goal.empty()) {  // on the deck a goal not given is over the mount
    const Vector6d g = deckGoal(m);
    for (int k = 0; k < 6; ++k)
      o.goal.push_back(g[k] * (k < 3 ? 1 : kRadToDeg) + 0.0);  // + 0.0: no "-0" in the scenario written
  }
  if (o.force_limits)
    for (const StageModel* s : {&m.lower, &m.upper})
      if (!std::isfinite(s->force_limit))
        observer.warning("--force-limits: " + s->robot.name +
                             "'s robot file sets no legs.force_limit, so its leg forces are not limited",
                         false);
  p.motion = makeMotion(o, p.motion_description);
  if (!o.upper_motion_file.empty()) {
    auto upper = std::make_unique<RecordedMotion>(readRecordedMotion(o.upper_motion_file));
    if (!(upper->startTime() <= 0 && upper->endTime() >= o.duration))
      throw MotionFileError(fmt::format("{}: plate 2's motion covers {:g} to {:g} s, the run 0 to {:g} s",
                                        o.upper_motion_file, upper->startTime(), upper->endTime(), o.duration));
    p.upper_motion = std::move(upper);
  }
  for (RunKind run : o.runs) {
    ScenarioRun r;
    r.run = run;
    r.label = runLabel(run, o);
    r.options = simulationOptions(run, o);
    r.options.encoder_offset = encoder_offset;
    out.runs.push_back(std::move(r));
  }
  p.plan = referencePlan(o, *p.motion);
  capBySeaState(o, m, *p.motion, p.plan);
  checkMotionSpan(o, *p.motion, p.plan);
  // Short runs hold their reference, planned once for all of them; a
  // single run, or a longer one (past kPlanSamplesHeld), samples it from the
  // motion as it goes (the same samples, without 144 B a millisecond held).
  bool hold =
      out.runs.size() > 1 && std::lround(p.plan.duration / p.plan.period) + 1 <= static_cast<long>(kPlanSamplesHeld);
  double failure_time = 0;
  const auto plan_reference = hold ? planPlateReference : fitPlateReference;
  if (Status s = plan_reference(m, *p.motion, p.plan, p.reference, failure_time, [&] { observer.planning(); });
      !s.ok()) {
    observer.referenceRefused(p, s, failure_time);
    handle_plan_failure(p, s, failure_time, observer);
    hold = false;
  }
  observer.planned(p);

  // Each row goes to the observer as it is made: nothing held grows with the duration.
  for (ScenarioRun& r : out.runs) {
    PlateReferenceStream stream(*p.motion, p.plan, p.reference);
    const ReferenceAt reference_at = [&](long k, PoseMotion& pose) {
      if (hold)
        pose = p.reference.samples[static_cast<size_t>(k)];
      else
        stream.next(pose);  // simulate() asks for k = 0, 1, ... in order
    };
    observer.runStarts(r);
    // The plant, and the controllers' model when it is not the plant.
    SimulationOptions run_options = r.options;
    if (p.plant) run_options.controller_model = &m;
    run_options.upper_motion = p.upper_motion.get();
    simulate(
        p.plant ? *p.plant : m, reference_at, p.reference.home1, run_options, r.result,
        [&](const SimulationSample& row) { observer.sample(r, row); },
        [&](double fraction) { observer.progress(r, fraction); });
    observer.runEnds(r);
  }
  p.reference.samples = {};
  return out;
}

}  // namespace gsp::studies
