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

TEST(SensitivityCli, AValueOutsideTheParametersRangeIsRefused) {
  const std::string dir = gsp::test::scratchDirectory("gsp_sensitivity_cli", "bad");
  const GspOutcome corner = runGsp(GSP_EXE, {"sensitivity", "--vary", "corner", "--values", "100,0", "--out", dir});
  EXPECT_EQ(corner.exit_code, 2);
  EXPECT_NE(corner.output.find("--values: 0 is outside 0.1..10000 Hz for the estimator corner"), std::string::npos)
      << corner.output;
  const GspOutcome vary = runGsp(GSP_EXE, {"sensitivity", "--vary", "gain", "--out", dir});
  EXPECT_EQ(vary.exit_code, 2) << vary.output;
}

}  // namespace
