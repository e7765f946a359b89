// Pose utilities: angles round trip, and the motion composition and relative
// motion against finite differences of the composed poses.
#include "test_robots.h"

#include "gsp/pose.h"

#include <Eigen/Geometry>

namespace gsp::test {
namespace {

PoseMotion random_motion(Rng& rng) {
  PoseMotion m;
  m.p = randomVector6(rng, 0.6);
  m.pd = randomVector6(rng, 0.5);
  m.pdd = randomVector6(rng, 0.5);
  return m;
}

// The pose at time t of p(t) = p + pd t + pdd t^2 / 2.
Vector6d pose_at(const PoseMotion& m, double t) { return m.p + m.pd * t + 0.5 * m.pdd * t * t; }

TEST(Pose, AnglesRoundTrip) {
  Rng rng(61);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d a = randomVector6(rng, 1.4).head<3>();
    EXPECT_LT((anglesXYZ(rotationXYZ(a)) - a).norm(), 1e-14);
  }
}

TEST(Pose, RotationIsTheProductOfTheThreeAxisRotations) {
  Rng rng(64);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d a = randomVector6(rng, 3.0).head<3>();
    const Eigen::Matrix3d expected =
        (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    // The same products in another order: a few roundings of unit-size terms.
    EXPECT_TRUE(CompareMatrices(rotationXYZ(a), expected, 1e-15, "R"));
  }
}

TEST(Pose, MotionRoundTrip) {
  Rng rng(62);
  const PoseMotion m = random_motion(rng);
  const PoseMotion back = poseMotion(frameMotion(m));
  EXPECT_TRUE(CompareMatrices(back.p, m.p, 1e-14, "p"));
  EXPECT_TRUE(CompareMatrices(back.pd, m.pd, 1e-14, "pd"));
  EXPECT_TRUE(CompareMatrices(back.pdd, m.pdd, 1e-13, "pdd"));
}

TEST(Pose, ComposedAndRelativeMotionsMatchDifferencesOfPoses) {
  Rng rng(63);
  const PoseMotion parent = random_motion(rng), local = random_motion(rng);
  const auto composed_pose = [&](double t) {
    return poseOf(compose(poseTransform(pose_at(parent, t)), poseTransform(pose_at(local, t))));
  };
  const PoseMotion c = poseMotion(composeMotion(frameMotion(parent), frameMotion(local)));
  const double h = 1e-4;
  const Vector6d p0 = composed_pose(0), pp = composed_pose(h), pm = composed_pose(-h);
  EXPECT_TRUE(CompareMatrices(c.p, p0, 1e-14, "p"));
  // Central differences: ~h^2 for the rate, rounding ~eps / h^2 for the second difference.
  EXPECT_TRUE(CompareToScale(c.pd, Vector6d((pp - pm) / (2 * h)), 1e-7, "pd"));
  EXPECT_TRUE(CompareToScale(c.pdd, Vector6d((pp - 2 * p0 + pm) / (h * h)), 1e-5, "pdd"));

  // relativeMotion undoes composeMotion.
  const PoseMotion r =
      poseMotion(relativeMotion(frameMotion(parent), composeMotion(frameMotion(parent), frameMotion(local))));
  EXPECT_TRUE(CompareMatrices(r.p, local.p, 1e-13, "relative p"));
  EXPECT_TRUE(CompareMatrices(r.pd, local.pd, 1e-12, "relative pd"));
  EXPECT_TRUE(CompareMatrices(r.pdd, local.pdd, 1e-12, "relative pdd"));
}

}  // namespace
}  // namespace gsp::test
