// Shared pieces of the benchmarks: the robots, inputs for every kernel, and
// a heap-allocation count per call.
#pragma once

#include "robot_fixtures.h"

#include "gsp/dual_stage.h"

#include <gsp_kernels.h>

#include <benchmark/benchmark.h>

#include <vector>

namespace gsp::bench {

using fixtures::dual;
using fixtures::e1500;
using fixtures::m600;
// Plate coordinates near the scenario's home, with rates: a typical state.
Vector12d dualState();
Vector12d dualRates();

struct Inputs {
  std::vector<std::vector<double>> values;
  std::vector<const double*> pointers;
};
Inputs kernelInputs(const gen::KernelInfo& info);

// Counts heap allocations (malloc interposed) while it lives.
class Allocations {
 public:
  Allocations();
  ~Allocations();
  long count() const;

 private:
  void* scope_;
};

// Sets the "allocs/call" counter from an Allocations scope around the loop.
void reportAllocations(benchmark::State& state, const Allocations& a);

}  // namespace gsp::bench
