// Scenario files (studies/scenario_file.h): the documented example reproduces
// the defaults, every key reaches its option, and each kind of bad input is
// refused with a message naming the file, the line, the key and the problem.
#include "scenario_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace gsp::studies {
namespace {

std::string error_of(const std::string& text, const SimulateOptions& base = {}) {
  try {
    parseScenarioText(text, "run.toml", base);
  } catch (const ScenarioFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Field by field, so a failure names the option.
void expect_same_options(const SimulateOptions& a, const SimulateOptions& b) {
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.control_rate, b.control_rate);
  EXPECT_EQ(a.output_period, b.output_period);
  EXPECT_EQ(a.sea_state, b.sea_state);
  EXPECT_EQ(std::isnan(a.hs), std::isnan(b.hs));
  if (!std::isnan(a.hs)) {
    EXPECT_EQ(a.hs, b.hs);
  }
  EXPECT_EQ(std::isnan(a.tp), std::isnan(b.tp));
  if (!std::isnan(a.tp)) {
    EXPECT_EQ(a.tp, b.tp);
  }
  EXPECT_EQ(a.heading_deg, b.heading_deg);
  EXPECT_EQ(a.spreading, b.spreading);
  EXPECT_EQ(a.crests, b.crests);
  EXPECT_EQ(a.components, b.components);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.motion_file, b.motion_file);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.runs, b.runs);
  EXPECT_EQ(a.mounting, b.mounting);
  EXPECT_EQ(a.lever_arm, b.lever_arm);
  EXPECT_EQ(a.kp1, b.kp1);
  EXPECT_EQ(a.kd1, b.kd1);
  EXPECT_EQ(a.kp2, b.kp2);
  EXPECT_EQ(a.kd2, b.kd2);
  EXPECT_EQ(a.ct_kp, b.ct_kp);
  EXPECT_EQ(a.ct_kd, b.ct_kd);
  EXPECT_EQ(a.noise_position, b.noise_position);
  EXPECT_EQ(a.noise_angle_deg, b.noise_angle_deg);
  EXPECT_EQ(a.noise_velocity, b.noise_velocity);
  EXPECT_EQ(a.noise_rate_deg, b.noise_rate_deg);
  EXPECT_EQ(a.delay, b.delay);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.encoder_resolution, b.encoder_resolution);
  EXPECT_EQ(a.encoder_noise, b.encoder_noise);
  EXPECT_EQ(a.latency, b.latency);
  EXPECT_EQ(a.estimator_corner, b.estimator_corner);
  EXPECT_EQ(a.mru_angle_noise_deg, b.mru_angle_noise_deg);
  EXPECT_EQ(a.mru_angle_noise_time, b.mru_angle_noise_time);
  EXPECT_EQ(a.mru_rate_noise_deg, b.mru_rate_noise_deg);
  EXPECT_EQ(a.mru_rate_bias_deg, b.mru_rate_bias_deg);
  EXPECT_EQ(a.mru_acceleration_noise, b.mru_acceleration_noise);
  EXPECT_EQ(a.mru_heave_period, b.mru_heave_period);
  EXPECT_EQ(a.mru_latency, b.mru_latency);
  EXPECT_EQ(a.deck_estimator_corner, b.deck_estimator_corner);
  EXPECT_EQ(a.force_limits, b.force_limits);
  EXPECT_EQ(std::isnan(a.translation_scale), std::isnan(b.translation_scale));
  if (!std::isnan(a.translation_scale)) {
    EXPECT_EQ(a.translation_scale, b.translation_scale);
  }
  EXPECT_EQ(std::isnan(a.rotation_scale), std::isnan(b.rotation_scale));
  if (!std::isnan(a.rotation_scale)) {
    EXPECT_EQ(a.rotation_scale, b.rotation_scale);
  }
  EXPECT_EQ(a.margin, b.margin);
  EXPECT_EQ(a.max_condition, b.max_condition);
}

