#include "simulate_flags.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gsp::app {

void addSimulateFlags(CLI::App& command, SimulateFlags& flags) {
  command
      .add_option(
          "--scenario", flags.scenario,
          "read the options from a scenario file (TOML, see scenarios/paper.toml, at most 16 MiB); flags given as well "
          "override it")
      ->check(CLI::ExistingFile);
  flags.options = std::make_unique<OptionFlags<SimulateOptions>>(command, studies::simulateOptionTable());
}

SimulateOptions mergedOptions(SimulateFlags& flags) {
  // --out and --no-plots have no scenario key: their rows are copied as any given.
  return studies::mergedOptions(flags.scenario, flags.options->values(), flags.options->given<studies::GivenOption>());
}

void prepareOutputDirectory(const std::string& out) {
  namespace fs = std::filesystem;
  if (out.empty()) throw std::invalid_argument("--out: must name a directory, got an empty path");
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw std::invalid_argument("--out: " + out + " exists and is not a directory");
  if (!fs::exists(st) && !fs::create_directories(out, ec) && ec)
    throw std::invalid_argument("--out: cannot create the directory " + out + ": " + ec.message());
  if (::access(out.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument("--out: cannot write into " + out + ": " + std::strerror(errno));
}

}  // namespace gsp::app
