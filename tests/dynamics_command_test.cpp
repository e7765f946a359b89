// gsp dynamics: one stage and the dual stage through the command's JSON
// interface, against the runtime's own check values and round trips, and its
// errors (exit code 2 for bad input, 3 outside the workspace).
#include "dynamics_command.h"

#include "test_robots.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <string>

namespace gsp::test {
namespace {

using nlohmann::json;

json zeros(int n) { return json(std::vector<double>(static_cast<size_t>(n), 0.0)); }

json poseJson(const Vector6d& p) { return json(std::vector<double>(p.data(), p.data() + 6)); }

// The scenario's home (docs/model.md section 8): plate 2 at z = 2.403 m with the
// M600 at mid-stroke on a level plate 1.
json dualHome() {
  const Vector12d p = gsp::dualHome(dual(), (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished());
  return json(std::vector<double>(p.data(), p.data() + 12));
}

json run(const json& request, int expected_exit = 0) {
  const app::CommandResult r = app::runDynamics(request.dump(), true);
  EXPECT_EQ(r.exit_code, expected_exit) << r.err;
  return json::parse(r.out);
}

std::vector<double> vec(const json& j) { return j.get<std::vector<double>>(); }

TEST(DynamicsCommand, StageStaticForcesAtHomeAreTheModelsCheckValues) {
  const json out = run(
      {{"system", "E1500"}, {"mode", "inverse"}, {"p", poseJson(e1500().home)}, {"pd", zeros(6)}, {"pdd", zeros(6)}});
  // docs/model.md section 4's check values, printed to 3 decimals there.
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(out["U"][i].get<double>(), i % 2 ? 938.102 : 727.438, 5e-4) << i;
  EXPECT_EQ(out["Jd"].size(), 6u);
  EXPECT_EQ(out["Mbar"][5].size(), 6u);
  EXPECT_EQ(vec(out["U"]), vec(out["gravity_U"]));  // at rest they are the same forces
}

TEST(DynamicsCommand, StageForwardThenInverseReturnsTheForces) {
  const json pose = {0.05, -0.03, m600().home[2] + 0.02, 0.04, -0.05, 0.1};
  const json pd = {0.1, -0.2, 0.05, 0.3, -0.1, 0.2};
  const json U = {90.0, 110.0, 100.0, 120.0, 95.0, 105.0};
  const json fwd = run({{"system", "M600"}, {"mode", "forward"}, {"p", pose}, {"pd", pd}, {"U", U}});
  const json inv = run({{"system", "M600"}, {"mode", "inverse"}, {"p", pose}, {"pd", pd}, {"pdd", fwd["pdd"]}});
  // Two 6 x 6 solves of a well-conditioned model (cond ~ 14): 1e-9 N.
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(inv["U"][i].get<double>(), U[i].get<double>(), 1e-9) << i;
}

TEST(DynamicsCommand, DualStaticForcesCarryTheUpperStageOnlyWhenCoupled) {
  const json request = {
      {"system", "dual"}, {"mode", "inverse"}, {"p", dualHome()}, {"pd", zeros(12)}, {"pdd", zeros(12)}};
  const json coupled = run(request);
  json decoupled_request = request;
  decoupled_request["model"] = "decoupled";
  const json decoupled = run(decoupled_request);
  // docs/model.md section 8's note: 923.922 / 1137.04 N coupled, 709.472 / 922.588
  // N decoupled (the M600's 1.2 kN on plate 1 or not); the M600 105.564 N.
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(coupled["U"][i].get<double>(), i % 2 ? 1137.04 : 923.922, 5e-3) << i;
    EXPECT_NEAR(decoupled["U"][i].get<double>(), i % 2 ? 922.588 : 709.472, 5e-3) << i;
    EXPECT_NEAR(coupled["U"][6 + i].get<double>(), 105.564, 5e-4) << i;
  }
  EXPECT_EQ(coupled["model"], "coupled");
  EXPECT_EQ(coupled["legs"].size(), 12u);
  ASSERT_EQ(coupled["Jd"].size(), 12u);
  ASSERT_EQ(coupled["Mbar"].size(), 12u);
  for (int r = 0; r < 12; ++r) {
    ASSERT_EQ(coupled["Mbar"][r].size(), 12u);
    for (int c = 0; c < 12; ++c) {
      EXPECT_NEAR(coupled["Mbar"][r][c].get<double>(), coupled["Mbar"][c][r].get<double>(), 1e-9);
      if ((r < 6) != (c < 6)) {
        EXPECT_EQ(coupled["Jd"][r][c].get<double>(), 0.0);  // block-diagonal
      }
    }
  }
  // The coupled inertia couples the stages; the decoupled one does not.
  EXPECT_GT(std::abs(coupled["Mbar"][0][6].get<double>()), 1.0);
  EXPECT_EQ(decoupled["Mbar"][0][6].get<double>(), 0.0);
}

TEST(DynamicsCommand, DualForwardThenInverseReturnsTheForces) {
  json p = dualHome();
  p[0] = 0.04, p[4] = 0.03, p[7] = -0.02, p[9] = 0.05;
  json pd = zeros(12);
  pd[2] = 0.2, pd[3] = -0.1, pd[8] = 0.05, pd[11] = 0.3;
  const json U = {900.0, 1100.0, 950.0, 1150.0, 920.0, 1120.0, 100.0, 110.0, 105.0, 98.0, 107.0, 103.0};
  const json fwd = run({{"system", "dual"}, {"mode", "forward"}, {"p", p}, {"pd", pd}, {"U", U}});
  const json inv = run({{"system", "dual"}, {"mode", "inverse"}, {"p", p}, {"pd", pd}, {"pdd", fwd["pdd"]}});
  // A 12 x 12 Cholesky solve and back: forces of ~1e3 N to 1e-8 N.
  for (int i = 0; i < 12; ++i)
    EXPECT_NEAR(inv["U"][i].get<double>(), U[i].get<double>(), 1e-8) << i;
}

TEST(DynamicsCommand, BadRequestsNameTheKeyAndExitWithTwo) {
  const json home = dualHome();
  struct Case {
    json request;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{{"system", "dual"}, {"mode", "inverse"}, {"p", poseJson(e1500().home)}, {"pd", zeros(12)}, {"pdd", zeros(12)}},
       "\"p\""},
      {{{"system", "dual"}, {"mode", "inverse"}, {"p", home}, {"pd", zeros(12)}, {"pdd", zeros(12)}, {"model", "x"}},
       "\"model\""},
      {{{"system", "dual"}, {"mode", "inverse"}, {"p", home}, {"pd", zeros(12)}, {"pdd", zeros(12)}, {"upper", "nope"}},
       "\"upper\""},
      {{{"system", "dual"}, {"mode", "inverse"}, {"p", home}, {"pd", zeros(12)}, {"pdd", zeros(12)}, {"extra", 1}},
       "extra"},
      {{{"system", "E1500"}, {"mode", "forward"}, {"p", poseJson(e1500().home)}, {"pd", zeros(6)}}, "\"U\""},
      {{{"system", "E1500"}, {"mode", "sideways"}}, "\"mode\""},
  };
  for (const Case& c : cases) {
    const app::CommandResult r = app::runDynamics(c.request.dump(), false);
    EXPECT_EQ(r.exit_code, 2) << c.request.dump();
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

TEST(DynamicsCommand, ARobotNameHoldingANulSaysSoAndExitsWithTwo) {
  // The name reached the file system and the message stopped at the NUL:
  // `"system": E1500` and nothing after.
  const std::string nul_name = std::string("E1500") + '\0' + "x";
  const json stage = {
      {"system", nul_name}, {"mode", "inverse"}, {"p", poseJson(e1500().home)}, {"pd", zeros(6)}, {"pdd", zeros(6)}};
  app::CommandResult r = app::runDynamics(stage.dump(), false);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "gsp dynamics: \"system\": \"E1500\\x00x\": the name holds a NUL byte\n");
  const json dual_request = {{"system", "dual"}, {"mode", "inverse"}, {"p", dualHome()},  {"pd", zeros(12)},
                             {"pdd", zeros(12)}, {"lower", "E1500"},  {"upper", nul_name}};
  r = app::runDynamics(dual_request.dump(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "gsp dynamics: \"upper\": \"E1500\\x00x\": the name holds a NUL byte\n");
  EXPECT_EQ(json::parse(r.out)["error"], r.err);
}

TEST(DynamicsCommand, OtherQuotedStringsShowTheirNulToo) {
  const std::string nul = std::string(1, '\0');
  struct Case {
    json request;
    std::string err;
  };
  const std::vector<Case> cases = {
      {{{"system", "E1500"}, {"mode", "inverse" + nul + "z"}},
       "gsp dynamics: \"mode\" must be \"forward\" or \"inverse\", got \"inverse\\x00z\"\n"},
      {{{"system", "dual"}, {"mode", "inverse"}, {"model", "cou" + nul + "pled"}},
       "gsp dynamics: \"model\" must be \"coupled\" or \"decoupled\", got \"cou\\x00pled\"\n"},
      {{{"system", "E1500"}, {"mode", "inverse"}, {"ex" + nul + "tra", 1}},
       "gsp dynamics: unknown key \"ex\\x00tra\"\n"},
  };
  for (const Case& c : cases) {
    const app::CommandResult r = app::runDynamics(c.request.dump(), false);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, c.err);
  }
}

TEST(DynamicsCommand, APoseOutsideTheWorkspaceNamesTheStageAndExitsWithThree) {
  json p = dualHome();
  p[8] = 0.95;  // plate 2 far above the M600's stroke
  const app::CommandResult r = app::runDynamics(
      json{{"system", "dual"}, {"mode", "inverse"}, {"p", p}, {"pd", zeros(12)}, {"pdd", zeros(12)}}.dump(), true);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("p[6..11]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("M600"), std::string::npos) << r.err;
  EXPECT_TRUE(json::parse(r.out).contains("error"));
}

}  // namespace
}  // namespace gsp::test
