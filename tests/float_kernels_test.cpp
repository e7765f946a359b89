// Every kernel instantiated for float (the firmware's single precision) against
// the double instantiation on the same inputs.
#include "test_robots.h"

#include <gsp_kernels.h>

#include <cstring>

namespace gsp::test {
namespace {

std::vector<double> input_for(const char* name, int size, const StageModel& m, Rng& rng) {
  std::vector<double> v;
  if (!std::strcmp(name, "param")) return {m.param.begin(), m.param.end()};
  if (!std::strcmp(name, "x")) {
    if (size == 30) {
      const Vector6d b = randomPose(e1500(), rng);
      v.assign(b.data(), b.data() + 6);
    }
    const Vector24d X = randomCoordinates(m, rng);
    v.insert(v.end(), X.data(), X.data() + 24);
    return v;
  }
  if (!std::strcmp(name, "p") || !std::strcmp(name, "base")) {
    const Vector6d p = randomPose(!std::strcmp(name, "p") ? m : e1500(), rng);
    return {p.data(), p.data() + 6};
  }
  for (int k = 0; k < size; ++k)
    v.push_back(uniform(rng, -0.5, 0.5));
  return v;
}

class FloatKernel : public ::testing::TestWithParam<int> {};

TEST_P(FloatKernel, AgreesWithDouble) {
  const int idx = GetParam();
  const gen::KernelInfo& info = gen::kKernelInfo[idx];
  Rng rng(100 + idx);
  for (const NamedRobot& robot : bothRobots()) {
    std::vector<std::vector<double>> in_d;
    std::vector<std::vector<float>> in_f;
    std::vector<const double*> pd;
    std::vector<const float*> pf;
    for (int i = 0; i < info.inputs; ++i) {
      in_d.push_back(input_for(info.input_name[i], info.input_size[i], *robot.model, rng));
      in_f.emplace_back(in_d.back().begin(), in_d.back().end());
    }
    // Round the double inputs to float too, so both see the same numbers.
    for (int i = 0; i < info.inputs; ++i) {
      in_d[i].assign(in_f[i].begin(), in_f[i].end());
      pd.push_back(in_d[i].data());
      pf.push_back(in_f[i].data());
    }
    std::vector<std::vector<double>> out_d(info.outputs);
    std::vector<std::vector<float>> out_f(info.outputs);
    std::vector<double*> od;
    std::vector<float*> of;
    for (int o = 0; o < info.outputs; ++o) {
      out_d[o].assign(info.output_size[o], 0);
      out_f[o].assign(info.output_size[o], 0);
      od.push_back(out_d[o].data());
      of.push_back(out_f[o].data());
    }
    gen::kKernelCall<double>[idx](pd.data(), od.data());
    gen::kKernelCall<float>[idx](pf.data(), of.data());
    for (int o = 0; o < info.outputs; ++o) {
      const Eigen::Map<const Eigen::VectorXd> d(out_d[o].data(), out_d[o].size());
      const Eigen::VectorXd f = Eigen::Map<const Eigen::VectorXf>(out_f[o].data(), out_f[o].size()).cast<double>();
      // Single precision: eps = 6e-8; a few hundred operations with
      // cancellation between terms up to ~1e2 times the result's scale.
      EXPECT_TRUE(CompareToScale(f, d, 2e-5, robot.name + " " + info.name + "." + info.output_name[o]));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, FloatKernel, ::testing::Range(0, gen::kKernelCount),
                         [](const auto& info) { return std::string(gen::kKernelInfo[info.param].name); });

}  // namespace
}  // namespace gsp::test
