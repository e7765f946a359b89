// The runtime's hot paths against the baseline: one stage's task-space
// model, the coupled dual-stage forward dynamics (the plant's right-hand
// side), inverse dynamics, forward kinematics, and one controller step of
// each law for both stages. Each reports its heap allocations per call.
#include "baseline_model.h"
#include "bench_support.h"

#include "gsp/controller.h"
#include "gsp/kkt_check.h"
#include "gsp/leg_drives.h"
#include "gsp/simulation.h"
#include "gsp/stage_dynamics.h"

#include <memory>

namespace {

using namespace gsp;
using bench::Allocations;

// The call under test, out of the optimiser's reach.
template <class F>
__attribute__((noinline)) void call(F&& f) {
  f();
}

void BM_TaskSpaceModel_Generated(benchmark::State& state) {
  auto d = std::make_unique<StageData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const Vector6d p1 = p.head<6>(), p1d = pd.head<6>();
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(computeTaskSpaceModel(bench::e1500(), *d, p1, p1d)); });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_TaskSpaceModel_Generated)->Name("task_space_model/E1500/generated");

void BM_TaskSpaceModel_Baseline(benchmark::State& state) {
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const Eigen::VectorXd p1 = p.head<6>(), p1d = pd.head<6>();
  baseline::ReducedModel r;
  for (auto _ : state)
    call([&] { baseline::stageModel(bench::e1500(), p1, p1d, r); });
}
BENCHMARK(BM_TaskSpaceModel_Baseline)->Name("task_space_model/E1500/baseline");

void BM_CoupledForward_Generated(benchmark::State& state) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const Vector12d U = (Vector12d() << Vector6d::Constant(1000), Vector6d::Constant(110)).finished();
  Vector12d pdd;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(coupledForwardDynamics(bench::dual(), *d, p, pd, U, pdd)); });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_CoupledForward_Generated)->Name("coupled_forward_dynamics/generated");

// The plant with the shipped robots' assumed drives: the reflected inertia
// in the model, friction and the torque-speed curve on the legs' forces.
void BM_CoupledForward_Driven(benchmark::State& state) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const Vector12d U = (Vector12d() << Vector6d::Constant(1000), Vector6d::Constant(110)).finished();
  const LegDrives drives(fixtures::drivenDual());
  Vector12d pdd;
  Allocations a;
  for (auto _ : state)
    call([&] {
      benchmark::DoNotOptimize(drivenAccelerations(fixtures::drivenDual(), *d, PlantEquations::coupled, drives, p, pd,
                                                   Vector6d::Zero(), U, pdd));
    });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_CoupledForward_Driven)->Name("coupled_forward_dynamics/driven");

void BM_CoupledForward_Baseline(benchmark::State& state) {
  const Eigen::VectorXd p = bench::dualState(), pd = bench::dualRates();
  const Eigen::VectorXd U = (Vector12d() << Vector6d::Constant(1000), Vector6d::Constant(110)).finished();
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(baseline::coupledForwardDynamics(bench::dual(), p, pd, U)); });
}
BENCHMARK(BM_CoupledForward_Baseline)->Name("coupled_forward_dynamics/baseline");

void BM_CoupledForward_KKT(benchmark::State& state) {
  auto d = std::make_unique<DualStageKktData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const Vector12d U = (Vector12d() << Vector6d::Constant(1000), Vector6d::Constant(110)).finished();
  Vector12d pdd;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(coupledForwardDynamicsKKT(bench::dual(), *d, p, pd, U, pdd)); });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_CoupledForward_KKT)->Name("coupled_forward_dynamics/kkt_84x84");

void BM_CoupledInverse(benchmark::State& state) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates(), pdd = 0.5 * bench::dualRates();
  Vector12d U;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(coupledInverseDynamics(bench::dual(), *d, p, pd, pdd, U)); });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_CoupledInverse)->Name("coupled_inverse_dynamics/generated");

void BM_StageInverse(benchmark::State& state) {
  auto d = std::make_unique<StageData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const Vector6d p1 = p.head<6>(), p1d = pd.head<6>(), p1dd = 0.5 * p1d;
  Vector6d U;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(inverseDynamics(bench::e1500(), *d, p1, p1d, p1dd, U)); });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_StageInverse)->Name("stage_inverse_dynamics/E1500");

void BM_ForwardKinematics(benchmark::State& state) {
  const Vector6d target = bench::dualState().head<6>();
  StageKinematics k;
  inverseKinematics(bench::e1500(), target, Vector6d::Zero(), k);
  ForwardKinematicsResult r;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(forwardKinematics(bench::e1500(), k.lengths, bench::e1500().home, r)); });
  bench::reportAllocations(state, a);
  state.counters["newton_iterations"] = r.iterations;
}
BENCHMARK(BM_ForwardKinematics)->Name("forward_kinematics/E1500_from_home");

