// The replay page's writer and its run-folder reader, as a user meets them:
// names escaped for HTML, the samples decimated as documented, gsp simulate
// writing replay.html (listed in its manifest) unless --no-replay, and gsp
// replay refusing what is not a run, a malformed or changed run, and a file
// it did not write, naming the file, the line or key and the reason. The page
// in a browser is tests/replay_browser_test.py (label browser).
#include "gsp_process.h"
#include "scratch_files.h"

#include "replay_page.h"
#include "replay_scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using gsp::test::GspOutcome;
using gsp::test::runGsp;

std::string scratch(const std::string& name) { return gsp::test::scratchDirectory("gsp_replay_page", name); }
std::string read(const std::string& path) { return gsp::test::readFile(path); }
void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A short run of one law, once per test process; each test copies it. CTest
// runs each test in a process of its own, two at a time: the folder is the
// test's own, or two processes write one folder at once.
const std::string& run_once() {
  static const std::string out = [] {
    const std::string dir =
        scratch(std::string("run-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const GspOutcome r =
        runGsp(GSP_EXE, {"simulate", "--out", dir, "--no-plots", "--duration", "2", "--runs", "computed-torque"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir;
  }();
  return out;
}

std::string copy_of_run(const std::string& name) {
  const std::string dir = scratch(name);
  fs::remove_all(dir);
  fs::copy(run_once(), dir, fs::copy_options::recursive);
  return dir;
}

gsp::replay::ReplayScene small_scene() {
  gsp::replay::ReplayScene s;
  s.label = "a run";
  s.setting = "a sea";
  for (int i = 0; i < 6; ++i) {
    s.lower.base_joints[i] = s.upper.base_joints[i] = Eigen::Vector3d(std::cos(i), std::sin(i), 0);
    s.lower.plate_joints[i] = s.upper.plate_joints[i] = Eigen::Vector3d(0.5 * std::cos(i), 0.5 * std::sin(i), 0);
  }
  s.samples.resize(3);
  for (size_t k = 0; k < 3; ++k)
    s.samples[k].t = 0.1 * static_cast<double>(k);
  return s;
}

TEST(ReplayPage, NamesAndTitlesAreEscapedSoThatARobotNamedScriptIsText) {
  EXPECT_EQ(gsp::replay::htmlEscaped("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
  gsp::replay::ReplayScene s = small_scene();
  s.upper.name = "</script><script>alert(1)</script>";
  s.label = "<b>law</b>";
  const std::string page = gsp::replay::replayPage(s);
  EXPECT_FALSE(has(page, "<script>alert(1)")) << "the robot's name ends the data block";
  EXPECT_FALSE(has(page, "<b>law</b>"));
  EXPECT_TRUE(has(page, "\\u003c/script\\u003e\\u003cscript\\u003ealert(1)")) << "the name as JSON text";
  EXPECT_TRUE(has(page, "<title>gsp replay: &lt;b&gt;law&lt;/b&gt; (a sea)</title>"));
  EXPECT_TRUE(has(page, "three.js r111")) << "the page names the three.js it embeds";
  EXPECT_FALSE(has(page, "@GSP_")) << "a placeholder left";
}

TEST(ReplayPage, TheSamplesAreDecimatedToAtMostFiftyASecondAndThirtyThousandInAll) {
  using gsp::replay::replayStride;
  EXPECT_EQ(replayStride(60, 0.01), 2);     // the main job: 100 Hz rows, 50 Hz shown
  EXPECT_EQ(replayStride(3600, 0.01), 12);  // an hour: 30,000 samples
  EXPECT_EQ(replayStride(60, 0.1), 1);      // rows slower than 50 Hz: all of them
  EXPECT_EQ(replayStride(864000, 0.01), 2880);
  EXPECT_LE(3600 / (0.01 * replayStride(3600, 0.01)), gsp::replay::kMaxReplaySamples);
}

TEST(ReplayPage, SimulateWritesItIntoEachRunFolderAndListsItUnlessNoReplay) {
  const std::string dir = run_once();
  const std::string page = read(dir + "/computed-torque/replay.html");
  EXPECT_TRUE(has(page, "<meta name=\"generator\" content=\"gsp replay\">"));
  EXPECT_FALSE(has(page, "src=\"http")) << "no remote script";
  const nlohmann::json manifest = nlohmann::json::parse(read(dir + "/gsp-manifest.json"));
  EXPECT_NE(std::find(manifest["files"].begin(), manifest["files"].end(), "computed-torque/replay.html"),
            manifest["files"].end())
      << manifest.dump();
  // gsp replay writes the same page from the folder.
  const std::string again = scratch("again") + "/page.html";
  const GspOutcome r = runGsp(GSP_EXE, {"replay", dir + "/computed-torque", "--output", again});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(again), page);

  const std::string none = scratch("none");
  const GspOutcome n = runGsp(GSP_EXE, {"simulate", "--out", none, "--no-plots", "--no-replay", "--duration", "1",
                                        "--runs", "computed-torque"});
  ASSERT_EQ(n.exit_code, 0) << n.output;
  EXPECT_FALSE(fs::exists(none + "/computed-torque/replay.html"));
}

TEST(ReplayPage, AFolderThatIsNotARunIsRefusedNamingWhatItLacks) {
  const GspOutcome r = runGsp(GSP_EXE, {"replay", run_once()});  // the --out folder, not a run's
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "not a run folder of gsp simulate: it has no time_series.csv")) << r.output;
  const GspOutcome missing = runGsp(GSP_EXE, {"replay", scratch("missing") + "/no-such-folder"});
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_TRUE(has(missing.output, "not a directory")) << missing.output;
}

TEST(ReplayPage, ATimeSeriesCutShortIsDrawnToItsLastWholeRowWithAWarning) {
  const std::string dir = copy_of_run("cut") + "/computed-torque";
  std::string csv = read(dir + "/time_series.csv");
  csv.resize(csv.size() - 40);  // the last row loses its end
  write(dir + "/time_series.csv", csv);
  const GspOutcome r = runGsp(GSP_EXE, {"replay", dir});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "time_series.csv: line 202: cut short (no end of line)")) << r.output;
}

TEST(ReplayPage, AMalformedTimeSeriesIsRefusedNamingTheLineAndColumn) {
  const std::string dir = copy_of_run("malformed") + "/computed-torque";
  const std::string csv = read(dir + "/time_series.csv");
  // Row 3 (line 4): its second field is not a number.
  size_t line4 = 0;
  for (int i = 0; i < 3; ++i)
    line4 = csv.find('\n', line4) + 1;
  const size_t comma = csv.find(',', line4);
  write(dir + "/time_series.csv", csv.substr(0, comma + 1) + "x" + csv.substr(csv.find(',', comma + 1)));
  const GspOutcome bad = runGsp(GSP_EXE, {"replay", dir});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(has(bad.output, "time_series.csv: line 4, column 2 (p1_x_m): \"x\" is not a number")) << bad.output;
  // A row with fewer fields than the header.
  write(dir + "/time_series.csv",
        csv.substr(0, csv.find('\n', line4)) + ",1\n" + csv.substr(csv.find('\n', line4) + 1));
  const GspOutcome wide = runGsp(GSP_EXE, {"replay", dir});
  EXPECT_EQ(wide.exit_code, 2) << wide.output;
  const auto width = std::count(csv.begin(), csv.begin() + static_cast<long>(csv.find('\n')), ',') + 1;
  EXPECT_TRUE(has(wide.output,
                  "line 4: " + std::to_string(width + 1) + " fields where the header has " + std::to_string(width)))
      << wide.output;
  // A header without the poses.
  write(dir + "/time_series.csv", "t_s,x\n0,1\n");
  const GspOutcome header = runGsp(GSP_EXE, {"replay", dir});
  EXPECT_EQ(header.exit_code, 2) << header.output;
  EXPECT_TRUE(has(header.output, "time_series.csv: line 1: no column p1_x_m")) << header.output;
}

TEST(ReplayPage, ARunWhoseRobotFileChangedSinceIsRefused) {
  const std::string dir = scratch("changed");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string robot = dir + "/my_m600.toml";
  fs::copy_file(std::string(GSP_SOURCE_DIR) + "/robots/M600.toml", robot);
  const GspOutcome run = runGsp(GSP_EXE, {"simulate", "--out", dir + "/out", "--no-plots", "--duration", "1", "--runs",
                                          "computed-torque", "--upper", robot});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir + "/out/computed-torque/replay.html"));
  write(robot, read(robot) + "# changed after the run\n");
  const GspOutcome r = runGsp(GSP_EXE, {"replay", dir + "/out/computed-torque", "--output", dir + "/page.html"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "my_m600.toml: changed since the run: its content hash is not")) << r.output;
  EXPECT_TRUE(has(r.output, "provenance.json's robots.upper.content")) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/page.html"));
}