// A file name the system cannot look up (longer than a name may be) is a
// refusal naming the key and the reason, not an exception out of the reader
// (found by fuzz_scenario_file).
TEST(ScenarioFile, AnInputFileNameTooLongToLookUpIsRefusedWithItsReason) {
  const std::string text = "[robots]\nplant_tolerances = \"" + std::string(5000, 'x') + ".toml\"\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("plant_tolerances"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot look up"), std::string::npos) << e;
  EXPECT_NE(e.find("File name too long"), std::string::npos) << e;
}

TEST(ScenarioFile, ThePapersExampleIsTheDefaultMainJob) {
  const Scenario s = readScenarioFile(GSP_SOURCE_DIR "/scenarios/paper.toml");
  expect_same_options(s.options, SimulateOptions{});
  // Every key it sets is located, e.g. [time] duration on its own line.
  ASSERT_TRUE(s.where.count("time.duration"));
  EXPECT_NE(s.where.at("time.duration").find("paper.toml:"), std::string::npos) << s.where.at("time.duration");
}

TEST(ScenarioFile, EveryKeyReachesItsOption) {
  const std::string text = R"(
[robots]
lower = "M600"
upper = "M600"
[sea]
sea_state = 4
significant_height = 1.5
peak_period = 7.5
heading = 135
crests = "short"
spreading = 3
components = 50
seed = 9
[motion]
scale = [0.25, "auto"]
margin = 0.2
[goal]
plate2 = [0.1, 0, 1.5, 1, 2, 3]
[control]
runs = ["computed-torque"]
rate = 500
[control.paper]
kp1 = 1
kd1 = 2
kp2 = 3
kd2 = 4
[control.computed_torque]
kp = 5
kd = 6
[measurement]
state = "exact"
encoder_resolution = [2e-8, 3e-8]
encoder_noise = 4e-8
latency = 0.002
estimator_corner = 80
noise_position = 1e-4
noise_angle = 0.01
noise_velocity = 1e-3
noise_rate = 0.1
delay = 0.004
[limits]
force_limits = true
max_condition = 50
[time]
duration = 2.5
dt = 0.0005
output_period = 0.02
)";
  const SimulateOptions o = parseScenarioText(text, "all.toml").options;
  SimulateOptions expected;
  expected.lower = expected.upper = "M600";
  expected.sea_state = 4;
  expected.hs = 1.5;
  expected.tp = 7.5;
  expected.heading_deg = 135;
  expected.crests = Crests::short_crested;
  expected.spreading = 3;
  expected.components = 50;
  expected.seed = 9;
  expected.translation_scale = 0.25;
  expected.margin = 0.2;
  expected.goal = {0.1, 0, 1.5, 1, 2, 3};
  expected.runs = {RunKind::computed_torque};
  expected.control_rate = 500;
  expected.kp1 = 1;
  expected.kd1 = 2;
  expected.kp2 = 3;
  expected.kd2 = 4;
  expected.ct_kp = 5;
  expected.ct_kd = 6;
  expected.state = StateSource::exact;
  expected.encoder_resolution = {2e-8, 3e-8};
  expected.encoder_noise = {4e-8, 4e-8};
  expected.latency = 0.002;
  expected.estimator_corner = 80;
  expected.noise_position = 1e-4;
  expected.noise_angle_deg = 0.01;
  expected.noise_velocity = 1e-3;
  expected.noise_rate_deg = 0.1;
  expected.delay = 0.004;
  expected.force_limits = true;
  expected.max_condition = 50;
  expected.duration = 2.5;
  expected.dt = 0.0005;
  expected.output_period = 0.02;
  expect_same_options(o, expected);
}

