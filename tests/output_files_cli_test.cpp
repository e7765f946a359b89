// What gsp writes and runs, tried as a hostile user would: shell and
// gnuplot syntax in paths and robot names runs nothing, control bytes never
// reach the terminal raw, a file that cannot be written is exit 3 naming it
// and the OS reason and is never listed (nor left half-written), a failed
// run's metrics say it failed, and --out's manifest lists every file written
// and lets a rerun remove exactly those.
#include "gsp_process.h"
#include "version.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace gsp::test {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  std::string dir = ::testing::TempDir() + "gsp_output_files_cli/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

GspOutcome gsp(const std::vector<std::string>& args, const std::string& cwd = "", long file_size_limit = 0) {
  GspRunOptions run;
  run.cwd = cwd;
  run.file_size_limit = file_size_limit;
  return runGsp(GSP_EXE, args, run);
}

std::vector<std::string> quick(const std::string& out, double duration = 1) {
  return {"simulate", "--out", out, "--runs", "computed-torque", "--no-plots", "--duration", std::to_string(duration)};
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped E1500 under another name.
std::string renamed_e1500(const std::string& dir, const std::string& toml_name) {
  std::string text = read(GSP_SOURCE_DIR "/robots/E1500.toml");
  const std::string key = "name = \"E1500\"";
  const size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, key.size(), "name = \"" + toml_name + "\"");
  std::string path = dir + "/renamed.toml";
  std::ofstream(path) << text;
  return path;
}

// Names in `dir` a reader could mistake for an output: temporaries are hidden.
std::vector<std::string> hidden_files(const std::string& dir) {
  std::vector<std::string> hidden;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') hidden.push_back(e.path().string());
  return hidden;
}

// The time as the message prints it.
std::string at_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "at t = %.3f s", t);
  return buf;
}

#define EXPECT_OUTPUT_HAS(outcome, text) \
  EXPECT_NE((outcome).output.find(text), std::string::npos) << "missing: " << (text) << "\n" << (outcome).output

TEST(OutputFilesCli, ShellAndGnuplotSyntaxInTheOutPathAndRobotNameRunNothing) {
  const std::string dir = scratch("shell");
  const std::string out = dir + "/x$(touch F)`touch G`'\"";
  const std::string robot = renamed_e1500(dir, "E`touch H`@x'1500");
  const GspOutcome o =
      gsp({"simulate", "--out", out, "--runs", "computed-torque", "--duration", "0.5", "--lower", robot}, dir);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::string run = out + "/computed-torque";
  for (const std::string& where : {dir, run})
    for (const char* name : {"F", "G", "H"})
      EXPECT_FALSE(fs::exists(where + "/" + name)) << where << "/" << name << " was created\n" << o.output;
  EXPECT_TRUE(fs::exists(run + "/metrics.json"));
  // The title is a single-quoted gnuplot string, the file names relative.
  const std::string script = read(run + "/plots.gp");
  EXPECT_NE(script.find("'computed torque, coupled plant: E`touch H`@x''1500 legs; sea state 6, "), std::string::npos)
      << script;
  EXPECT_EQ(script.find(out), std::string::npos) << script;
}

TEST(OutputFilesCli, ControlCharactersInARobotNameReachTheTerminalEscaped) {
  const std::string dir = scratch("control");
  const std::string robot = renamed_e1500(dir, "E\\u001b[31mRED");
  const GspOutcome o =
      gsp({"simulate", "--out", dir + "/out", "--runs", "computed-torque", "--duration", "0.5", "--lower", robot});
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(o.output.find('\x1b'), std::string::npos) << o.output;
  EXPECT_OUTPUT_HAS(o, "E\\x1b[31mRED");
}

TEST(OutputFilesCli, AWorkableRunsFilesAreListedAndNoTemporaryStays) {
  const std::string dir = scratch("ok");
  const GspOutcome o = gsp(quick(dir + "/out"));
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::string run = dir + "/out/computed-torque";
  const auto metrics = nlohmann::json::parse(read(run + "/metrics.json"));
  EXPECT_EQ(metrics.at("status"), "workable");
  EXPECT_FALSE(metrics.contains("limit"));
  EXPECT_TRUE(hidden_files(run).empty());
  EXPECT_TRUE(hidden_files(dir + "/out").empty());
  EXPECT_OUTPUT_HAS(o, "files:\n  " + dir + "/out/scenario.toml\n  " + run + "/time_series.csv\n  " + run +
                           "/metrics.json\n  " + run + "/provenance.json\n  " + run + "/replay.html\n  " + dir +
                           "/out/gsp-manifest.json\n");
}

