// Every compiled kernel against GiNaC's own evaluation of the expressions it
// was generated from, at random states of both robots. The reference is
// evaluated with 40 significant digits, so the comparison measures the
// compiled double code alone (CSE, printing, operation order).
#include "gsp_kernels.h"
#include "program.h"
#include "stage_kernels.h"
#include "test_robots.h"

#include <cstdio>
#include <cstring>
#include <map>

namespace gsp::test {
namespace {

namespace D = gsp::derive;

const D::StageDerivation& derivation() {
  static const auto d = D::derive_stage();
  return *d;
}

std::vector<double> random_input(const D::KernelInput& in, const StageModel& m, Rng& rng) {
  if (in.name == "param") return {m.param.begin(), m.param.end()};
  std::vector<double> v;
  if (in.name == "x") {
    if (in.symbols.size() == 30) {
      const Vector6d base = randomPose(e1500(), rng);
      v.assign(base.data(), base.data() + 6);
    }
    const Vector24d X = randomCoordinates(m, rng);
    v.insert(v.end(), X.data(), X.data() + 24);
  } else if (in.name == "p") {
    const Vector6d p = randomPose(m, rng);
    v.assign(p.data(), p.data() + 6);
  } else if (in.name == "base") {
    const Vector6d p = randomPose(e1500(), rng);
    v.assign(p.data(), p.data() + 6);
  } else {  // rates
    for (size_t k = 0; k < in.symbols.size(); ++k)
      v.push_back(uniform(rng, -0.5, 0.5));
  }
  return v;
}

GiNaC::ex precise(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return GiNaC::numeric(buf);
}

double to_double(const GiNaC::ex& e) {
  const GiNaC::ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("expression did not evaluate to a number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

int registry_index(const std::string& name) {
  for (int k = 0; k < gen::kKernelCount; ++k)
    if (name == gen::kKernelInfo[k].name) return k;
  return -1;
}

using Arrays = std::map<std::string, std::vector<double>>;

// Evaluates a kernel symbolically: named input arrays in, named output arrays
// (and locals) out, the leg helper applied once per leg as the emitted code does.
void evaluate(const D::Kernel& k, const Arrays& in, Arrays& out) {
  GiNaC::exmap values;
  for (const D::KernelInput& input : k.inputs) {
    const std::vector<double>& v = in.at(input.name);
    for (size_t j = 0; j < input.symbols.size(); ++j)
      values[input.symbols[j]] = precise(v[j]);
  }
  for (const D::Binding& b : k.bindings)
    values[b.sym] = b.value.subs(values).evalf();
  for (const D::KernelOutput& o : k.outputs) {
    if (o.filled_by_helper) {
      out[o.name].assign(D::stored_size(o), 0.0);
      continue;
    }
    std::vector<double>& dst = out[o.name];
    if (dst.empty()) dst.assign(D::stored_size(o), 0.0);
    for (size_t j = 0; j < o.values.size(); ++j) {
      const double v = to_double(o.values[j].subs(values));
      const size_t at = o.index.empty() ? j : o.index[j];
      dst[at] = o.accumulate ? dst[at] + v : v;
    }
  }
  if (!k.leg_helper) return;
  for (int i = 0; i < gen::layout::kLegs; ++i) {
    Arrays leg_in = in;
    for (const auto& [name, v] : out)
      leg_in[name] = v;  // locals such as the plate's sines and cosines
    const std::vector<double>& param = in.at("param");
    const auto first = param.begin() + gen::layout::param_leg + i * gen::layout::kLegStride;
    leg_in[D::kLegInput].assign(first, first + gen::layout::kLegStride);
    // A helper reads gravity from the stage's parameters, not the whole array.
    const auto gravity = param.begin() + gen::layout::param_gravity;
    leg_in["gravity"].assign(gravity, gravity + 3);
    // The helper writes through pointers advanced by leg_stride * i.
    Arrays leg_out;
    for (const D::KernelOutput& o : k.leg_helper->outputs) {
      const std::vector<double>& whole = out.at(o.name);
      leg_out[o.name].assign(whole.begin() + o.leg_stride * i, whole.end());
    }
    evaluate(*k.leg_helper, leg_in, leg_out);
    for (const D::KernelOutput& o : k.leg_helper->outputs)
      std::copy(leg_out[o.name].begin(), leg_out[o.name].end(), out[o.name].begin() + o.leg_stride * i);
  }
}

class KernelVsGinac : public ::testing::TestWithParam<std::string> {};

TEST_P(KernelVsGinac, MatchesSymbolicEvaluation) {
  GiNaC::Digits = 40;
  const std::string name = GetParam();
  const D::KernelRecipe* recipe = nullptr;
  for (const auto& r : D::kernel_recipes())
    if (r.name == name) recipe = &r;
  ASSERT_NE(recipe, nullptr);
  const D::Kernel kernel = recipe->build(derivation());
  const int idx = registry_index(name);
  ASSERT_GE(idx, 0) << "kernel " << name << " is not in the compiled registry";
  const gen::KernelInfo& info = gen::kKernelInfo[idx];
  ASSERT_EQ(info.inputs, static_cast<int>(kernel.inputs.size()));

  Rng rng(std::hash<std::string>{}(name));
  for (const NamedRobot& robot : bothRobots()) {
    Arrays in, reference;
    std::vector<const double*> in_ptr;
    for (const D::KernelInput& input : kernel.inputs)
      in[input.name] = random_input(input, *robot.model, rng);
    for (const D::KernelInput& input : kernel.inputs)
      in_ptr.push_back(in[input.name].data());
    evaluate(kernel, in, reference);

    std::vector<std::vector<double>> out(info.outputs);
    std::vector<double*> out_ptr;
    for (int o = 0; o < info.outputs; ++o) {
      out[o].assign(info.output_size[o], NAN);
      out_ptr.push_back(out[o].data());
    }
    gen::kKernelCall<double>[idx](in_ptr.data(), out_ptr.data());

    for (int o = 0; o < info.outputs; ++o) {
      const std::vector<double>& ref = reference.at(info.output_name[o]);
      ASSERT_EQ(ref.size(), out[o].size());
      const Eigen::Map<const Eigen::VectorXd> compiled(out[o].data(), out[o].size()), expected(ref.data(), ref.size());
      // Straight-line double code: rounding errors of a few hundred operations
      // on terms of size up to ~1e3 relative to the result's scale.
      EXPECT_TRUE(CompareMatrices(compiled, expected, 1e-11, robot.name + " " + name + "." + info.output_name[o]));
    }
  }
}

std::vector<std::string> kernel_names() {
  std::vector<std::string> n;
  for (const auto& r : D::kernel_recipes())
    n.push_back(r.name);
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelVsGinac, ::testing::ValuesIn(kernel_names()),
                         [](const auto& info) { return info.param; });

TEST(KernelRegistry, ListsEveryRecipe) {
  EXPECT_EQ(gen::kKernelCount, static_cast<int>(D::kernel_recipes().size()));
  for (const auto& r : D::kernel_recipes())
    EXPECT_GE(registry_index(r.name), 0) << r.name;
}

}  // namespace
}  // namespace gsp::test
