#include "bench_support.h"

#include "allocation_counter.h"

#include <cstring>
#include <random>

namespace gsp::bench {

Vector12d dualState() {
  Vector12d p = dualHome(dual(), (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished());
  p.head<6>() += (Vector6d() << 0.03, -0.02, 0.05, 0.02, -0.03, 0.01).finished();
  p.tail<6>() += (Vector6d() << -0.01, 0.02, -0.03, -0.02, 0.03, 0.01).finished();
  return p;
}

Vector12d dualRates() {
  Vector12d v;
  v << 0.1, -0.05, 0.08, 0.04, -0.06, 0.02, -0.1, 0.05, -0.08, -0.04, 0.06, -0.02;
  return v;
}

Inputs kernelInputs(const gen::KernelInfo& info) {
  Inputs in;
  std::mt19937_64 rng(info.operations);
  std::uniform_real_distribution<double> small(-0.05, 0.05);
  const Vector12d p = dualState();
  for (int i = 0; i < info.inputs; ++i) {
    const char* name = info.input_name[i];
    std::vector<double> v(info.input_size[i]);
    if (!std::strcmp(name, "param")) {
      v.assign(m600().param.begin(), m600().param.end());
    } else if (!std::strcmp(name, "p")) {
      v.assign(p.data() + 6, p.data() + 12);
    } else if (!std::strcmp(name, "base")) {
      v.assign(p.data(), p.data() + 6);
    } else if (!std::strcmp(name, "x")) {
      // d at mid-stroke, small angles, then the plate pose (moving: the base first).
      size_t k = 0;
      if (v.size() == 30)
        for (; k < 6; ++k)
          v[k] = p[k];
      for (int j = 0; j < 6; ++j)
        v[k + j] = 0.6386 + small(rng);
      for (int j = 6; j < 18; ++j)
        v[k + j] = 0.2 + small(rng);
      for (int j = 0; j < 6; ++j)
        v[k + 18 + j] = p[6 + j];
    } else {
      for (double& x : v)
        x = small(rng) * 4;
    }
    in.values.push_back(v);
  }
  for (const auto& v : in.values)
    in.pointers.push_back(v.data());
  return in;
}

Allocations::Allocations() : scope_(new test::AllocationScope) {}
Allocations::~Allocations() { delete static_cast<test::AllocationScope*>(scope_); }
long Allocations::count() const { return static_cast<test::AllocationScope*>(scope_)->count(); }

void reportAllocations(benchmark::State& state, const Allocations& a) {
  state.counters["allocs/call"] =
      benchmark::Counter(static_cast<double>(a.count()) / static_cast<double>(state.iterations()));
}

}  // namespace gsp::bench
