// `gsp simulate` on bad input, run as a user would run it: each problem
// gives exit code 2 (bad input) or 3 (a reference at a set scale leaves the
// workspace) and a message naming the time and the stage and leg, or the
// file, line and key; saturation at the force limits is counted and
// reported, never silent.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <set>
#include <string>

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Short runs of one law keep each case well under a second (Release).
std::string quick(double duration = 1) {
  return " --runs computed-torque --no-plots --duration " + std::to_string(duration);
}
const std::string kQuick = quick();

// Emptied at its first use in this process: an earlier build's outputs there
// have no manifest, and --out refuses to mix with them.
std::string scratch(const std::string& name) {
  static std::set<std::string> emptied;
  std::string dir = ::testing::TempDir() + "gsp_simulate_cli/" + name;
  if (emptied.insert(dir).second) std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Outcome gsp_simulate(const std::string& name, const std::string& args) {
  const std::string command = std::string(GSP_EXE) + " simulate --out " + scratch(name) + "/out " + args + " 2>&1";
  Outcome o;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    o.output.append(buf.data(), n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

std::string write_file(const std::string& name, const std::string& file, const std::string& text) {
  std::string path = scratch(name) + "/" + file;
  std::ofstream(path) << text;
  return path;
}

// A still motion record from 0 to `end` s at 0.1 s.
std::string still_record(double end) {
  std::ostringstream os;
  os << "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n";
  for (int k = 0; k * 0.1 <= end + 1e-9; ++k)
    os << k * 0.1 << ",0,0,0,0,0,0\n";
  return os.str();
}

// The shipped E1500 with a leg force limit.
std::string limited_e1500(const std::string& name, double limit) {
  std::ifstream in(GSP_SOURCE_DIR "/robots/E1500.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string key = "damping = 0.0";
  s.insert(s.find(key) + key.size(), "\nforce_limit = " + std::to_string(limit));
  return write_file(name, "E1500-limited.toml", s);
}

#define EXPECT_OUTPUT_HAS(outcome, text) \
  EXPECT_NE((outcome).output.find(text), std::string::npos) << "missing: " << (text) << "\n" << (outcome).output

TEST(SimulateCli, TheQuickRunSucceeds) {
  const Outcome o = gsp_simulate("quick", kQuick);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_OUTPUT_HAS(o, "computed torque, coupled plant");
}

TEST(SimulateCli, ARecordedMotionShorterThanTheRunIsRefusedWithItsEnd) {
  const std::string csv = write_file("short_motion", "short.csv", still_record(0.5));
  const Outcome o = gsp_simulate("short_motion", kQuick + " --motion " + csv);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o, "ends at t = 0.500 s");
  EXPECT_OUTPUT_HAS(o, "the run needs 1.000 s");
}

TEST(SimulateCli, NanInARecordedMotionIsRefusedWithItsLine) {
  const std::string csv = write_file("nan_motion", "nan.csv",
                                     "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n0,0,0,0,0,0,0\n1,0,0,0,nan,0,0\n");
  const Outcome o = gsp_simulate("nan_motion", kQuick + " --motion " + csv);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o, "nan.csv:3: column 5 (roll_rad): \"nan\" is not finite");
}

// Sea state 6 at full scale (1.24 m of heave) is more than the E1500's
// stroke allows: with the scale set, no run can start.
TEST(SimulateCli, AReferencePastAStrokeAtASetScaleNamesTheTimeStageAndLeg) {
  const Outcome o = gsp_simulate("full_scale", quick(20) + " --scale 1");
  EXPECT_EQ(o.exit_code, 3) << o.output;
  const std::regex message(
      R"(leaves the workspace at t = [0-9]+\.[0-9]{3} s: stage [12] leg [1-6] is [0-9.]+ m, (above|below) its stroke)");
  EXPECT_TRUE(std::regex_search(o.output, message)) << o.output;
  EXPECT_OUTPUT_HAS(o, "the scale 1: --scale");
}

// Left to fit, the scale is the largest feasible one, printed with the
// limit that full scale reaches; set per component, it is what was asked.
TEST(SimulateCli, TheReferenceScaleIsPrintedWithWhatSetsIt) {
  // By default the sea state's statistics set it, the same for a 2 s and
  // a 4 s run; on the run's own motion alone, the limit just above it.
  const Outcome fitted = gsp_simulate("fitted_scale", quick(2));
  EXPECT_EQ(fitted.exit_code, 0) << fitted.output;
  const std::regex sea_state(
      R"(plate 1's reference: translations x (0\.[0-9]{4}), rotations x 0\.[0-9]{4}, the sea state's: stage [12] leg )"
      R"([1-6]'s most probable largest excursion over 3 h fills its)");
  std::smatch two, four;
  EXPECT_TRUE(std::regex_search(fitted.output, two, sea_state)) << fitted.output;
  const Outcome longer = gsp_simulate("fitted_longer", quick(4));
  EXPECT_TRUE(std::regex_search(longer.output, four, sea_state)) << longer.output;
  if (!two.empty() && !four.empty()) {
    EXPECT_EQ(two[1], four[1]);
  }
  const Outcome own = gsp_simulate("own_motion", quick(2) + " --sea-duration 0");
  EXPECT_EQ(own.exit_code, 0) << own.output;
  const std::regex largest(
      R"(plate 1's reference: translations x 0\.[0-9]{4}, rotations x 0\.[0-9]{4}, the largest this run's motion )"
      R"(allows \(just above it, at t = [0-9.]+ s: stage [12] leg [1-6] is)");
  EXPECT_TRUE(std::regex_search(own.output, largest)) << own.output;
  const Outcome set = gsp_simulate("set_scale", quick(2) + " --scale 0.05,auto");
  EXPECT_EQ(set.exit_code, 0) << set.output;
  EXPECT_OUTPUT_HAS(set, "plate 1's reference: translations x 0.0500, rotations x ");
  const Outcome bad = gsp_simulate("bad_scale", quick(2) + " --scale 0.5,big");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_OUTPUT_HAS(bad, "--scale: the rotation scale must be auto or a number in [0, 10], got \"big\": not a number");
}

TEST(SimulateCli, APoseTooCloseToASingularityIsRefusedUnderTheConditionLimit) {
  // The M600's home has cond(J_d) = 13.6 (docs/model.md section 4).
  // Even plate 1 at its home breaks the limit: the inputs contradict.
  const Outcome o = gsp_simulate("max_condition", kQuick + " --max-condition 10");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o,
                    "plate 2's goal cannot be held even with plate 1 at its home: stage 2: too close to a "
                    "singularity: cond(J_d) = 13.6");
  EXPECT_OUTPUT_HAS(o, "exceeds the limit 10");
}

// --force-limits saturates and reports the count (the documented
// behaviour), and what saturation leads to. At 1300 N the E1500's leg 2,
// which needs ~1.3 kN from the start of this sea, is clipped at once; plate
// 1 falls behind, the M600 extends to hold plate 2 until a leg runs out of
// stroke, and the run ends there, not workable, naming the time, stage and
// leg. Neither law has anti-windup, so a limit below the demand is not
// benign: the count says how often it bit.
TEST(SimulateCli, ForceLimitsSaturateAndReportTheCount) {
  const std::string robot = limited_e1500("force_limits", 1300);
  const Outcome o = gsp_simulate("force_limits", quick(2) + " --force-limits --lower " + robot);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::regex count(
      R"(computed torque, coupled plant: ([0-9]+) leg force commands saturated at the force limits \(--force-limits; )"
      R"(first recorded at t = 0\.000 s, stage 1 leg 2 at 1300\.0 N\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(o.output, m, count)) << o.output;
  EXPECT_GT(std::stol(m[1]), 0);
  const std::regex failure(
      R"(computed torque, coupled plant: not workable: stage 2 leg [1-6] is [0-9.]+ m.* at t = [0-9.]+ s)");
  EXPECT_TRUE(std::regex_search(o.output, failure)) << o.output;
  std::ifstream metrics(scratch("force_limits") + "/out/computed-torque/metrics.json");
  std::stringstream json;
  json << metrics.rdbuf();
  EXPECT_NE(json.str().find("\"saturated_commands\": " + std::string(m[1])), std::string::npos) << json.str();
}

TEST(SimulateCli, ForceLimitsWithoutLimitsInTheRobotFilesWarn) {
  const Outcome o = gsp_simulate("no_limits", kQuick + " --force-limits");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_OUTPUT_HAS(o, "warning: --force-limits: E1500's robot file sets no legs.force_limit");
  EXPECT_OUTPUT_HAS(o, "warning: --force-limits: M600's robot file sets no legs.force_limit");
}

// The shipped robots' known findings are stated once (gsp robot check), not
// at every run; a robot file's are warned; --strict-inertia refuses both.
TEST(SimulateCli, InertiaFindingsAreWarnedForRobotFilesOnly) {
  const Outcome shipped = gsp_simulate("inertia_shipped", kQuick);
  EXPECT_EQ(shipped.exit_code, 0) << shipped.output;
  EXPECT_EQ(shipped.output.find("triangle inequality"), std::string::npos) << shipped.output;
  const std::string file = limited_e1500("inertia_file", 1e5);
  const Outcome own = gsp_simulate("inertia_file", kQuick + " --lower " + file);
  EXPECT_EQ(own.exit_code, 0) << own.output;
  EXPECT_OUTPUT_HAS(own, "warning: " + file + ": bodies.piston.inertia: principal moments");
  EXPECT_EQ(own.output.find("M600.toml (built in)"), std::string::npos) << own.output;
  const Outcome strict = gsp_simulate("inertia_strict", kQuick + " --strict-inertia");
  EXPECT_EQ(strict.exit_code, 2) << strict.output;
  EXPECT_OUTPUT_HAS(strict,
                    "E1500.toml (built in): bodies.piston.inertia: principal moments 0.046 2.362 2.632 "
                    "break the triangle inequality");
  const auto check = [](const std::string& args) {
    Outcome o;
    FILE* pipe = popen((std::string(GSP_EXE) + " robot check " + args + " 2>&1").c_str(), "r");
    std::array<char, 4096> buf;
    size_t n;
    while (pipe && (n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
      o.output.append(buf.data(), n);
    const int status = pipe ? pclose(pipe) : -1;
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return o;
  };
  const Outcome all = check("");
  EXPECT_EQ(all.exit_code, 0) << all.output;
  EXPECT_OUTPUT_HAS(all, "E1500 (E1500.toml (built in), sha256:");
  EXPECT_OUTPUT_HAS(all, "): 2 findings\n  - M600.toml (built in): bodies.base_cross.inertia");
  EXPECT_EQ(check("--strict-inertia M600").exit_code, 2);
  EXPECT_OUTPUT_HAS(check("e1500"), "(did you mean E1500?)");
}

// The plant need not be the controllers' model: the same robot as the plant
// gives the same runs byte for byte; a payload the controllers do not know
// leaves computed torque (no integral action) a steady error of plate 2.
TEST(SimulateCli, APlantThatIsNotTheControllersModel) {
  const Outcome same = gsp_simulate("plant_same", quick(2) + " --plant-upper M600 --plant-lower E1500");
  const Outcome none = gsp_simulate("plant_none", quick(2));
  ASSERT_EQ(same.exit_code, 0) << same.output;
  ASSERT_EQ(none.exit_code, 0) << none.output;
  const auto series = [](const std::string& name) {
    std::ifstream in(scratch(name) + "/out/computed-torque/time_series.csv");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  EXPECT_EQ(series("plant_same"), series("plant_none"));

  std::ifstream in(GSP_SOURCE_DIR "/robots/M600.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string heavy = write_file("plant_heavy", "M600-heavy.toml",
                                       text.str() +
                                           "\n[payload]\nmass = 10.0\ncom = [0, 0, 0.05]\n"
                                           "inertia = [0.1, 0.1, 0.15]\n");
  const Outcome loaded = gsp_simulate("plant_heavy", quick(2) + " --plant-upper " + heavy);
  ASSERT_EQ(loaded.exit_code, 0) << loaded.output;
  std::ifstream metrics(scratch("plant_heavy") + "/out/computed-torque/metrics.json");
  std::stringstream json;
  json << metrics.rdbuf();
  const std::regex mean(R"("stage2": \{\s*"mean_position_error_m": ([0-9.e+-]+))");
  const std::string metrics_text = json.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(metrics_text, m, mean)) << metrics_text;
  EXPECT_GT(std::stod(m[1]), 1e-4) << "10 kg the model lacks: plate 2 sags by a fraction of a millimetre";
  std::ifstream provenance(scratch("plant_heavy") + "/out/computed-torque/provenance.json");
  std::stringstream prov;
  prov << provenance.rdbuf();
  EXPECT_NE(prov.str().find("\"plant\": {"), std::string::npos) << prov.str();
  EXPECT_NE(prov.str().find(heavy), std::string::npos) << prov.str();

  const Outcome deck = gsp_simulate("plant_deck", kQuick + " --mounting deck --plant-lower E1500");
  EXPECT_EQ(deck.exit_code, 2) << deck.output;
  EXPECT_OUTPUT_HAS(deck, "--plant-lower: on the deck there is no lower stage");
}

// --actuators robot: the report names the drives, the series holds what
// they gave and what friction took, the scenario written repeats it; a
// robot file's bad drive value is bad input naming its line and key.
TEST(SimulateCli, TheRobotsDrivesAreSimulatedAndReported) {
  const Outcome driven = gsp_simulate("drives", quick(1) + " --actuators robot");
  ASSERT_EQ(driven.exit_code, 0) << driven.output;
  EXPECT_OUTPUT_HAS(driven, "legs: the robots' drives (--actuators robot): E1500: 246.7 kg reflected on each leg");
  std::ifstream csv(scratch("drives") + "/out/computed-torque/time_series.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_NE(header.find(",drive_force_1_1_N,"), std::string::npos) << header;
  EXPECT_NE(header.find(",friction_2_6_N"), std::string::npos) << header;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  std::ifstream scenario(scratch("drives") + "/out/scenario.toml");
  std::stringstream text;
  text << scenario.rdbuf();
  EXPECT_NE(text.str().find("actuators = \"robot\""), std::string::npos) << text.str();

  const Outcome ideal = gsp_simulate("drives_none", quick(1));
  ASSERT_EQ(ideal.exit_code, 0) << ideal.output;
  EXPECT_OUTPUT_HAS(ideal, "legs: ideal force sources (--actuators none: the paper's legs)");

  std::ifstream in(GSP_SOURCE_DIR "/robots/M600.toml");
  std::stringstream m600;
  m600 << in.rdbuf();
  std::string bad = m600.str();
  bad.replace(bad.find("coulomb = 60.0"), 14, "coulomb = -60.0");
  const std::string file = write_file("drives_bad", "M600-bad.toml", bad);
  const Outcome refused = gsp_simulate("drives_bad", quick(1) + " --actuators robot --upper " + file);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_TRUE(std::regex_search(refused.output, std::regex("M600-bad.toml:[0-9]+:[0-9]+: actuator.coulomb: must be in "
                                                           "\\[0, 1e\\+06\\] N, got -60")))
      << refused.output;
}

// Integral action: the paper's law on the coupled plant, not workable
// without it (plate 1 sags below the reference), holds the quick run with
// it and says so; gains computed torque cannot be stable with, and stage 1's
// on the deck, are bad input naming the keys.
TEST(SimulateCli, IntegralActionIsAnOptionOfBothLaws) {
  const Outcome o = gsp_simulate(
      "integral", " --no-plots --duration 1 --runs paper,computed-torque --ki 1000 --ki2 1000 --ct-ki 50000");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_OUTPUT_HAS(o, "integral action: paper's law K_I 1000, 1000 N/(m s); computed torque K_I 50000 1/s^3");
  const Outcome unstable = gsp_simulate("integral_unstable", quick(1) + " --ct-ki 250000");
  EXPECT_EQ(unstable.exit_code, 2) << unstable.output;
  EXPECT_OUTPUT_HAS(unstable, "--ct-ki");
  EXPECT_OUTPUT_HAS(unstable, "unstable: it must be below K_P K_D = 250000 1/s^3");
  const Outcome deck = gsp_simulate("integral_deck", quick(1) + " --mounting deck --ki 1000");
  EXPECT_EQ(deck.exit_code, 2) << deck.output;
  EXPECT_OUTPUT_HAS(deck, "--ki");
  EXPECT_OUTPUT_HAS(deck, "no lower stage to integrate");
}

// --plant-tolerances: zero deviations are the nominal plant byte for byte,
// a seed draws the same plant twice and another seed another; a bad file is
// bad input at its line and key.
TEST(SimulateCli, APlantDrawnFromTolerances) {
  const auto series = [](const std::string& name) {
    std::ifstream in(scratch(name) + "/out/computed-torque/time_series.csv");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const std::string zero = write_file("tol_zero", "zero.toml",
                                      "[upper.joint_position]\ndistribution = \"uniform\"\nbounds = [0.0, 0.0]\n"
                                      "[lower.friction]\ndistribution = \"uniform\"\nbounds = [0.0, 0.0]\n");
  const std::string spread = write_file("tol_spread", "spread.toml",
                                        "[upper.payload_mass]\ndistribution = \"uniform\"\nbounds = [0.0, 20.0]\n"
                                        "[upper.joint_position]\ndistribution = \"normal\"\nsigma = 0.3\n"
                                        "bounds = [-1.0, 1.0]\n");
  const std::string args = quick(1) + " --actuators robot";
  ASSERT_EQ(gsp_simulate("tol_none", args).exit_code, 0);
  ASSERT_EQ(gsp_simulate("tol_zero", args + " --plant-tolerances " + zero).exit_code, 0);
  EXPECT_EQ(series("tol_zero"), series("tol_none"));
  ASSERT_EQ(gsp_simulate("tol_a", args + " --plant-tolerances " + spread + " --plant-seed 3").exit_code, 0);
  ASSERT_EQ(gsp_simulate("tol_b", args + " --plant-tolerances " + spread + " --plant-seed 3").exit_code, 0);
  ASSERT_EQ(gsp_simulate("tol_c", args + " --plant-tolerances " + spread + " --plant-seed 4").exit_code, 0);
  EXPECT_EQ(series("tol_a"), series("tol_b"));
  EXPECT_NE(series("tol_a"), series("tol_c"));
  EXPECT_NE(series("tol_a"), series("tol_none"));

  const std::string crossed =
      write_file("tol_bad", "crossed.toml", "[upper.payload_mass]\ndistribution = \"uniform\"\nbounds = [5.0, 1.0]\n");
  const Outcome bad = gsp_simulate("tol_bad", args + " --plant-tolerances " + crossed);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_OUTPUT_HAS(bad, "crossed.toml:3:10: upper.payload_mass.bounds: cross");
  const Outcome deck = gsp_simulate(
      "tol_deck",
      kQuick + " --mounting deck --plant-tolerances " +
          write_file("tol_deck", "lower.toml", "[lower.friction]\ndistribution = \"uniform\"\nbounds = [0.0, 1.0]\n"));
  EXPECT_EQ(deck.exit_code, 2) << deck.output;
  EXPECT_OUTPUT_HAS(deck, "[lower.*]: on the deck there is no lower stage");
}

TEST(SimulateCli, AControlPeriodThatIsNotAMultipleOfDtNamesTheFlag) {
  const Outcome o = gsp_simulate("control_rate", kQuick + " --control-rate 300");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o,
                    "--control-rate: the control period 1/300 = 0.00333333 s is not a whole multiple of dt = 0.001 s");
}

TEST(SimulateCli, AScenarioErrorNamesTheFileLineAndKey) {
  const std::string file = write_file("scenario_error", "bad.toml", "[time]\n\nduration = -5\n");
  const Outcome o = gsp_simulate("scenario_error", kQuick + " --scenario " + file);
  // --duration 1 (in kQuick) overrides the file's value, which is still refused
  // where it is written: the file must be valid on its own.
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o, file + ":3:1: time.duration: must be in (0, 864000] s, got -5");
}

TEST(SimulateCli, FlagsOverrideTheScenarioFile) {
  const std::string file = write_file("override", "run.toml",
                                      "[control]\nruns = [\"computed-torque\"]\n[time]\nduration = 0.5\n"
                                      "output_period = 0.1\n");
  const Outcome o = gsp_simulate("override", "--no-plots --scenario " + file + " --duration 0.3");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream csv(scratch("override") + "/out/computed-torque/time_series.csv");
  std::string line, last;
  int rows = 0;
  while (std::getline(csv, line))
    if (!line.empty()) {
      last = line;
      ++rows;
    }
  EXPECT_EQ(rows, 1 + 4) << "header and t = 0, 0.1, 0.2, 0.3 (the file's output period, the flag's duration)";
  EXPECT_EQ(last.rfind("0.3", 0), 0u) << last;
}

TEST(SimulateCli, AConflictBetweenTheFileAndAFlagNamesTheFlag) {
  const std::string file = write_file("conflict", "run.toml", "[time]\ndt = 0.0005\n");
  const Outcome o = gsp_simulate("conflict", kQuick + " --scenario " + file + " --control-rate 300");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_OUTPUT_HAS(o,
                    "--control-rate: the control period 1/300 = 0.00333333 s is not a whole multiple of dt = 0.0005 s");
}

TEST(SimulateCli, ThePapersScenarioFileIsAccepted) {
  // The example file with the run cut short: the same options as no file.
  const Outcome o =
      gsp_simulate("paper_toml", std::string("--scenario ") + GSP_SOURCE_DIR + "/scenarios/paper.toml" + kQuick);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_OUTPUT_HAS(o, "sea state 6 (Hs 5.00 m");
}

}  // namespace
