// gsp excite: an excitation for one stage's identification, designed and
// written as a motion file (excite_study.h).
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addExciteCommand(CLI::App& app);

}  // namespace gsp::app
