// gsp operability as a user runs it: the same results byte for byte on one
// thread or two, an interrupted sweep resumed to the same results, and bad
// input refused with the flag named.
#include "gsp_process.h"
#include "scratch_files.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using gsp::test::GspOutcome;
using gsp::test::runGsp;

std::string scratch(const std::string& name) { return gsp::test::scratchDirectory("gsp_operability_cli", name); }

std::string read(const std::string& path) { return gsp::test::readFile(path); }

// A small sweep: 3 Hs x 2 Tp x 2 headings of 3 s, some workable, some not.
std::vector<std::string> sweep(const std::string& out, const std::string& jobs) {
  return {"operability",
          "--hs",
          "0.5,1,2",
          "--tp",
          "6,10",
          "--headings",
          "180,120",
          "--duration",
          "3",
          "--scatter",
          std::string(GSP_SOURCE_DIR) + "/scatter/north_atlantic_iacs34.csv",
          "--jobs",
          jobs,
          "--out",
          out};
}

// A rerun into the same --out removes the earlier sweep's files (its
// manifest) and nothing else, and lists every file it writes.
TEST(OperabilityCli, ARerunReplacesTheEarlierSweepsFiles) {
  const std::string dir = scratch("rerun");
  const auto sweep_of = [&](const std::string& headings) {
    return runGsp(GSP_EXE, {"operability", "--hs", "0.5", "--tp", "8", "--headings", headings, "--duration", "0.5",
                            "--out", dir});
  };
  const GspOutcome first = sweep_of("180,90");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(std::filesystem::exists(dir + "/outcome_heading_90.png")) << first.output;
  std::ofstream(dir + "/notes.txt") << "mine\n";
  const GspOutcome second = sweep_of("180");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/outcome_heading_90.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/outcome_heading_180.png"));
  EXPECT_EQ(read(dir + "/notes.txt"), "mine\n");
  for (const char* f : {"cases.csv", "cases.json", "sea_states.csv", "operability.gp", "operability.log",
                        "outcome_heading_180.png", "gsp-manifest.json"})
    EXPECT_NE(second.output.find(dir + "/" + f), std::string::npos) << f << "\n" << second.output;
  // Another command's manifest is not this one's to follow.
  const std::string other = scratch("other");
  std::ofstream(other + "/gsp-manifest.json") << R"({"format": 1, "command": "simulate", "gsp": "0.1.0", "files": []})";
  const GspOutcome refused = runGsp(GSP_EXE, {"operability", "--hs", "0.5", "--tp", "8", "--headings", "180",
                                              "--duration", "0.5", "--no-plots", "--out", other});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
}