TEST(ReplayPage, AFileThatIsNotAReplayPageIsNeverReplaced) {
  const std::string dir = copy_of_run("mine") + "/computed-torque";
  write(dir + "/replay.html", "my own notes\n");
  const GspOutcome r = runGsp(GSP_EXE, {"replay", dir});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "replay.html: exists and is not a replay page gsp wrote: not replaced")) << r.output;
  EXPECT_EQ(read(dir + "/replay.html"), "my own notes\n");
}

TEST(ReplayPage, ARobotNamedScriptRendersAsText) {
  const std::string dir = scratch("script");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = read(std::string(GSP_SOURCE_DIR) + "/robots/M600.toml");
  text.replace(text.find("name = \"M600\""), 13, "name = \"</script><script>alert(1)</script>\"");
  write(dir + "/m600.toml", text);
  const GspOutcome run = runGsp(GSP_EXE, {"simulate", "--out", dir + "/out", "--no-plots", "--duration", "1", "--runs",
                                          "computed-torque", "--upper", dir + "/m600.toml"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = read(dir + "/out/computed-torque/replay.html");
  EXPECT_FALSE(has(page, "<script>alert(1)"));
  EXPECT_TRUE(has(page, "\\u003c/script\\u003e\\u003cscript\\u003ealert(1)\\u003c/script\\u003e"));
}

}  // namespace

namespace {

TEST(ReplayPage, OneCaseOfAnOperabilitySweepIsReplayable) {
  const std::string dir = scratch("operability");
  fs::remove_all(dir);
  const std::vector<std::string> sweep{
      "operability", "--mounting", "deck", "--lever-arm", "0,0,10.5", "--hs",       "1,2",   "--tp",
      "8",           "--headings", "180",  "--duration",  "2",        "--no-plots", "--out", dir};
  std::vector<std::string> args = sweep;
  args.insert(args.end(), {"--replay", "1"});
  const GspOutcome r = runGsp(GSP_EXE, args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "case 1 (Hs 2 m, Tp 8 s, heading 180 deg, seed 1)")) << r.output;
  const std::string page = read(dir + "/case-1/computed-torque/replay.html");
  EXPECT_TRUE(has(page, "\"mounting\":\"deck\"")) << "the deck stack's page";
  args = sweep;
  args.insert(args.end(), {"--replay", "2"});
  const GspOutcome beyond = runGsp(GSP_EXE, args);
  EXPECT_EQ(beyond.exit_code, 2) << beyond.output;
  EXPECT_TRUE(has(beyond.output, "--replay: the sweep's cases are 0 to 1 (cases.csv's case column), not 2"))
      << beyond.output;
}

}  // namespace
