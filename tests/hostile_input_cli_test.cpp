// The gsp command against hostile input, run as a separate process with an
// argument vector (no shell between the test and gsp, so arguments reach it
// byte for byte): files that are not regular files, plans too large to run,
// numbers outside their ranges or not finite, JSON keys given twice, results
// that would not be finite, and control characters that must not reach the
// terminal raw. Each case checks the exit code (2 bad input, 3 a failure of
// the run) and that the message names what was wrong; a hang is a failure
// (the child is killed after a deadline).
#include "gsp_process.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Outcome {
  int exit_code = -1;
  bool hung = false;
  std::string output;  // stdout and stderr
};

std::string scratch() {
  std::string dir = ::testing::TempDir() + "gsp_hostile_input_cli/" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// gsp with `args` (no shell), stdin from `stdin_path`; with `stdout_path`,
// stdout goes there and only stderr is captured. A run past 30 s is a hang.
Outcome gsp(const std::vector<std::string>& args, const std::string& stdin_path = "/dev/null",
            const std::string& stdout_path = "") {
  gsp::test::GspRunOptions run;
  run.stdin_path = stdin_path;
  run.stdout_path = stdout_path;
  run.deadline_seconds = 30;
  const gsp::test::GspOutcome o = gsp::test::runGsp(GSP_EXE, args, run);
  return {o.exit_code, o.exit_code == 128 + SIGALRM, o.output};
}

std::string shipped_robot(const std::string& name) {
  std::ifstream in(std::string(GSP_SOURCE_DIR) + "/robots/" + name + ".toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

#define EXPECT_MESSAGE(o, code, text)                                  \
  do {                                                                 \
    EXPECT_FALSE((o).hung) << "gsp hung";                              \
    EXPECT_EQ((o).exit_code, code) << (o).output;                      \
    EXPECT_NE((o).output.find(text), std::string::npos) << (o).output; \
  } while (0)

std::string fifo() {
  std::string path = scratch() + "/fifo";
  mkfifo(path.c_str(), 0600);
  return path;
}

// --- Files that are not regular files: refused by name, never waited on. ---

TEST(HostileFiles, AFifoAsARobotFileIsRefusedNotWaitedOn) {
  const Outcome o = gsp({"ik", "--robot", fifo()});
  EXPECT_MESSAGE(o, 2, "is a FIFO (named pipe), not a regular file");
}

TEST(HostileFiles, AFifoAsAScenarioFileIsRefusedNotWaitedOn) {
  const Outcome o = gsp({"simulate", "--scenario", fifo(), "--out", scratch() + "/out"});
  EXPECT_MESSAGE(o, 2, "is a FIFO (named pipe), not a regular file");
}

TEST(HostileFiles, AFifoAsAMotionFileIsRefusedNotWaitedOn) {
  const Outcome o = gsp({"simulate", "--motion", fifo(), "--out", scratch() + "/out"});
  EXPECT_MESSAGE(o, 2, "is a FIFO (named pipe), not a regular file");
}

TEST(HostileFiles, ADirectoryAsARobotFileIsNamedAsADirectory) {
  const Outcome o = gsp({"ik", "--robot", scratch()});
  EXPECT_MESSAGE(o, 2, "is a directory, not a regular file");
}

TEST(HostileFiles, ADeviceAsARobotFileIsRefused) {
  const Outcome o = gsp({"ik", "--robot", "/dev/zero"});
  EXPECT_MESSAGE(o, 2, "is a character device, not a regular file");
}

TEST(HostileFiles, AnEndlessStdinIsCutAtItsLimit) {
  const Outcome o = gsp({"dynamics"}, "/dev/zero");
  EXPECT_MESSAGE(o, 2, "more than the limit of 16 MiB");
}

TEST(HostileFiles, AnOutputDirectoryThatIsAFileIsBadInput) {
  const Outcome o = gsp({"simulate", "--duration", "0.1", "--out", write_file("a_file", "x")});
  EXPECT_MESSAGE(o, 2, "exists and is not a directory");
}

TEST(HostileFiles, AnEmptyOutputDirectoryIsBadInput) {
  const Outcome o = gsp({"simulate", "--duration", "0.1", "--out", ""});
  EXPECT_MESSAGE(o, 2, "--out: must name a directory");
}

TEST(HostileFiles, AFullDiskUnderStdoutIsAFailure) {
  const Outcome o = gsp({"ik"}, "/dev/null", "/dev/full");
  EXPECT_MESSAGE(o, 3, "writing the output to stdout failed");
}

// --- Plans too large: refused up front with the number they would need. ---

TEST(HostilePlans, AStepBelowItsRangeIsRefused) {
  const Outcome o = gsp({"simulate", "--dt", "1e-12", "--out", scratch() + "/out"});
  EXPECT_MESSAGE(o, 2, "--dt: must be in [1e-06, 0.01] s, got 1e-12");
}

TEST(HostilePlans, TooManyStepsAreRefusedWithTheirCount) {
  const Outcome o =
      gsp({"simulate", "--duration", "86400", "--dt", "1e-4", "--control-rate", "1000", "--out", scratch() + "/out"});
  EXPECT_MESSAGE(o, 2, "8.64e+08 RK4 steps per run, more than the limit of 3e+08");
}

TEST(HostilePlans, TooManyShipMotionSamplesAreRefused) {
  const Outcome o = gsp({"ship-motion", "--duration", "1e9", "--step", "0.001"});
  EXPECT_MESSAGE(o, 2, "--step");
}

// --- Numbers: not finite, negative where unsigned, outside their range. ---

struct FlagCase {
  const char* what;
  std::vector<std::string> args;
  const char* message;
};

class HostileFlags : public ::testing::TestWithParam<FlagCase> {};

TEST_P(HostileFlags, AreBadInputNamingTheFlag) {
  const Outcome o = gsp(GetParam().args);
  EXPECT_MESSAGE(o, 2, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HostileFlags,
    ::testing::Values(
        FlagCase{"simulate_hs_nan", {"simulate", "--hs", "nan"}, "--hs: must be a number in [0, 20] m, got \"nan\""},
        FlagCase{
            "simulate_kp_inf", {"simulate", "--kp", "inf"}, "--kp: must be a number in (0, 1e+08] N/m, got \"inf\""},
        FlagCase{"simulate_seed_negative",
                 {"simulate", "--seed", "-1"},
                 "--seed: must be a whole number in 0..9223372036854775807, got -1"},
        FlagCase{"simulate_kp_huge", {"simulate", "--kp", "1e12"}, "--kp: must be in (0, 1e+08] N/m, got 1e+12"},
        FlagCase{"simulate_noise_huge", {"simulate", "--noise-angle", "1e5"}, "--noise-angle: must be in [0, 10]"},
        FlagCase{"simulate_goal_far", {"simulate", "--goal", "0", "0", "1e9", "0", "0", "0"}, "--goal: entry 3"},
        FlagCase{"simulate_heading_huge", {"simulate", "--heading", "1e300"}, "--heading: must be in [-360, 360]"},
        FlagCase{"ship_hs_huge", {"ship-motion", "--hs", "1e300"}, "--hs: must be in [0, 20] m, got 1e+300"},
        FlagCase{"ship_tp_tiny", {"ship-motion", "--tp", "1e-300"}, "--tp: must be in [0.5, 40] s, got 1e-300"},
        FlagCase{
            "ship_length_huge", {"ship-motion", "--length", "1e300"}, "--length: must be in [5, 500] m, got 1e+300"},
        FlagCase{"ship_seed_negative",
                 {"ship-motion", "--seed", "-1"},
                 "--seed: must be a whole number in 0..9223372036854775807, got -1"},
        FlagCase{"ship_hs_nan", {"ship-motion", "--hs", "nan"}, "--hs: must be a number in [0, 20] m, got \"nan\""},
        FlagCase{"ik_pose_nan", {"ik", "--pose", "nan", "0", "2", "0", "0", "0"}, "--pose: must be a finite number"},
        FlagCase{"fk_seed_nan",
                 {"fk", "--legs", "1.5", "1.5", "1.5", "1.5", "1.5", "1.5", "--seed", "nan", "0", "1", "0", "0", "0"},
                 "--seed: must be a finite number"}),
    [](const ::testing::TestParamInfo<FlagCase>& info) { return std::string(info.param.what); });

TEST(HostileScenario, AKeyOutOfItsRangeNamesTheFileLineAndKey) {
  const std::string file = write_file("gains.toml", "[control.paper]\nkp1 = 1e12\n");
  const Outcome o = gsp({"simulate", "--scenario", file, "--out", scratch() + "/out"});
  EXPECT_MESSAGE(o, 2, "gains.toml:2:1: control.paper.kp1: must be in (0, 1e+08] N/m, got 1e+12");
}

// --- Motion files: bytes and values no recorded sea holds. ---

const std::string kMotionHeader = "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n";

TEST(HostileMotion, ANulInANumberIsShownEscapedNotCut) {
  const std::string file =
      write_file("nul.csv", kMotionHeader + "0,0,0,0,0,0,0\n0.1,0" + '\0' + "5,0,0,0,0,0\n0.2,0,0,0,0,0,0\n");
  const Outcome o = gsp({"simulate", "--motion", file, "--duration", "0.2", "--out", scratch() + "/out", "--no-plots"});
  EXPECT_MESSAGE(o, 2, "/nul.csv:3: column 2 (x_m): \"0\\x005\" is not a number");
  EXPECT_EQ(o.output.find('\0'), std::string::npos) << o.output;
}

TEST(HostileMotion, AnAbsurdTranslationIsRefusedByTheReaderNotBlamedOnTheGoal) {
  const std::string file =
      write_file("far.csv", kMotionHeader + "0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n0.2,1e308,0,0,0,0,0\n0.3,0,0,0,0,0,0\n");
  const Outcome o = gsp({"simulate", "--motion", file, "--duration", "0.2", "--out", scratch() + "/out", "--no-plots"});
  EXPECT_MESSAGE(o, 2, "/far.csv:4: column 2 (x_m): 1e+308 is outside -1000..1000 m");
  EXPECT_EQ(o.output.find("goal.plate2"), std::string::npos) << o.output;
}

// --- gsp dynamics: ranges, duplicate keys, results that would not be finite. ---

TEST(HostileDynamics, ANulInTheSystemNameIsNamedNotCut) {
  // It used to print `"system": E1500` and nothing about what was wrong.
  const std::string request =
      write_file("nul_system.json", R"({"system": "E1500\u0000x", "mode": "inverse", "p": [0, 0, 1.3, 0, 0, 0],
                             "pd": [0, 0, 0, 0, 0, 0], "pdd": [0, 0, 0, 0, 0, 0]})");
  const Outcome o = gsp({"dynamics"}, request);
  EXPECT_MESSAGE(o, 2, "gsp dynamics: \"system\": \"E1500\\x00x\": the name holds a NUL byte\n");
  EXPECT_EQ(o.output.find('\0'), std::string::npos) << o.output;
  const Outcome json = gsp({"dynamics", "--json"}, request);
  EXPECT_MESSAGE(json, 2, R"({"error":"gsp dynamics: \"system\": \"E1500\\x00x\": the name holds a NUL byte\n"})");
}

TEST(HostileDynamics, AHugeLegForceIsOutOfRange) {
  const std::string request = write_file(
      "huge_u.json", R"({"system": "E1500", "mode": "forward", "p": [0, 0, 1.3, 0, 0, 0], "pd": [0, 0, 0, 0, 0, 0],
                         "U": [1e308, 0, 0, 0, 0, 0]})");
  const Outcome o = gsp({"dynamics"}, request);
  EXPECT_MESSAGE(o, 2, "\"U\"[0] = 1e+308 is outside +-1e+08 (N)");
}

TEST(HostileDynamics, AHugeAccelerationIsOutOfRange) {
  const std::string request = write_file(
      "huge_pdd.json", R"({"system": "E1500", "mode": "inverse", "p": [0, 0, 1.3, 0, 0, 0], "pd": [0, 0, 0, 0, 0, 0],
                           "pdd": [0, 0, 1e200, 0, 0, 0]})");
  const Outcome o = gsp({"dynamics"}, request);
  EXPECT_MESSAGE(o, 2, "\"pdd\"[2] = 1e+200 is outside +-100000");
}