TEST(OperabilityCli, OneThreadAndTwoGiveTheSameBytes) {
  const std::string dir = scratch("threads");
  const GspOutcome one = runGsp(GSP_EXE, sweep(dir + "/one", "1"));
  const GspOutcome two = runGsp(GSP_EXE, sweep(dir + "/two", "2"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_EQ(read(dir + "/one/cases.csv"), read(dir + "/two/cases.csv"));
  EXPECT_EQ(read(dir + "/one/cases.json"), read(dir + "/two/cases.json"));
  EXPECT_NE(one.output.find("heading 180 deg: workable "), std::string::npos) << one.output;
  EXPECT_NE(one.output.find(" ok "), std::string::npos) << one.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/one/cases.journal.csv")) << "the journal goes once the sweep is done";
  // 12 cases and the header.
  const std::string csv = read(dir + "/one/cases.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
}

// Killed after some cases, the sweep leaves its journal; --resume runs only
// the rest and writes what an uninterrupted sweep writes.
TEST(OperabilityCli, AnInterruptedSweepResumesToTheSameResults) {
  const std::string dir = scratch("resume");
  const GspOutcome whole = runGsp(GSP_EXE, sweep(dir + "/whole", "1"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  std::vector<std::string> args = sweep(dir + "/cut", "1");
  args.insert(args.begin(), GSP_EXE);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (std::string& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  // Wait for a few finished cases in the journal (two lines of its own).
  const std::string journal = dir + "/cut/cases.journal.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = read(journal);
    if (std::count(text.begin(), text.end(), '\n') >= 5) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it could be interrupted";
  ASSERT_TRUE(std::filesystem::exists(journal));

  const GspOutcome refused = runGsp(GSP_EXE, sweep(dir + "/cut", "1"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("holds an interrupted sweep: --resume goes on with it"), std::string::npos)
      << refused.output;

  std::vector<std::string> resume = sweep(dir + "/cut", "2");
  resume.push_back("--resume");
  const GspOutcome resumed = runGsp(GSP_EXE, resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed from"), std::string::npos) << resumed.output;
  EXPECT_EQ(read(dir + "/cut/cases.csv"), read(dir + "/whole/cases.csv"));
  EXPECT_EQ(read(dir + "/cut/cases.json"), read(dir + "/whole/cases.json"));

  // A journal of another sweep is not resumed into this one.
  std::ofstream(dir + "/cut/cases.journal.csv") << "# another sweep\n";
  std::vector<std::string> other = sweep(dir + "/cut", "1");
  other.push_back("--resume");
  const GspOutcome mismatch = runGsp(GSP_EXE, other);
  EXPECT_EQ(mismatch.exit_code, 2) << mismatch.output;
  EXPECT_NE(mismatch.output.find("is the journal of another sweep"), std::string::npos) << mismatch.output;
}

#ifdef GSP_MPIEXEC
// mpirun -n 2 --oversubscribe: rank 0 hands the cases to rank 1 and writes
// what one process writes, byte for byte.
TEST(OperabilityCli, TwoMpiRanksGiveWhatOneProcessGives) {
  const std::string dir = scratch("mpi");
  const GspOutcome one = runGsp(GSP_EXE, sweep(dir + "/one", "1"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  std::vector<std::string> args{"-n", "2", "--oversubscribe"};
  if (geteuid() == 0) args.push_back("--allow-run-as-root");  // OpenMPI refuses root otherwise
  args.push_back(GSP_EXE);
  const std::vector<std::string> rest = sweep(dir + "/ranks", "1");
  args.insert(args.end(), rest.begin(), rest.end());
  const GspOutcome ranks = runGsp(GSP_MPIEXEC, args);
  ASSERT_EQ(ranks.exit_code, 0) << ranks.output;
  EXPECT_NE(ranks.output.find("on 1 MPI ranks (and a coordinating one)"), std::string::npos) << ranks.output;
  EXPECT_EQ(read(dir + "/one/cases.csv"), read(dir + "/ranks/cases.csv"));
  EXPECT_EQ(read(dir + "/one/cases.json"), read(dir + "/ranks/cases.json"));
}
#endif

// A grid file gives what the flags give; a flag given overrides it; a bad
// key is named with its line.
TEST(OperabilityCli, AGridFileIsTheFlagsWrittenDown) {
  const std::string dir = scratch("grid");
  std::ofstream(dir + "/grid.toml") << "[grid]\nhs = [0.5, 1, 2]\ntp = [6, 10]\nheadings = [180, 120]\n"
                                       "duration = 3\n[workability]\nscatter = \""
                                    << GSP_SOURCE_DIR << "/scatter/north_atlantic_iacs34.csv\"\n";
  const GspOutcome flags = runGsp(GSP_EXE, sweep(dir + "/flags", "2"));
  const GspOutcome file =
      runGsp(GSP_EXE, {"operability", "--grid", dir + "/grid.toml", "--out", dir + "/file", "--jobs", "2"});
  ASSERT_EQ(flags.exit_code, 0) << flags.output;
  ASSERT_EQ(file.exit_code, 0) << file.output;
  EXPECT_EQ(read(dir + "/flags/cases.csv"), read(dir + "/file/cases.csv"));
  const GspOutcome shorter = runGsp(
      GSP_EXE, {"operability", "--grid", dir + "/grid.toml", "--out", dir + "/shorter", "--hs", "0.5", "--no-plots"});
  ASSERT_EQ(shorter.exit_code, 0) << shorter.output;
  EXPECT_NE(shorter.output.find("4 cases (1 Hs x 2 Tp x 2 headings x 1 seeds), 3 s cases"), std::string::npos)
      << shorter.output;

  std::ofstream(dir + "/bad.toml") << "[grid]\nhs = [1]\n[limits]\nleg_sped = 2\n";
  const GspOutcome bad = runGsp(GSP_EXE, {"operability", "--grid", dir + "/bad.toml", "--out", dir + "/bad"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad.toml:4:1: limits.leg_sped: unknown key"), std::string::npos) << bad.output;
  std::ofstream(dir + "/range.toml") << "[limits]\nstroke_margin = 0.7\n";
  const GspOutcome range = runGsp(GSP_EXE, {"operability", "--grid", dir + "/range.toml", "--out", dir + "/range"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.output.find("range.toml:2:1: limits.stroke_margin: must be in [0, 0.49], got 0.7"), std::string::npos)
      << range.output;
}

TEST(OperabilityCli, BadInputNamesTheFlag) {
  const std::string dir = scratch("bad");
  const auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"operability", "--out", dir + "/out", "--duration", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runGsp(GSP_EXE, args);
  };
  const GspOutcome hs = run({"--hs", "1,25"});
  EXPECT_EQ(hs.exit_code, 2);
  EXPECT_NE(hs.output.find("--hs: must be in (0, 20] m, got 25"), std::string::npos) << hs.output;
  const GspOutcome tp = run({"--tp", "nan"});
  EXPECT_EQ(tp.exit_code, 2) << tp.output;
  const GspOutcome scale = run({"--scale", "auto"});
  EXPECT_EQ(scale.exit_code, 2);
  EXPECT_NE(scale.output.find("a set scale"), std::string::npos) << scale.output;
  // The grid's size is refused by its count, before a case is made.
  std::string many = "0.5";
  for (int k = 1; k < 1000; ++k)
    many += ",0.5";
  const GspOutcome huge = run({"--hs", many, "--tp", many});
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.output.find("--hs: the grid is 1000 Hs x 1000 Tp x 4 headings x 1 seeds = 4000000 cases, more "
                             "than the limit of 100000"),
            std::string::npos)
      << huge.output;
  const GspOutcome too_long = run({"--hs", many + ",1"});
  EXPECT_EQ(too_long.exit_code, 2);
  EXPECT_NE(too_long.output.find("--hs: expected 1 to 1000 numbers, got 1001 values"), std::string::npos)
      << too_long.output;
  std::ofstream(dir + "/bad.csv") << "hs_m/tz_s,5\n1,x\n";
  const GspOutcome scatter = run({"--scatter", dir + "/bad.csv", "--hs", "1", "--tp", "8", "--headings", "180"});
  EXPECT_EQ(scatter.exit_code, 2);
  EXPECT_NE(scatter.output.find("bad.csv:2: column 2: an occurrence must be a number >= 0"), std::string::npos)
      << scatter.output;
}

// The M600 on the deck from flags and from a grid file alike, its outcomes
// naming stage 2 only; what only the lab has is refused, naming the flag.
TEST(OperabilityCli, TheUpperStageOnTheDeck) {
  const std::string dir = scratch("deck");
  const std::vector<std::string> deck{"operability", "--mounting", "deck", "--hs",       "0.25,2", "--tp",
                                      "8",           "--headings", "180",  "--duration", "3",      "--no-plots"};
  std::vector<std::string> flags = deck;
  flags.insert(flags.end(), {"--lever-arm", "-40,0,6", "--out", dir + "/flags"});
  const GspOutcome run = runGsp(GSP_EXE, flags);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("deck at -40, 0, 6 m, computed-torque"), std::string::npos) << run.output;
  const std::string csv = read(dir + "/flags/cases.csv");
  EXPECT_NE(csv.find("workable"), std::string::npos) << csv;
  EXPECT_NE(csv.find("stage 2 leg"), std::string::npos) << "Hs 2 m puts a leg past its stroke: " << csv;
  EXPECT_EQ(csv.find("stage 1"), std::string::npos) << csv;

  std::ofstream(dir + "/grid.toml") << "[grid]\nhs = [0.25, 2]\ntp = [8]\nheadings = [180]\nduration = 3\n"
                                       "[case]\nmounting = \"deck\"\nlever_arm = [-40, 0, 6]\n";
  const GspOutcome file = runGsp(
      GSP_EXE, {"operability", "--grid", dir + "/grid.toml", "--out", dir + "/file", "--no-plots", "--jobs", "1"});
  ASSERT_EQ(file.exit_code, 0) << file.output;
  EXPECT_EQ(read(dir + "/file/cases.csv"), csv);

  const auto refused = [&](std::vector<std::string> extra, const std::string& message) {
    std::vector<std::string> args = deck;
    args.insert(args.end(), {"--out", dir + "/refused"});
    args.insert(args.end(), extra.begin(), extra.end());
    const GspOutcome r = runGsp(GSP_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  };
  refused({"--law", "paper-decoupled"}, "--law: paper-decoupled puts stage 2 on a still base");
  refused({"--scale", "0.5"}, "--scale: on the deck the ship's own motion moves the base");
  refused({"--lower", "M600"}, "--lower: on the deck there is no lower stage");
  refused({"--lever-arm", "0,0,900"}, "--lever-arm: must be in [-500, 500] m, got 900");
  refused({"--lever-arm", "0,0"}, "--lever-arm: expected 3 numbers, x,y,z (m), got 2 values");
  std::ofstream(dir + "/far.toml") << "[case]\nmounting = \"deck\"\nlever_arm = [0, 0, 900]\n";
  const GspOutcome far = runGsp(GSP_EXE, {"operability", "--grid", dir + "/far.toml", "--out", dir + "/far"});
  EXPECT_EQ(far.exit_code, 2) << far.output;
  EXPECT_NE(far.output.find("far.toml:3:1: case.lever_arm: must be in [-500, 500] m, got 900"), std::string::npos)
      << far.output;
  // What only the lab has, written in a grid file: blamed at its line.
  std::ofstream(dir + "/decoupled.toml") << "[case]\nmounting = \"deck\"\nlaw = \"paper-decoupled\"\n";
  const GspOutcome decoupled =
      runGsp(GSP_EXE, {"operability", "--grid", dir + "/decoupled.toml", "--out", dir + "/decoupled"});
  EXPECT_EQ(decoupled.exit_code, 2) << decoupled.output;
  EXPECT_NE(decoupled.output.find("decoupled.toml:3:1: case.law: paper-decoupled puts stage 2 on a still base"),
            std::string::npos)
      << decoupled.output;
}

}  // namespace