// The scenario written beside a run's results reads back into the options
// that ran, every key, so it repeats the run.
TEST(ScenarioFile, AWrittenScenarioReadsBackIntoTheSameOptions) {
  SimulateOptions defaults;
  EXPECT_NO_FATAL_FAILURE(
      expect_same_options(parseScenarioText(scenarioText(defaults, "the defaults"), "w.toml").options, defaults));

  const std::string dir = ::testing::TempDir() + "gsp_scenario_writer_test";
  std::filesystem::create_directories(dir);
  const std::string motion = dir + "/sea.csv";
  std::ofstream(motion) << "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n";
  SimulateOptions o;
  o.lower = "M600";
  o.upper = dir + "/../gsp_scenario_writer_test/mine.toml";
  o.motion_file = motion;
  o.goal = {0.1, -0.2, 1.9, 1.5, -2, 0.3};
  o.runs = {RunKind::computed_torque, RunKind::paper};
  o.control_rate = 500;
  o.kp1 = 1.0 / 3;
  o.kd2 = 0.1;
  o.ct_kp = 1e4;
  o.state = StateSource::exact;
  o.noise_position = 1e-4;
  o.noise_rate_deg = 0.07;
  o.delay = 0.004;
  o.force_limits = true;
  o.translation_scale = 0.3;  // rotations fitted
  o.margin = 0.05;
  o.max_condition = 77.5;
  o.duration = 12;
  o.dt = 5e-4;
  o.output_period = 0.02;
  const Scenario back = parseScenarioText(scenarioText(o), "w.toml");
  SimulateOptions expected = o;
  expected.upper = dir + "/mine.toml";  // written absolute and normal
  EXPECT_NO_FATAL_FAILURE(expect_same_options(back.options, expected));

  SimulateOptions sea;
  sea.hs = 2.5;
  sea.tp = 8.25;
  sea.crests = Crests::short_crested;
  sea.spreading = 3.5;
  sea.seed = 123456789012345ULL;
  sea.translation_scale = sea.rotation_scale = 0.125;
  EXPECT_NO_FATAL_FAILURE(expect_same_options(parseScenarioText(scenarioText(sea), "w.toml").options, sea));

  SimulateOptions deck;
  deck.mounting = Mounting::deck;
  deck.lever_arm = {-40, 2.5, 6};
  deck.runs = {RunKind::computed_torque};
  deck.goal = {-40, 2.5, 6.62, 0, 0, 0};
  deck.mru_angle_noise_deg = 0.05;
  deck.mru_angle_noise_time = 3;
  deck.mru_rate_noise_deg = 0.02;
  deck.mru_rate_bias_deg = -0.01;
  deck.mru_acceleration_noise = 0.02;
  deck.mru_heave_period = 200;
  deck.mru_latency = 0.005;
  deck.deck_estimator_corner = 1;
  EXPECT_NO_FATAL_FAILURE(expect_same_options(parseScenarioText(scenarioText(deck), "w.toml").options, deck));
}

TEST(ScenarioFile, KeysLeftOutKeepTheOptionsItIsReadOnto) {
  SimulateOptions base;
  base.duration = 5;
  base.kp1 = 123;
  const SimulateOptions o = parseScenarioText("[time]\ndt = 0.0005\n", "partial.toml", base).options;
  EXPECT_EQ(o.dt, 0.0005);
  EXPECT_EQ(o.duration, 5);
  EXPECT_EQ(o.kp1, 123);
}

TEST(ScenarioFile, PathsAreTakenFromTheScenarioFilesDirectory) {
  const std::string dir = ::testing::TempDir() + "gsp_scenario_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/sea.csv") << "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n";
  std::ofstream(dir + "/run.toml") << "[robots]\nlower = \"E1500\"\nupper = \"robots/mine.toml\"\n"
                                      "[motion]\nfile = \"sea.csv\"\n";
  const SimulateOptions o = readScenarioFile(dir + "/run.toml").options;
  EXPECT_EQ(o.lower, "E1500") << "a shipped robot's name is not a path";
  EXPECT_EQ(o.upper, dir + "/robots/mine.toml");
  EXPECT_EQ(o.motion_file, dir + "/sea.csv");
  std::filesystem::remove_all(dir);
}

struct BadCase {
  std::string what, text, location, problem;
};

