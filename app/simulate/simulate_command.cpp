#include "simulate_command.h"

#include "output_manifest.h"
#include "simulate_flags.h"
#include "simulate_run.h"
#include "simulate_description.h"

#include "gsp/motion_csv.h"
#include "gsp/robot_file.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include "gsp/tolerances.h"
#include "gsp/vessel_rao.h"

#include <memory>
#include <stdexcept>

namespace gsp::app {

namespace {

// The errors that are bad input (exit 2): the flags, the scenario, robot and
// motion files, and what only shows once the robots and the motion are known.
bool is_bad_input(const std::exception& e) {
  return dynamic_cast<const studies::ScenarioFileError*>(&e) || dynamic_cast<const studies::RunInputError*>(&e) ||
         dynamic_cast<const RobotFileError*>(&e) || dynamic_cast<const MotionFileError*>(&e) ||
         dynamic_cast<const ToleranceFileError*>(&e) || dynamic_cast<const VesselFileError*>(&e) ||
         dynamic_cast<const std::invalid_argument*>(&e);
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto flags = std::make_shared<SimulateFlags>();
  auto* cmd = app.add_subcommand(
      "simulate",
      "The paper's scenario: plate 1 reproduces a ship's motion at sea about its home (1:1 where both stages\n"
      "stay inside their strokes, else at the largest scale at which they do, the same for every run: --scale),\n"
      "plate 2 is held at a world pose. Runs the paper's PD law with forces compensation (on the decoupled plant,\n"
      "as the paper, and on the coupled plant) and a computed-torque law on the coupled plant; prints the metrics\n"
      "beside the paper's, writes time series (CSV), metrics and provenance (JSON), the paper's figures (PNG) and\n"
      "the scenario as run (scenario.toml, which repeats the runs) under --out, and gsp-manifest.json listing every\n"
      "file written: a rerun into the same --out first removes the files its manifest lists, and nothing else (an\n"
      "--out that holds such files without a manifest is refused). A run that reaches a limit ends there as a\n"
      "result, \"not workable\" with the limit in its metrics.json, and the others go on.\n"
      "Exit codes: 0 done (whatever the runs' outcomes), 2 bad input (flags, scenario, robot or motion files, a\n"
      "goal that cannot be held, an --out that cannot be used as it is), 3 the reference at a set --scale leaves\n"
      "the workspace (the message names the time, the stage and the leg) or an output file cannot be written\n"
      "(named, with the reason).");
  addSimulateFlags(*cmd, *flags);
  cmd->callback([flags] {
    int rc;
    try {
      const SimulateOptions options = mergedOptions(*flags);
      prepareOutputDirectory(options.out);
      OutputManifest manifest(options.out, "simulate", simulateOutputs());  // exit 2 when --out cannot be used
      rc = runSimulate(options, manifest);
    } catch (const std::exception& e) {
      if (!is_bad_input(e)) throw;
      std::cerr << "gsp simulate: " << e.what() << "\n";
      rc = 2;
    }
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace gsp::app
