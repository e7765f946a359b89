// Files a `gsp simulate` run writes: the time series (CSV, the columns'
// units in their names), the metrics (JSON) and the paper's figures (PNG,
// drawn by gnuplot: plate motion, errors, and leg lengths, velocities,
// accelerations and forces, for each stage).
#pragma once

#include "gsp/simulation.h"

#include <string>
#include <vector>

namespace gsp::app {

// All of one run's files in `directory` (created): time_series.csv,
// metrics.json and, with `plots` and rows to plot, the figures (a gnuplot
// problem is a warning on stderr). Returns the files written.
std::vector<std::string> writeRunFiles(const std::string& directory, const SimulationResult& r,
                                       const std::string& title, const std::string& lower_name,
                                       const std::string& upper_name, bool plots);

}  // namespace gsp::app
