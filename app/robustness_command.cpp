#include "robustness_command.h"

#include "gnuplot_figures.h"
#include "operability_mpi.h"
#include "robustness_study.h"
#include "study_command.h"
#include "simulate_flags.h"

#include "simulate_description.h"

#include "gsp/printable_text.h"
#include "gsp/tolerances.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

namespace {

using Options = RobustnessOptions;

std::string outcome_text(const SimulationResult& r) {
  if (r.status.ok()) return "workable";
  return fmt::format("not workable: {} at t = {:.3f} s", describe(r.status), r.failure_time);
}

// One row per plant and law, in plant order: the same bytes for any number of threads.
void write_csv(const std::vector<RobustnessCase>& cases, const std::string& path) {
  std::string text =
      "plant,plant_seed,law,outcome,limit_time_s,mean_position_error_m,max_position_error_m,max_angle_error_deg,"
      "max_leg_force_stage1_N,max_leg_force_stage2_N,rated_force_use_stage1,rated_force_use_stage2\n";
  for (const RobustnessCase& c : cases) {
    const SimulationResult& r = c.result;
    text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", c.plant, c.plant_seed, runKey(c.run),
                        r.status.ok() ? "workable" : "not workable", r.status.ok() ? 0.0 : r.failure_time,
                        r.stage[1].mean_position_error, r.stage[1].max_position_error,
                        r.stage[1].max_angle_error / kDegToRad, r.stage[0].max_leg_force, r.stage[1].max_leg_force,
                        r.stage[0].rated_force_use, r.stage[1].rated_force_use);
  }
  writeFileAtomically(path, text);
}

// Plate 2's largest error over the plants, sorted: the fraction of plants
// at or below each error, one curve per law (its workable plants).
void plot(const std::vector<RobustnessCase>& cases, const std::string& dir, std::vector<std::string>& written,
          std::string& problem) {
  std::string blocks;
  for (RunKind law : {RunKind::paper, RunKind::computed_torque}) {
    std::vector<double> errors;
    int plants = 0;
    for (const RobustnessCase& c : cases)
      if (c.run == law) {
        ++plants;
        if (c.result.status.ok()) errors.push_back(c.result.stage[1].max_position_error);
      }
    std::sort(errors.begin(), errors.end());
    blocks += fmt::format("${} << EOD\n", law == RunKind::paper ? "paper" : "ct");
    for (size_t k = 0; k < errors.size(); ++k)
      blocks += fmt::format("{} {}\n", errors[k], static_cast<double>(k + 1) / plants);
    blocks += "EOD\n";
  }
  GnuplotScript gp("set terminal pngcairo size 1000,600\nset grid\nset key bottom right\nset logscale x\n" + blocks);
  gp.figure("robustness",
            "set title " +
                gnuplotString("plate 2's largest error over the plants drawn; a curve short of 1: the other "
                              "plants reached a limit") +
                "\nset xlabel " + gnuplotString("plate 2's largest error from its goal (m)") + "\nset ylabel " +
                gnuplotString("fraction of the plants") +
                "\nset yrange [0:1.02]\nplot $paper using 1:2 with steps lc 1 title 'paper''s law', $paper using 1:2 "
                "with points pt 7 lc 1 notitle, $ct using 1:2 with steps lc 2 title 'computed torque', $ct using "
                "1:2 with points pt 7 lc 2 notitle\n");
  gp.draw(dir, "robustness.gp", written, problem);
}

