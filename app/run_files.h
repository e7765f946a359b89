// Files a `gsp simulate` run writes: the time series (CSV), the metrics
// (JSON) and the paper's figures (PNG, drawn by gnuplot).
#pragma once

#include "gsp/simulation.h"

#include <nlohmann/json.hpp>

#include <string>

namespace gsp::app {

// Column names of the time series, in order (units in the names).
std::string timeSeriesHeader();
void writeTimeSeries(const std::string& path, const SimulationResult& r);

nlohmann::ordered_json metricsJson(const SimulationResult& r);

// Draws the paper's figures for one run from its CSV: plate motion, errors,
// and leg lengths, velocities, accelerations and forces, for each stage.
// Returns the PNG files written, empty (with a message in `problem`) when
// gnuplot is missing or fails.
std::vector<std::string> plotRun(const std::string& csv, const std::string& directory, const std::string& title,
                                 const std::string& lower_name, const std::string& upper_name, std::string& problem);

// All of one run's files in `directory` (created): time_series.csv,
// metrics.json and, with `plots` and rows to plot, the figures (a gnuplot
// problem is a warning on stderr). Returns the files written.
std::vector<std::string> writeRunFiles(const std::string& directory, const SimulationResult& r,
                                       const std::string& title, const std::string& lower_name,
                                       const std::string& upper_name, bool plots);

}  // namespace gsp::app
