// gsp sensitivity: both laws on estimated state while one measurement
// parameter (the latency, the encoders' noise, the estimator's corner) takes
// each of a list of values: plate 2's residual error and the leg-force
// noise for each, and where each law goes unstable; a table, a CSV and a
// figure.
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addSensitivityCommand(CLI::App& app);

}  // namespace gsp::app
