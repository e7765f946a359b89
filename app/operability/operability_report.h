// What gsp operability prints and writes: per heading a table of the
// outcome over Hs and Tp, the workability under a scatter diagram, and the
// cases as CSV and JSON (with what produced them).
#pragma once

#include "operability_options.h"
#include "operability_sizing.h"
#include "operability_sweep.h"

#include "gsp/scatter_diagram.h"

#include <optional>
#include <string>
#include <vector>

namespace gsp::app {

struct OperabilityReport {
  const studies::OperabilityOptions& options;  // the grid, the scatter diagram's path (empty: none)
  std::string sweep_key;                       // what decided the results (operability_command.cpp)
  std::optional<ScatterDiagram> scatter;
  const std::vector<studies::SweepCase>& cases;  // in sweepCases' order: heading, then Tp, then Hs, then seed
  std::optional<studies::StrokeSizing> sizing;   // --size
};

void printOperabilityTable(const OperabilityReport& r);

// cases.csv, cases.json, sea_states.csv (a row per sea state and heading)
// and, with a scatter diagram, workability.csv under `out`, atomically;
// returns their paths.
std::vector<std::string> writeOperabilityFiles(const OperabilityReport& r, const std::string& out);

// The figures, from those files: a map of the outcome over Hs and Tp per
// heading and, with a scatter diagram, a polar plot of the workability over
// the heading; titled with `title`. Each file written (the script, its log,
// each PNG) is appended to `written`. A gnuplot problem is `problem` (the
// CSVs hold the data).
void plotOperability(const OperabilityReport& r, const std::string& out, const std::string& title,
                     std::vector<std::string>& written, std::string& problem);

}  // namespace gsp::app
