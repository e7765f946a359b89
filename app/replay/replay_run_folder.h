// A `gsp simulate` run folder read back for its replay page: the time series
// (time_series.csv, by its columns' names), the provenance (provenance.json:
// the run, the robots' content hashes, the sea, the scales) and the scenario
// as run (../scenario.toml: the robots, the goal, the duration). A folder
// that is not a run, a time series cut short or malformed, or robot files
// changed since the run are refused, naming the file, the line, column or
// key and the reason.
#pragma once

#include "replay_scene.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::replay {

class ReplayInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Reads the run folder `directory`; what is worth a warning but still
// drawn (a last row cut short by an interrupted run) is appended to
// `warnings`. Throws ReplayInputError.
ReplayScene readRunFolder(const std::string& directory, std::vector<std::string>& warnings);

// directory/replay.html, written atomically from the folder; returns its
// path. Throws ReplayInputError, OutputFileError.
std::string writeRunReplay(const std::string& directory, std::vector<std::string>& warnings);

}  // namespace gsp::replay
