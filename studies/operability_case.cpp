#include "operability_case.h"

#include "named_model.h"
#include "operability_screening.h"
#include "simulate_motion.h"
#include "simulate_study.h"

#include "gsp/robot_file.h"
#include "gsp/scatter_diagram.h"

#include <memory>
#include <optional>

namespace gsp::studies {

namespace {

// Checks each row of the case's one run; the monitor ends it at a limit.
class CaseWatch : public ScenarioObserver {
 public:
  CaseWatch(const OperabilityLimits& limits, CaseOutcome& out, std::optional<ExtremeEstimate> extremes)
      : limits_(limits), out_(out), extremes_(extremes) {}

  void referenceRefused(const ScenarioPlan&, const Status& s, double failure_time) override {
    takeCaseStatus(out_, OperabilityLimit::reference, s, failure_time);
    out_.cause = "the commanded motion: " + out_.cause;
    throw OperabilityLimitReached{};
  }
  void planned(const ScenarioPlan& plan) override { monitor_.emplace(plan.model, limits_, out_, extremes_); }
  void sample(const ScenarioRun&, const SimulationSample& row) override { monitor_->add(row); }
  void finish() {
    if (monitor_) monitor_->finish();
  }

 private:
  OperabilityLimits limits_;
  CaseOutcome& out_;
  std::optional<ExtremeEstimate> extremes_;
  std::optional<OperabilityMonitor> monitor_;
};

// The case by its time-domain run.
CaseOutcome simulate_case(const OperabilityOptions& o, const OperabilityCase& c) {
  CaseOutcome out;
  std::optional<ExtremeEstimate> extremes;
  if (o.windows >= 2) extremes = ExtremeEstimate{o.windows, o.duration, o.sea_duration};
  CaseWatch watch(operabilityLimits(o), out, extremes);
  ScenarioOutcome run;
  try {
    run = runScenario(operabilityScenario(o, c), watch);
  } catch (const OperabilityLimitReached&) {
    watch.finish();
    return out;
  }
  watch.finish();
  const SimulationResult& r = run.runs.front().result;
  if (!r.status.ok()) takeCaseStatus(out, limitOfRunFailure(r.status), r.status, r.failure_time);
  return out;
}

}  // namespace

SimulateOptions operabilityScenario(const OperabilityOptions& o, const OperabilityCase& c) {
  SimulateOptions s;
  s.lower = o.lower;
  s.upper = o.upper;
  s.robots = o.robots;
  s.strict_inertia = o.strict_inertia;
  s.actuators = o.actuators;
  s.mounting = o.mounting;
  s.lever_arm = o.lever_arm;
  if (o.mounting == Mounting::deck) s.goal.clear();  // over the mount
  s.duration = o.duration;
  s.output_period = 1 / s.control_rate;  // every tick is checked
  s.hs = c.hs;
  s.tp = c.tp;
  s.heading_deg = c.heading_deg;
  s.seed = c.seed;
  s.crests = o.crests;
  s.spreading = o.spreading;
  s.components = o.components;
  s.vessel = o.vessel;
  s.vessel_raos = o.vessel_raos;
  s.runs = {o.law};
  s.state = o.state;
  s.translation_scale = o.translation_scale;
  s.rotation_scale = o.rotation_scale;
  s.margin = o.stroke_margin;
  s.sea_duration = o.sea_duration;
  s.max_condition = o.max_condition;
  return s;
}

CaseOutcome runOperabilityCase(const OperabilityOptions& o, const OperabilityCase& c) {
  if (o.method == SweepMethod::time) return simulate_case(o, c);
  CaseOutcome screened = screenOperabilityCase(o, c);
  if (o.method == SweepMethod::screen || screened.screened_use > 1 + o.band) return screened;
  CaseOutcome simulated = simulate_case(o, c);
  simulated.screened_use = screened.screened_use;
  return simulated;
}

void loadSweepInputs(OperabilityOptions& o, std::vector<std::string>& warnings) {
  o.vessel_raos = vesselOf(o.vessel, o.vessel_raos);
  if (o.bins) {
    const ScatterDiagram d = readScatterDiagram(o.scatter);
    o.hs = d.hs;
    o.tp.clear();
    for (std::size_t t = 0; t < d.period.size(); ++t)
      o.tp.push_back(d.peakPeriod(t));
  }
  const auto load = [&](const std::string& name, std::shared_ptr<const RobotDescription>& robot) {
    if (robot) return;
    robot = std::make_shared<const RobotDescription>(loadNamedRobot(name, o.strict_inertia, warnings));
  };
  if (o.mounting == Mounting::lab) load(o.lower, o.robots.lower);
  load(o.upper, o.robots.upper);
  if (o.method != SweepMethod::time && !o.linear_legs) o.linear_legs = sweepLinearLegs(o);
  if (o.method != SweepMethod::time && !o.screening_moments) o.screening_moments = std::make_shared<ScreeningMoments>();
}

std::vector<SweepCase> sweepCases(const OperabilityOptions& o) {
  std::vector<SweepCase> cases;
  cases.reserve(o.hs.size() * o.tp.size() * o.headings.size() * static_cast<size_t>(o.seeds));
  for (double heading : o.headings)
    for (double tp : o.tp)
      for (double hs : o.hs)
        for (int seed = 1; seed <= o.seeds; ++seed) {
          SweepCase c;
          c.sea = {hs, tp, heading, static_cast<std::uint64_t>(seed)};
          cases.push_back(c);
        }
  return cases;
}

}  // namespace gsp::studies
