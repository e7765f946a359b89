// Robot files: the shipped robots, their warnings, and each kind of bad
// input with the message that names the file, the key and the problem.
#include "test_robots.h"

#include "gsp/robot_file.h"
#include "gsp/content_hash.h"

#include <regex>

namespace gsp::test {
namespace {

// A minimal valid file; tests replace one line.
const std::string kValid = R"(name = "Test"
[geometry]
base_radius = 0.5
plate_radius = 0.4
base_offset = 10
plate_offset = 20
[legs]
length_min = 0.5
length_max = 0.9
[bodies.base_cross]
mass = 1
com = [0, 0, 0]
inertia = [0.01, 0.01, 0.01]
[bodies.cylinder]
mass = 5
com = [0, 0, 0.2]
inertia = [0.1, 0.1, 0.01]
[bodies.piston]
mass = 2
com = [0, 0, -0.1]
inertia = [0.05, 0.05, 0.005]
[bodies.top_cross]
mass = 1
com = [0, 0, 0]
inertia = [0.01, 0.01, 0.01]
[bodies.plate]
mass = 20
com = [0, 0, 0.1]
inertia = [1, 1, 1.5]
)";

std::string replaced(const std::string& from, const std::string& to) {
  const size_t at = kValid.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::string s = kValid;
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text, const RobotFileOptions& o = {}) {
  try {
    parseRobotText(text, "test.toml", o);
  } catch (const RobotFileError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotFile, ShippedRobotsLoadWithTheMODELsWarnings) {
  const RobotDescription e = loadRobot("E1500"), m = loadRobot("M600");
  EXPECT_EQ(e.name, "E1500");
  EXPECT_EQ(m.name, "M600");
  // docs/model.md section 4: the E1500 plate and piston and the M600 crosses.
  ASSERT_EQ(e.warnings.size(), 2u);
  EXPECT_NE(e.warnings[0].find("bodies.piston"), std::string::npos) << e.warnings[0];
  EXPECT_NE(e.warnings[1].find("bodies.plate"), std::string::npos) << e.warnings[1];
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_NE(m.warnings[0].find("bodies.base_cross"), std::string::npos);
  EXPECT_NE(m.warnings[1].find("bodies.top_cross"), std::string::npos);
}

TEST(RobotFile, StrictInertiaTurnsTheWarningIntoAnError) {
  RobotFileOptions strict;
  strict.strict_inertia = true;
  try {
    loadRobot("E1500", strict);
    FAIL() << "expected an error";
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle inequality"), std::string::npos) << e.what();
  }
}

TEST(RobotFile, AValidFileParses) { EXPECT_EQ(error_of(kValid), ""); }

TEST(RobotFile, PerLegValuesAreRead) {
  const std::string text = replaced("com = [0, 0, 0.2]",
                                    "com = [[0, 0.05, 0.2], [0, -0.05, 0.2], [0, 0.05, 0.2], [0, -0.05, 0.2], "
                                    "[0, 0.05, 0.2], [0, -0.05, 0.2]]");
  const RobotDescription r = parseRobotText(text, "test.toml");
  EXPECT_DOUBLE_EQ(r.legs[0].cylinder.com.y(), 0.05);
  EXPECT_DOUBLE_EQ(r.legs[1].cylinder.com.y(), -0.05);
}

struct BadInput {
  const char* what;
  std::string text;
  const char* expected;  // regex the message must match
};

class BadRobotFile : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadRobotFile, IsRefusedWithAMessageNamingTheKey) {
  const std::string message = error_of(GetParam().text);
  ASSERT_NE(message, "") << GetParam().what << " was accepted";
  EXPECT_TRUE(std::regex_search(message, std::regex(GetParam().expected))) << message;
  EXPECT_NE(message.find("test.toml"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadRobotFile,
    ::testing::Values(
        BadInput{"syntax", replaced("mass = 20", "mass = = 20"), "test.toml:[0-9]+:[0-9]+"},
        BadInput{"unknown key", replaced("length_max = 0.9", "length_max = 0.9\nlenght_min = 0.4"),
                 "legs.lenght_min: unknown key"},
        BadInput{"missing key", replaced("plate_radius = 0.4\n", ""), "geometry.plate_radius: missing"},
        BadInput{"wrong type", replaced("mass = 20", "mass = \"twenty\""), "bodies.plate.mass: expected a number"},
        BadInput{"wrong size", replaced("com = [0, 0, 0.1]", "com = [0, 0.1]"),
                 "bodies.plate.com: expected 3 numbers, got 2"},
        BadInput{"negative mass", replaced("mass = 5", "mass = -5"), "bodies.cylinder.mass.*must be positive"},
        BadInput{"zero mass", replaced("mass = 20", "mass = 0"), "bodies.plate.mass.*must be positive"},
        BadInput{"indefinite inertia", replaced("inertia = [1, 1, 1.5]", "inertia = [1, 1, 1.5, 2, 0, 0]"),
                 "bodies.plate.inertia: inertia tensor is not positive definite"},
        BadInput{"coincident joints",
                 replaced("base_radius = 0.5\nplate_radius = 0.4\nbase_offset = 10\nplate_offset = 20",
                          "base_joints = [[1,0,0],[0,1,0],[-1,0,0],[0,-1,0],[1,0,0],[0.5,0.5,0]]\n"
                          "plate_joints = [[0.5,0,0],[0,0.5,0],[-0.5,0,0],[0,-0.5,0],[0.3,0.3,0],[-0.3,0.3,0]]"),
                 "base joints of leg 1 and leg 5 coincide"},
        BadInput{"stroke", replaced("length_min = 0.5", "length_min = 0.95"),
                 "legs: length_min .* must be less than length_max"},
        BadInput{"not finite", replaced("mass = 20", "mass = nan"), "bodies.plate.mass: must be finite"},
        BadInput{"negative radius", replaced("base_radius = 0.5", "base_radius = -0.5"),
                 "geometry.base_radius: must be positive"},
        // Found with gsp dynamics: makeStageModel's home search threw, uncaught (exit 134).
        BadInput{"legs too short for the joint circles", replaced("base_radius = 0.5", "base_radius = 5"),
                 "legs: no level pose puts the legs at mid-stroke: mid-stroke is 0.7 m"},
        BadInput{"empty file", "", "name: missing"},
        // The [actuator] table: each value in its range at its line, and the values that must agree.
        BadInput{"negative rotor inertia", kValid + "[actuator]\nrotor_inertia = -1e-3\nscrew_lead = 0.01\n",
                 "test.toml:31:17: actuator.rotor_inertia: must be in \\[0, 10\\] kg m\\^2, got -0.001"},
        BadInput{"zero screw lead", kValid + "[actuator]\nscrew_lead = 0\n",
                 "test.toml:31:14: actuator.screw_lead: must be in \\(0, 1\\] m, got 0"},
        BadInput{"rotor without a lead", kValid + "[actuator]\nrotor_inertia = 1e-3\n",
                 "test.toml:31:.*actuator.screw_lead: is needed with rotor_inertia"},
        BadInput{"non-finite friction", kValid + "[actuator]\ncoulomb = inf\n", "actuator.coulomb: must be finite"},
        BadInput{"one leg's value out of range", kValid + "[actuator]\nviscous = [1, 2, 3, 4, -5, 6]\n",
                 "test.toml:31:.*actuator.viscous\\[4\\]: must be in \\[0, 1e\\+06\\] N s/m, got -5"},
        BadInput{"a list of five", kValid + "[actuator]\nviscous = [1, 2, 3, 4, 5]\n",
                 "actuator.viscous: expected a number \\(all legs\\) or a list of six, got a list of 5"},
        BadInput{"breakaway below Coulomb", kValid + "[actuator]\ncoulomb = 100\nbreakaway = 50\n",
                 "test.toml:32:.*actuator.breakaway: must be at least coulomb \\(100.*\\(leg 1\\)"},
        BadInput{"Stribeck without its speed", kValid + "[actuator]\ncoulomb = 100\nbreakaway = 150\n",
                 "actuator.stribeck_speed: is needed when breakaway exceeds coulomb"},
        BadInput{"knee above no-load speed",
                 kValid + "[actuator]\npeak_force = 1000\nknee_speed = 0.6\nno_load_speed = 0.5\n",
                 "test.toml:32:.*actuator.knee_speed: must be below no_load_speed \\(0.5"},
        BadInput{"rated above peak", kValid + "[actuator]\npeak_force = 1000\nrated_force = 2000\n",
                 "test.toml:32:.*actuator.rated_force: must not exceed peak_force"},
        BadInput{"no-load speed without a peak", kValid + "[actuator]\nno_load_speed = 0.5\n",
                 "actuator.peak_force: is needed with no_load_speed"},
        BadInput{"unknown actuator key", kValid + "[actuator]\nscrew_pitch = 0.01\n",
                 "actuator.screw_pitch: unknown key"},
        // toml++ 3.3.0 asserts on these in a debug build (issue 294); found by fuzz_robot_file.
        BadInput{"table header with a comment for a key", "[# bodies]\n" + kValid, "test.toml:1:2: .*key"},
        BadInput{"triple bracket header", "[[[1]]]\n" + kValid, "test.toml:1:"},
        // U+FDFF after a value: toml++ 3.3.0's whitespace table is UB here (fuzz/toml_known_issues.h).
        BadInput{"code point toml++ misclassifies", "name = \"x\"\xef\xb7\xbf\n", "test.toml:1:11:"}),
    [](const auto& info) {
      std::string n = info.param.what;
      for (char& c : n)
        c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return n;
    });

TEST(RobotFile, AMissingFileIsNamed) {
  try {
    readRobotFile("/nonexistent/robot.toml");
    FAIL();
  } catch (const RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace gsp::test

// The content hash outputs record of their inputs is SHA-256 (FIPS 180-2's
// examples), as `sha256sum` prints it.
TEST(ContentHash, IsSha256) {
  EXPECT_EQ(gsp::sha256Text(""), "sha256:e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(gsp::sha256Text("abc"), "sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(gsp::sha256Text("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "sha256:248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}
