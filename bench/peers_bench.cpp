// The peer: gsp's coupled dual-stage forward dynamics against MuJoCo's
// mj_forward on the same dual stage (the MJCF written from gsp's robots,
// bench/peer/), the same state and the same leg forces, in one process. It
// first checks that both give the same p'' and stops if they do not; then it
// times both and prints the ratio. Run it pinned: taskset -c 1 bench_peers.
//
// Both engines get the shipped robots with three inertia tensors balanced
// (MuJoCo refuses them as published; peer/balanced_inertia.h). MuJoCo is timed
// as its users get it: its default solver (Newton, tolerance 1e-8, 100
// iterations) and default soft closures, warm-started from the converged
// accelerations of the same state; and, beside it, the model the agreement is
// checked on (the stiffest closures MuJoCo has, tolerance 1e-12).
#include "agreement.h"
#include "mjcf_dual_stage.h"
#include "peer_robots.h"

#include "bench_support.h"

#include <cstdio>
#include <map>
#include <memory>
#include <string>

namespace {

using namespace gsp;
using peer::Closures;
using peer::MujocoDualStage;

const Vector12d kForces = (Vector12d() << Vector6d::Constant(1000), Vector6d::Constant(110)).finished();

template <class F>
__attribute__((noinline)) void call(F&& f) {
  f();
}

std::unique_ptr<MujocoDualStage> mujocoModel(Closures closures, bool tight) {
  const DualStageModel& m = peer::peerRobots().model;
  auto mj = std::make_unique<MujocoDualStage>(m, peer::mjcfDualStage(m, closures));
  if (tight) {
    mj->model()->opt.tolerance = 1e-12;
    mj->model()->opt.iterations = 1000;
  }
  return mj;
}

void BM_Gsp(benchmark::State& state) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d p = bench::dualState(), pd = bench::dualRates();
  Vector12d pdd;
  bench::Allocations a;
  for (auto _ : state)
    call([&] { benchmark::DoNotOptimize(coupledForwardDynamics(peer::peerRobots().model, *d, p, pd, kForces, pdd)); });
  bench::reportAllocations(state, a);
}

void BM_MuJoCo(benchmark::State& state, Closures closures, bool tight) {
  auto mj = mujocoModel(closures, tight);
  if (!mj->setState(bench::dualState(), bench::dualRates(), kForces).ok()) {
    state.SkipWithError("the state has no inverse kinematics");
    return;
  }
  mjModel* m = mj->model();
  mjData* d = mj->data();
  mj_forward(m, d);
  mju_copy(d->qacc_warmstart, d->qacc, m->nv);  // as mj_step leaves it for the next step
  long iterations = 0;
  for (auto _ : state) {
    call([&] { mj_forward(m, d); });
    iterations += d->solver_iter;
  }
  state.counters["solver_iter"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}

// Keeps each benchmark's real and CPU time per call (us): the median where repeated.
class Times : public benchmark::ConsoleReporter {
 public:
  struct Time {
    double real = 0, cpu = 0;
  };
  std::map<std::string, Time> us;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median")  // the median comes last
        us[r.run_name.str()] = {r.GetAdjustedRealTime(), r.GetAdjustedCPUTime()};
    ConsoleReporter::ReportRuns(runs);
  }
};

bool agreementHolds() {
  for (const std::string& line : peer::peerRobots().balanced)
    std::printf("balanced for both engines: %s\n", line.c_str());
  auto mj = mujocoModel(Closures::stiffest, true);
  const peer::Agreement a =
      peer::compareForwardDynamics(peer::peerRobots().model, *mj, bench::dualState(), bench::dualRates(), kForces);
  if (!a.status.ok()) {
    std::fprintf(stderr, "bench_peers: %s\n", describe(a.status).c_str());
    return false;
  }
  std::printf(
      "agreement (MuJoCo's stiffest closures, solver tolerance 1e-12, J' q' added): max |gsp p'' - MuJoCo p''| = %.3g "
      "(%.3g relative, %d solver iterations; closures %.2g m, %.2g m/s)\n",
      a.difference, a.relative, a.solver_iterations, a.closure, a.closure_rate);
  auto soft = mujocoModel(Closures::mujoco_default, false);
  const peer::Agreement s =
      peer::compareForwardDynamics(peer::peerRobots().model, *soft, bench::dualState(), bench::dualRates(), kForces);
  std::printf("plain mj_forward (no J' q'): %.3g relative; with MuJoCo's default soft closures: %.3g relative\n",
              a.plain_relative, s.relative);
  if (!a.agrees()) {
    std::fprintf(stderr,
                 "bench_peers: gsp and MuJoCo disagree on p'' (%.3g relative, tolerance %.0e): not timing them\n",
                 a.relative, peer::kAgreementTolerance);
    for (int i = 0; i < 12; ++i)
      std::fprintf(stderr, "  p''[%2d]  gsp %14.8g  MuJoCo %14.8g\n", i, a.gsp_pdd[i], a.mujoco_pdd[i]);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("MuJoCo %s\n", mj_versionString());
  if (!agreementHolds()) return 1;
  benchmark::RegisterBenchmark("peers/gsp_coupled_forward_dynamics", BM_Gsp)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("peers/mj_forward/defaults", BM_MuJoCo, Closures::mujoco_default, false)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("peers/mj_forward/stiffest_closures_tol_1e-12", BM_MuJoCo, Closures::stiffest, true)
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Times times;
  benchmark::RunSpecifiedBenchmarks(&times);
  benchmark::Shutdown();
  const auto gsp = times.us.find("peers/gsp_coupled_forward_dynamics");
  const auto mj = times.us.find("peers/mj_forward/defaults");
  const auto stiff = times.us.find("peers/mj_forward/stiffest_closures_tol_1e-12");
  if (gsp == times.us.end() || mj == times.us.end()) return 0;  // filtered out: no ratio
  // Real time is what the README's other tables report; CPU time beside it
  // shows how much a loaded machine took away.
  std::printf("gsp coupled forward dynamics: %.3f us; MuJoCo %s mj_forward: %.3f us (defaults)", gsp->second.real,
              mj_versionString(), mj->second.real);
  if (stiff != times.us.end()) std::printf(", %.3f us (stiffest closures, solver tolerance 1e-12)", stiff->second.real);
  std::printf("; ratio %.1f (CPU time: %.3f us vs %.3f us, ratio %.1f)\n", mj->second.real / gsp->second.real,
              gsp->second.cpu, mj->second.cpu, mj->second.cpu / gsp->second.cpu);
  return 0;
}
