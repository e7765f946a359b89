// gsp simulate's reference and provenance, as a user meets them: one
// reference for every law (whichever runs are selected), a result for every
// law where the sea is too much for one of them, and beside each run's
// metrics what produced it, down to the robots' and the motion's content
// hashes; the scenario written with the results repeats them exactly.
#include "gsp_process.h"
#include "scratch_files.h"

#include "gsp/content_hash.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using gsp::test::GspOutcome;
using gsp::test::runGsp;

std::string scratch(const std::string& name) {
  return gsp::test::scratchDirectory("gsp_reference_provenance_cli", name);
}

std::string read(const std::string& path) { return gsp::test::readFile(path); }

nlohmann::json json_file(const std::string& path) { return nlohmann::json::parse(read(path)); }

GspOutcome simulate(const std::string& out, std::vector<std::string> args) {
  std::vector<std::string> all{"simulate", "--out", out, "--no-plots"};
  all.insert(all.end(), args.begin(), args.end());
  return runGsp(GSP_EXE, all);
}

// The p1_ref columns (2..7 after t) of a time series, row by row.
std::vector<std::string> reference_columns(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(read(csv));
  for (std::string line; std::getline(in, line);) {
    size_t from = 0;
    for (int comma = 0; comma < 7; ++comma)
      from = line.find(',', from) + 1;
    size_t to = from;
    for (int comma = 0; comma < 6; ++comma)
      to = line.find(',', to) + 1;
    rows.push_back(line.substr(from, to - from));
  }
  return rows;
}

TEST(ReferenceProvenanceCli, EveryLawGetsTheSameReferenceWhicheverRunsAreSelected) {
  const std::string all = scratch("all"), one = scratch("one");
  const GspOutcome a = simulate(all + "/out", {"--duration", "4"});
  const GspOutcome b = simulate(one + "/out", {"--duration", "4", "--runs", "computed-torque"});
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(read(all + "/out/computed-torque/metrics.json"), read(one + "/out/computed-torque/metrics.json"));
  EXPECT_EQ(read(all + "/out/computed-torque/time_series.csv"), read(one + "/out/computed-torque/time_series.csv"));
  // Row by row while each run lasts (the paper's law on the coupled plant
  // may reach a limit first).
  const auto ct = reference_columns(all + "/out/computed-torque/time_series.csv");
  for (const char* run : {"paper", "paper-decoupled"}) {
    SCOPED_TRACE(run);
    const auto other = reference_columns(all + "/out/" + run + "/time_series.csv");
    ASSERT_GT(other.size(), 10u);
    ASSERT_LE(other.size(), ct.size());
    EXPECT_TRUE(std::equal(other.begin(), other.end(), ct.begin()));
  }
}

// Sea state 6 in beam seas rolls the ship 17 deg: no stage reproduces it at
// full scale, and the paper's law on the coupled plant, which sags 12 cm,
// has no room left; each law still ends with its result.
TEST(ReferenceProvenanceCli, BeamSeasInSeaState6EndWithAResultForEveryLaw) {
  const std::string dir = scratch("beam");
  const GspOutcome o = simulate(dir + "/out", {"--heading", "90"});
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("plate 1's reference: translations x 0.0"), std::string::npos) << o.output;
  for (const char* run : {"paper-decoupled", "paper", "computed-torque"}) {
    SCOPED_TRACE(run);
    const auto metrics = json_file(dir + "/out/" + run + "/metrics.json");
    const std::string status = metrics.at("status");
    EXPECT_TRUE(status == "workable" || status == "not workable") << status;
    EXPECT_EQ(status == "not workable", metrics.contains("limit"));
  }
  EXPECT_EQ(json_file(dir + "/out/computed-torque/metrics.json").at("status"), "workable");
}

