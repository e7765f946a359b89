#include "simulate_run.h"

#include "atomic_file.h"
#include "gsp/printable_text.h"
#include "progress_bar.h"
#include "provenance.h"
#include "replay_command.h"
#include "replay_run_folder.h"
#include "run_files.h"
#include "run_metrics.h"

#include "gsp/leg_drives.h"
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
  Renderer(const std::string& out, OutputManifest& manifest)
      : out_(out), scenario_file_((out_ / "scenario.toml").string()), manifest_(manifest) {}

  void warning(const std::string& text, bool) override { std::cerr << "warning: " << text << "\n"; }

  void planned(const ScenarioPlan& p) override {
    plan_ = &p;
    printPlan(p.options, p.model, p.motion_description, p.plan, p.reference);
    fmt::print("{}\n", studies::describeDrives(p.plant ? *p.plant : p.model));
    if (!p.options.plant_tolerances.empty())
      fmt::print("the plant: the robots with deviations drawn from {}, seed {}; the controllers keep the nominal\n",
                 printable(p.options.plant_tolerances), p.options.plant_seed);
    // The inputs are good (a bad one keeps the earlier results): the earlier
    // run's files go before the first of this one's.
    manifest_.removeEarlierFiles();
    // The scenario as run, every key: `gsp simulate --scenario` repeats it.
    writeFileAtomically(scenario_file_, studies::scenarioText(p.options,
                                                              "The scenario of the runs in this folder, every key as "
                                                              "run; repeat them with\ngsp simulate --scenario " +
                                                                  scenario_file_));
    manifest_.record(scenario_file_);
    manifest_.write();
  }

  void runStarts(const ScenarioRun& r) override {
    files_ = std::make_unique<RunFiles>((out_ / studies::runKey(r.run)).string(),
                                        !LegDrives(plan_->plant ? *plan_->plant : plan_->model).ideal());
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
    // Recorded also when a file fails: the manifest of a failed command
    // lists what it did write.
    const auto record = [&] {
      for (const std::string& f : files_->written())
        manifest_.record(f);
    };
    try {
      files_->finish(r.result, plot_context(r, p.model, p.plan, p.reference, setting(o, *p.motion, p.reference)),
                     !o.no_plots);
    } catch (...) {
      record();
      throw;
    }
    record();
    files_.reset();
    const std::string provenance = (out_ / studies::runKey(r.run) / "provenance.json").string();
    writeFileAtomically(provenance, provenanceJson(o, p.model, p.plant.get(), *p.motion, p.reference, r));
    manifest_.record(provenance);
    if (!o.no_replay) write_replay((out_ / studies::runKey(r.run)).string());
    // After each run: a command interrupted later leaves the runs done listed.
    manifest_.write();
  }

  const std::vector<SimulateRun>& runs() const { return runs_; }

 private:
  // The run's replay page, from its folder as written (the page gsp replay
  // writes); a folder it cannot read is a warning, not the run's failure.
  void write_replay(const std::string& run_directory) {
    std::vector<std::string> warnings;
    try {
      manifest_.record(writeRunReplay(run_directory, warnings));
    } catch (const replay::ReplayInputError& e) {
      warnings.push_back(std::string("no replay page: ") + e.what());
    }
    for (const std::string& w : warnings)
      std::cerr << "warning: " << gsp::printable(w) << "\n";
  }

  std::filesystem::path out_;
  std::string scenario_file_;
  OutputManifest& manifest_;
  const ScenarioPlan* plan_ = nullptr;
  std::unique_ptr<RunFiles> files_;
  std::function<void(double)> progress_;
  std::vector<SimulateRun> runs_;
};

// The manifest of a command that failed, listing what it wrote before; a
// manifest that cannot be written is one more message.
void write_manifest_after_failure(OutputManifest& manifest) {
  try {
    manifest.write();
  } catch (const OutputFileError& e) {
    std::cerr << "gsp simulate: " << gsp::printable(e.what()) << "\n";
  }
}

}  // namespace

std::vector<std::string> simulateOutputs() {
  std::vector<std::string> files{"scenario.toml"};
  for (const studies::RunKind run : studies::allRuns())
    for (const char* name :
         {"time_series.csv", "metrics.json", "provenance.json", "plots.gp", "plots.log", "replay.html"})
      files.push_back(std::string(studies::runKey(run)) + "/" + name);
  return files;
}

int runSimulate(const SimulateOptions& o, OutputManifest& manifest) {
  const auto t0 = std::chrono::steady_clock::now();
  Renderer renderer(o.out, manifest);
  studies::ScenarioOutcome outcome;
  try {
    outcome = studies::runScenario(o, renderer);
  } catch (const studies::WorkspaceError& e) {
    std::cerr << "gsp simulate: " << e.what() << "\n";
    write_manifest_after_failure(manifest);
    return 3;
  } catch (const OutputFileError& e) {
    // A file that could not be written is never listed as written.
    std::cerr << "gsp simulate: " << gsp::printable(e.what()) << "\n";
    write_manifest_after_failure(manifest);
    return 3;
  } catch (...) {
    write_manifest_after_failure(manifest);
    throw;
  }
  try {
    manifest.write();
  } catch (const OutputFileError& e) {
    std::cerr << "gsp simulate: " << gsp::printable(e.what()) << "\n";
    return 3;
  }
  printResults(renderer.runs(), outcome.plan.model, studies::isPapersScenario(outcome.plan.options),
               !outcome.plan.options.upper_motion_file.empty());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printFiles(manifest.files(), renderer.runs().size(), o.duration, wall);
  return 0;
}

}  // namespace gsp::app