TEST(HostileDynamics, AKeyGivenTwiceIsRefused) {
  const std::string request =
      write_file("twice.json", R"({"system": "E1500", "mode": "forward", "mode": "inverse", "p": [0, 0, 1.3, 0, 0, 0],
                        "pd": [0, 0, 0, 0, 0, 0], "U": [0, 0, 0, 0, 0, 0]})");
  const Outcome o = gsp({"dynamics"}, request);
  EXPECT_MESSAGE(o, 2, "the key \"mode\" is given twice in one object");
}

TEST(HostileDynamics, AKeyGivenTwiceInANestedObjectIsRefusedToo) {
  const std::string request = write_file("nested.json", R"({"x": {"a": 1, "a": 2}, "system": "E1500"})");
  const Outcome o = gsp({"dynamics"}, request);
  EXPECT_MESSAGE(o, 2, "the key \"a\" is given twice in one object");
}

TEST(HostileDynamics, AnEqualKeyInTwoObjectsIsFine) {
  const std::string request = write_file("two.json", R"({"x": {"a": 1}, "y": {"a": 2}, "system": "E1500"})");
  const Outcome o = gsp({"dynamics"}, request);
  EXPECT_EQ(o.output.find("given twice"), std::string::npos) << o.output;
}

// --- Robot files: magnitudes that would overflow the model. ---

