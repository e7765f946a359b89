// Every generated kernel (double), with its operation count from the
// generator and the measured operations per nanosecond; the task-space
// kernels also through their SIMD-across-legs drivers, as the runtime calls
// them (gsp/core/fast_kernels.h), named kernel/<name>/packed.
#include "bench_support.h"

#include "gsp/core/fast_kernels.h"

#include <gsp_kernels.h>

#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

namespace {

using Call = void (*)(const double* const* in, double* const* out);

template <class F>
void BM_Kernel(benchmark::State& state, int idx, F call) {
  const gsp::gen::KernelInfo& info = gsp::gen::kKernelInfo[idx];
  gsp::bench::Inputs in = gsp::bench::kernelInputs(info);
  std::vector<std::vector<double>> out(info.outputs);
  std::vector<double*> out_ptr;
  for (int o = 0; o < info.outputs; ++o) {
    out[o].assign(info.output_size[o], 0);
    out_ptr.push_back(out[o].data());
  }
  for (auto _ : state) {
    call(in.pointers.data(), out_ptr.data());
    benchmark::DoNotOptimize(out_ptr.data());
    benchmark::ClobberMemory();
  }
  state.counters["operations"] = static_cast<double>(info.operations);
  // Operations per nanosecond, shown as G/s by the rate counter.
  state.counters["Gop"] =
      benchmark::Counter(static_cast<double>(info.operations) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

namespace core = gsp::core;

// The packed drivers, with the scalar kernels' array arguments.
const std::pair<const char*, Call> kPackedCalls[] = {
    {"task_kinematics", [](const double* const* i,
                           double* const* o) { core::taskKinematics(i[0], i[1], i[2], o[0], o[1], o[2], o[3], o[4]); }},
    // Measured although the runtime calls the scalar one (fast_kernels.h).
    {"task_jacobian",
     [](const double* const* i, double* const* o) {
       gsp::gen::task_jacobian_packed<double, core::KernelPack>(i[0], i[1], o[0], o[1]);
     }},
    {"task_gravity", [](const double* const* i, double* const* o) { core::taskGravity(i[0], i[1], o[0], o[1]); }},
    {"task_space",
     [](const double* const* i, double* const* o) { core::taskSpace(i[0], i[1], i[2], o[0], o[1], o[2], o[3], o[4]); }},
    {"moving_task_space",
     [](const double* const* i, double* const* o) {
       core::movingTaskSpace(i[0], i[1], i[2], i[3], o[0], o[1], o[2], o[3], o[4]);
     }},
};

int register_all() {
  for (int k = 0; k < gsp::gen::kKernelCount; ++k) {
    const std::string name = gsp::gen::kKernelInfo[k].name;
    benchmark::RegisterBenchmark(("kernel/" + name).c_str(), BM_Kernel<Call>, k, gsp::gen::kKernelCall<double>[k]);
    for (const auto& [packed_name, call] : kPackedCalls)
      if (name == packed_name)
        benchmark::RegisterBenchmark(("kernel/" + name + "/packed").c_str(), BM_Kernel<Call>, k, call);
  }
  return 0;
}
const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
