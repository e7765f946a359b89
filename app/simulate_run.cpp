#include "simulate_run.h"

#include "atomic_file.h"
#include "gsp/printable_text.h"
#include "progress_bar.h"
#include "provenance.h"
#include "run_files.h"
#include "scenario_file.h"
#include "simulate_report.h"
#include "simulate_study.h"

#include "gsp/ship_motion.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

namespace gsp::app {

namespace {

using studies::ScenarioPlan;
using studies::ScenarioRun;

// The sea (or the record), the heading and the scale, short enough for a title.
std::string setting(const SimulateOptions& o, const MotionSource& motion, const PlateReference& reference) {
  std::string sea = "recorded motion " + std::filesystem::path(o.motion_file).filename().string();
  if (const auto* ship = dynamic_cast<const ShipMotion*>(&motion))
    sea = fmt::format("sea state {}, Hs {:.2f} m, Tp {:.1f} s, heading {:g} deg", o.sea_state,
                      ship->significantHeight(), ship->peakPeriod(), o.heading_deg);
  if (o.mounting == Mounting::deck)
    return fmt::format("{}; on the deck at ({:g}, {:g}, {:g}) m", sea, o.lever_arm[0], o.lever_arm[1], o.lever_arm[2]);
  return fmt::format("{}; reference x {:.4g} / x {:.4g} (translations / rotations)", sea, reference.translation_scale,
                     reference.rotation_scale);
}

RunPlotContext plot_context(const SimulateRun& r, const DualStageModel& m, const ReferencePlan& plan,
                            const PlateReference& reference, const std::string& setting_text) {
  RunPlotContext c;
  c.title = r.label;
  c.setting = setting_text;
  c.lower_name = m.lower.robot.name;
  c.upper_name = m.upper.robot.name;
  c.on_deck = m.mounting == Mounting::deck;
  c.home1 = reference.home1;
  c.goal2 = plan.plate2_goal;
  c.translation_scale = reference.translation_scale;
  c.rotation_scale = reference.rotation_scale;
  const StageModel* stages[2] = {&m.lower, &m.upper};
  for (int k = 0; k < 2; ++k) {
    c.leg_min[k] = stages[k]->leg_min;
    c.leg_max[k] = stages[k]->leg_max;
    c.force_limit[k] = stages[k]->force_limit;
  }
  return c;
}

// The study rendered as it goes: warnings on stderr, the plan and the
// scenario as run once planned, each run's rows into its files.
class Renderer : public studies::ScenarioObserver {
 public:
  explicit Renderer(const std::string& out) : out_(out), scenario_file_((out_ / "scenario.toml").string()) {}

  void warning(const std::string& text, bool) override { std::cerr << "warning: " << text << "\n"; }

  void planned(const ScenarioPlan& p) override {
    plan_ = &p;
    printPlan(p.options, p.model, p.motion_description, p.plan, p.reference);
    // The scenario as run, every key: `gsp simulate --scenario` repeats it.
    writeFileAtomically(scenario_file_, studies::scenarioText(p.options,
                                                              "The scenario of the runs in this folder, every key as "
                                                              "run; repeat them with\ngsp simulate --scenario " +
                                                                  scenario_file_));
  }

  void runStarts(const ScenarioRun& r) override {
    files_ = std::make_unique<RunFiles>((out_ / studies::runKey(r.run)).string());
    progress_ = progressBar(r.label);
  }
  void sample(const ScenarioRun&, const SimulationSample& row) override { files_->add(row); }
  void progress(const ScenarioRun&, double fraction) override { progress_(fraction); }

  void runEnds(const ScenarioRun& s) override {
    SimulateRun& r = runs_.emplace_back();
    static_cast<ScenarioRun&>(r) = s;
    reportRunProblems(r);
    const ScenarioPlan& p = *plan_;
    const SimulateOptions& o = p.options;
    r.files = files_->finish(
        r.result, plot_context(r, p.model, p.plan, p.reference, setting(o, *p.motion, p.reference)), !o.no_plots);
    const std::string provenance = (out_ / studies::runKey(r.run) / "provenance.json").string();
    writeFileAtomically(provenance, provenanceJson(o, p.model, *p.motion, p.reference, r));
    r.files.push_back(provenance);
    files_.reset();
  }

  const std::vector<SimulateRun>& runs() const { return runs_; }
  const std::string& scenarioFile() const { return scenario_file_; }

 private:
  std::filesystem::path out_;
  std::string scenario_file_;
  const ScenarioPlan* plan_ = nullptr;
  std::unique_ptr<RunFiles> files_;
  std::function<void(double)> progress_;
  std::vector<SimulateRun> runs_;
};

}  // namespace

int runSimulate(const SimulateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Renderer renderer(o.out);
  studies::ScenarioOutcome outcome;
  try {
    outcome = studies::runScenario(o, renderer);
  } catch (const studies::WorkspaceError& e) {
    std::cerr << "gsp simulate: " << e.what() << "\n";
    return 3;
  } catch (const OutputFileError& e) {
    // A file that could not be written is never listed as written.
    std::cerr << "gsp simulate: " << gsp::printable(e.what()) << "\n";
    return 3;
  }
  printResults(renderer.runs(), outcome.plan.model, studies::isPapersScenario(outcome.plan.options));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printFiles(renderer.scenarioFile(), renderer.runs(), o.duration, wall);
  return 0;
}

}  // namespace gsp::app