void controller_bench(benchmark::State& state, ControlLaw law) {
  auto c = std::make_unique<ControllerData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  initController(bench::dual(), *c, p);
  PlateMeasurement meas;
  meas.p1 = p.head<6>();
  meas.p1d = pd.head<6>();
  meas.p2_world = (Vector6d() << 0.001, -0.002, 2.4025, 0.001, -0.001, 0.0005).finished();
  meas.p2d_world = (Vector6d() << 0.01, 0.0, -0.01, 0.0, 0.01, 0.0).finished();
  const PoseMotion ref1 = poseWithRate(Vector6d(p.head<6>() + Vector6d::Constant(1e-3)), Vector6d(pd.head<6>()));
  const Vector6d goal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();
  const ControllerGains g = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  Vector12d U;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(controllerStep(bench::dual(), law, g, *c, meas, ref1, goal, U)); });
  bench::reportAllocations(state, a);
}
BENCHMARK_CAPTURE(controller_bench, paper, ControlLaw::paper_pd)->Name("controller_step/paper_pd/both_stages");
BENCHMARK_CAPTURE(controller_bench, ct, ControlLaw::computed_torque)
    ->Name("controller_step/computed_torque/both_stages");

// The measurement path of one tick on estimated state (gsp/sensing.h): the
// estimator's step and its prediction over the latency (12 coordinates),
// forward kinematics of both stages from the encoders warm-started a tick
// away, and the estimator with either law's step on the estimate in plate
// coordinates, as the simulation and the firmware's encoder step give it.
struct EstimatedTick {
  SensorModel sensors;
  core::EstimatorTuning<double> tuning;
  core::PlateEstimator<double> estimator;
  Vector12d z, legs;
  EstimatedTick() {
    const Vector12d p = bench::dualState();
    tuning = estimatorTuning(bench::dual(), sensors, 1e-3, p);
    core::startEstimator(tuning, estimator, p);
    z = p + Vector12d::Constant(1e-7);
    StageKinematics k;
    inverseKinematics(bench::e1500(), p.head<6>(), Vector6d::Zero(), k);
    legs.head<6>() = k.lengths;
    inverseKinematics(bench::dual().upper, p.tail<6>(), Vector6d::Zero(), k);
    legs.tail<6>() = k.lengths;
  }
  // The estimator's step and the state the controller is given.
  void estimate(PlateState& state) {
    core::estimatorStep(tuning, estimator, z);
    Vector12d pdd;
    core::estimateNow(tuning, estimator, state.p, state.pd, pdd);
    state.p1dd = pdd.head<6>();
  }
};

void BM_EstimatorStep(benchmark::State& state) {
  EstimatedTick tick;
  PlateState meas;
  Allocations a;
  for (auto _ : state)
    call([&] {
      tick.estimate(meas);
      benchmark::DoNotOptimize(meas);
    });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_EstimatorStep)->Name("estimator_step/12_coordinates_and_prediction");

void BM_PlatesFromEncoders(benchmark::State& state) {
  EstimatedTick tick;
  const Vector12d seed = bench::dualState() + Vector12d::Constant(5e-4);  // half a millimetre: a tick's travel
  Vector12d p;
  Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(platesFromLegs(bench::dual(), tick.legs, seed, 6, p)); });
  bench::reportAllocations(state, a);
}
BENCHMARK(BM_PlatesFromEncoders)->Name("forward_kinematics/both_stages_warm_started");

void estimated_controller_bench(benchmark::State& state, ControlLaw law) {
  EstimatedTick tick;
  auto c = std::make_unique<ControllerData>();
  initController(bench::dual(), *c, bench::dualState());
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  const PoseMotion ref1 = poseWithRate(Vector6d(p.head<6>() + Vector6d::Constant(1e-3)), Vector6d(pd.head<6>()));
  const Vector6d goal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();
  const ControllerGains g = law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  PlateState meas;
  Vector12d U;
  Allocations a;
  for (auto _ : state)
    call([&] {
      tick.estimate(meas);
      benchmark::DoNotOptimize(controllerStep(bench::dual(), law, g, *c, meas, ref1, goal, U));
    });
  bench::reportAllocations(state, a);
}
BENCHMARK_CAPTURE(estimated_controller_bench, paper, ControlLaw::paper_pd)
    ->Name("estimator_and_controller_step/paper_pd");
BENCHMARK_CAPTURE(estimated_controller_bench, ct, ControlLaw::computed_torque)
    ->Name("estimator_and_controller_step/computed_torque");

}  // namespace

BENCHMARK_MAIN();
