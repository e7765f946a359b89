// Tolerance files and the plants drawn from them: each bad value refused at
// its line and key, the draws reproducible per seed and distributed as
// stated, and each parameter applied to the robot in its unit.
#include "test_robots.h"

#include "gsp/robot_file.h"
#include "gsp/tolerances.h"

#include <regex>

namespace gsp::test {
namespace {

std::string error_of(const std::string& text) {
  try {
    parseToleranceText(text, "tol.toml");
  } catch (const ToleranceFileError& e) {
    return e.what();
  }
  return "";
}

struct BadTolerance {
  const char* what;
  std::string text;
  const char* expected;
};

class BadToleranceFile : public ::testing::TestWithParam<BadTolerance> {};

TEST_P(BadToleranceFile, IsRefusedAtItsLineAndKey) {
  const std::string message = error_of(GetParam().text);
  ASSERT_NE(message, "") << GetParam().what << " was accepted";
  EXPECT_TRUE(std::regex_search(message, std::regex(GetParam().expected))) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadToleranceFile,
    ::testing::Values(
        BadTolerance{"bounds that cross", "[upper.payload_mass]\ndistribution = \"uniform\"\nbounds = [5.0, 1.0]\n",
                     "tol.toml:3:10: upper.payload_mass.bounds: cross: the lower 5 is above the upper 1"},
        BadTolerance{"bounds out of range", "[lower.joint_position]\ndistribution = \"uniform\"\nbounds = [-200, 1]\n",
                     "tol.toml:3:.*lower.joint_position.bounds: must lie in \\[-100, 100\\] mm"},
        BadTolerance{"no sigma", "[upper.friction]\ndistribution = \"normal\"\nbounds = [-10, 10]\n",
                     "upper.friction.sigma: missing"},
        BadTolerance{"negative sigma", "[upper.friction]\ndistribution = \"normal\"\nsigma = -1\nbounds = [-10, 10]\n",
                     "tol.toml:3:.*upper.friction.sigma: must be in \\(0, 10100\\] %"},
        BadTolerance{"not finite", "[upper.friction]\ndistribution = \"uniform\"\nbounds = [-10, nan]\n",
                     "upper.friction.bounds.*finite"},
        BadTolerance{"unknown distribution", "[upper.friction]\ndistribution = \"gauss\"\nbounds = [-1, 1]\n",
                     "tol.toml:2:.*upper.friction.distribution: must be \"normal\" or \"uniform\""},
        BadTolerance{"sigma for a uniform one",
                     "[upper.friction]\ndistribution = \"uniform\"\nsigma = 1\nbounds = [-1, 1]\n",
                     "upper.friction.sigma: unknown key"},
        BadTolerance{"unknown parameter", "[upper.payload_masss]\ndistribution = \"uniform\"\nbounds = [0, 1]\n",
                     "upper.payload_masss: unknown key"},
        BadTolerance{"bounds in the far tail",
                     "[upper.friction]\ndistribution = \"normal\"\nsigma = 1\nbounds = [50, 60]\n",
                     "upper.friction.bounds: hold 0 of the normal distribution"},
        BadTolerance{"no tolerance at all", "", "no tolerance"}),
    [](const auto& info) {
      std::string n = info.param.what;
      for (char& c : n)
        c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return n;
    });

TEST(ToleranceDraws, AreTheSameForASeedAndStayInTheirBounds) {
  Distribution u{Distribution::Kind::uniform, 0, 0, -2, 3};
  Distribution n{Distribution::Kind::normal, 0.5, 1.0, -1.0, 2.5};
  ToleranceDraws a(7), b(7), c(8);
  double sum = 0, sum_sq = 0;
  const int count = 200000;
  for (int k = 0; k < count; ++k) {
    const double x = a.draw(u), y = a.draw(n);
    ASSERT_EQ(x, b.draw(u));
    ASSERT_EQ(y, b.draw(n));
    ASSERT_TRUE(x >= -2 && x <= 3);
    ASSERT_TRUE(y >= -1 && y <= 2.5);
    sum += y;
    sum_sq += y * y;
  }
  EXPECT_NE(a.draw(u), c.draw(u));
  // The truncated normal's mean and variance in closed form (a = -1.5, b = 2 sigmas from the mean).
  const auto phi = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); };
  const auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double al = -1.5, be = 2.0, Z = Phi(be) - Phi(al);
  const double mean = 0.5 + (phi(al) - phi(be)) / Z;
  const double var = 1 + (al * phi(al) - be * phi(be)) / Z - std::pow((phi(al) - phi(be)) / Z, 2);
  const double m = sum / count, v = sum_sq / count - m * m;
  EXPECT_NEAR(m, mean, 4 * std::sqrt(var / count));
  EXPECT_NEAR(v, var, 0.01 * var);
}

TEST(DrawRobot, AppliesEachParameterInItsUnit) {
  const PlantTolerances t = parseToleranceText(R"(
[upper.payload_mass]
distribution = "uniform"
bounds = [12.5, 12.5]
[upper.payload_com]
distribution = "uniform"
bounds = [30.0, 30.0]
[upper.joint_position]
distribution = "uniform"
bounds = [-0.5, -0.5]
[upper.leg_length_offset]
distribution = "uniform"
bounds = [0.2, 0.2]
[upper.friction]
distribution = "uniform"
bounds = [-20.0, -20.0]
[upper.reflected_inertia]
distribution = "uniform"
bounds = [10.0, 10.0]
)",
                                               "fixed.toml");
  const RobotDescription nominal = loadRobot("M600");
  ToleranceDraws draws(1);
  Vector6d offsets;
  const RobotDescription r = drawRobot(nominal, t.upper, draws, t.source, "upper", offsets);
  EXPECT_EQ(r.payload.mass, 12.5);  // a point mass on a robot without a payload
  EXPECT_NEAR(r.payload.com.z(), 0.030, 1e-15);
  EXPECT_NEAR((r.base_joints[2] - nominal.base_joints[2]).norm(), std::sqrt(3.0) * 0.5e-3, 1e-15);
  EXPECT_NEAR(r.plate_joints[4].x() - nominal.plate_joints[4].x(), -0.5e-3, 1e-15);
  EXPECT_EQ(offsets, Vector6d::Constant(0.2e-3));
  EXPECT_NEAR(r.actuators[3].coulomb, 0.8 * nominal.actuators[3].coulomb, 1e-12);
  EXPECT_NEAR(r.actuators[3].breakaway, 0.8 * nominal.actuators[3].breakaway, 1e-12);
  EXPECT_NEAR(r.actuators[5].rotor_inertia, 1.1 * nominal.actuators[5].rotor_inertia, 1e-18);
  EXPECT_NE(r.source.find("fixed.toml's upper tolerances"), std::string::npos) << r.source;

  // A draw that makes no robot is named.
  const PlantTolerances lighter =
      parseToleranceText("[upper.payload_mass]\ndistribution = \"uniform\"\nbounds = [-5.0, -5.0]\n", "lighter.toml");
  try {
    drawRobot(nominal, lighter.upper, draws, lighter.source, "upper", offsets);
    FAIL() << "a negative payload mass was drawn";
  } catch (const ToleranceFileError& e) {
    EXPECT_NE(std::string(e.what()).find("lighter.toml: upper: the plant drawn is no robot"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gsp::test