// Each case: the text, where the message must start, and what it must say.
const BadCase kBadCases[] = {
    {"syntax error", "[time]\nduration = = 5\n", "run.toml:2:", ""},
    // toml++ 3.3.0 asserts on this in a debug build (issue 294); found by fuzz_scenario_file.
    {"table header with a comment for a key", "[# time]\nduration = 5\n", "run.toml:1:2:", ""},
    {"unknown top-level table", "[sea_stat]\nx = 1\n", "run.toml:1:2: sea_stat: unknown key", ""},
    {"unknown key", "[time]\nduration = 5\nstep = 0.001\n", "run.toml:3:1: time.step: unknown key", ""},
    {"misspelt gain", "[control.paper]\nkp = 1\n", "run.toml:2:1: control.paper.kp: unknown key", ""},
    {"table where a value goes", "[time.duration]\nx = 1\n",
     "run.toml:1:", "time.duration: expected a number, got a table"},
    {"string for a number", "[time]\nduration = \"60\"\n",
     "run.toml:2:", "time.duration: expected a number, got a string"},
    {"number for a string", "[robots]\nlower = 1500\n",
     "run.toml:2:", "robots.lower: expected a string, got an integer"},
    {"float for an integer", "[sea]\nsea_state = 6.0\n",
     "run.toml:2:", "sea.sea_state: expected an integer, got a number"},
    {"string for a boolean", "[limits]\nforce_limits = \"yes\"\n",
     "run.toml:2:", "limits.force_limits: expected true or false, got a string"},
    {"sea state out of range", "[sea]\nsea_state = 9\n",
     "run.toml:2:", "sea.sea_state: must be a whole number in 0..8, got 9"},
    {"negative seed", "[sea]\nseed = -1\n", "run.toml:2:", "sea.seed: must be a whole number in 0.."},
    {"zero components", "[sea]\ncomponents = 0\n",
     "run.toml:2:", "sea.components: must be a whole number in 1..100000, got 0"},
    {"unknown crests", "[sea]\ncrests = \"wavy\"\n", "run.toml:2:", "sea.crests: expected \"long\" or \"short\""},
    {"negative duration", "[time]\nduration = -5\n", "run.toml:2:", "time.duration: must be in (0, 864000] s, got -5"},
    {"zero dt", "[time]\ndt = 0\n", "run.toml:2:", "time.dt: must be in [1e-06, 0.01] s, got 0"},
    {"infinite duration", "[time]\nduration = inf\n", "run.toml:2:", "time.duration: must be finite"},
    {"NaN gain", "[control.paper]\nkp1 = nan\n", "run.toml:2:", "control.paper.kp1: must be finite"},
    {"negative Hs", "[sea]\nsignificant_height = -1\n", "run.toml:2:", "sea.significant_height: must be in [0, 20] m"},
    {"zero Tp", "[sea]\npeak_period = 0\n", "run.toml:2:", "sea.peak_period: must be in [0.5, 40] s"},
    {"spreading too large", "[sea]\nspreading = 101\n", "run.toml:2:", "sea.spreading: must be in (0, 100]"},
    {"negative noise", "[measurement]\nnoise_angle = -0.1\n",
     "run.toml:2:", "measurement.noise_angle: must be in [0, 10] deg"},
    {"margin of half the stroke", "[motion]\nmargin = 0.5\n", "run.toml:2:", "motion.margin: must be in [0, 0.5)"},
    {"condition limit below 1", "[limits]\nmax_condition = 0.5\n",
     "run.toml:2:", "limits.max_condition: must be in [1, 1e+08]"},
    {"zero gain", "[control.computed_torque]\nkp = 0\n",
     "run.toml:2:", "control.computed_torque.kp: must be in (0, 1e+06] 1/s^2"},
    {"short goal", "[goal]\nplate2 = [0, 0, 2.4]\n",
     "run.toml:2:", "goal.plate2: expected 6 numbers, x,y,z (m),alpha,beta,gamma (deg), got 3 values"},
    {"text in the goal", "[goal]\nplate2 = [0, 0, \"z\", 0, 0, 0]\n",
     "run.toml:2:", "goal.plate2: expected a number, got a string"},
    {"unknown run", "[control]\nruns = [\"paper\", \"lqr\"]\n",
     "run.toml:2:", "control.runs: unknown \"lqr\" (expected paper-decoupled, paper, computed-torque)"},
    {"run listed twice", "[control]\nruns = [\"paper\", \"paper\"]\n",
     "run.toml:2:", "control.runs: \"paper\" is listed twice"},
    {"no runs", "[control]\nruns = []\n",
     "run.toml:2:", "control.runs: must name at least one of paper-decoupled, paper, computed-torque"},
    {"control period not a multiple of dt", "[control]\nrate = 300\n",
     "run.toml:2:", "control.rate: the control period 1/300 = 0.00333333 s is not a whole multiple of dt = 0.001 s"},
    {"dt that does not divide the control period", "[time]\ndt = 0.0007\n",
     "run.toml:2:", "time.dt: the control period 1/1000 = 0.001 s is not a whole multiple of dt = 0.0007 s"},
    {"duration between control periods", "[time]\nduration = 1.0005\n",
     "run.toml:2:", "time.duration: the duration 1.0005 s is not a whole number of control periods"},
    {"output period below the control period", "[time]\noutput_period = 0.0005\n", "run.toml:2:",
     "time.output_period: the output period 0.0005 s is not a whole multiple of the control period 0.001 s"},
    {"exact-state noise on estimated state", "[measurement]\nnoise_angle = 0.1\n",
     "run.toml:2:", "measurement.noise_angle: applies to the exact state"},
    {"an unknown state source", "[measurement]\nstate = \"perfect\"\n",
     "run.toml:2:", "measurement.state: expected \"estimated\" or \"exact\", got \"perfect\""},
    {"three encoder counts", "[measurement]\nencoder_resolution = [1e-8, 1e-8, 1e-8]\n",
     "run.toml:2:", "measurement.encoder_resolution: expected one number, or stage 1,stage 2, got 3 values"},
    {"a negative latency", "[measurement]\nlatency = -0.001\n",
     "run.toml:2:", "measurement.latency: must be in [0, 1] s, got -0.001"},
    {"missing motion file", "[motion]\nfile = \"no/such.csv\"\n",
     "run.toml:2:", "motion.file: no such file: no/such.csv"},
    {"empty robot name", "[robots]\nupper = \"\"\n", "run.toml:2:", "robots.upper: must not be empty"},
};

