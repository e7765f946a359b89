// The moving-base kernels: their own physics (M from T, h from Lagrange, P
// from V in the 30 coordinates (base pose, X)), their reduction to the
// fixed-base kernels when the base is still, the base twist map, and the
// agreement of the two moving-base formulations (explicit base-pose
// coordinates versus base twist).
#include "test_robots.h"

#include <gsp_kernels.h>

#include <Eigen/Geometry>

namespace gsp::test {
namespace {

struct Robot : ::testing::TestWithParam<NamedRobot> {
  const StageModel& m() const { return *GetParam().model; }
  const StageParameters& param() const { return m().param; }
};

Vector30d unit30(int k) { return Vector30d::Unit(k); }

Vector30d randomMovingCoordinates(const StageModel& m, Rng& rng) {
  Vector30d x;
  x.head<6>() = randomPose(e1500(), rng);
  x.tail<24>() = randomCoordinates(m, rng);
  return x;
}

Vector30d randomMovingRates(Rng& rng) {
  Vector30d v;
  for (int k = 0; k < 30; ++k)
    v[k] = uniform(rng, -0.5, 0.5);
  return v;
}

double kinetic(const StageParameters& p, const Vector30d& x, const Vector30d& xd) {
  double T, V;
  movingEnergy(p, x, xd, T, V);
  return T;
}

Eigen::Matrix3d rotation(const Vector6d& pose) {
  return (Eigen::AngleAxisd(pose[3], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(pose[4], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(pose[5], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

TEST_P(Robot, MovingMassMatrixIsTheHessianOfKineticEnergy) {
  Rng rng(11);
  const Vector30d x = randomMovingCoordinates(m(), rng), xd = randomMovingRates(rng);
  Matrix30d M, M_fd;
  movingMassMatrix(param(), x, M);
  // Exactly quadratic in the rates: unit steps leave only rounding.
  for (int j = 0; j < 30; ++j)
    for (int k = 0; k < 30; ++k) {
      const Vector30d a = unit30(j), b = unit30(k);
      M_fd(j, k) = (kinetic(param(), x, xd + a + b) - kinetic(param(), x, xd + a - b) -
                    kinetic(param(), x, xd - a + b) + kinetic(param(), x, xd - a - b)) /
                   4;
    }
  EXPECT_TRUE(CompareMatrices(M, M_fd, 1e-9, "M"));
}

TEST_P(Robot, MovingVelocityTermsSatisfyLagrangesEquations) {
  Rng rng(12);
  const Vector30d x = randomMovingCoordinates(m(), rng), xd = randomMovingRates(rng);
  const auto dT_dxd = [&](const Vector30d& xs, int j) {
    return (kinetic(param(), xs, xd + unit30(j)) - kinetic(param(), xs, xd - unit30(j))) / 2;
  };
  const double h = 1e-5;
  Vector30d h_fd, hv;
  for (int j = 0; j < 30; ++j) {
    const double ddt = (dT_dxd(x + h * xd, j) - dT_dxd(x - h * xd, j)) / (2 * h);
    const double dx = (kinetic(param(), x + h * unit30(j), xd) - kinetic(param(), x - h * unit30(j), xd)) / (2 * h);
    h_fd[j] = ddt - dx;
  }
  movingCoriolisForce(param(), x, xd, hv);
  // Central differences of T: rounding ~eps |T| / h, truncation ~h^2 |T'''|.
  EXPECT_TRUE(CompareToScale(hv, h_fd, 1e-7, "h"));
}

TEST_P(Robot, MovingGravityIsTheGradientOfPotentialEnergy) {
  Rng rng(13);
  const Vector30d x = randomMovingCoordinates(m(), rng);
  Vector30d P, P_fd;
  movingGravityForce(param(), x, P);
  const double h = 1e-5;
  for (int j = 0; j < 30; ++j) {
    double T, Vp, Vm;
    movingEnergy(param(), x + h * unit30(j), Vector30d::Zero(), T, Vp);
    movingEnergy(param(), x - h * unit30(j), Vector30d::Zero(), T, Vm);
    P_fd[j] = (Vp - Vm) / (2 * h);
  }
  EXPECT_TRUE(CompareToScale(P, P_fd, 1e-8, "P"));
}

// A still base: the moving kernels give the fixed-base ones, with gravity
// expressed in the base frame.
TEST_P(Robot, MovingKernelsReduceToFixedBaseOnesWhenTheBaseIsStill) {
  Rng rng(14);
  const Vector30d x = randomMovingCoordinates(m(), rng);
  Vector30d xd = randomMovingRates(rng);
  xd.head<6>().setZero();
  const Vector24d X = x.tail<24>(), Xd = xd.tail<24>();
  StageParameters p = param();
  setBaseGravity(p, rotation(x.head<6>()).transpose() * Eigen::Vector3d(0, 0, -9.81));

  Matrix30d Mm;
  Matrix24d M;
  movingMassMatrix(p, x, Mm);
  massMatrix(p, X, M);
  EXPECT_TRUE(CompareMatrices(Mm.bottomRightCorner<24, 24>(), M, 1e-12, "M"));
  Vector30d hm, Pm;
  Vector24d h, P;
  movingCoriolisForce(p, x, xd, hm);
  coriolisForce(p, X, Xd, h);
  EXPECT_TRUE(CompareMatrices(hm.tail<24>(), h, 1e-12, "h"));
  movingGravityForce(p, x, Pm);
  gravityForce(p, X, P);
  EXPECT_TRUE(CompareMatrices(Pm.tail<24>(), P, 1e-11, "P"));
  double Tm, Vm, T, V;
  movingEnergy(p, x, xd, Tm, Vm);
  energy(p, X, Xd, T, V);
  EXPECT_NEAR(Tm, T, 1e-11 * T);
}

TEST_P(Robot, MovingTaskSpaceReducesToFixedTaskSpaceWhenTheTwistIsZero) {
  Rng rng(15);
  const Vector6d p = randomPose(m(), rng), pd = randomVector6(rng, 0.3);
  const Vector6d twist = Vector6d::Zero();
  double Jd[36], Mbar[21], Cbar[6], Pbar[6], bias[6], Jd_m[36], Mbar_m[78], Cbar_m[12], Pbar_m[12], bias_m[6];
  gen::task_space(p.data(), pd.data(), param().data(), Jd, Mbar, Cbar, Pbar, bias);
  gen::moving_task_space(p.data(), pd.data(), twist.data(), param().data(), Jd_m, Mbar_m, Cbar_m, Pbar_m, bias_m);
  for (int k = 0; k < 36; ++k)
    EXPECT_NEAR(Jd_m[k], Jd[k], 1e-14 * (1 + std::abs(Jd[k])));
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(bias_m[k], bias[k], 1e-14 * (1 + std::abs(bias[k])));
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c <= r; ++c) {
      const int fixed = r * (r + 1) / 2 + c, R = r + 6, moving = R * (R + 1) / 2 + c + 6;
      EXPECT_NEAR(Mbar_m[moving], Mbar[fixed], 1e-11 * (1 + std::abs(Mbar[fixed]))) << r << "," << c;
    }
    EXPECT_NEAR(Cbar_m[6 + r], Cbar[r], 1e-11 * (1 + std::abs(Cbar[r])));
    EXPECT_NEAR(Pbar_m[6 + r], Pbar[r], 1e-11 * (1 + std::abs(Pbar[r])));
  }
}

TEST(BaseTwist, MatchesDifferencesOfTheBaseFrameMotion) {
  Rng rng(16);
  StageParameters p = m600().param;
  const Eigen::Matrix3d Rm = rotation((Vector6d() << 0, 0, 0, 0.05, -0.03, 0.4).finished());
  const Eigen::Vector3d tm(0.02, -0.01, 0.05);
  setMount(p, Rm, tm);
  const Vector6d b = randomPose(e1500(), rng), bd = randomVector6(rng, 0.4), bdd = randomVector6(rng, 0.4);
  double twist[6], A[36], bias[6], g[3];
  gen::base_twist(b.data(), bd.data(), p.data(), twist, A, bias, g);

  // The base frame's pose along b(t) = b + t bd + t^2/2 bdd.
  const auto pose_at = [&](double t, Eigen::Matrix3d& R, Eigen::Vector3d& o) {
    const Vector6d bt = b + t * bd + 0.5 * t * t * bdd;
    R = rotation(bt) * Rm;
    o = bt.head<3>() + rotation(bt) * tm;
  };
  const auto twist_at = [&](double t) {
    const double h = 1e-6;
    Eigen::Matrix3d Rp, Rn, R;
    Eigen::Vector3d op, on, o;
    pose_at(t + h, Rp, op);
    pose_at(t - h, Rn, on);
    pose_at(t, R, o);
    const Eigen::Matrix3d W = R.transpose() * (Rp - Rn) / (2 * h);
    Vector6d v;
    v << R.transpose() * (op - on) / (2 * h), W(2, 1), W(0, 2), W(1, 0);
    return v;
  };
  const Eigen::Map<const Vector6d> tw(twist), bias_v(bias);
  const Eigen::Map<const RowMatrix6d> Am(A);
  EXPECT_TRUE(CompareToScale(tw, twist_at(0), 1e-8, "twist"));
  EXPECT_TRUE(CompareToScale(Vector6d(Am * bd), tw, 1e-14, "A base'"));
  const double h = 1e-4;
  const Vector6d accel = (twist_at(h) - twist_at(-h)) / (2 * h);
  EXPECT_TRUE(CompareToScale(Vector6d(Am * bdd + bias_v), accel, 1e-6, "twist'"));
  const Eigen::Vector3d g_expected = (rotation(b) * Rm).transpose() * Eigen::Vector3d(0, 0, -9.81);
  EXPECT_TRUE(CompareMatrices(Eigen::Map<const Eigen::Vector3d>(g), g_expected, 1e-14, "gravity"));
}

// The reduced model of a stage on a moving base, two ways: from the explicit
// 30-coordinate kernels (base pose as coordinates) reduced with H, and from
// the twist-based task-space kernel mapped through the base twist.
TEST_P(Robot, TwistAndPoseFormulationsOfTheMovingBaseAgree) {
  Rng rng(17);
  StageParameters p = param();
  const Vector6d b = randomPose(e1500(), rng), bd = randomVector6(rng, 0.3);
  const Vector6d q = randomPose(m(), rng), qd = randomVector6(rng, 0.3);

  // Twist route.
  double twist[6], A[36], bias[6], g[3];
  gen::base_twist(b.data(), bd.data(), p.data(), twist, A, bias, g);
  setBaseGravity(p, Eigen::Map<const Eigen::Vector3d>(g));
  double Jd[36], Mq[78], Cq[12], Pq[12], leg_bias[6];
  gen::moving_task_space(q.data(), qd.data(), twist, p.data(), Jd, Mq, Cq, Pq, leg_bias);
  Matrix12d Mtw;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c <= r; ++c)
      Mtw(r, c) = Mtw(c, r) = Mq[r * (r + 1) / 2 + c];
  Matrix12d At = Matrix12d::Identity();
  At.topLeftCorner<6, 6>() = Eigen::Map<const RowMatrix6d>(A);
  Vector12d bias12 = Vector12d::Zero();
  bias12.head<6>() = Eigen::Map<const Vector6d>(bias);
  const Matrix12d M_twist = At.transpose() * Mtw * At;
  const Vector12d C_twist = At.transpose() * (Eigen::Map<const Vector12d>(Cq) + Mtw * bias12);
  const Vector12d P_twist = At.transpose() * Eigen::Map<const Vector12d>(Pq);

  // Pose route: X from the closed-form inverse kinematics, then H^T M H.
  double lengths[6], trig[24], rates[18], H[108], s[18];
  gen::task_kinematics(q.data(), qd.data(), p.data(), lengths, trig, rates, H, s);
  Vector30d x, xd;
  x << b, Eigen::Map<const Vector6d>(lengths), Vector12d::Zero(), q;
  for (int i = 0; i < 6; ++i) {
    x[12 + i] = std::atan2(trig[4 * i], trig[4 * i + 1]);
    x[18 + i] = std::atan2(trig[4 * i + 2], trig[4 * i + 3]);
  }
  xd << bd, Eigen::Map<const Vector18d>(rates), qd;
  Eigen::Matrix<double, 30, 12> Hx = Eigen::Matrix<double, 30, 12>::Zero();
  Hx.topLeftCorner<6, 6>().setIdentity();
  Hx.block<18, 6>(6, 6) = Eigen::Map<const Eigen::Matrix<double, 18, 6, Eigen::RowMajor>>(H);
  Hx.bottomRightCorner<6, 6>().setIdentity();
  Vector30d sx = Vector30d::Zero();
  sx.segment<18>(6) = Eigen::Map<const Vector18d>(s);
  Matrix30d M30;
  Vector30d h30, P30;
  movingMassMatrix(p, x, M30);
  movingCoriolisForce(p, x, xd, h30);
  movingGravityForce(p, x, P30);

  EXPECT_TRUE(CompareMatrices(M_twist, Matrix12d(Hx.transpose() * M30 * Hx), 1e-10, "Mbar"));
  EXPECT_TRUE(CompareToScale(C_twist, Vector12d(Hx.transpose() * (M30 * sx + h30)), 1e-11, "Cbar p'"));
  EXPECT_TRUE(CompareToScale(P_twist, Vector12d(Hx.transpose() * P30), 1e-12, "Pbar"));
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Robot, ::testing::ValuesIn(bothRobots()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace gsp::test
