// The controller's cheap workspace checks (gsp/core/workspace_checks.h)
// against the runtime's exact ones: leg lengths against inverse kinematics,
// the condition-number decision against the SVD's condition number, in
// double and in float, and the float core refusing what the double one does.
#include "test_robots.h"

#include "gsp/core/control_laws.h"
#include "gsp/dual_stage.h"
#include "gsp/kinematics.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace gsp::test {
namespace {

TEST(WorkspaceChecks, LegLengthsAreInverseKinematicsLengths) {
  Rng rng(7);
  for (const NamedRobot& r : bothRobots())
    for (int n = 0; n < 50; ++n) {
      const Vector6d p = randomPose(*r.model, rng, 2.0);
      StageKinematics k;
      ASSERT_TRUE(inverseKinematics(*r.model, p, Vector6d::Zero(), k).ok());
      Vector6d d;
      core::legLengths(r.model->param.data(), p, d);
      EXPECT_TRUE(CompareMatrices(d, k.lengths, 1e-14, r.name));
    }
}

// A J with singular values from 1 down to 1/cond, in random directions.
RowMatrix6d withCondition(Rng& rng, double cond) {
  const Matrix6d U = Eigen::JacobiSVD<Matrix6d>(Matrix6d::NullaryExpr([&] { return uniform(rng, -1, 1); }),
                                                Eigen::ComputeFullU | Eigen::ComputeFullV)
                         .matrixU();
  const Matrix6d V = Eigen::JacobiSVD<Matrix6d>(Matrix6d::NullaryExpr([&] { return uniform(rng, -1, 1); }),
                                                Eigen::ComputeFullU | Eigen::ComputeFullV)
                         .matrixV();
  Vector6d s;
  for (int k = 0; k < 6; ++k)
    s[k] = std::pow(cond, -uniform(rng, 0, 1));
  s[0] = 1;
  s[5] = 1 / cond;
  return U * s.asDiagonal() * V.transpose();
}

// Decided right everywhere except within 0.7 % above the limit (refused,
// on the safe side); the bound given is on the right side of the truth.
template <typename real>
void expectDecisionsMatchTheSvd(double rel_tol) {
  Rng rng(11);
  const real limit = 1000;
  int cheap = 0, total = 0;
  for (double cond : {1.5, 3.6, 13.6, 100.0, 160.0, 400.0, 900.0, 990.0, 1010.0, 1100.0, 5e3, 1e5, 1e9})
    for (int n = 0; n < 40; ++n, ++total) {
      const RowMatrix6d J = withCondition(rng, cond);
      const double exact = conditionNumber(J);
      // A copy in float; in double the cast is J itself.
      const core::RowMat6<real> Jr = J.cast<real>();  // NOLINT(performance-unnecessary-copy-initialization)
      const core::Mat6<real> Jinv = Jr.inverse();
      real bound = 0;
      const bool within = core::conditionWithin<real>(Jr, Jinv, limit, bound);
      SCOPED_TRACE("cond " + std::to_string(exact) + ", bound " + std::to_string(bound));
      if (exact <= limit * (1 - rel_tol)) {
        EXPECT_TRUE(within);
        EXPECT_GE(bound, exact * (1 - rel_tol));
      }
      if (exact > limit * (1 + rel_tol)) {
        EXPECT_FALSE(within);
        // The value reported is only as good as J^-1 in `real`: beyond
        // cond ~ 0.1 / epsilon (1e9 in float) the inverse itself is noise,
        // and only the refusal is promised.
        if (exact * std::numeric_limits<real>::epsilon() < 0.1) {
          EXPECT_LE(bound, exact * (1 + rel_tol));
        }
      }
      if (within) {
        EXPECT_LE(bound, limit);
      }
      cheap += J.norm() * J.inverse().norm() <= limit;
    }
  // The Frobenius test alone decides the well-conditioned poses.
  EXPECT_GE(cheap, 3 * 40) << "of " << total;
}

TEST(WorkspaceChecks, ConditionDecisionMatchesTheSvdInDouble) { expectDecisionsMatchTheSvd<double>(0.0071); }

// In float, J^-1 itself is only good to about cond * 6e-8 relative.
TEST(WorkspaceChecks, ConditionDecisionMatchesTheSvdInFloat) { expectDecisionsMatchTheSvd<float>(0.01); }

TEST(WorkspaceChecks, NanOrSingularIsNeverWithin) {
  RowMatrix6d J = RowMatrix6d::Identity();
  Matrix6d Jinv = Matrix6d::Identity();
  Jinv(2, 2) = std::nan("");
  double bound;
  EXPECT_FALSE(core::conditionWithin<double>(J, Jinv, 1e3, bound));
  Jinv(2, 2) = INFINITY;
  EXPECT_FALSE(core::conditionWithin<double>(J, Jinv, 1e3, bound));
  EXPECT_TRUE(core::conditionWithin<double>(J, Matrix6d::Identity(), 1e3, bound));
  EXPECT_LE(bound, std::sqrt(6.0) * std::sqrt(6.0));
}

// ||J^-1||_F from the LU of J^T (all six columns at once in a pack on this
// build's target) against the explicit inverse's, from well conditioned to
// cond ~ 1e8; a factor that is not finite gives no finite norm.
TEST(WorkspaceChecks, InverseFrobeniusIsTheInversesNorm) {
  std::srand(17);
  for (double spread : {1.0, 1e2, 1e4, 1e8})
    for (int trial = 0; trial < 20; ++trial) {
      Matrix6d J = Matrix6d::Random();
      J.col(trial % 6) /= spread;  // one direction nearly lost
      const Eigen::PartialPivLU<Matrix6d> lu(J.transpose());
      const double want = J.inverse().norm();
      const Eigen::JacobiSVD<Matrix6d> svd(J);
      const double cond = svd.singularValues()(0) / svd.singularValues()(5);
      // Both are good to about cond * eps relative.
      EXPECT_NEAR(core::detail::inverseFrobenius<double>(lu), want, 1e-14 * cond * want) << spread;
    }
  Matrix6d J = Matrix6d::Identity();
  J(1, 4) = 1e300;  // J^-1 has a -1e300 entry: its square overflows
  EXPECT_FALSE(std::isfinite(core::detail::inverseFrobenius<double>(Eigen::PartialPivLU<Matrix6d>(J.transpose()))));
  J(1, 4) = std::nan("");
  EXPECT_FALSE(std::isfinite(core::detail::inverseFrobenius<double>(Eigen::PartialPivLU<Matrix6d>(J.transpose()))));
}

// The float core with limits: plate 1 raised past its strokes is refused with
// the held output and the fault named, as in double.
TEST(WorkspaceChecks, FloatCoreRefusesAPosePastAStroke) {
  const DualStageModel m = makeDualStageModel(e1500(), m600());
  std::array<float, layout::kParam> lower, upper;
  for (int k = 0; k < layout::kParam; ++k) {
    lower[k] = static_cast<float>(m.lower.param[k]);
    upper[k] = static_cast<float>(m.upper.param[k]);
  }
  core::DualStageParameters<float> view;
  view.lower_param = lower.data();
  view.upper_param = upper.data();
  view.mount = core::mountOf(upper.data());
  view.gravity = m.lower.robot.gravity.cast<float>();
  const auto f = [](double v) { return static_cast<float>(v); };
  const core::ControllerLimits<float> limits{{f(m.lower.leg_min), f(m.lower.leg_max), f(m.lower.max_condition)},
                                             {f(m.upper.leg_min), f(m.upper.leg_max), f(m.upper.max_condition)}};
  const Vector6d goal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();
  const Vector12d home = dualHome(m, goal);
  auto data = std::make_unique<core::ControllerData<float>>();
  ASSERT_TRUE(core::initController<float>(view, *data, home.cast<float>()).ok());
  core::PlateMeasurement<float> meas;
  meas.p1 = home.head<6>().cast<float>();
  meas.p2_world = goal.cast<float>();
  const core::PoseMotion<float> ref1 = core::stillPose<float>(meas.p1);
  const core::Vec6<float> goal_f = goal.cast<float>();
  core::Vec12<float> U;
  ASSERT_TRUE(core::controllerStep<float>(view, limits, core::ControlLaw::paper_pd, {1e4f, 1e3f, 1e4f, 1e3f}, *data,
                                          meas, ref1, goal_f, U)
                  .ok());
  const core::Vec12<float> good = U;
  meas.p1[2] += 0.6f;
  meas.p2_world[2] += 0.6f;
  const core::Status<float> s = core::controllerStep<float>(view, limits, core::ControlLaw::paper_pd,
                                                            {1e4f, 1e3f, 1e4f, 1e3f}, *data, meas, ref1, goal_f, U);
  EXPECT_TRUE(U == good);
  EXPECT_EQ(s.code, core::StatusCode::leg_too_long);
  EXPECT_EQ(s.stage, 1);
  EXPECT_GT(s.value, s.limit);
}

}  // namespace
}  // namespace gsp::test
