// What gsp operability prints and writes: per heading a table of the
// outcome over Hs and Tp, the workability under a scatter diagram, and the
// cases as CSV and JSON (with what produced them).
#pragma once

#include "operability_sweep.h"

#include "gsp/scatter_diagram.h"

#include <optional>
#include <string>
#include <vector>

namespace gsp::app {

struct OperabilityReport {
  std::vector<double> hs, tp, headings;
  int seeds = 1;
  std::string sweep_key;     // what decided the results (operability_command.cpp)
  std::string scatter_path;  // empty: no scatter diagram
  std::optional<ScatterDiagram> scatter;
  const std::vector<studies::SweepCase>& cases;  // heading, then Tp, then Hs, then seed, as make_cases orders them
};

// A sea state at a heading works when every seed of it does; the first
// limit (in case order) of a seed that does not is its outcome.
const studies::SweepCase* limitingSeed(const OperabilityReport& r, size_t heading, size_t tp, size_t hs);

// Workability at each heading (the scatter diagram's), in heading order.
std::vector<Workability> workabilityByHeading(const OperabilityReport& r);

void printOperabilityTable(const OperabilityReport& r);

// cases.csv, cases.json, sea_states.csv (a row per sea state and heading)
// and, with a scatter diagram, workability.csv under `out`, atomically;
// returns their paths.
std::vector<std::string> writeOperabilityFiles(const OperabilityReport& r, const std::string& out);

// The figures, from those files: a map of the outcome over Hs and Tp per
// heading and, with a scatter diagram, a polar plot of the workability over
// the heading; titled with `title`. A gnuplot problem is `problem` (the
// CSVs hold the data).
std::vector<std::string> plotOperability(const OperabilityReport& r, const std::string& out, const std::string& title,
                                         std::string& problem);

}  // namespace gsp::app
