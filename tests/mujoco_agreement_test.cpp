// gsp's coupled forward dynamics against MuJoCo's mj_forward (the peer of
// bench_peers) on the same dual stage, state and leg forces. The tolerance
// follows from MuJoCo's soft closures (peer/agreement.h); the last tests show
// it still sees a missing body or a leg force of the wrong sign.
#include "agreement.h"
#include "mjcf_dual_stage.h"
#include "peer_robots.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace {

using namespace gsp;
using peer::Closures;
using peer::MujocoDualStage;

const DualStageModel& robots() { return peer::peerRobots().model; }

Vector12d homeAtRest() { return dualHome(robots(), (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished()); }

// A moving state near the scenario's home (bench_support's dualState and dualRates).
Vector12d movingState() {
  Vector12d p = homeAtRest();
  p.head<6>() += (Vector6d() << 0.03, -0.02, 0.05, 0.02, -0.03, 0.01).finished();
  p.tail<6>() += (Vector6d() << -0.01, 0.02, -0.03, -0.02, 0.03, 0.01).finished();
  return p;
}
Vector12d movingRates() {
  return (Vector12d() << 0.1, -0.05, 0.08, 0.04, -0.06, 0.02, -0.1, 0.05, -0.08, -0.04, 0.06, -0.02).finished();
}
// Leg forces that differ from leg to leg and accelerate both plates.
Vector12d legForces() { return (Vector12d() << 1100, 700, 1300, 900, 600, 1200, 150, 60, 120, 90, 140, 80).finished(); }

std::unique_ptr<MujocoDualStage> peerModel(const DualStageModel& m = robots()) {
  auto mj = std::make_unique<MujocoDualStage>(m, peer::mjcfDualStage(m, Closures::stiffest));
  mj->model()->opt.tolerance = 1e-12;
  mj->model()->opt.iterations = 1000;
  return mj;
}

::testing::AssertionResult agree(const peer::Agreement& a) {
  if (!a.status.ok()) return ::testing::AssertionFailure() << describe(a.status);
  char line[160];
  std::snprintf(line, sizeof line, "max |gsp - MuJoCo| = %.3g (relative %.3g, tolerance %.0e), closure %.2g m",
                a.difference, a.relative, peer::kAgreementTolerance, a.closure);
  if (!a.agrees())
    return ::testing::AssertionFailure() << line << "\n  gsp    " << a.gsp_pdd.transpose() << "\n  MuJoCo "
                                         << a.mujoco_pdd.transpose();
  return ::testing::AssertionSuccess() << line;
}

TEST(MujocoAgreement, TheModelHasTheDualStagesCoordinatesAndClosures) {
  auto mj = peerModel();
  EXPECT_EQ(mj->model()->nv, 48);  // two plates' 6 and 36 leg joints: gsp's 48 coordinates
  EXPECT_EQ(mj->model()->nq, 50);  // the plates' quaternions
  EXPECT_EQ(mj->model()->neq, 12);
  EXPECT_EQ(mj->model()->nu, 0);

  double mass = 0;  // every body of both stages above the ground
  for (const StageModel* s : {&robots().lower, &robots().upper}) {
    for (const LegBodies& leg : s->robot.legs)
      mass += leg.base_cross.mass + leg.cylinder.mass + leg.piston.mass + leg.top_cross.mass;
    mass += s->robot.plate.mass + s->robot.payload.mass;
  }
  EXPECT_NEAR(mj_getTotalmass(mj->model()), mass, 1e-9);
  EXPECT_NEAR(mass, 1359.9 + 123.2, 0.1);  // docs/model.md section 4
}

TEST(MujocoAgreement, TheRefusedTextIsReportedWithMuJoCosError) {
  try {
    MujocoDualStage bad(robots(),
                        "<mujoco><worldbody><body><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 3\"/>"
                        "<joint type=\"hinge\"/></body></worldbody></mujoco>");
    FAIL() << "the model was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("A + B >= C"), std::string::npos) << e.what();
  }
}

TEST(MujocoAgreement, TheStateMapsOntoClosedLoopsAndBack) {
  auto mj = peerModel();
  const Vector12d p = movingState(), pd = movingRates();
  ASSERT_TRUE(mj->setState(p, pd, legForces()).ok());
  mj_forward(mj->model(), mj->data());
  EXPECT_LT(mj->closureResidual(), 1e-12);  // the legs' inverse kinematics closes MuJoCo's loops
  EXPECT_LT(mj->closureRateResidual(), 1e-12);
  Vector12d p_back, pd_back;
  mj->plateState(p_back, pd_back);
  EXPECT_LT((p_back - p).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((pd_back - pd).cwiseAbs().maxCoeff(), 1e-13);

  // MuJoCo's own integration of qvel moves the plates as gsp's p' does: the
  // free joints' velocity convention is read right (first order in h).
  const double h = 1e-6;
  mj_integratePos(mj->model(), mj->data()->qpos, mj->data()->qvel, h);
  mj->plateState(p_back, pd_back);
  EXPECT_LT((p_back - (p + h * pd)).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(MujocoAgreement, HomeAtRest) {
  auto mj = peerModel();
  const peer::Agreement a = peer::compareForwardDynamics(robots(), *mj, homeAtRest(), Vector12d::Zero(), legForces());
  EXPECT_TRUE(agree(a));
  std::printf("home at rest: %s\n", agree(a).message());
}

TEST(MujocoAgreement, MovingState) {
  auto mj = peerModel();
  const peer::Agreement a = peer::compareForwardDynamics(robots(), *mj, movingState(), movingRates(), legForces());
  EXPECT_TRUE(agree(a));
  std::printf("moving: %s\n", agree(a).message());
}

TEST(MujocoAgreement, ATopCrossLeftOutOfGspIsSeen) {
  DualStageModel light = robots();
  RobotDescription e1500 = light.lower.robot;
  for (auto& leg : e1500.legs)
    leg.top_cross.mass *= 0.5;  // 7.4 kg of the E1500's 1360
  light = makeDualStageModel(makeStageModel(e1500), light.upper);
  auto mj = peerModel(robots());
  const peer::Agreement a = peer::compareForwardDynamics(light, *mj, movingState(), movingRates(), legForces());
  EXPECT_FALSE(agree(a));
}

TEST(MujocoAgreement, ALegForceOfTheWrongSignIsSeen) {
  auto mj = peerModel();
  Vector12d U = legForces();
  const peer::Agreement right = peer::compareForwardDynamics(robots(), *mj, movingState(), movingRates(), U);
  U[9] = -U[9];  // stage 2, leg 4 pulls instead of pushing, in gsp only
  auto d = std::make_unique<DualStageData>();
  Vector12d pdd;
  ASSERT_TRUE(coupledForwardDynamics(robots(), *d, movingState(), movingRates(), U, pdd).ok());
  EXPECT_GT((pdd - right.mujoco_pdd).cwiseAbs().maxCoeff(), 10 * peer::kAgreementTolerance * pdd.cwiseAbs().maxCoeff());
}

}  // namespace
