// The SIMD-across-legs drivers <kernel>_packed give the scalar kernels'
// numbers, for the build's native pack and for two-lane packs (three passes
// over the six legs, with spare lanes).
#include "test_robots.h"

#include "gsp/core/simd_pack.h"

#include <gsp_kernels_packed.h>

namespace gsp::test {
namespace {

template <size_t... Sizes>
struct Outputs {
  std::array<std::vector<double>, sizeof...(Sizes)> v{std::vector<double>(Sizes)...};
  double* operator[](size_t i) { return v[i].data(); }
};

template <class A, class B>
void expect_same(const A& scalar, const B& packed, const std::string& what) {
  for (size_t o = 0; o < scalar.v.size(); ++o) {
    const Eigen::Map<const Eigen::VectorXd> s(scalar.v[o].data(), scalar.v[o].size()),
        p(packed.v[o].data(), packed.v[o].size());
    // The same operations lane by lane, summed over the legs in the same
    // order: bitwise equal without fused multiply-adds; with them (GSP_ARCH)
    // the compiler contracts the scalar and the vector code differently, so
    // the rounding of a few thousand operations on terms up to ~1e2 of the
    // result's scale: 1e-12.
    EXPECT_TRUE(CompareMatrices(p, s, 1e-12, what + " output " + std::to_string(o)));
  }
}

template <class Pack>
void check_all(const std::string& pack_name) {
  Rng rng(81);
  for (const NamedRobot& robot : bothRobots()) {
    const StageModel& m = *robot.model;
    const Vector6d p = randomPose(m, rng), pd = randomVector6(rng, 0.3), twist = randomVector6(rng, 0.3);
    const double* param = m.param.data();
    const std::string tag = robot.name + " " + pack_name;
    {
      Outputs<6, 24, 18, 108, 18> a, b;
      gen::task_kinematics<double>(p.data(), pd.data(), param, a[0], a[1], a[2], a[3], a[4]);
      gen::task_kinematics_packed<double, Pack>(p.data(), pd.data(), param, b[0], b[1], b[2], b[3], b[4]);
      expect_same(a, b, tag + " task_kinematics");
    }
    {
      Outputs<6, 36> a, b;
      gen::task_jacobian<double>(p.data(), param, a[0], a[1]);
      gen::task_jacobian_packed<double, Pack>(p.data(), param, b[0], b[1]);
      expect_same(a, b, tag + " task_jacobian");
    }
    {
      Outputs<36, 6> a, b;
      gen::task_gravity<double>(p.data(), param, a[0], a[1]);
      gen::task_gravity_packed<double, Pack>(p.data(), param, b[0], b[1]);
      expect_same(a, b, tag + " task_gravity");
    }
    {
      Outputs<36, 21, 6, 6, 6> a, b;
      gen::task_space<double>(p.data(), pd.data(), param, a[0], a[1], a[2], a[3], a[4]);
      gen::task_space_packed<double, Pack>(p.data(), pd.data(), param, b[0], b[1], b[2], b[3], b[4]);
      expect_same(a, b, tag + " task_space");
    }
    {
      Outputs<36, 78, 12, 12, 6> a, b;
      gen::moving_task_space<double>(p.data(), pd.data(), twist.data(), param, a[0], a[1], a[2], a[3], a[4]);
      gen::moving_task_space_packed<double, Pack>(p.data(), pd.data(), twist.data(), param, b[0], b[1], b[2], b[3],
                                                  b[4]);
      expect_same(a, b, tag + " moving_task_space");
    }
  }
}

TEST(PackedKernels, NativePackMatchesScalar) { check_all<simd::NativePack>("native pack"); }
TEST(PackedKernels, TwoLanePackMatchesScalar) { check_all<simd::Pack<double, 2>>("2-lane pack"); }
TEST(PackedKernels, FourLanePackMatchesScalar) { check_all<simd::Pack<double, 4>>("4-lane pack"); }

}  // namespace
}  // namespace gsp::test
