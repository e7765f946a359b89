// gsp simulate's command line (the real flags of addSimulateFlags, with the
// numeric checks of checkNumericFlags): the input is the argument vector,
// one argument per line. Every argument vector is either refused (a CLI11
// parse error, std::invalid_argument naming a flag, a ScenarioFileError) or
// merged into options that pass the checks the run relies on; nothing else
// may escape, and nothing runs.
#include "argument_lines.h"
#include "flag_checks.h"
#include "scenario_file.h"
#include "simulate_flags.h"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = gsp::fuzz::argumentLines(data, size, "simulate");
  if (args.empty()) return 0;

  CLI::App app;
  gsp::app::SimulateFlags flags;
  CLI::App* command = app.add_subcommand("simulate");
  gsp::app::addSimulateFlags(*command, flags);
  gsp::app::checkNumericFlags(app);
  try {
    gsp::fuzz::parseArguments(app, args);
    const gsp::studies::SimulateOptions o = gsp::app::mergedOptions(flags);
    if (gsp::studies::findOptionProblem(o)) std::abort();  // merged options must be valid
    if (!(o.duration / o.dt <= gsp::studies::SimulateLimits::kMaxPlantSteps)) std::abort();
  } catch (const CLI::ParseError&) {
  } catch (const std::invalid_argument&) {
  } catch (const gsp::studies::ScenarioFileError&) {
  }
  return 0;
}