// --out is a manifest (app/output_manifest.h): D/gsp-manifest.json lists
// what the last run wrote, and a rerun removes exactly that first.

// `args` run with stdout to a file of its own (stderr apart), and the files
// its "files:" list names.
struct ListedRun {
  GspOutcome outcome;
  std::vector<std::string> listed;
};
ListedRun gsp_listing(const std::vector<std::string>& args, const std::string& stdout_file) {
  std::ofstream(stdout_file).close();  // the child opens it for writing, it does not create it
  GspRunOptions run;
  run.stdout_path = stdout_file;
  ListedRun r{runGsp(GSP_EXE, args, run), {}};
  std::istringstream out(read(stdout_file));
  r.outcome.output += out.str();
  bool in_list = false;
  for (std::string line; std::getline(out, line);) {
    if (in_list && line.rfind("  ", 0) == 0) r.listed.push_back(line.substr(2));
    if (line == "files:") in_list = true;
    if (line.rfind("wall time", 0) == 0) in_list = false;
  }
  return r;
}

std::vector<std::string> quick_runs(const std::string& out, const std::string& runs) {
  return {"simulate", "--out", out, "--runs", runs, "--no-plots", "--duration", "0.5"};
}

std::vector<std::string> manifest_files(const std::string& out) {
  return nlohmann::json::parse(read(out + "/gsp-manifest.json")).at("files").get<std::vector<std::string>>();
}

void write_manifest(const std::string& out, const std::string& command, const std::vector<std::string>& files) {
  std::ofstream(out + "/gsp-manifest.json")
      << nlohmann::json{{"format", 1}, {"command", command}, {"gsp", "0.1.0"}, {"files", files}}.dump();
}

TEST(OutputManifestCli, EveryFileWrittenIsListedOnStdoutAndInTheManifest) {
  const std::string dir = scratch("manifest_listed"), out = dir + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/my_notes.txt") << "the user's own\n";
  // With the figures: the gnuplot script and its log are files written too.
  const ListedRun r =
      gsp_listing({"simulate", "--out", out, "--runs", "computed-torque", "--duration", "0.5"}, dir + "/stdout.txt");
  ASSERT_EQ(r.outcome.exit_code, 0) << r.outcome.output;
  const std::string run = out + "/computed-torque";
  for (const std::string& f :
       {run + "/plots.gp", run + "/plots.log", run + "/ship_motion.png", out + "/gsp-manifest.json"})
    EXPECT_NE(std::find(r.listed.begin(), r.listed.end(), f), r.listed.end()) << f << " not listed\n"
                                                                              << r.outcome.output;
  for (const std::string& f : r.listed)
    EXPECT_TRUE(fs::is_regular_file(f)) << f << " is listed but not there";
  std::vector<std::string> relative;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file() || e.path() == out + "/my_notes.txt") continue;
    EXPECT_NE(std::find(r.listed.begin(), r.listed.end(), e.path().string()), r.listed.end())
        << e.path() << " was written but not listed\n"
        << r.outcome.output;
  }
  for (const std::string& f : r.listed)
    relative.push_back(fs::path(f).lexically_relative(out).string());
  EXPECT_EQ(manifest_files(out), relative);
  const auto manifest = nlohmann::json::parse(read(out + "/gsp-manifest.json"));
  EXPECT_EQ(manifest.at("command"), "simulate");
  EXPECT_EQ(manifest.at("gsp"), gsp::studies::gspVersion());
  EXPECT_TRUE(fs::exists(out + "/my_notes.txt"));
}

