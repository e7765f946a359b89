// The generator itself: the shared derivation and every kernel's emission.
#include "emit_files.h"
#include "stage_kernels.h"

#include <benchmark/benchmark.h>

namespace {

void BM_Derive(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(gsp::derive::derive_stage());
}
BENCHMARK(BM_Derive)->Name("generator/derive_stage")->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AllKernels(benchmark::State& state) {
  for (auto _ : state) {
    const auto d = gsp::derive::derive_stage();
    std::vector<gsp::derive::EmittedKernel> kernels;
    for (const auto& r : gsp::derive::kernel_recipes())
      kernels.push_back(gsp::derive::emit_kernel(r.build(*d)));
    benchmark::DoNotOptimize(gsp::derive::generated_files(kernels, "bench"));
  }
}
BENCHMARK(BM_AllKernels)->Name("generator/all_kernels")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
