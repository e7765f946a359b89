// gsp robustness as a user runs it: a row per plant and law, the same bytes
// on one thread and on two, the summary's distribution, and bad input
// refused naming the flag or the file's line.
#include "gsp_process.h"
#include "scratch_files.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

namespace {

using gsp::test::GspOutcome;
using gsp::test::runGsp;

const char* kTolerances =
    "[upper.payload_mass]\ndistribution = \"uniform\"\nbounds = [0.0, 20.0]\n"
    "[upper.joint_position]\ndistribution = \"normal\"\nsigma = 0.3\nbounds = [-1.0, 1.0]\n"
    "[lower.friction]\ndistribution = \"normal\"\nsigma = 20.0\nbounds = [-50.0, 50.0]\n";

std::string tolerance_file(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/tolerances.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(RobustnessCli, ThePlantsAreTheSameOnAnyNumberOfThreads) {
  const std::string one = gsp::test::scratchDirectory("gsp_robustness_cli", "one");
  const std::string two = gsp::test::scratchDirectory("gsp_robustness_cli", "two");
  const std::string tolerances = tolerance_file(one, kTolerances);
  const auto run = [&](const std::string& dir, const char* jobs) {
    return runGsp(GSP_EXE, {"robustness", "--tolerances", tolerances, "--plants", "3", "--duration", "2", "--jobs",
                            jobs, "--no-plots", "--out", dir + "/out"});
  };
  const GspOutcome a = run(one, "1"), b = run(two, "2");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string csv = gsp::test::readFile(one + "/out/robustness.csv");
  EXPECT_EQ(csv, gsp::test::readFile(two + "/out/robustness.csv"));
  EXPECT_NE(csv.find("\n0,1,computed-torque,workable,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,3,paper,"), std::string::npos) << csv;
  EXPECT_NE(a.output.find("3 plants drawn from"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("computed-torque     3 of 3"), std::string::npos) << a.output;
}

#ifdef GSP_MPIEXEC
// mpirun -n 2: rank 0 hands the plants to rank 1 and writes what one process writes.
TEST(RobustnessCli, TwoMpiRanksGiveWhatOneProcessGives) {
  const std::string one = gsp::test::scratchDirectory("gsp_robustness_cli", "mpi_one");
  const std::string ranks = gsp::test::scratchDirectory("gsp_robustness_cli", "mpi_ranks");
  const std::string tolerances = tolerance_file(one, kTolerances);
  const std::vector<std::string> args{"robustness", "--tolerances", tolerances, "--plants", "2", "--duration",
                                      "2",          "--no-plots",   "--out"};
  std::vector<std::string> single = args;
  single.push_back(one + "/out");
  const GspOutcome a = runGsp(GSP_EXE, single);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  std::vector<std::string> mpi{"-n", "2", "--oversubscribe"};
  if (geteuid() == 0) mpi.push_back("--allow-run-as-root");  // OpenMPI refuses root otherwise
  mpi.push_back(GSP_EXE);
  mpi.insert(mpi.end(), args.begin(), args.end());
  mpi.push_back(ranks + "/out");
  const GspOutcome b = runGsp(GSP_MPIEXEC, mpi);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("on 1 MPI ranks (and a coordinating one)"), std::string::npos) << b.output;
  EXPECT_EQ(gsp::test::readFile(one + "/out/robustness.csv"), gsp::test::readFile(ranks + "/out/robustness.csv"));
}
#endif

TEST(RobustnessCli, BadInputIsRefused) {
  const std::string dir = gsp::test::scratchDirectory("gsp_robustness_cli", "bad");
  const GspOutcome none = runGsp(GSP_EXE, {"robustness", "--plants", "2", "--out", dir + "/out"});
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("--tolerances: is needed"), std::string::npos) << none.output;
  const std::string crossed =
      tolerance_file(dir, "[upper.friction]\ndistribution = \"uniform\"\nbounds = [10.0, -10.0]\n");
  const GspOutcome bad = runGsp(
      GSP_EXE, {"robustness", "--tolerances", crossed, "--plants", "2", "--duration", "1", "--out", dir + "/out2"});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("tolerances.toml:3:10: upper.friction.bounds: cross"), std::string::npos) << bad.output;
  const GspOutcome zero = runGsp(GSP_EXE, {"robustness", "--tolerances", crossed, "--plants", "0", "--out", dir});
  EXPECT_EQ(zero.exit_code, 2) << zero.output;
}

}  // namespace
