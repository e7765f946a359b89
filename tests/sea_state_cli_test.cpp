// The vessel and the screening as a user meets them: --vessel on gsp
// ship-motion, simulate and operability, the refusals (exit 2, the file,
// line and field), an operability sweep screened over every bin of the
// North Atlantic whose workability the stroke sizing repeats, and --method
// auto deciding a high sea by the screening and a low one by its run.
#include "run_command.h"
#include "scratch_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gsp::test {
namespace {

using ::testing::HasSubstr;

const std::string kGsp = GSP_EXE;
const std::string kSource = GSP_SOURCE_DIR;
const std::string kSemisub = kSource + "/vessels/mss_semisub/semisub.toml";
const std::string kAtlantic = kSource + "/scatter/north_atlantic_iacs34.csv";

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');)
      f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

std::string fmt_percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

TEST(SeaStateCli, ShipMotionThroughAVesselsTable) {
  const std::string dir = scratchDirectory("SeaStateCli", "ship_motion");
  const CommandOutcome r = runCommand(kGsp + " ship-motion --vessel " + kSemisub +
                                      " --hs 2 --tp 9 --heading 150 --duration 100 --step 0.5 --out " + dir + "/m.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("MSS semisubmersible (115 x 80 m), RAOs from"));
  EXPECT_THAT(readFile(dir + "/m.csv"), HasSubstr("; MSS semisubmersible"));
}

TEST(SeaStateCli, BadVesselsAreRefused) {
  const std::string dir = scratchDirectory("SeaStateCli", "bad");
  // A .4 alone, a particular of the closed-form ship beside a vessel, a CSV
  // table without its yaw columns.
  CommandOutcome r = runCommand(kGsp + " ship-motion --vessel " + kSource + "/vessels/mss_semisub/semisub.4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("does not say its length scale"));
  r = runCommand(kGsp + " ship-motion --vessel " + kSemisub + " --length 100");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("ship.length is the closed-form ship's"));
  std::ofstream(dir + "/t.csv") << "# phase_convention: lead\n# heading_convention: towards\n"
                                   "# translation_unit: m/m\n# rotation_unit: rad/m\n# reference_point: 0, 0, 0\n"
                                   "period_s,heading_deg,surge_amp,surge_phase_deg,sway_amp,sway_phase_deg,heave_amp,"
                                   "heave_phase_deg,roll_amp,roll_phase_deg,pitch_amp,pitch_phase_deg\n";
  r = runCommand(kGsp + " simulate --vessel " + dir + "/t.csv --duration 1 --out " + dir + "/run");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir + "/t.csv:6: header: column yaw_amp is missing"));
  r = runCommand(kGsp + " operability --bins --method screen --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("name it (--scatter)"));
  r = runCommand(kGsp + " operability --sea-duration 10 --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--sea-duration"));
}

TEST(SeaStateCli, SimulateOnTheSemisubsDeck) {
  const std::string dir = scratchDirectory("SeaStateCli", "simulate");
  const CommandOutcome r = runCommand(kGsp + " simulate --mounting deck --lever-arm 0,0,10.5 --vessel " + kSemisub +
                                      " --hs 1 --tp 8 --duration 1 --runs computed-torque --no-plots --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string provenance = readFile(dir + "/computed-torque/provenance.json");
  EXPECT_THAT(provenance, HasSubstr("\"name\": \"MSS semisubmersible\""));
  EXPECT_THAT(provenance, HasSubstr("\"content\": \"sha256:"));
  EXPECT_THAT(readFile(dir + "/scenario.toml"), HasSubstr("semisub.toml"));
}

TEST(SeaStateCli, ScreenedNorthAtlanticAndTheStrokeItNeeds) {
  const std::string dir = scratchDirectory("SeaStateCli", "screen");
  const CommandOutcome r = runCommand(
      kGsp + " operability --mounting deck --lever-arm 0,0,10.5 --vessel " + kSemisub + " --scatter " + kAtlantic +
      " --bins --method screen --headings 180,90 --size --max-leg-speed 2 --no-plots --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("612 cases (17 Hs x 18 Tp x 2 headings x 1 seeds), screened over 3 h"));
  const auto cases = csv_rows(readFile(dir + "/cases.csv"));
  ASSERT_EQ(cases.size(), 613u);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cases[0].begin(), cases[0].end(), name) - cases[0].begin());
  };
  for (std::size_t k = 1; k < cases.size(); ++k)
    EXPECT_EQ(cases[k][column("method")], "screened") << k;
  // The sweep's workability (each bin by its own case, through the scatter
  // diagram's mapping) is the sizing's at today's stroke (its own bins).
  const auto workability = csv_rows(readFile(dir + "/workability.csv"));
  const auto needed = csv_rows(readFile(dir + "/stroke_needed.csv"));
  ASSERT_EQ(workability.size(), 3u);
  ASSERT_EQ(needed.size(), 3u);
  const auto stroke = csv_rows(readFile(dir + "/stroke.csv"));
  for (int h = 1; h <= 2; ++h) {
    EXPECT_EQ(workability[h][0], needed[h][0]);
    // At the needed stroke (where finite) the curve reaches the target.
    const double f = std::stod(needed[h][3]);
    if (!std::isfinite(f)) continue;
    for (std::size_t k = 1; k < stroke.size(); ++k)
      if (std::stod(stroke[k][1]) >= f) {
        EXPECT_GE(std::stod(stroke[k][1 + h]), 90.0) << h;
        break;
      }
  }
  EXPECT_THAT(r.output, HasSubstr("% workable today"));
  // Today's workability printed by the sizing equals the sweep's.
  for (int h = 1; h <= 2; ++h) {
    const double sweep = std::stod(workability[h][1]);
    EXPECT_THAT(r.output, HasSubstr(fmt_percent(sweep) + " % workable today"));
  }
}

TEST(SeaStateCli, AutoScreensOutTheHighSeaAndRunsTheLowOne) {
  const std::string dir = scratchDirectory("SeaStateCli", "auto");
  const CommandOutcome r = runCommand(kGsp +
                                      " operability --mounting deck --lever-arm 0,0,10.5 --hs 0.3,6 --tp 9 "
                                      "--headings 180 --duration 1 --method auto --no-plots --out " +
                                      dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto cases = csv_rows(readFile(dir + "/cases.csv"));
  ASSERT_EQ(cases.size(), 3u);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cases[0].begin(), cases[0].end(), name) - cases[0].begin());
  };
  EXPECT_EQ(cases[1][column("method")], "simulated");
  EXPECT_GT(std::stod(cases[1][column("simulated_s")]), 0.0);
  EXPECT_LT(std::stod(cases[1][column("screened_use")]), 1.2);
  EXPECT_GT(std::stod(cases[1][column("screened_use")]), 0.0);
  EXPECT_EQ(cases[2][column("method")], "screened");
  EXPECT_GT(std::stod(cases[2][column("screened_use")]), 1.2);
  EXPECT_EQ(cases[2][column("limit")], "reference");
  EXPECT_THAT(r.output, HasSubstr("ref*"));
}

}  // namespace
}  // namespace gsp::test
