// gsp sensitivity as a user runs it: a row per value and law, the paper's
// law unstable at 5 ms of latency where computed torque is not, and values
// outside a parameter's range refused.
#include "gsp_process.h"
#include "scratch_files.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using gsp::test::GspOutcome;
using gsp::test::runGsp;

TEST(SensitivityCli, ARowPerValueAndLawAndWhereEachGoesUnstable) {
  const std::string dir = gsp::test::scratchDirectory("gsp_sensitivity_cli", "latency");
  const GspOutcome run =
      runGsp(GSP_EXE, {"sensitivity", "--values", "0,0.005", "--duration", "1", "--no-plots", "--out", dir});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string csv = gsp::test::readFile(dir + "/sensitivity.csv");
  EXPECT_NE(csv.find("latency,0,paper,stable,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("latency,0,computed-torque,stable,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("latency,0.005,paper,unstable,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("latency,0.005,computed-torque,stable,"), std::string::npos) << csv;
  EXPECT_NE(run.output.find("unstable: stage 2 leg"), std::string::npos) << run.output;
}

TEST(SensitivityCli, TheMotionReferenceUnitsParametersRunOnTheDeck) {
  // The accelerometers' noise is what the unit's heave integrates: more of
  // it, more of plate 2's error in the world.
  const std::string dir = gsp::test::scratchDirectory("gsp_sensitivity_cli", "deck");
  const GspOutcome run = runGsp(GSP_EXE, {"sensitivity", "--vary", "mru-acceleration-noise", "--values", "0,0.1",
                                          "--duration", "5", "--no-plots", "--out", dir});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("sea state 3 with the M600 on the deck at (0, 0, 10.5) m"), std::string::npos)
      << run.output;
  const std::string csv = gsp::test::readFile(dir + "/sensitivity.csv");
  const auto error = [&](const std::string& row) {
    const size_t at = csv.find(row);
    EXPECT_NE(at, std::string::npos) << row << "\n" << csv;
    if (at == std::string::npos) return 0.0;
    // parameter,value,law,status,failure_time_s,max_position_error_m,...
    size_t field = at;
    for (int k = 0; k < 5; ++k)
      field = csv.find(',', field) + 1;
    return std::stod(csv.substr(field));
  };
  EXPECT_GT(error("mru-acceleration-noise,0.1,computed-torque,stable,"),
            3 * error("mru-acceleration-noise,0,computed-torque,stable,"));
  const GspOutcome scale =
      runGsp(GSP_EXE, {"sensitivity", "--vary", "mru-latency", "--scale", "0.5", "--out", dir + "/s"});
  EXPECT_EQ(scale.exit_code, 2);
  EXPECT_NE(scale.output.find("--scale: the deck moves with the ship's motion at full scale"), std::string::npos)
      << scale.output;
}

TEST(SensitivityCli, AValueOutsideTheParametersRangeIsRefused) {
  const std::string dir = gsp::test::scratchDirectory("gsp_sensitivity_cli", "bad");
  const GspOutcome corner = runGsp(GSP_EXE, {"sensitivity", "--vary", "corner", "--values", "100,0", "--out", dir});
  EXPECT_EQ(corner.exit_code, 2);
  EXPECT_NE(corner.output.find("--values: the estimator corner must be in [0.1, 10000] Hz, got 0 (as gsp simulate "
                               "--estimator-corner takes it)"),
            std::string::npos)
      << corner.output;
  const GspOutcome vary = runGsp(GSP_EXE, {"sensitivity", "--vary", "laterncy", "--out", dir});
  EXPECT_EQ(vary.exit_code, 2) << vary.output;
  EXPECT_NE(vary.output.find("got \"laterncy\" (did you mean latency?)"), std::string::npos) << vary.output;
  const GspOutcome too_many = runGsp(GSP_EXE, {"sensitivity", "--values", "0,0.001", "--scale", "0.01,1,2"});
  EXPECT_EQ(too_many.exit_code, 2) << too_many.output;
}

// A parameter without --values runs its own typical values, in its unit
// (the corner in Hz), not another parameter's.
TEST(SensitivityCli, EachParameterHasItsOwnTypicalValues) {
  const std::string dir = gsp::test::scratchDirectory("gsp_sensitivity_cli", "typical");
  const GspOutcome run =
      runGsp(GSP_EXE, {"sensitivity", "--vary", "corner", "--duration", "0.2", "--no-plots", "--out", dir});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("corner (Hz)"), std::string::npos) << run.output;
  const std::string csv = gsp::test::readFile(dir + "/sensitivity.csv");
  for (const char* row : {"corner,30,paper,", "corner,50,computed-torque,", "corner,100,paper,", "corner,300,paper,"})
    EXPECT_NE(csv.find(row), std::string::npos) << row << "\n" << csv;
}

}  // namespace
