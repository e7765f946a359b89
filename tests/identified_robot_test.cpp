// From base parameters back to a robot file (gsp/physical_consistency.h,
// gsp/robot_file_writer.h): the writer's text reads back as the robot it
// was written from, and the consistent parameters reproduce the base
// parameters they were made for, their robot passes the triangle
// inequality the paper's tensors break, and it predicts the same leg forces
// as the robot whose base parameters they were.
#include "test_robots.h"

#include "gsp/identification.h"
#include "gsp/physical_consistency.h"
#include "gsp/robot_file.h"
#include "gsp/robot_file_writer.h"

#include <iostream>

namespace gsp::test {
namespace {

void expect_same_body(const BodyInertia& a, const BodyInertia& b, const std::string& what) {
  EXPECT_EQ(a.mass, b.mass) << what;
  EXPECT_EQ(a.com, b.com) << what;
  EXPECT_EQ(a.inertia, b.inertia) << what;
}

TEST(RobotFileWriter, ItsTextReadsBackAsTheRobot) {
  for (const char* name : {"E1500", "M600"}) {
    RobotDescription r = loadRobot(name);
    r.name = "identified \"" + std::string(name) + "\"\\";
    r.payload.mass = 35.5;
    r.payload.com = Eigen::Vector3d(0.01, 0.02, 0.3);
    r.payload.inertia = Eigen::Vector3d(1.2, 1.1, 0.9).asDiagonal();
    r.payload.inertia(0, 1) = r.payload.inertia(1, 0) = 0.05;
    r.legs[2].piston.mass = 33.25;
    r.actuators[4].coulomb = 171.5;
    r.actuators[4].breakaway = std::max(r.actuators[4].breakaway, 171.5);
    const std::string text = robotFileText(r, "written by a test\nsecond line");
    const RobotDescription back = parseRobotText(text, "written");
    EXPECT_EQ(back.name, r.name);
    EXPECT_EQ(back.gravity, r.gravity);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_EQ(back.base_joints[i], r.base_joints[i]);
      EXPECT_EQ(back.plate_joints[i], r.plate_joints[i]);
      EXPECT_NEAR(back.joint_frame_angle[i], r.joint_frame_angle[i], 1e-15);
      expect_same_body(back.legs[i].base_cross, r.legs[i].base_cross, "cross");
      expect_same_body(back.legs[i].cylinder, r.legs[i].cylinder, "cylinder");
      expect_same_body(back.legs[i].piston, r.legs[i].piston, "piston");
      expect_same_body(back.legs[i].top_cross, r.legs[i].top_cross, "top cross");
      EXPECT_TRUE(back.actuators[i] == r.actuators[i]) << name << " leg " << i + 1;
    }
    expect_same_body(back.plate, r.plate, "plate");
    expect_same_body(back.payload, r.payload, "payload");
    EXPECT_EQ(back.leg_min, r.leg_min);
    EXPECT_EQ(back.leg_max, r.leg_max);
    EXPECT_EQ(back.force_limit, r.force_limit);
    EXPECT_EQ(back.has_actuators, r.has_actuators);
  }
}

TEST(ConsistentParameters, ReproduceTheBaseParametersWithRealBodies) {
  for (const char* name : {"E1500", "M600"}) {
    const StageModel nominal = makeStageModel(loadRobot(name));
    // Another robot's base parameters: every body's parameters changed,
    // as identification would find them, and physical (the paper's
    // tensors that break the triangle inequality made real: their largest
    // principal moment the sum of the other two, less 5 %).
    RobotDescription other = nominal.robot;
    Rng rng(5);
    const auto made_real = [](BodyInertia& b) {
      Eigen::Vector3d d = b.inertia.diagonal();
      for (int a = 0; a < 3; ++a)
        d[a] = std::min(d[a], 0.95 * (d[(a + 1) % 3] + d[(a + 2) % 3]));
      b.inertia.diagonal() = d;
    };
    for (LegBodies& leg : other.legs)
      for (BodyInertia* b : {&leg.base_cross, &leg.cylinder, &leg.piston}) {
        b->mass *= uniform(rng, 0.8, 1.3);
        b->inertia *= uniform(rng, 0.8, 1.3);
        made_real(*b);
      }
    made_real(other.plate);
    other.plate.mass *= 1.2;
    other.plate.com.z() += 0.05;
    const StageModel truth = makeStageModel(other);
    const BaseParameters basis = baseParameters(nominal);
    const Eigen::VectorXd beta = basis.combine(standardParameters(truth));

    const ConsistentParameters c =
        consistentParameters(standardParameters(nominal), writtenOffsets(nominal.robot), basis, beta);
    std::cout << "[ info ] " << name << ": " << c.iterations << " evaluations of the fit, base mismatch "
              << c.base_mismatch << ", " << c.unmet.size() << " base parameters unmet\n";
    EXPECT_LT(c.base_mismatch, 1e-6);
    EXPECT_TRUE(c.unmet.empty()) << c.unmet.front();

    Vector6d coulomb;
    for (int i = 0; i < 6; ++i)
      coulomb[i] = truth.robot.actuators[i].coulomb;
    const RobotDescription written = robotWithParameters(nominal.robot, c.theta, coulomb);
    // Strict: a tensor breaking the triangle inequality is an error, not a warning.
    RobotFileOptions strict;
    strict.strict_inertia = true;
    const RobotDescription read = parseRobotText(robotFileText(written, "identified"), "identified", strict);
    const StageModel model = makeStageModel(read);
    double worst = 0;
    for (int n = 0; n < 50; ++n) {
      const Vector6d p = randomPose(nominal, rng, 0.5), pd = randomVector6(rng, 0.3), pdd = randomVector6(rng, 2.0);
      Vector6d expected, got;
      predictedForces(truth, p, pd, pdd, expected);
      predictedForces(model, p, pd, pdd, got);
      worst = std::max(worst, (got - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
    }
    std::cout << "[ info ] " << name << ": leg forces of the written robot against the truth, worst relative " << worst
              << "\n";
    EXPECT_LT(worst, 1e-6);
  }
}

// The published E1500 as the truth: its plate's tensor breaks the triangle
// inequality and its parameters are base parameters, so no real bodies
// meet them. The bodies stay real and the plate's base parameters are
// named as missed.
TEST(ConsistentParameters, SayWhichBaseParametersNoRealBodyMeets) {
  const StageModel nominal = makeStageModel(loadRobot("E1500"));
  const BaseParameters basis = baseParameters(nominal);
  const Eigen::VectorXd beta = basis.combine(standardParameters(nominal));
  const ConsistentParameters c =
      consistentParameters(standardParameters(nominal), writtenOffsets(nominal.robot), basis, beta);
  std::cout << "[ info ] " << c.iterations << " evaluations of the fit, " << c.unmet.size() << " unmet\n";
  ASSERT_FALSE(c.unmet.empty());
  bool plate = false;
  for (const std::string& s : c.unmet) {
    std::cout << "[ info ] unmet: " << s << "\n";
    plate = plate || s.rfind("plate ", 0) == 0;
  }
  EXPECT_TRUE(plate);
  RobotFileOptions strict;
  strict.strict_inertia = true;
  const RobotDescription written = robotWithParameters(nominal.robot, c.theta, Vector6d::Constant(150));
  EXPECT_NO_THROW(parseRobotText(robotFileText(written, "identified"), "identified", strict));
}

}  // namespace
}  // namespace gsp::test
