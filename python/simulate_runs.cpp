#include "simulate_runs.h"

#include "interrupts.h"

#include <cmath>

namespace gsp::python {

namespace {

class Keeper : public studies::ScenarioObserver {
 public:
  explicit Keeper(KeptSimulation& k) : k_(k) {}
  void warning(const std::string& text, bool robot) override {
    (robot ? k_.robot_warnings : k_.warnings).push_back(text);
  }
  void planning() override { stopOnInterrupt(); }  // planning a long run takes seconds
  void runStarts(const studies::ScenarioRun& r) override {
    k_.rows.emplace_back().reserve(static_cast<size_t>(std::lround(r.options.duration / r.options.output_period)) + 1);
  }
  void sample(const studies::ScenarioRun&, const SimulationSample& row) override { k_.rows.back().push_back(row); }
  void progress(const studies::ScenarioRun&, double) override { stopOnInterrupt(); }

 private:
  KeptSimulation& k_;
};

}  // namespace

KeptSimulation runSimulation(const studies::SimulateOptions& options) {
  KeptSimulation k;
  Keeper keeper(k);
  k.outcome = studies::runScenario(options, keeper);
  return k;
}

}  // namespace gsp::python
