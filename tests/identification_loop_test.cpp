// Issue 27's loop closed, run as a user runs it: the M600 with a payload
// 20 % heavier than its robot file says (examples/identification), excited
// on a still foundation (gsp excite, gsp simulate --mounting deck
// --sea-state 0 --upper-motion), identified from the record (gsp identify),
// and computed torque in the lab stack on the main job's sea with the
// nominal, the true and the identified robot: the identified one must hold
// plate 2 within twice the error the true parameters reach, and far better
// than the nominal one.
#include "run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

namespace fs = std::filesystem;

int gsp(const std::string& args, std::string& output) {
  const gsp::test::CommandOutcome o = gsp::test::runCommand(std::string(GSP_EXE) + " " + args);
  output = o.output;
  return o.exit_code;
}

double plate2_max_error(const std::string& run_dir) {
  std::ifstream in(run_dir + "/computed-torque/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  return m["stage2"]["max_position_error_m"].get<double>();
}

TEST(IdentificationLoop, TheIdentifiedRobotHoldsPlate2NearlyAsTheTrueOne) {
  const std::string dir = ::testing::TempDir() + "gsp_identification_loop/" + std::to_string(getpid());
  fs::create_directories(dir);
  const std::string examples = std::string(GSP_SOURCE_DIR) + "/examples/identification/";
  const std::string nominal = examples + "M600_payload.toml", plant = examples + "M600_payload_plant.toml";
  std::string out;
  ASSERT_EQ(
      gsp("excite --stage upper --robot " + nominal + " --periods 4 --evaluations 1000 --out " + dir + "/ex", out), 0)
      << out;
  ASSERT_EQ(gsp("simulate --mounting deck --sea-state 0 --upper-motion " + dir + "/ex/excitation.csv --upper " +
                    nominal + " --plant-upper " + plant +
                    " --runs computed-torque --actuators robot --output-period 0.002 --duration 40 --no-plots --out " +
                    dir + "/rec",
                out),
            0)
      << out;
  ASSERT_EQ(gsp("identify --record " + dir + "/rec/computed-torque/time_series.csv --stage upper --robot " + nominal +
                    " --out " + dir + "/id",
                out),
            0)
      << out;
  std::cout << out.substr(out.find("force prediction"), 400) << "\n";
  const std::string identified = dir + "/id/M600_payload_identified.toml";
  ASSERT_TRUE(fs::exists(identified));
  double error[3];
  const std::string robots[3] = {nominal, plant, identified};
  const char* names[3] = {"nominal", "true", "identified"};
  for (int k = 0; k < 3; ++k) {
    const std::string run = dir + "/run_" + names[k];
    ASSERT_EQ(gsp("simulate --upper " + robots[k] + " --plant-upper " + plant +
                      " --runs computed-torque --actuators robot --friction-compensation desired --duration 30 "
                      "--no-plots --out " +
                      run,
                  out),
              0)
        << out;
    error[k] = plate2_max_error(run);
  }
  std::cout << "[ info ] plate 2's largest error with the nominal, the true and the identified robot: " << error[0]
            << ", " << error[1] << ", " << error[2] << " m\n";
  EXPECT_LT(error[2], 2 * error[1]);
  EXPECT_LT(error[2], 0.2 * error[0]);
}

}  // namespace