TEST(HostileRobot, AHugePlateMassIsOutOfRange) {
  const std::string robot = shipped_robot("E1500");
  const std::size_t plate = robot.find("[bodies.plate]");
  ASSERT_NE(plate, std::string::npos);
  const std::size_t mass = robot.find("mass", plate);
  const std::size_t end = robot.find('\n', mass);
  const std::string file =
      write_file("heavy.toml", robot.substr(0, mass) + "mass = 1e308" + robot.substr(end, std::string::npos));
  const Outcome o = gsp({"ik", "--robot", file});
  EXPECT_MESSAGE(o, 2, "bodies.plate.mass: must be within +-1e+06 kg (got 1e+308)");
}

// --- Messages: the user's value named, control characters escaped. ---

TEST(HostileMessages, AnUnreachablePoseIsNamedInTheMessage) {
  const Outcome o = gsp({"ik", "--pose", "0", "0", "40", "0", "0", "0"});
  EXPECT_FALSE(o.hung);
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_NE(o.output.find("the pose x 0.0000 m, y 0.0000 m, z 40.0000 m"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("leg 1 is 40.0053 m, above its stroke"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("leg 0"), std::string::npos) << o.output;  // legs are numbered 1..6
}

TEST(HostileMessages, ControlCharactersInARobotNameNeverReachTheTerminalRaw) {
  const std::string robot = shipped_robot("M600");
  const std::string file = write_file("escape.toml", replaced(robot, "name = \"M600\"", "name = \"M\\u001b[31mRED\""));
  const Outcome o = gsp({"ik", "--robot", file});
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(o.output.find('\x1b'), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("M\\x1b[31mRED"), std::string::npos) << o.output;
}

TEST(HostileMessages, ControlCharactersInAnArgumentAreEscaped) {
  const Outcome o = gsp({"\x1b]0;owned\x07"});
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(o.output.find('\x1b'), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find('\x07'), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("\\x1b]0;owned\\x07"), std::string::npos) << o.output;
}

TEST(HostileMessages, C1ControlsInUtf8AreEscapedAndOtherUtf8Passes) {
  // U+009B (CSI as one C1 character) and an accented letter.
  const Outcome o = gsp({"caf\xc3\xa9\xc2\x9b"});
  EXPECT_EQ(o.output.find("\xc2\x9b"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("caf\xc3\xa9\\xc2\\x9b"), std::string::npos) << o.output;
}

}  // namespace
