// Kinematics of one stage: the closed form against the loop equations and
// finite differences, forward against inverse kinematics over the workspace,
// the workspace checks, and docs/model.md's check values.
#include "test_robots.h"

#include "gsp/kinematics.h"

#include <Eigen/Geometry>

namespace gsp::test {
namespace {

struct Robot : ::testing::TestWithParam<NamedRobot> {
  const StageModel& m() const { return *GetParam().model; }
};

Eigen::Matrix3d rotation(const Vector6d& p) {
  return (Eigen::AngleAxisd(p[3], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(p[4], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(p[5], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

TEST_P(Robot, ClosedFormSatisfiesTheLoopEquations) {
  Rng rng(21);
  for (int n = 0; n < 20; ++n) {
    const Vector6d p = randomPose(m(), rng, 1.5), pd = randomVector6(rng, 0.3);
    StageKinematics k;
    ASSERT_TRUE(inverseKinematics(m(), p, pd, k).ok());
    Vector24d X, Xd;
    fullCoordinates(k, p, pd, X, Xd);
    Vector18d f;
    constraints(m().param, X, f);
    // Leg vectors of ~1 m: the loop closes to rounding.
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-14);
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d l = p.head<3>() + rotation(p) * m().robot.plate_joints[i] - m().robot.base_joints[i];
      EXPECT_NEAR(k.lengths[i], l.norm(), 1e-14);
    }
    // The rates satisfy the differentiated loop equations G X' = 0.
    Matrix18x24d G;
    constraintJacobian(m().param, X, G);
    EXPECT_LT((G * Xd).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST_P(Robot, RatesAndAccelerationsMatchDifferencesAlongAPath) {
  Rng rng(22);
  const Vector6d p0 = randomPose(m(), rng), v = randomVector6(rng, 0.3), a = randomVector6(rng, 0.3);
  // p(t) = p0 + v t + a t^2 / 2, so p'(0) = v and p''(0) = a.
  const auto q_at = [&](double t) {
    StageKinematics k;
    EXPECT_TRUE(inverseKinematics(m(), p0 + v * t + 0.5 * a * t * t, v + a * t, k).ok());
    return k;
  };
  const double h = 1e-4;
  const StageKinematics k0 = q_at(0), kp = q_at(h), km = q_at(-h);
  const Vector18d qd_fd = (kp.q - km.q) / (2 * h);
  const Vector18d qdd_fd = (kp.q - 2 * k0.q + km.q) / (h * h);
  Vector18d qdd;
  jointAccelerations(k0, a, qdd);
  // Central differences: h^2 |q'''| ~ 1e-9 for the rates; the second difference
  // carries rounding ~eps |q| / h^2 ~ 1e-8.
  EXPECT_TRUE(CompareToScale(k0.qd, qd_fd, 1e-8, "q'"));
  EXPECT_TRUE(CompareToScale(qdd, qdd_fd, 1e-6, "q''"));
}

TEST_P(Robot, ForwardKinematicsInvertsInverseKinematicsOverTheWorkspace) {
  Rng rng(23);
  int tried = 0;
  for (int n = 0; n < 200 && tried < 50; ++n) {
    const Vector6d p = randomPose(m(), rng, 2.0);
    if (!checkWorkspace(m(), p).ok()) continue;
    ++tried;
    StageKinematics k;
    ASSERT_TRUE(inverseKinematics(m(), p, Vector6d::Zero(), k).ok());
    ForwardKinematicsResult fk;
    const Status s = forwardKinematics(m(), k.lengths, m().home, fk);
    ASSERT_TRUE(s.ok()) << describe(s);
    // Newton converges quadratically: the pose is exact to rounding.
    EXPECT_LT((fk.p.head<3>() - p.head<3>()).cwiseAbs().maxCoeff(), 1e-12) << "position (m)";
    EXPECT_LT((fk.p.tail<3>() - p.tail<3>()).cwiseAbs().maxCoeff(), 1e-12) << "angles (rad)";
    EXPECT_LT(fk.iterations, 10);
  }
  EXPECT_GE(tried, 20);
}

TEST_P(Robot, ForwardKinematicsReportsItsResidualWhenItStopsEarly) {
  Vector6d p = m().home;
  p[0] += 0.05;
  p[4] += 0.1;
  StageKinematics k;
  ASSERT_TRUE(inverseKinematics(m(), p, Vector6d::Zero(), k).ok());
  ForwardKinematicsResult fk;
  ForwardKinematicsOptions once;
  once.max_iterations = 1;
  const Status s = forwardKinematics(m(), k.lengths, m().home, fk, once);
  EXPECT_EQ(s.code, StatusCode::no_convergence);
  EXPECT_GT(s.value, once.tolerance);
  EXPECT_EQ(s.value, fk.residual);
  EXPECT_NE(describe(s).find("residual"), std::string::npos);
}

TEST_P(Robot, StrokeAndSingularityChecksNameTheProblem) {
  Vector6d lengths = Vector6d::Constant(0.5 * (m().leg_min + m().leg_max));
  EXPECT_TRUE(checkLegStrokes(m(), lengths).ok());
  lengths[3] = m().leg_max + 0.01;
  Status s = checkLegStrokes(m(), lengths);
  EXPECT_EQ(s.code, StatusCode::leg_too_long);
  EXPECT_EQ(s.leg, 3);
  EXPECT_NE(describe(s).find("leg 4"), std::string::npos) << describe(s);
  lengths[3] = m().leg_min - 0.01;
  EXPECT_EQ(checkLegStrokes(m(), lengths).code, StatusCode::leg_too_short);
  ForwardKinematicsResult fk;
  EXPECT_EQ(forwardKinematics(m(), lengths, m().home, fk).code, StatusCode::leg_too_short);

  Vector6d high = m().home;
  high[2] += m().leg_max;  // every leg past its stroke
  EXPECT_EQ(checkWorkspace(m(), high).code, StatusCode::leg_too_long);
  StageModel strict = m();
  strict.max_condition = 1.0;  // nothing is that well conditioned
  s = checkWorkspace(strict, m().home);
  EXPECT_EQ(s.code, StatusCode::near_singularity);
  EXPECT_GT(s.value, 1.0);
  Vector6d nan_pose = m().home;
  nan_pose[1] = NAN;
  StageKinematics k;
  EXPECT_EQ(inverseKinematics(m(), nan_pose, Vector6d::Zero(), k).code, StatusCode::not_finite);
  EXPECT_EQ(checkWorkspace(m(), nan_pose).code, StatusCode::not_finite);
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Robot, ::testing::ValuesIn(bothRobots()),
                         [](const auto& info) { return info.param.name; });

// docs/model.md section 2 and 4 check values (given there to 6 and 4 digits).
TEST(CheckValues, HorizontalSpansMidStrokeHeightsAndConditionNumbers) {
  const struct {
    const StageModel* m;
    double span, height, condition, condition_digit;
  } cases[] = {{&e1500(), 0.650420, 1.658135, 3.605, 1e-3}, {&m600(), 0.143076, 0.622366, 13.60, 1e-2}};
  for (const auto& c : cases) {
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d l = c.m->robot.plate_joints[i] - c.m->robot.base_joints[i];
      EXPECT_NEAR(l.head<2>().norm(), c.span, 5e-7) << c.m->robot.name << " leg " << i + 1;
    }
    EXPECT_NEAR(c.m->home[2], c.height, 5e-7) << c.m->robot.name;
    StageKinematics k;
    ASSERT_TRUE(inverseKinematics(*c.m, c.m->home, Vector6d::Zero(), k).ok());
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(k.lengths[i], 0.5 * (c.m->leg_min + c.m->leg_max), 1e-12);
    EXPECT_NEAR(conditionNumber(k.Jd), c.condition, 0.5 * c.condition_digit) << c.m->robot.name;
  }
}

}  // namespace
}  // namespace gsp::test
