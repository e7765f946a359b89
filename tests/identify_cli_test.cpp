// gsp identify as a user runs it: a record of a changed E1500 (the
// identification test's plant) in gsp simulate's columns, identified into a
// robot file that gsp reads back and that predicts the plant's forces; and
// records that must be refused with their line, exit 2, nothing written.
#include "identification_records.h"

#include "gsp/robot_file.h"
#include "run_command.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gsp::test {
namespace {

namespace fs = std::filesystem;

std::string scratch() {
  std::string dir = ::testing::TempDir() + "gsp_identify_cli/" + std::to_string(getpid());
  fs::create_directories(dir);
  return dir;
}

CommandOutcome gsp(const std::string& args) { return runCommand(std::string(GSP_EXE) + " " + args); }

std::string write(const std::string& name, const std::string& text) {
  std::string path = scratch() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string& record_text() {
  static const std::string text = [] {
    const StageModel nominal = makeStageModel(loadRobot("E1500"));
    const StageModel plant = makeStageModel(changedPlant(nominal.robot));
    return recordCsv(recordOf(plant, testExcitation(nominal), 40, 500, 1e-6, 20, 7), 1);
  }();
  return text;
}

TEST(IdentifyCli, WritesARobotFileThatPredictsThePlant) {
  const std::string record = write("record.csv", record_text()), out = scratch() + "/out";
  const CommandOutcome o = gsp("identify --record " + record + " --out " + out);
  std::cout << o.output;
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f : {"parameters.csv", "validation.csv", "E1500_identified.toml", "gsp-manifest.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  EXPECT_NE(o.output.find("force prediction on the validation part"), std::string::npos);
  // The file is a robot gsp reads, and it knows the payload the nominal robot did not.
  const RobotDescription identified = readRobotFile(out + "/E1500_identified.toml");
  const StageModel model = makeStageModel(identified);
  const StageModel plant = makeStageModel(changedPlant(loadRobot("E1500")));
  const StageModel nominal = makeStageModel(loadRobot("E1500"));
  Rng rng(9);
  double err_identified = 0, err_nominal = 0;
  for (int n = 0; n < 30; ++n) {
    const Vector6d p = randomPose(nominal, rng, 0.5), pd = randomVector6(rng, 0.2), pdd = randomVector6(rng, 1.0);
    Vector6d truth, got, before;
    predictedForces(plant, p, pd, pdd, truth);
    predictedForces(model, p, pd, pdd, got);
    predictedForces(nominal, p, pd, pdd, before);
    err_identified = std::max(err_identified, (got - truth).cwiseAbs().maxCoeff());
    err_nominal = std::max(err_nominal, (before - truth).cwiseAbs().maxCoeff());
  }
  std::cout << "[ info ] largest leg force error on 30 states: nominal " << err_nominal << " N, identified "
            << err_identified << " N\n";
  // Off the excitation (random states, all axes), where the weakly excited
  // parameters (the reflected masses, +-500 kg here) rest on the nominal
  // robot as the prior: measured 11 N against 848 N.
  EXPECT_LT(err_identified, 0.05 * err_nominal);
}

// Each damaged record: its problem named with its line, exit 2, no file written.
TEST(IdentifyCli, RefusesADamagedRecordWithItsLine) {
  std::vector<std::string> lines;
  std::istringstream in(record_text());
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& l : v)
      s += l + "\n";
    return s;
  };
  const auto field = [](std::string line, int index, const std::string& value) {
    size_t start = 0;
    for (int k = 0; k < index; ++k)
      start = line.find(',', start) + 1;
    const size_t end = line.find(',', start);
    return line.replace(start, end == std::string::npos ? std::string::npos : end - start, value);
  };
  struct Damage {
    std::string name, expected;
    std::vector<std::string> lines;
  };
  std::vector<Damage> damaged;
  {
    std::vector<std::string> v = lines;
    v.erase(v.begin() + 101, v.begin() + 104);  // three rows lost: a gap before line 102
    damaged.push_back({"gap", ":102: t_s: a step of", v});
  }
  {
    std::vector<std::string> v = lines;
    v[200] = field(v[200], 3, "nan");
    damaged.push_back({"nan", ":201: leg_length_1_3_m: \"nan\" is not a finite number", v});
  }
  {
    std::vector<std::string> v = lines;
    std::swap(v[300], v[301]);
    damaged.push_back({"order", ":301: t_s:", v});
  }
  {
    std::vector<std::string> v = lines;
    v[400] = v[400].substr(0, v[400].rfind(','));
    damaged.push_back({"count", ":401: 12 fields where the header has 13", v});
  }
  {
    std::vector<std::string> v = lines;
    v[500] = field(v[500], 2, "2.4");
    damaged.push_back({"stroke", ":501: leg_length_1_2_m: 2.4 m is outside the E1500's stroke", v});
  }
  for (const Damage& d : damaged) {
    const std::string record = write(d.name + ".csv", joined(d.lines)), out = scratch() + "/out_" + d.name;
    const CommandOutcome o = gsp("identify --record " + record + " --out " + out);
    EXPECT_EQ(o.exit_code, 2) << d.name << ": " << o.output;
    EXPECT_NE(o.output.find(d.expected), std::string::npos) << d.name << ": " << o.output;
    EXPECT_FALSE(fs::exists(fs::path(out) / "parameters.csv")) << d.name;
    EXPECT_FALSE(fs::exists(fs::path(out) / "E1500_identified.toml")) << d.name;
  }
}

}  // namespace
}  // namespace gsp::test
