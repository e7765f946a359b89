// Integral action (gsp/controller.h, integrateErrors and preloadIntegral):
// the paper's law's bumpless start on the coupled plant, and both laws
// taking out a payload their model does not know, against the closed form
// of the error a plain PD keeps.
#include "test_robots.h"

#include "gsp/controller.h"
#include "gsp/robot_file.h"
#include "gsp/scenario.h"
#include "gsp/simulation.h"
#include "gsp/dual_stage.h"

#include <iostream>

namespace gsp::test {
namespace {

constexpr double kExtraPayload = 10;  // kg on plate 2 the controllers do not know of

// The dual stage with plate 2 carrying kExtraPayload more at its centre.
const DualStageModel& heavierPlant() {
  static const DualStageModel m = [] {
    RobotDescription upper = withoutDrives(loadRobot("M600"));
    const double m0 = upper.payload.mass;
    upper.payload.com *= m0 / (m0 + kExtraPayload);  // the added mass at the plate's origin
    upper.payload.mass = m0 + kExtraPayload;
    return makeDualStageModel(e1500(), makeStageModel(upper));
  }();
  return m;
}

SimulationResult holdStill(const DualStageModel& plant, ControlLaw law, const ControllerGains& g, double duration) {
  SimulationOptions o;
  o.duration = duration;
  o.law = law;
  o.gains = g;
  o.state = StateSource::exact;
  o.controller_model = &dual();
  const Vector6d home1 = dualHome(dual(), o.plate2_goal).head<6>();
  const std::vector<PoseMotion> reference(static_cast<size_t>(duration / o.dt) + 1, stillPose(home1));
  SimulationResult r;
  EXPECT_TRUE(simulate(plant, reference, home1, o, r).ok());
  return r;
}

// Without integral action the paper's law starts at its own equilibrium
// below the reference (it leaves the M600's weight out): plate 1 sits
// there, paperLawSag's closed form. With it, the integral starts with that
// weight: plate 1 stays on its reference from the first tick.
TEST(IntegralAction, ThePaperLawsStartIsBumplessOnTheCoupledPlant) {
  ControllerGains g = ControllerGains::paper();
  const SimulationResult pd = holdStill(dual(), ControlLaw::paper_pd, g, 2.0);
  const Vector12d home = dualHome(dual(), Eigen::Map<const Vector6d>(kPlate2Goal.data()));
  const double sag = paperLawSag(dual(), home, g.kp1).head<3>().norm();
  std::cout << "[ info ] paper's law: plate 1 " << pd.stage[0].mean_position_error << " m below, closed form " << sag
            << " m\n";
  EXPECT_NEAR(pd.stage[0].mean_position_error, sag, 1e-3 * sag);
  g.ki1 = g.ki2 = 1000;
  const SimulationResult pid = holdStill(dual(), ControlLaw::paper_pd, g, 2.0);
  std::cout << "[ info ] with integral action: plate 1 at most " << pid.stage[0].max_position_error
            << " m off, plate 2 " << pid.stage[1].max_position_error << " m\n";
  EXPECT_LT(pid.stage[0].max_position_error, 1e-9);
  EXPECT_LT(pid.stage[1].max_position_error, 1e-9);
}

// 10 kg the controllers do not know of on plate 2. The paper's law's
// stage 2 settles at K_P e = the payload's weight in task space (its
// gravity term is the nominal one); with integral action the error decays.
TEST(IntegralAction, ThePaperLawTakesOutAnUnknownPayload) {
  ControllerGains g = ControllerGains::paper();
  const SimulationResult pd = holdStill(heavierPlant(), ControlLaw::paper_pd, g, 20.0);
  const double closed_form = kExtraPayload * 9.81 / g.kp2;
  const double settled = pd.samples.back().error2_position;
  std::cout << "[ info ] paper's law: plate 2 settles " << settled << " m low, closed form " << closed_form << " m\n";
  EXPECT_NEAR(settled, closed_form, 0.005 * closed_form);
  g.ki1 = g.ki2 = 3000;
  const SimulationResult pid = holdStill(heavierPlant(), ControlLaw::paper_pd, g, 20.0);
  std::cout << "[ info ] with integral action: " << pid.samples.back().error2_position << " m after 20 s\n";
  EXPECT_LT(pid.samples.back().error2_position, 0.01 * closed_form);
}

// Computed torque on the same plant: at rest U = J_d^-T (Mbar K_P e +
// Pbar_nominal) must carry the true weight, so e = (K_P Mbar)^-1 (Pbar_true -
// Pbar_nominal); with K_I (below K_P K_D) it decays.
TEST(IntegralAction, ComputedTorqueTakesOutAnUnknownPayload) {
  ControllerGains g = ControllerGains::computedTorque();
  const SimulationResult pd = holdStill(heavierPlant(), ControlLaw::computed_torque, g, 5.0);
  const Vector12d home = dualHome(dual(), Eigen::Map<const Vector6d>(kPlate2Goal.data()));
  auto nominal = std::make_unique<DualStageData>(), truth = std::make_unique<DualStageData>();
  ASSERT_TRUE(computeCoupledModel(dual(), *nominal, home, Vector12d::Zero()).ok());
  ASSERT_TRUE(computeCoupledModel(heavierPlant(), *truth, home, Vector12d::Zero()).ok());
  const Vector12d e = (g.kp1 * nominal->model.Mbar).lu().solve(truth->model.Pbar - nominal->model.Pbar);
  const double closed_form = e.segment<3>(6).norm();
  const double settled = pd.samples.back().error2_position;
  std::cout << "[ info ] computed torque: plate 2 settles " << settled << " m off, closed form " << closed_form
            << " m\n";
  EXPECT_NEAR(settled, closed_form, 0.01 * closed_form);
  g.ki1 = g.ki2 = 0.2 * g.kp1 * g.kd1;
  const SimulationResult pid = holdStill(heavierPlant(), ControlLaw::computed_torque, g, 5.0);
  std::cout << "[ info ] with integral action: " << pid.samples.back().error2_position << " m after 5 s\n";
  EXPECT_LT(pid.samples.back().error2_position, 0.01 * closed_form);
}

}  // namespace
}  // namespace gsp::test
