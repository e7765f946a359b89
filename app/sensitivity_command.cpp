#include "sensitivity_command.h"

#include "gnuplot_figures.h"
#include "sensitivity_study.h"
#include "study_command.h"
#include "gsp/printable_text.h"
#include "simulate_flags.h"

#include "gsp/simulation.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

namespace {

using Options = SensitivityOptions;

std::string status_text(const SimulationResult& r) {
  if (r.status.ok()) return "stable";
  return fmt::format("unstable: {} at t = {:.3f} s", describe(r.status), r.failure_time);
}

void write_csv(const Options& o, const std::vector<SensitivityCase>& cases, const std::string& path) {
  std::string text =
      "parameter,value,law,status,failure_time_s,max_position_error_m,max_angle_error_rad,"
      "leg_force_noise_stage1_N,leg_force_noise_stage2_N,controller_faults\n";
  for (const SensitivityCase& c : cases) {
    const SimulationResult& r = c.result;
    text += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", parameterOf(o.vary).word, c.value, runKey(c.run),
                        r.status.ok() ? "stable" : "unstable", r.status.ok() ? 0.0 : r.failure_time,
                        r.stage[1].max_position_error, r.stage[1].max_angle_error, r.stage[0].leg_force_noise,
                        r.stage[1].leg_force_noise, r.controller_faults);
  }
  writeFileAtomically(path, text);
}

// Plate 2's error and the M600's force noise against the value, one curve
// per law from a data block of its stable cases: an unstable one has no
// point.
void plot(const Options& o, const std::vector<SensitivityCase>& cases, const std::string& dir,
          std::vector<std::string>& written, std::string& problem) {
  const SensitivityParameter& p = parameterOf(o.vary);
  std::string blocks;
  for (RunKind law : {RunKind::paper, RunKind::computed_torque}) {
    blocks += fmt::format("${} << EOD\n", law == RunKind::paper ? "paper" : "ct");
    for (const SensitivityCase& c : cases)
      if (c.run == law && c.result.status.ok())
        blocks +=
            fmt::format("{} {} {}\n", c.value, c.result.stage[1].max_position_error, c.result.stage[1].leg_force_noise);
    blocks += "EOD\n";
  }
  GnuplotScript gp(
      "set terminal pngcairo size 1000,800\nset grid\nset key top left\nset logscale y\nset format y '%g'\n" + blocks);
  std::string body = "set multiplot layout 2,1 title " +
                     gnuplotString(fmt::format("both laws on estimated state, {} varied; a law without a point "
                                               "there is unstable",
                                               p.name)) +
                     "\n";
  for (const auto& [column, label] :
       {std::pair{2, "plate 2's largest error from its goal (m)"}, std::pair{3, "M600 leg-force noise (N rms)"}}) {
    body += "set xlabel " + gnuplotString(fmt::format("{} ({})", p.name, unitOf(o.vary))) + "\nset ylabel " +
            gnuplotString(label) + "\n";
    body += fmt::format(
        "plot $paper using 1:{0} with linespoints title 'paper''s law', $ct using 1:{0} with linespoints title "
        "'computed torque'\n",
        column);
  }
  body += "unset multiplot\n";
  gp.figure("sensitivity_" + fileNamePart(p.word), body);
  gp.draw(dir, "sensitivity.gp", written, problem);
}

void run(const Options& o) {
  prepareOutputDirectory(o.out);
  OutputManifest manifest(o.out, "sensitivity", {"sensitivity.csv"});  // exit 2 when --out cannot be used
  const SensitivityParameter& p = parameterOf(o.vary);
  std::vector<std::string> warnings;
  std::vector<SensitivityCase> cases;
  try {
    cases = runSensitivity(o, warnings);
  } catch (const WorkspaceError& e) {
    throw CLI::ValidationError("--scale", e.what());
  }
  for (const std::string& w : warnings)
    std::cerr << "warning: " << printable(w) << "\n";  // as gsp simulate says them

  const bool deck = p.mounting == Mounting::deck;
  const auto& arm = SensitivityDeck::kLeverArm;
  const std::string where = deck ? fmt::format("sea state {} with the M600 on the deck at ({:g}, {:g}, {:g}) m",
                                               SensitivityDeck::kSeaState, arm[0], arm[1], arm[2])
                                 : fmt::format("sea state 6 at scale {}",
                                               fmt::join(findRow(sensitivityOptionTable(), "scale")->format(o), ","));
  fmt::print("both laws on estimated state{}, {} s of {}, {} varied:\n\n",
             o.actuators == Actuators::robot ? " with the robots' drives (--actuators robot)" : "", o.duration, where,
             p.name);
  fmt::print("{:>12} {:<16} {:>14} {:>14} {:>12} {:>12}  {}\n", fmt::format("{} ({})", p.word, unitOf(o.vary)), "law",
             "max e_p2 (m)", "max e_R2 (rad)", "noise 1 (N)", "noise 2 (N)", "status");
  for (const SensitivityCase& c : cases) {
    const SimulationResult& res = c.result;
    fmt::print("{:>12g} {:<16} {:>14.3e} {:>14.3e} {:>12.3f} {:>12.3f}  {}\n", c.value, runKey(c.run),
               res.stage[1].max_position_error, res.stage[1].max_angle_error, res.stage[0].leg_force_noise,
               res.stage[1].leg_force_noise, status_text(res));
  }
  manifest.removeEarlierFiles();
  const std::string csv = (std::filesystem::path(o.out) / "sensitivity.csv").string();
  writeRecorded(manifest, [&](std::vector<std::string>& written, std::string& problem) {
    write_csv(o, cases, csv);
    written.push_back(csv);
    if (!o.no_plots) plot(o, cases, o.out, written, problem);
  });
}

}  // namespace

void addSensitivityCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sensitivity",
      "Both laws on estimated state (the E1500 under the M600, the main job's sea; for the motion\n"
      "reference unit's parameters the M600 on the deck) while one measurement parameter takes each\n"
      "value of --values, in the unit gsp simulate's own flag for it takes (--latency in s): plate 2's\n"
      "largest error, each stage's leg-force noise and whether the law stays stable. Each value is a\n"
      "gsp simulate scenario. Writes sensitivity.csv and a figure under --out. Exit codes: 0 done\n"
      "(whatever the outcomes), 2 bad input, 3 an output cannot be written.");
  addStudyFlags(*cmd, sensitivityOptionTable(), findSensitivityProblem, "sensitivity", run);
}

}  // namespace gsp::app
