// A whole 60 s run of the main job's scenario (sea state 6, head seas, 1 kHz
// control, RK4 at 1 ms), per law, the reference planned once outside.
#include "bench_support.h"

#include "operability_case.h"
#include "operability_screening.h"
#include "simulate_description.h"
#include "simulate_study.h"

#include "gsp/excitation_design.h"
#include "gsp/identification.h"
#include "gsp/kinematics.h"
#include "gsp/operability.h"
#include "gsp/robot_file.h"
#include "gsp/scenario.h"
#include "gsp/ship_motion.h"
#include "gsp/simulation.h"

namespace {

using namespace gsp;

const PlateReference& reference() {
  static const PlateReference r = [] {
    ShipMotion ship;
    // A fixed scale at which the paper's law, sagging 12 cm on the coupled
    // plant, keeps the M600 inside its strokes for the whole minute.
    ReferencePlan plan;
    plan.translation_scale = 0.01;
    plan.rotation_scale = 1.0;
    PlateReference ref;
    double t = 0;
    planPlateReference(bench::dual(), ship, plan, ref, t);
    return ref;
  }();
  return r;
}

void BM_Run(benchmark::State& state, ControlLaw law, bool coupled, bool driven = false) {
  SimulationOptions o;
  o.law = law;
  o.gains = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  o.coupled_plant = coupled;
  SimulationResult r;
  const PlateReference& ref = reference();  // planned once, outside the timing
  for (auto _ : state)
    benchmark::DoNotOptimize(simulate(driven ? fixtures::drivenDual() : bench::dual(), ref.samples, ref.home1, o, r));
  if (!r.status.ok()) state.SkipWithError("the run did not reach its end: its time is not a 60 s run's");
  state.counters["simulated_s"] = o.duration;
}
// The same computed-torque run taking its reference from the motion as it
// goes (PlateReferenceStream): a single run's way in runScenario.
void BM_RunStreamed(benchmark::State& state) {
  SimulationOptions o;
  o.law = ControlLaw::computed_torque;
  o.gains = ControllerGains::computedTorque();
  SimulationResult r;
  const ShipMotion ship;
  ReferencePlan plan;
  plan.translation_scale = 0.01;
  plan.rotation_scale = 1.0;
  PlateReference ref;
  double t = 0;
  fitPlateReference(bench::dual(), ship, plan, ref, t);
  std::vector<SimulationSample> rows;  // as the stored run keeps them
  for (auto _ : state) {
    PlateReferenceStream stream(ship, plan, ref);
    rows.clear();
    benchmark::DoNotOptimize(simulate(
        bench::dual(), [&](long, PoseMotion& pose) { stream.next(pose); }, ref.home1, o, r,
        [&](const SimulationSample& row) { rows.push_back(row); }));
  }
  if (!r.status.ok()) state.SkipWithError("the run did not reach its end: its time is not a 60 s run's");
  state.counters["simulated_s"] = o.duration;
}
BENCHMARK(BM_RunStreamed)
    ->Name("main_job_60s/computed_torque_coupled_streamed")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_CAPTURE(BM_Run, paper_coupled, ControlLaw::paper_pd, true)
    ->Name("main_job_60s/paper_pd_coupled")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Run, computed_torque, ControlLaw::computed_torque, true)
    ->Name("main_job_60s/computed_torque_coupled")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// With the shipped robots' assumed drives (friction, force loop, reflected
// inertia in the plant and in computed torque's model).
BENCHMARK_CAPTURE(BM_Run, computed_torque_driven, ControlLaw::computed_torque, true, true)
    ->Name("main_job_60s/computed_torque_coupled_driven")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_PlanReference(benchmark::State& state) {
  ShipMotion ship;
  ReferencePlan plan;
  PlateReference ref;
  double t = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(planPlateReference(bench::dual(), ship, plan, ref, t));
}
BENCHMARK(BM_PlanReference)->Name("main_job_60s/plan_reference")->Unit(benchmark::kMillisecond)->Iterations(1);

// The main job's own plan: the scale capped by the sea state's 3-h most
// probable largest leg excursions (the screening's moments included), then
// one pass of checks; held for several runs (planPlateReference), or fitted
// for one run that streams it (fitPlateReference, as runScenario plans a
// single run: the streamed run below).
void BM_PlanReferenceOfTheSeaState(benchmark::State& state, bool held) {
  ShipMotion ship;
  ReferencePlan plan;
  PlateReference ref;
  double t = 0;
  for (auto _ : state) {
    ReferencePlan capped = plan;
    studies::capBySeaState(studies::SimulateOptions{}, bench::dual(), ship, capped);
    benchmark::DoNotOptimize(held ? planPlateReference(bench::dual(), ship, capped, ref, t)
                                  : fitPlateReference(bench::dual(), ship, capped, ref, t));
  }
  state.counters["scale"] = ref.translation_scale;
}
BENCHMARK_CAPTURE(BM_PlanReferenceOfTheSeaState, held, true)
    ->Name("main_job_60s/plan_reference_sea_state_held")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_PlanReferenceOfTheSeaState, fitted, false)
    ->Name("main_job_60s/plan_reference_sea_state")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// One operability case of the sweeps in the README (60 s of computed torque,
