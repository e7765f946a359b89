#include "replay_command.h"

#include "atomic_file.h"
#include "replay_page.h"
#include "replay_run_folder.h"

#include "gsp/printable_text.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace gsp::app {

namespace fs = std::filesystem;

std::string writeRunReplay(const std::string& run_directory, std::vector<std::string>& warnings,
                           const std::string& output) {
  std::string path = output.empty() ? (fs::path(run_directory) / "replay.html").string() : output;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec)) &&
      !(fs::is_regular_file(fs::symlink_status(path, ec)) && replay::isReplayPage(path)))
    throw replay::ReplayInputError(path +
                                   ": exists and is not a replay page gsp wrote: not replaced (remove it, or "
                                   "give --output another file)");
  const replay::ReplayScene scene = replay::readRunFolder(run_directory, warnings);
  writeFileAtomically(path, replay::replayPage(scene));
  return path;
}

void addReplayCommand(CLI::App& app) {
  struct Options {
    std::string run, output;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Writes the replay page of a run folder of gsp simulate (OUT/<run>, e.g. results/computed-torque): one HTML\n"
      "file that opens offline in a browser and shows the run's robots moving (legs coloured by stroke use or force),\n"
      "the ship, plate 2's goal, with a time slider, play/pause, speed and plots (README, Watching a run). gsp\n"
      "simulate writes it into each run folder unless --no-replay. The URL's #t=12.5 opens it at that time.\n"
      "Exit codes: 0 written, 2 not a run folder, a time series cut short or malformed, robot files changed since\n"
      "the run, or an --output that is not a replay page (never replaced), 3 the page cannot be written.");
  cmd->add_option("RUN_DIR", o->run, "the run folder (time_series.csv, provenance.json; scenario.toml beside it)")
      ->required();
  cmd->add_option("--output", o->output, "the page to write (default: RUN_DIR/replay.html)");
  cmd->callback([o] {
    std::vector<std::string> warnings;
    // What the reader warned of before it finished or refused.
    const auto print_warnings = [&warnings] {
      for (const std::string& w : warnings)
        std::cerr << "warning: " << printable(w) << "\n";
    };
    try {
      const std::string path = writeRunReplay(o->run, warnings, o->output);
      print_warnings();
      std::cout << printable(path) << "\n";
    } catch (const replay::ReplayInputError& e) {
      print_warnings();
      std::cerr << "gsp replay: " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(2);
    } catch (const OutputFileError& e) {
      std::cerr << "gsp replay: " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(3);
    }
  });
}

}  // namespace gsp::app
