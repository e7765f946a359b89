// gsp simulate with the M600 on the deck, as a user meets it: the deck's two
// runs, plate 2 over the mount, no stage 1 in the results, the scenario
// written repeating them; a sea too much for the stroke ends each run as a
// result; what only the lab has refused, naming the flag or the file's line.
#include "gsp_process.h"
#include "scratch_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using gsp::test::GspOutcome;
using gsp::test::runGsp;

std::string scratch(const std::string& name) { return gsp::test::scratchDirectory("gsp_deck_cli", name); }

std::string read(const std::string& path) { return gsp::test::readFile(path); }

nlohmann::json json_file(const std::string& path) { return nlohmann::json::parse(read(path)); }

GspOutcome simulate(const std::string& out, std::vector<std::string> args) {
  std::vector<std::string> all{"simulate", "--out", out, "--no-plots", "--duration", "3"};
  all.insert(all.end(), args.begin(), args.end());
  return runGsp(GSP_EXE, all);
}

TEST(DeckCli, TheUpperStageOnTheDeckRunsTheDecksTwoLawsAndHoldsPlateTwoOverTheMount) {
  const std::string dir = scratch("calm");
  const GspOutcome run = simulate(dir + "/a", {"--mounting", "deck", "--lever-arm", "0,0,10.5", "--sea-state", "3"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("M600 on the deck, its base at (0, 0, 10.5) m in the ship frame; plate 2 held at "
                            "(0.000, 0.000, 11.122) m"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("the deck moves with the ship's motion at full scale"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/a/paper-decoupled")) << "no still-base plant on the deck";
  for (const char* key : {"paper", "computed-torque"}) {
    const nlohmann::json metrics = json_file(dir + "/a/" + key + "/metrics.json");
    EXPECT_EQ(metrics["status"], "workable") << key;
    EXPECT_FALSE(metrics.contains("stage1")) << key;
    // On estimated state plate 2 is wrong by what the motion reference unit
    // gets wrong of the deck (mm here; tests/mru_test.cpp).
    EXPECT_LT(metrics["stage2"]["max_position_error_m"].get<double>(), 0.02) << key;
    const nlohmann::json provenance = json_file(dir + "/a/" + key + "/provenance.json");
    EXPECT_EQ(provenance["robots"]["mounting"], "deck");
    EXPECT_EQ(provenance["robots"]["lever_arm_m"], nlohmann::json::array({0.0, 0.0, 10.5}));
    EXPECT_FALSE(provenance["robots"].contains("lower"));
  }
  // The scenario written beside the results repeats them byte for byte.
  const GspOutcome again =
      runGsp(GSP_EXE, {"simulate", "--scenario", dir + "/a/scenario.toml", "--out", dir + "/b", "--no-plots"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  for (const char* file : {"paper/time_series.csv", "computed-torque/metrics.json"})
    EXPECT_EQ(read(dir + "/a/" + file), read(dir + "/b/" + file)) << file;
}

TEST(DeckCli, ASeaTooMuchForTheStrokeEndsEachRunAsAResult) {
  const std::string dir = scratch("rough");
  const GspOutcome run = simulate(dir, {"--mounting", "deck"});  // sea state 6
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("on the deck the ship's motion asks more than stage 2's strokes"), std::string::npos)
      << run.output;
  for (const char* key : {"paper", "computed-torque"}) {
    const nlohmann::json metrics = json_file(dir + "/" + key + "/metrics.json");
    EXPECT_EQ(metrics["status"], "not workable") << key;
    EXPECT_EQ(metrics["limit"]["stage"], 2) << key;
  }
}

TEST(DeckCli, WhatOnlyTheLabHasIsRefused) {
  const std::string dir = scratch("refused");
  const auto refused = [&](std::vector<std::string> extra, const std::string& message) {
    std::vector<std::string> args{"--mounting", "deck"};
    args.insert(args.end(), extra.begin(), extra.end());
    const GspOutcome r = simulate(dir + "/out", args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  };
  refused({"--runs", "paper-decoupled"}, "--runs: paper-decoupled puts stage 2 on a still base");
  refused({"--scale", "0.5"}, "--scale: on the deck the ship's own motion moves the base: no scale");
  refused({"--lower", "M600"}, "--lower: on the deck there is no lower stage");
  refused({"--lever-arm", "0,0,600"}, "--lever-arm: must be in [-500, 500] m, got 600");
  refused({"--lever-arm", "0,0"}, "--lever-arm: expected 3 numbers, x,y,z (m), got 2 values");

  std::ofstream(dir + "/deck.toml") << "[robots]\nmounting = \"deck\"\n[control]\nruns = [\"paper-decoupled\"]\n";
  const GspOutcome file = runGsp(GSP_EXE, {"simulate", "--scenario", dir + "/deck.toml", "--out", dir + "/out"});
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find("deck.toml:4:1: control.runs: paper-decoupled puts stage 2 on a still base"),
            std::string::npos)
      << file.output;
  std::ofstream(dir + "/where.toml") << "[robots]\nmounting = \"ship\"\n";
  const GspOutcome where = runGsp(GSP_EXE, {"simulate", "--scenario", dir + "/where.toml", "--out", dir + "/out"});
  EXPECT_EQ(where.exit_code, 2) << where.output;
  EXPECT_NE(where.output.find("where.toml:2:1: robots.mounting: expected \"lab\" or \"deck\", got \"ship\""),
            std::string::npos)
      << where.output;
}

TEST(DeckCli, TheMotionReferenceUnitsFlagsSetWhatTheControllerSeesOfTheDeck) {
  // A unit without noise or bias and with its heave filter's corner far
  // below the sea leaves plate 2 within 0.08 mm in 3 s of sea state 3 (the
  // encoders' share); the default unit, 6 mm (1.8 mm of it the heave
  // filter's start-up). Its flags apply on the deck, on estimated state.
  const std::string dir = scratch("unit");
  const std::vector<std::string> deck{"--mounting",  "deck", "--lever-arm", "0,0,10.5",
                                      "--sea-state", "3",    "--runs",      "computed-torque"};
  std::vector<std::string> ideal = deck;
  for (const char* flag : {"--mru-angle-noise", "--mru-rate-noise", "--mru-rate-bias", "--mru-acceleration-noise"})
    ideal.insert(ideal.end(), {flag, "0"});
  ideal.insert(ideal.end(), {"--mru-heave-period", "100000"});
  ASSERT_EQ(simulate(dir + "/ideal", ideal).exit_code, 0);
  ASSERT_EQ(simulate(dir + "/default", deck).exit_code, 0);
  const auto error = [&](const std::string& run) {
    return json_file(dir + "/" + run + "/computed-torque/metrics.json")["stage2"]["max_position_error_m"].get<double>();
  };
  EXPECT_LT(error("ideal"), 1e-4);
  EXPECT_GT(error("default"), 10 * error("ideal"));
  const GspOutcome lab = simulate(dir + "/lab", {"--mru-latency", "0.01"});
  EXPECT_EQ(lab.exit_code, 2);
  EXPECT_NE(lab.output.find("--mru-latency: is the deck's motion reference unit: it applies on the deck"),
            std::string::npos)
      << lab.output;
  std::vector<std::string> exact = deck;
  exact.insert(exact.end(), {"--state", "exact", "--mru-heave-period", "100"});
  const GspOutcome on_exact = simulate(dir + "/exact", exact);
  EXPECT_EQ(on_exact.exit_code, 2);
  EXPECT_NE(on_exact.output.find("--mru-heave-period: applies on estimated state"), std::string::npos)
      << on_exact.output;
}

}  // namespace