// every tick checked against the limits): its inverse is the sweep's rate
// in cases per core-second. A workable case (Hs 1 m, Tp 6 s, head seas)
// runs its whole minute; one that ends at a limit costs less. The dual
// stage in the lab on the sensors (the sweep's default), and the M600 alone
// on the deck (midships, 10.5 m up) on the exact state.
void BM_OperabilityCase(benchmark::State& state, bool on_deck) {
  studies::OperabilityOptions setup;  // the sweep's defaults: the shipped robots, computed torque, 60 s
  if (on_deck) {
    setup.mounting = Mounting::deck;
    setup.lever_arm = {0, 0, 10.5};
    // On the deck's motion reference unit no case holds plate 2 within 1 cm
    // for a minute (README, Operability): the workable case runs on the exact state.
    setup.state = StateSource::exact;
  }
  std::vector<std::string> warnings;
  studies::loadSweepInputs(setup, warnings);  // as the sweep does: once
  CaseOutcome outcome;
  for (auto _ : state) {
    outcome = studies::runOperabilityCase(setup, {1.0, 6.0, 180.0, 1});
    benchmark::DoNotOptimize(outcome);
  }
  if (!outcome.workable()) state.SkipWithError(("the case was to be workable: " + outcome.cause).c_str());
  state.counters["cases_per_core_second"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
// The same case as a plain run: its scenario through runScenario, rows at
// the default output period and no limits watched; a case's cost over it is
// the sweep's own (every tick's row built and checked).
void BM_OperabilityCaseAsARun(benchmark::State& state) {
  studies::OperabilityOptions setup;
  std::vector<std::string> warnings;
  studies::loadSweepInputs(setup, warnings);
  studies::SimulateOptions scenario = studies::operabilityScenario(setup, {1.0, 6.0, 180.0, 1});
  scenario.output_period = studies::SimulateOptions{}.output_period;
  studies::ScenarioObserver nobody;
  for (auto _ : state) {
    const studies::ScenarioOutcome run = studies::runScenario(scenario, nobody);
    if (!run.runs.front().result.status.ok()) state.SkipWithError("the case's run was to reach its end");
  }
}
BENCHMARK(BM_OperabilityCaseAsARun)
    ->Name("operability/case_60s_as_a_plain_run")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

BENCHMARK_CAPTURE(BM_OperabilityCase, lab, false)
    ->Name("operability/case_60s_workable")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_OperabilityCase, deck, true)
    ->Name("operability/deck_case_60s_workable")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// gsp identify's estimator on 60 s of one stage recorded at 1 kHz (issue
// 27: under 2 s on one core): the E1500 with its drives following a
// designed excitation (a short search), the design and the record made
// outside the timing; beside the 60 s runs above in the same binary.
// Screening every bin of the IACS North Atlantic diagram (17 Hs x 18 Tp) at
// 12 headings, the deck stack, as gsp operability --method screen --bins
// does (each period and heading's moments once, every height from them).
void BM_ScreenNorthAtlantic(benchmark::State& state, bool semisub, bool short_crested) {
  studies::OperabilityOptions o;
  o.mounting = Mounting::deck;
  o.lever_arm = {0, 0, 10.5};
  o.method = studies::SweepMethod::screen;
  o.scatter = std::string(GSP_SOURCE_DIR) + "/scatter/north_atlantic_iacs34.csv";
  o.bins = true;
  o.crests = short_crested ? Crests::short_crested : Crests::long_crested;
  if (semisub) o.vessel = std::string(GSP_SOURCE_DIR) + "/vessels/mss_semisub/semisub.toml";
  o.headings.clear();
  for (int h = 0; h < 12; ++h)
    o.headings.push_back(30.0 * h);
  std::vector<std::string> warnings;
  studies::loadSweepInputs(o, warnings);
  std::size_t cases = 0;
  for (auto _ : state) {
    o.screening_moments = std::make_shared<studies::ScreeningMoments>();  // nothing carried over
    const std::vector<studies::SweepCase> all = studies::sweepCases(o);
    for (const studies::SweepCase& c : all) {
      CaseOutcome out = studies::runOperabilityCase(o, c.sea);
      benchmark::DoNotOptimize(out);
    }
    cases = all.size();
  }
  state.counters["cases"] = static_cast<double>(cases);
}
BENCHMARK_CAPTURE(BM_ScreenNorthAtlantic, frigate_long, false, false)
    ->Name("screen/north_atlantic_12_headings/frigate_long_crested")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_ScreenNorthAtlantic, semisub_short, true, true)
    ->Name("screen/north_atlantic_12_headings/semisub_short_crested")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_IdentifyStage(benchmark::State& state) {
  const StageModel m = makeStageModel(loadRobot("E1500"));
  ExcitationDesignOptions design;
  design.evaluations = 400;
  const FourierExcitation x = designExcitation(m, design).excitation;
  StageRecord r;
  for (int n = 0; n <= 60000; ++n) {
    const double t = n * 1e-3;
    Vector6d p, pd, pdd, U;
    x.sample(t, p, pd, pdd);
    StageKinematics k;
    if (!inverseKinematics(m, p, pd, k).ok()) {
      state.SkipWithError("the excitation leaves the workspace");
      return;
    }
    predictedForces(m, p, pd, pdd, U);
    r.time.push_back(t);
    r.lengths.push_back(k.lengths);
    r.forces.push_back(U);
  }
  IdentifiedStage id;
  for (auto _ : state) {
    id = identifyStage(m, r);
    benchmark::DoNotOptimize(id.estimate.data());
  }
  state.counters["unknowns"] = static_cast<double>(id.estimate.size());
  state.counters["samples"] = static_cast<double>(r.time.size());
}
BENCHMARK(BM_IdentifyStage)->Name("identify/e1500_60s_1kHz")->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
