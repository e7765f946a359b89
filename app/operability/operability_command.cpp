#include "operability_command.h"

#include "atomic_file.h"
#include "named_model.h"
#include "operability_grid.h"
#include "operability_mpi.h"
#include "operability_report.h"
#include "output_manifest.h"
#include "operability_case.h"
#include "operability_sweep.h"
#include "gsp/printable_text.h"
#include "scenario_file.h"
#include "option_flags.h"
#include "simulate_flags.h"
#include "simulate_run.h"
#include "version.h"

#include "gsp/content_hash.h"
#include "gsp/robot_file.h"
#include "gsp/scatter_diagram.h"
#include "gsp/vessel_rao.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace gsp::app {

using namespace gsp::studies;  // the sweep's options, setup and cases

namespace {

using Options = OperabilityOptions;

// Bad input is 2 (a grid, robot or scatter file, a value out of range, a
// journal that does not fit); an output that cannot be written is 3.
int exitCodeOf(const std::exception& e) {
  const bool output =
      dynamic_cast<const OutputFileError*>(&e) || dynamic_cast<const std::filesystem::filesystem_error*>(&e);
  const bool input = dynamic_cast<const GridFileError*>(&e) || dynamic_cast<const RobotFileError*>(&e) ||
                     dynamic_cast<const ScatterFileError*>(&e) || dynamic_cast<const VesselFileError*>(&e) ||
                     dynamic_cast<const std::invalid_argument*>(&e);
  return output ? 3 : input ? 2 : 3;
}

// "lab", or "deck at x, y, z m".
std::string where_text(const Options& o) {
  if (o.mounting != Mounting::deck) return "lab";
  return fmt::format("deck at {:g}, {:g}, {:g} m", o.lever_arm[0], o.lever_arm[1], o.lever_arm[2]);
}

// "60 s cases", "screened over 3 h", "60 s cases, screened over 3 h beyond the band".
std::string cases_text(const Options& o) {
  std::string screened = fmt::format("screened over {:g} h", o.sea_duration / 3600);
  switch (o.method) {
    case SweepMethod::time: return fmt::format("{:g} s cases", o.duration);
    case SweepMethod::screen: return screened;
    case SweepMethod::automatic: return fmt::format("{:g} s cases, {} beyond the band", o.duration, screened);
  }
  return "";
}

// What the controllers were fed, as the report says it.
std::string state_text(const Options& o) {
  if (o.state == StateSource::exact) return "on the exact state";
  return o.mounting == Mounting::deck ? "on estimated state (leg encoders and the deck's motion reference unit)"
                                      : "on estimated state (leg encoders)";
}

// The reference's scale: "1", or "0.5,1" (translations, rotations).
std::string scale_text(const Options& o) {
  if (o.translation_scale == o.rotation_scale) return fmt::format("{:g}", o.translation_scale);
  return fmt::format("{:g},{:g}", o.translation_scale, o.rotation_scale);
}

// What decides the results: a resumed sweep must have the same, or its
// journal is refused. Also recorded in the outputs' provenance.
std::string sweep_key(const Options& o, const DualStageModel& m) {
  return fmt::format("gsp {} kernels {} | lower {} {} | upper {} {} | vessel {} | {}", gspVersion(),
                     kernelsInputsHash(), m.lower.robot.name, m.lower.robot.text_sha256, m.upper.robot.name,
                     m.upper.robot.text_sha256, o.vessel_raos ? o.vessel_raos->content_sha256 : "closed-form frigate",
                     operabilityOptionsText(o));
}

// Reads the journal of an earlier run of the same sweep into `cases`.
size_t resume_from(const std::string& journal, const std::string& key, std::vector<SweepCase>& cases) {
  std::ifstream in(journal);
  if (!in) return 0;
  std::string line;
  if (!std::getline(in, line) || line != "# " + key)
    throw CLI::ValidationError("--resume", journal +
                                               " is the journal of another sweep (other grid, limits, robots "
                                               "or build); remove it or choose another --out");
  std::getline(in, line);  // the header
  size_t read = 0;
  while (std::getline(in, line)) {
    size_t index = 0;
    try {
      const size_t comma = line.find(',');
      index = std::stoul(line.substr(0, comma));
      if (index >= cases.size()) throw std::invalid_argument("no such case");
      readCaseRow(line, index, cases[index]);
      ++read;
    } catch (const std::exception&) {
      break;  // a row cut short by the interruption: that case runs again
    }
  }
  return read;
}

class Progress {
 public:
  Progress(size_t total, size_t done) : total_(total), done_(done), start_done_(done) {}
  void tick() {
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double per_case = elapsed / static_cast<double>(done_ - start_done_);
    const double left = per_case * static_cast<double>(total_ - done_);
    const int pct = static_cast<int>(100 * done_ / total_);
    const std::string text = fmt::format("cases {}/{} ({}%), about {:.0f} s left", done_, total_, pct, left);
    if (tty_) {
      std::cerr << "\r  " << text << "    " << (done_ == total_ ? "\n" : "") << std::flush;
    } else if (pct / 10 != last_ / 10 || done_ == total_) {
      std::cerr << "  " << text << "\n";
    }
    last_ = pct;
  }

