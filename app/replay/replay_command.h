// gsp replay RUN_DIR: the replay page (replay_page.h) of a run folder that
// gsp simulate wrote, and the call with which gsp simulate writes it into
// each run folder.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace gsp::app {

// RUN_DIR/replay.html (or `output`) from the run folder, written atomically;
// returns its path. A file there that is not a gsp replay page is not
// replaced (ReplayInputError). Throws replay::ReplayInputError for a folder
// that is not a run, OutputFileError when the page cannot be written.
std::string writeRunReplay(const std::string& run_directory, std::vector<std::string>& warnings,
                           const std::string& output = "");

void addReplayCommand(CLI::App& app);

}  // namespace gsp::app