TEST(ScenarioFile, EachBadInputNamesTheFileLineKeyAndProblem) {
  for (const BadCase& c : kBadCases) {
    const std::string m = error_of(c.text);
    EXPECT_EQ(m.rfind(c.location, 0), 0u) << c.what << ": " << m;
    EXPECT_NE(m.find(c.problem), std::string::npos) << c.what << ": " << m;
  }
}

TEST(ScenarioFile, ASeaAndARecordedMotionTogetherAreRefused) {
  const std::string csv = ::testing::TempDir() + "gsp_scenario_both.csv";
  std::ofstream(csv) << "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n0,0,0,0,0,0,0\n1,0,0,0,0,0,0\n";
  const std::string m = error_of("[sea]\nsea_state = 5\n[motion]\nfile = \"" + csv + "\"\n");
  EXPECT_EQ(m.rfind("run.toml:4:", 0), 0u) << m;
  EXPECT_NE(m.find("motion.file: a recorded motion replaces the generated sea"), std::string::npos) << m;
  std::remove(csv.c_str());
}

// The checks between options see the options the file is read onto: a file
// setting only dt is judged against the control rate given elsewhere.
TEST(ScenarioFile, CrossChecksBlameTheKeyTheFileSets) {
  SimulateOptions base;
  base.control_rate = 400;  // period 2.5 ms
  EXPECT_EQ(error_of("[time]\ndt = 0.0005\n", base), "(accepted)");
  const std::string m = error_of("[time]\ndt = 0.001\n", base);
  EXPECT_EQ(m.rfind("run.toml:2:", 0), 0u) << m;
  EXPECT_NE(m.find("time.dt: the control period 1/400 = 0.0025 s is not a whole multiple of dt = 0.001 s"),
            std::string::npos)
      << m;
}

TEST(ScenarioFile, AMissingFileIsNamed) {
  try {
    readScenarioFile("/no/such/scenario.toml");
    FAIL() << "a missing file was read";
  } catch (const ScenarioFileError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/no/such/scenario.toml: cannot read the scenario file: No such file or directory");
  }
}

TEST(ScenarioFile, DefaultOptionsHaveNoProblem) { EXPECT_FALSE(findOptionProblem(SimulateOptions{}).has_value()); }

}  // namespace
}  // namespace gsp::studies
