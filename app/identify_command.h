// gsp identify: a recorded run of one stage to the base parameters, their
// deviations, the force prediction on the validation part before and after,
// and a robot file with physically consistent parameters (identify_study.h).
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addIdentifyCommand(CLI::App& app);

}  // namespace gsp::app