TEST(ReferenceProvenanceCli, TheProvenanceNamesTheRobotsMotionScaleAndBuild) {
  const std::string dir = scratch("provenance");
  const std::string upper = dir + "/my_m600.toml";
  std::filesystem::copy_file(std::string(GSP_SOURCE_DIR) + "/robots/M600.toml", upper);
  const GspOutcome o = simulate(dir + "/out", {"--duration", "1", "--runs", "computed-torque", "--upper", upper,
                                               "--seed", "7", "--heading", "150"});
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto p = json_file(dir + "/out/computed-torque/provenance.json");
  EXPECT_EQ(p.at("robots").at("upper").at("content"), gsp::sha256Text(read(upper)));
  EXPECT_EQ(p.at("robots").at("upper").at("source"), upper);
  EXPECT_EQ(p.at("robots").at("lower").at("content"),
            gsp::sha256Text(read(std::string(GSP_SOURCE_DIR) + "/robots/E1500.toml")));
  EXPECT_EQ(p.at("motion").at("seed"), 7);
  EXPECT_DOUBLE_EQ(p.at("motion").at("heading_deg").get<double>(), 150);
  EXPECT_EQ(p.at("scenario").at("sea").at("seed"), 7);
  EXPECT_EQ(p.at("run").at("key"), "computed-torque");

  const GspOutcome version = runGsp(GSP_EXE, {"--version"});
  const std::string kernels = p.at("produced_by").at("kernels");
  EXPECT_NE(version.output.find("kernels: " + kernels), std::string::npos) << version.output;
  EXPECT_NE(version.output.find("gsp " + p.at("produced_by").at("gsp").get<std::string>()), std::string::npos);

  // The scales are the ones printed, and below 1 only with the reason.
  const auto& r = p.at("reference");
  const double ts = r.at("translation_scale"), rs = r.at("rotation_scale");
  EXPECT_EQ(ts, rs);  // both fitted: one common scale
  char printed[64];
  std::snprintf(printed, sizeof printed, "translations x %.4f, rotations x %.4f", ts, rs);
  EXPECT_NE(o.output.find(printed), std::string::npos) << o.output;
  EXPECT_LT(ts, 1);
  EXPECT_TRUE(r.contains("full_scale_limit"));
  EXPECT_NEAR(r.at("reference_peak_about_home").at("heave_m").get<double>(),
              ts * r.at("motion_peak").at("heave_m").get<double>(), 1e-15);
}

TEST(ReferenceProvenanceCli, ARecordedMotionIsNamedByItsContent) {
  const std::string dir = scratch("recorded");
  std::ostringstream csv;
  csv << "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n";
  for (int k = 0; k <= 30; ++k)
    csv << 0.1 * k << ",0,0," << 0.001 * k << ",0,0,0\n";
  const std::string motion = dir + "/motion.csv";
  std::ofstream(motion) << csv.str();
  const GspOutcome o = simulate(dir + "/out", {"--duration", "2", "--runs", "computed-torque", "--motion", motion});
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto p = json_file(dir + "/out/computed-torque/provenance.json");
  EXPECT_EQ(p.at("motion").at("kind"), "recorded");
  EXPECT_EQ(p.at("motion").at("content"), gsp::sha256Text(csv.str()));
  EXPECT_EQ(p.at("reference").at("translation_scale"), 1.0) << "a small motion is reproduced at full scale";
  EXPECT_FALSE(p.at("reference").contains("full_scale_limit"));
}

TEST(ReferenceProvenanceCli, TheScenarioWrittenWithTheResultsRepeatsThem) {
  const std::string dir = scratch("repeat");
  const GspOutcome first =
      simulate(dir + "/first", {"--duration", "2", "--kp", "20000", "--scale", "0.1,auto", "--encoder-noise",
                                "1e-7,2e-7", "--latency", "0.0007", "--seed", "3"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const GspOutcome again = simulate(dir + "/again", {"--scenario", dir + "/first/scenario.toml"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  for (const char* run : {"paper-decoupled", "paper", "computed-torque"}) {
    SCOPED_TRACE(run);
    EXPECT_EQ(read(dir + "/first/" + run + "/metrics.json"), read(dir + "/again/" + run + "/metrics.json"));
    EXPECT_EQ(read(dir + "/first/" + run + "/time_series.csv"), read(dir + "/again/" + run + "/time_series.csv"));
  }
}

}  // namespace