TEST(OutputManifestCli, ARerunWithFewerRunsRemovesTheEarlierRunsFolderAndKeepsTheUsersFiles) {
  const std::string dir = scratch("manifest_rerun"), out = dir + "/out";
  const GspOutcome first = gsp(quick_runs(out, "paper-decoupled,computed-torque"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(out + "/paper-decoupled/metrics.json"));
  std::ofstream(out + "/my_notes.txt") << "the user's own\n";
  std::ofstream(out + "/computed-torque/my_plot.py") << "the user's own, in a run folder\n";
  const GspOutcome second = gsp(quick_runs(out, "computed-torque"));
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_FALSE(fs::exists(out + "/paper-decoupled")) << "the earlier run's folder stayed, looking current";
  EXPECT_TRUE(fs::exists(out + "/computed-torque/metrics.json"));
  EXPECT_EQ(read(out + "/my_notes.txt"), "the user's own\n");
  EXPECT_EQ(read(out + "/computed-torque/my_plot.py"), "the user's own, in a run folder\n");
  EXPECT_EQ(manifest_files(out),
            (std::vector<std::string>{"scenario.toml", "computed-torque/time_series.csv",
                                      "computed-torque/metrics.json", "computed-torque/provenance.json",
                                      "computed-torque/replay.html", "gsp-manifest.json"}));
}

TEST(OutputManifestCli, AnotherCommandsManifestIsRefusedAndNothingRemoved) {
  const std::string dir = scratch("manifest_other"), out = dir + "/out";
  fs::create_directories(out + "/computed-torque");
  std::ofstream(out + "/table.csv") << "operability's\n";
  std::ofstream(out + "/computed-torque/metrics.json") << "{}\n";
  write_manifest(out, "operability", {"table.csv", "computed-torque/metrics.json"});
  const std::string before = read(out + "/gsp-manifest.json");
  const GspOutcome o = gsp(quick_runs(out, "computed-torque"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o, out + "/gsp-manifest.json lists the outputs of gsp operability, not of gsp simulate");
  EXPECT_OUTPUT_HAS(o, "give --out another directory");
  EXPECT_EQ(read(out + "/table.csv"), "operability's\n");
  EXPECT_EQ(read(out + "/computed-torque/metrics.json"), "{}\n");
  EXPECT_EQ(read(out + "/gsp-manifest.json"), before);
  EXPECT_FALSE(fs::exists(out + "/scenario.toml"));
}

TEST(OutputManifestCli, AManifestThatDoesNotParseIsRefusedAndNothingRemoved) {
  const std::string dir = scratch("manifest_broken"), out = dir + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/scenario.toml") << "kept\n";
  std::ofstream(out + "/gsp-manifest.json") << "{\"format\": 1, \"files\": [\"scenario.toml\"";
  const GspOutcome o = gsp(quick_runs(out, "computed-torque"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o, out + "/gsp-manifest.json: not valid JSON");
  EXPECT_OUTPUT_HAS(o, "nothing was removed");
  EXPECT_EQ(read(out + "/scenario.toml"), "kept\n");
}

TEST(OutputManifestCli, AnEntryOutsideTheDirectoryIsRefusedAndTheFileThereUntouched) {
  const std::string dir = scratch("manifest_outside"), out = dir + "/out";
  fs::create_directories(out);
  const std::string outside = dir + "/outside.txt";
  for (const std::string& entry :
       {std::string("../outside.txt"), outside, std::string("computed-torque/../../outside.txt")}) {
    std::ofstream(outside) << "not gsp's\n";
    write_manifest(out, "simulate", {"scenario.toml", entry});
    const GspOutcome o = gsp(quick_runs(out, "computed-torque"));
    EXPECT_EQ(o.exit_code, 2) << entry << "\n" << o.output;
    EXPECT_OUTPUT_HAS(o, "lists \"" + entry + "\", which is not a file inside " + out);
    EXPECT_EQ(read(outside), "not gsp's\n") << entry;
  }
}

TEST(OutputManifestCli, ASymbolicLinkInTheListIsLeftAloneAndItsTargetUntouched) {
  const std::string dir = scratch("manifest_symlink"), out = dir + "/out";
  const GspOutcome first = gsp(quick_runs(out, "computed-torque"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string outside = dir + "/outside.txt";
  std::ofstream(outside) << "not gsp's\n";
  fs::create_directories(dir + "/elsewhere");
  std::ofstream(dir + "/elsewhere/figure.png") << "not gsp's either\n";
  // Links where the earlier run's files were: one to a file, one to a directory above an entry.
  fs::create_symlink(outside, out + "/computed-torque/old.png");
  fs::create_symlink(dir + "/elsewhere", out + "/linked");
  write_manifest(out, "simulate", {"scenario.toml", "computed-torque/old.png", "linked/figure.png"});
  const GspOutcome o = gsp(quick_runs(out, "computed-torque"));
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_OUTPUT_HAS(o, out + "/computed-torque/old.png is a symbolic link now");
  EXPECT_OUTPUT_HAS(o, out + "/linked is a symbolic link");
  EXPECT_EQ(read(outside), "not gsp's\n");
  EXPECT_EQ(read(dir + "/elsewhere/figure.png"), "not gsp's either\n");
  EXPECT_TRUE(fs::is_symlink(out + "/computed-torque/old.png"));
}

// Without a manifest, files where gsp simulate writes are an older gsp's
// outputs or the user's: refused rather than mixed with or removed.
TEST(OutputManifestCli, OutputsWithoutAManifestAreRefusedAndKept) {
  const std::string dir = scratch("manifest_none"), out = dir + "/out";
  fs::create_directories(out + "/paper");
  std::ofstream(out + "/paper/time_series.csv") << "an older gsp's\n";
  const GspOutcome o = gsp(quick_runs(out, "computed-torque"));
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o, out + " holds " + out + "/paper/time_series.csv but no gsp-manifest.json");
  EXPECT_OUTPUT_HAS(o, "remove the earlier outputs, or give --out another directory");
  EXPECT_EQ(read(out + "/paper/time_series.csv"), "an older gsp's\n");
  EXPECT_FALSE(fs::exists(out + "/gsp-manifest.json"));
  // A directory of the user's own files is no obstacle.
  fs::remove_all(out + "/paper");
  std::ofstream(out + "/README") << "the user's own\n";
  EXPECT_EQ(gsp(quick_runs(out, "computed-torque")).exit_code, 0);
  EXPECT_EQ(read(out + "/README"), "the user's own\n");
}

// A failed command (exit 3) still leaves the manifest of what it wrote.
TEST(OutputManifestCli, AFailedRunsManifestListsWhatItWrote) {
  const std::string dir = scratch("manifest_failed"), out = dir + "/out";
  fs::create_directories(out + "/computed-torque/metrics.json");  // a directory where the file goes
  const GspOutcome o = gsp(quick_runs(out, "computed-torque"));
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_EQ(manifest_files(out),
            (std::vector<std::string>{"scenario.toml", "computed-torque/time_series.csv", "gsp-manifest.json"}));
}

// A run that reaches a limit is a result: its metrics say which limit,
// where and when, and the command goes on (exit 0).
TEST(OutputFilesCli, ARunThatReachesALimitWritesItIntoItsMetrics) {
  const std::string dir = scratch("failed");
  // Computed torque fed 50 ms old measurements oscillates the M600 out of
  // its strokes within a fifth of a second.
  const GspOutcome o = gsp({"simulate", "--out", dir + "/out", "--runs", "computed-torque", "--no-plots", "--duration",
                            "2", "--state", "exact", "--delay", "0.05"});
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_OUTPUT_HAS(o, "computed torque, coupled plant: not workable: stage 2 leg ");
  const auto metrics = nlohmann::json::parse(read(dir + "/out/computed-torque/metrics.json"));
  EXPECT_EQ(metrics.at("status"), "not workable");
  const auto& limit = metrics.at("limit");
  EXPECT_EQ(limit.at("stage"), 2);
  EXPECT_GE(limit.at("leg").get<int>(), 1);
  EXPECT_LE(limit.at("leg").get<int>(), 6);
  EXPECT_TRUE(limit.at("code") == "leg_too_short" || limit.at("code") == "leg_too_long") << limit.dump();
  EXPECT_GT(std::abs(limit.at("value").get<double>() - limit.at("limit").get<double>()), 0);
  const double t = limit.at("time_s");
  EXPECT_GT(t, 0);
  EXPECT_LT(t, 2);
  EXPECT_OUTPUT_HAS(o, at_time(t));
  EXPECT_NE(metrics.at("limit").at("cause").get<std::string>().find("leg"), std::string::npos) << metrics.dump();
}

TEST(OutputFilesCli, AFileSizeLimitIsAWriteErrorThatLeavesNoPartialFile) {
  const std::string dir = scratch("fsize");
  const GspOutcome o = gsp(quick(dir + "/out", 5), "", 64 * 1024);
  const std::string run = dir + "/out/computed-torque";
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_OUTPUT_HAS(o, "cannot write " + run + "/time_series.csv: File too large");
  EXPECT_EQ(o.output.find("files:"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(run + "/time_series.csv"));
  EXPECT_TRUE(hidden_files(run).empty());
}

TEST(OutputFilesCli, MetricsThatCannotBeWrittenAreAnErrorAndNotListed) {
  const std::string dir = scratch("metrics");
  const std::string run = dir + "/out/computed-torque";
  fs::create_directories(run + "/metrics.json");  // a directory where the file goes
  const GspOutcome o = gsp(quick(dir + "/out"));
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_OUTPUT_HAS(o, "cannot write " + run + "/metrics.json: Is a directory");
  EXPECT_EQ(o.output.find("files:"), std::string::npos) << o.output;
  EXPECT_TRUE(hidden_files(run).empty());
}

// --out itself is checked before the run (an input: exit 2, hostile_input_cli_test);
// a run's own directory that cannot be made is a failure of the run.
TEST(OutputFilesCli, ARunDirectoryThatCannotBeMadeIsExit3NamingIt) {
  const std::string dir = scratch("not_a_directory");
  std::ofstream(dir + "/computed-torque") << "a file where the run's directory goes\n";
  const GspOutcome o = gsp(quick(dir));
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_OUTPUT_HAS(o, "cannot create the directory " + dir + "/computed-torque");
}

// Ended mid-run by a signal, gsp leaves no hidden temporary behind.
TEST(OutputFilesCli, AnInterruptedRunLeavesNoTemporary) {
  const std::string dir = scratch("interrupted");
  const std::string run = dir + "/out/computed-torque";
  std::vector<std::string> args{GSP_EXE};
  for (const std::string& a : quick(dir + "/out", 200))
    args.push_back(a);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ASSERT_GT(pid, 0);
  // Wait until the time series is being written, then interrupt. The wait
  // is long (a sanitizer build on a loaded machine plans slowly) but ends
  // as soon as the run does.
  bool writing = false, ended = false;
  int status = 0;
  for (int i = 0; i < 30000 && !writing && !ended; ++i) {
    writing = fs::exists(run) && !hidden_files(run).empty();
    ended = !writing && ::waitpid(pid, &status, WNOHANG) == pid;
    if (!writing && !ended) ::usleep(10000);
  }
  if (!ended) {
    ::kill(pid, SIGTERM);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  }
  ASSERT_TRUE(writing) << "the run never started its time series";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the interrupt: make it longer";
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(hidden_files(run).empty());
  EXPECT_FALSE(fs::exists(run + "/time_series.csv"));
}

TEST(OutputFilesCli, ShipMotionToAFullDiskIsExit3WithTheReason) {
  const GspOutcome o = gsp({"ship-motion", "--duration", "10", "--out", "/dev/full"});
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_OUTPUT_HAS(o, "cannot write /dev/full: No space left on device");
  struct stat st;
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device must be written, never replaced";
}

TEST(OutputFilesCli, ShipMotionUnderAFileSizeLimitKeepsTheOldFile) {
  const std::string dir = scratch("ship_fsize");
  const std::string path = dir + "/motion.csv";
  std::ofstream(path) << "old\n";
  const GspOutcome o = gsp({"ship-motion", "--duration", "600", "--out", path}, "", 16 * 1024);
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_OUTPUT_HAS(o, "cannot write " + path + ": File too large");
  EXPECT_EQ(read(path), "old\n");
  EXPECT_TRUE(hidden_files(dir).empty());
}

TEST(OutputFilesCli, ShipMotionWritesItsFileWhole) {
  const std::string dir = scratch("ship_ok");
  const std::string path = dir + "/motion.csv";
  const GspOutcome o = gsp({"ship-motion", "--duration", "10", "--out", path});
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::string text = read(path);
  EXPECT_EQ(text.rfind("# gsp ship-motion", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + 1001);  // comment, header, 0 to 10 s at 0.01 s
  EXPECT_TRUE(hidden_files(dir).empty());
}

// The memory of a run does not grow with its duration: 270 s (past the
// 2^18 samples a plan holds, so the reference is sampled as the run goes)
// peaks within a few MB of 10 s; holding the reference took 80 MB more.
TEST(OutputFilesCli, PeakMemoryDoesNotGrowWithTheDuration) {
#ifdef GSP_SANITIZED_BUILD
  GTEST_SKIP() << "peak memory under a sanitizer measures the sanitizer";
#endif
  const std::string dir = scratch("memory");
  const auto run = [&](double duration) {
    std::vector<std::string> args = quick(dir + "/out", duration);
    args.insert(args.end(), {"--output-period", "1"});
    const GspOutcome o = gsp(args);
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return o.max_rss_kb;
  };
  const long short_kb = run(10), long_kb = run(270);
  EXPECT_LT(long_kb, short_kb + 8 * 1024) << "10 s: " << short_kb << " kB, 270 s: " << long_kb << " kB";
}

}  // namespace
}  // namespace gsp::test