void print_summary(const Options& o, const std::vector<RobustnessCase>& cases) {
  fmt::print("{} plants drawn from {} (seeds {} to {}), both laws on {} state, {} s of sea state {} {}:\n", o.plants,
             printable(o.tolerances), o.first_seed, o.first_seed + static_cast<std::uint64_t>(o.plants) - 1,
             o.state == StateSource::estimated ? "estimated" : "exact", o.duration, o.sea_state,
             o.mounting == Mounting::deck ? "on the deck" : "in the lab");
  if (const std::string integral = studies::describeIntegralAction(studies::robustnessScenario(o, 0));
      !integral.empty())
    fmt::print("{}\n", integral);
  fmt::print("\n{:<16} {:>9}  {:>33}  {:>33}  {:>24}\n", "law", "workable", "plate 2's largest error (mm)",
             "plate 2's mean error (mm)", "largest leg force (N)");
  fmt::print("{:<16} {:>9}  {:>10} {:>10} {:>11}  {:>10} {:>10} {:>11}  {:>7} {:>7} {:>8}\n", "", "", "median", "95 %",
             "worst", "median", "95 %", "worst", "median", "95 %", "worst");
  for (const RobustnessSummary& s : summarise(cases))
    fmt::print(
        "{:<16} {:>4} of {:<3}  {:>10.4g} {:>10.4g} {:>11.4g}  {:>10.4g} {:>10.4g} {:>11.4g}  {:>7.0f} {:>7.0f} "
        "{:>8.0f}\n",
        runKey(s.run), s.workable, s.plants, s.max_error.median * 1e3, s.max_error.p95 * 1e3, s.max_error.worst * 1e3,
        s.mean_error.median * 1e3, s.mean_error.p95 * 1e3, s.mean_error.worst * 1e3, s.max_force.median,
        s.max_force.p95, s.max_force.worst);
  for (const RobustnessCase& c : cases)
    if (!c.result.status.ok())
      fmt::print("  plant {} (seed {}), {}: {}\n", c.plant, c.plant_seed, runKey(c.run), outcome_text(c.result));
}

// Under mpirun rank 0 hands the plants out and writes; each plant comes back
// as its exact record, so the outputs are one process's byte for byte.
void hand_out(const MpiWorld& world, const Options& o, std::vector<RobustnessCase>& cases) {
  cases.resize(2 * static_cast<size_t>(o.plants));
  std::vector<RobustnessCase> mine(cases.size());
  handOutOverRanks(
      world, static_cast<size_t>(o.plants), [](size_t) { return false; },
      [&](size_t k) {
        runRobustnessPlant(o, k, mine);
        return plantRecord(mine, k);
      },
      [&](size_t k, const std::string& text) { readPlantRecord(text, k, cases); }, "robustness");
}

void run(const Options& o) {
  readToleranceFile(o.tolerances);  // bad input before any rank starts a plant
  std::unique_ptr<MpiWorld> world;
  if (launchedByMpi()) world = std::make_unique<MpiWorld>();
  std::vector<RobustnessCase> cases;
  if (world && world->rank() != 0) {  // runs plants, writes nothing
    hand_out(*world, o, cases);
    return;
  }
  prepareOutputDirectory(o.out);
  OutputManifest manifest(o.out, "robustness", {"robustness.csv"});  // exit 2 when --out cannot be used
  std::vector<std::string> warnings;
  try {
    if (world) {
      hand_out(*world, o, cases);
      fmt::print("on {} MPI ranks (and a coordinating one)\n", world->size() - 1);
    } else {
      cases = runRobustness(o, warnings);
    }
  } catch (const WorkspaceError& e) {
    throw CLI::ValidationError("--sea-state", e.what());
  }
  for (const std::string& w : warnings)
    std::cerr << "warning: " << printable(w) << "\n";  // as gsp simulate says them
  print_summary(o, cases);
  manifest.removeEarlierFiles();
  const std::string csv = (std::filesystem::path(o.out) / "robustness.csv").string();
  writeRecorded(manifest, [&](std::vector<std::string>& written, std::string& problem) {
    write_csv(cases, csv);
    written.push_back(csv);
    if (!o.no_plots) plot(cases, o.out, written, problem);
  });
}

}  // namespace

void addRobustnessCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "robustness",
      "Plants drawn from a tolerance file (payload, joints, encoder zeros, drives' friction and inertia;\n"
      "docs/model.md section 5), each run with both laws on estimated state while the controllers keep the\n"
      "nominal robots: the median, 95th percentile and worst of plate 2's error and of the leg forces, and\n"
      "how many plants stay workable. Plant k is drawn with seed --first-seed + k: the same plants on any\n"
      "number of threads. Writes robustness.csv and a figure under --out. Exit codes: 0 done (whatever the\n"
      "outcomes), 2 bad input, 3 an output cannot be written.");
  addStudyFlags(*cmd, robustnessOptionTable(), findRobustnessProblem, "robustness", run);
}

}  // namespace gsp::app
