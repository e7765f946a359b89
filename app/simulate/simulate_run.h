// gsp simulate's rendering of the study (studies/simulate_study.h): the
// plan printed, each run's files streamed under the output directory as
// its samples come, every file recorded in the directory's manifest
// (output_manifest.h), the report at the end.
#pragma once

#include "output_manifest.h"
#include "simulate_options.h"
#include "simulate_study.h"

#include "gsp/simulation.h"

#include <string>
#include <vector>

namespace gsp::app {

using studies::SimulateOptions;

// One run of the study; its files are under SimulateOptions::out/<its runKey>.
using SimulateRun = studies::ScenarioRun;

// The files gsp simulate writes under --out whatever the options, relative
// to it (scenario.toml, each run folder's time series, metrics, provenance
// and script): what a directory without a manifest must not hold
// (OutputManifest). The figures are named after the robots.
std::vector<std::string> simulateOutputs();

// Runs the scenario and prints its report. Once the inputs are known good,
// the earlier run's files in `manifest` are removed; every file written is
// recorded there and the manifest written after each run and at the end,
// also when the command fails. Returns 0, or 3 when the motion leaves the
// workspace, a run fails or an output file cannot be written; throws
// studies::RunInputError, RobotFileError and MotionFileError for bad input.
int runSimulate(const SimulateOptions& o, OutputManifest& manifest);

}  // namespace gsp::app
