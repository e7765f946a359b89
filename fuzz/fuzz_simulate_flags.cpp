// gsp simulate's command line (the real flags of addSimulateFlags, with the
// numeric checks of checkNumericFlags): the input is the argument vector,
// one argument per line. Every argument vector is either refused (a CLI11
// parse error, std::invalid_argument naming a flag, a ScenarioFileError) or
// merged into options that pass the checks the run relies on; nothing else
// may escape, and nothing runs.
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
  std::vector<std::string> args{"simulate"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  args.push_back(current);
  if (args.size() > 64) return 0;

  CLI::App app;
  gsp::app::SimulateFlags flags;
  CLI::App* command = app.add_subcommand("simulate");
  gsp::app::addSimulateFlags(*command, flags);
  gsp::app::checkNumericFlags(app);
  std::vector<const char*> argv{"gsp"};
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    const gsp::app::SimulateOptions o = gsp::app::mergedOptions(flags);
    if (gsp::app::findOptionProblem(o)) std::abort();  // merged options must be valid
    if (!(o.duration / o.dt <= gsp::app::SimulateLimits::kMaxPlantSteps)) std::abort();
  } catch (const CLI::ParseError&) {
  } catch (const std::invalid_argument&) {
  } catch (const gsp::app::ScenarioFileError&) {
  }
  return 0;
}