 private:
  size_t total_, done_, start_done_;
  int last_ = -1;
  bool tty_ = isatty(STDERR_FILENO);
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

void run_here(const Options& o, const DualStageModel& m, std::vector<SweepCase>& cases, const MpiWorld* world);

// --replay CASE: one case of the sweep as gsp simulate runs it (the case's
// scenario, the sweep's law), into --out/case-CASE with its replay page.
void replay_case(const Options& o) {
  const std::vector<SweepCase> cases = sweepCases(o);
  if (o.replay < 0 || static_cast<size_t>(o.replay) >= cases.size())
    throw std::invalid_argument(fmt::format("--replay: the sweep's cases are 0 to {} (cases.csv's case column), not {}",
                                            cases.size() - 1, o.replay));
  const OperabilityCase& c = cases[static_cast<size_t>(o.replay)].sea;
  SimulateOptions s = operabilityScenario(o, c);
  s.out = (std::filesystem::path(o.out) / fmt::format("case-{}", o.replay)).string();
  s.no_plots = o.no_plots;  // the page is written: no_replay stays false
  prepareOutputDirectory(s.out);
  OutputManifest manifest(s.out, "simulate", simulateOutputs());
  fmt::print("gsp operability: case {} (Hs {:g} m, Tp {:g} s, heading {:g} deg, seed {}) as gsp simulate runs it\n",
             o.replay, c.hs, c.tp, c.heading_deg, c.seed);
  std::fflush(stdout);
  if (const int rc = runSimulate(s, manifest)) throw CLI::RuntimeError(rc);
}

// The sweep on this process, or on rank 0 of an MPI run (the others run
// cases as rank 0 hands them out, and write nothing).
void run(const Options& given) {
  std::unique_ptr<MpiWorld> world;
  if (launchedByMpi()) world = std::make_unique<MpiWorld>();
  Options o = given;
  std::vector<std::string> robot_warnings;
  loadSweepInputs(o, robot_warnings);  // once: no case reads a file
  if (o.replay >= 0) {
    if (world && world->rank() != 0) return;  // one case: rank 0's
    for (const std::string& w : robot_warnings)
      std::cerr << "warning: " << printable(w) << "\n";
    replay_case(o);
    return;
  }
  const DualStageModel m =
      namedModel(o.mounting, o.lower, o.upper, o.lever_arm, o.strict_inertia, o.robots, robot_warnings, o.actuators);
  std::vector<SweepCase> cases = sweepCases(o);
  if (world && world->size() > 1 && world->rank() != 0) {
    runSweepOverRanks(*world, o, cases, {});
    return;
  }
  // As gsp simulate says them; once, by rank 0.
  for (const std::string& w : robot_warnings)
    std::cerr << "warning: " << printable(w) << "\n";
  try {
    run_here(o, m, cases, world.get());
  } catch (const std::exception& e) {
    if (!world || world->size() < 2) throw;
    // The other ranks wait on this one: end them all.
    std::cerr << "gsp operability: " << printable(e.what()) << "\n";
    world->abort(exitCodeOf(e));
  }
}

void run_here(const Options& o, const DualStageModel& m, std::vector<SweepCase>& cases, const MpiWorld* world) {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<ScatterDiagram> scatter;
  if (!o.scatter.empty()) scatter = readScatterDiagram(o.scatter);
  const bool ranks = world && world->size() > 1;
  const int jobs = ranks        ? world->size() - 1
                   : o.jobs > 0 ? o.jobs
                                : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  prepareOutputDirectory(o.out);  // exit 2 when --out is a file or cannot be made
  // The files of the sweep written there before (its manifest) go once the
  // inputs are good; an --out holding a sweep's files without one is refused.
  OutputManifest manifest(o.out, "operability", {"cases.csv", "cases.json", "sea_states.csv"});
  const std::string journal = (std::filesystem::path(o.out) / "cases.journal.csv").string();
  const std::string key = sweep_key(o, m);
  size_t resumed = 0;
  if (o.resume) {
    resumed = resume_from(journal, key, cases);
  } else if (std::filesystem::exists(journal)) {
    throw CLI::ValidationError("--out", journal + " holds an interrupted sweep: --resume goes on with it");
  }
  manifest.removeEarlierFiles();
  fmt::print("gsp operability: {} cases ({} Hs x {} Tp x {} headings x {} seeds), {}, {}, {} {}, on {} {}{}\n",
             cases.size(), o.hs.size(), o.tp.size(), o.headings.size(), o.seeds, cases_text(o), where_text(o),
             runKey(o.law), state_text(o), jobs, ranks ? "MPI ranks (and a coordinating one)" : "threads",
             resumed ? fmt::format(", {} resumed from {}", resumed, printable(journal)) : "");
  std::fflush(stdout);

  // The journal: the key, the header, then each case as it ends (resumed
  // ones first, rewritten whole so a cut-off row is gone).
  {
    std::ofstream out(journal, std::ios::trunc);
    out << "# " << key << "\n" << caseHeader() << "\n";
    for (size_t k = 0; k < cases.size(); ++k)
      if (cases[k].done) out << caseRow(k, cases[k]) << "\n";
    if (!out.flush()) throw OutputFileError("cannot write " + journal);
  }
  std::ofstream out(journal, std::ios::app);
  Progress progress(cases.size(), resumed);
  const auto finished = [&](size_t k) {
    out << caseRow(k, cases[k]) << "\n" << std::flush;
    if (!out) throw OutputFileError("cannot write " + journal);
    progress.tick();
  };
  if (ranks)
    runSweepOverRanks(*world, o, cases, finished);
  else
    runSweep(o, cases, jobs, finished);
  out.close();

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  OperabilityReport report{o, key, scatter, cases, std::nullopt};
  if (o.size) report.sizing = sizeUpperStroke(o, *scatter);
  printOperabilityTable(report);
  // The manifest lists what was written, also when a file fails.
  try {
    for (const std::string& f : writeOperabilityFiles(report, o.out))
      manifest.record(f);
    if (!o.no_plots) {
      std::string problem;
      const std::string stages =
          m.mounting == Mounting::deck
              ? fmt::format("{} on the deck at ({:g}, {:g}, {:g}) m, {} {}; {}", m.upper.robot.name, o.lever_arm[0],
                            o.lever_arm[1], o.lever_arm[2], runKey(o.law),
                            o.state == StateSource::exact ? "on exact state" : "on estimated state", cases_text(o))
              : fmt::format("{} below, {} above, {} {}; {} at scale {}", m.lower.robot.name, m.upper.robot.name,
                            runKey(o.law), o.state == StateSource::exact ? "on exact state" : "on estimated state",
                            cases_text(o), scale_text(o));
      const std::string title =
          stages + (o.scatter.empty() ? "" : "; " + std::filesystem::path(o.scatter).filename().string());
      std::vector<std::string> figures;
      try {
        plotOperability(report, o.out, title, figures, problem);
      } catch (...) {
        for (const std::string& f : figures)
          manifest.record(f);
        throw;
      }
      for (const std::string& f : figures)
        manifest.record(f);
      if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
    }
  } catch (...) {
    manifest.write();
    throw;
  }
  manifest.write();
  std::filesystem::remove(journal);
  fmt::print("\nfiles:\n");
  for (const std::string& f : manifest.files())
    fmt::print("  {}\n", printable(f));
  fmt::print("wall time {:.1f} s for {} cases ({:.3f} cases per core-second on {} {})\n", wall, cases.size() - resumed,
             static_cast<double>(cases.size() - resumed) / (wall * jobs), jobs, ranks ? "computing ranks" : "threads");
}

}  // namespace

void addOperabilityCommand(CLI::App& app) {
  struct Flags {
    std::string grid;
    std::unique_ptr<OptionFlags<Options>> options;
  };
  auto flags = std::make_shared<Flags>();
  auto* cmd = app.add_subcommand(
      "operability",
      "Operability of the dual stage at sea: for each sea state (Hs, Tp), heading and seed of a grid, the E1500\n"
      "reproduces the ship's motion (at full scale unless --scale says otherwise) and the M600 holds plate 2 at\n"
      "its world goal under one law; with --mounting deck the M600 stands on the ship itself at --lever-arm and\n"
      "holds plate 2 above that point. A case is workable when it reaches no limit for its whole duration, else\n"
      "its outcome is the first limit reached. The controllers are fed the sensors (gsp simulate's default\n"
      "encoders and estimator, on the deck its motion reference unit) unless --state exact. With a wave scatter\n"
      "diagram (--scatter), the share of time the system works at each heading. Writes cases.csv and cases.json\n"
      "under --out; an interrupted sweep resumes with --resume. Lists take commas or spaces (--hs 1,2,3). Exit\n"
      "codes: 0 done (whatever the outcomes), 2 bad input, 3 an output cannot be written.");
  cmd->add_option("--grid", flags->grid,
                  "read the grid, the case, the limits and the scatter diagram from a TOML file "
                  "(scenarios/operability_north_atlantic.toml); flags given override it")
      ->check(CLI::ExistingFile);
  flags->options = std::make_unique<OptionFlags<Options>>(*cmd, operabilityOptionTable());
  cmd->callback([flags] {
    try {
      run(mergedOperabilityOptions(flags->grid, flags->options->values(),
                                   flags->options->given<GivenOperabilityOption>()));
    } catch (const CLI::Error&) {
      throw;
    } catch (const OptionError& e) {
      throw CLI::ValidationError(e.source(), e.problem());
    } catch (const std::exception& e) {
      std::cerr << "gsp operability: " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(exitCodeOf(e));
    }
  });
}

}  // namespace gsp::app
