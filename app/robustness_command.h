// gsp robustness: N plants drawn from a tolerance file, each run with both
// laws on estimated state while the controllers keep the nominal robots:
// the distribution of plate 2's error, of the leg forces and of the outcome;
// a table, a CSV and a figure.
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addRobustnessCommand(CLI::App& app);

}  // namespace gsp::app
