#include "operability_command.h"

#include "atomic_file.h"
#include "named_model.h"
#include "operability_grid.h"
#include "operability_mpi.h"
#include "operability_report.h"
#include "operability_setup.h"
#include "operability_sweep.h"
#include "gsp/printable_text.h"
#include "scenario_file.h"
#include "simulate_flags.h"
#include "version.h"

#include "gsp/content_hash.h"
#include "gsp/robot_file.h"
#include "gsp/scatter_diagram.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

namespace gsp::app {

using namespace gsp::studies;  // the sweep's options, setup and cases

namespace {

using Options = OperabilityOptions;

// A flag and how it overrides the grid file's value.
struct Override {
  CLI::Option* option;
  std::function<void(Options&, const Options&)> copy;
};

// Bad input is 2 (a grid, robot or scatter file, a value out of range, a
// journal that does not fit); an output that cannot be written is 3.
int exitCodeOf(const std::exception& e) {
  const bool output =
      dynamic_cast<const OutputFileError*>(&e) || dynamic_cast<const std::filesystem::filesystem_error*>(&e);
  const bool input = dynamic_cast<const GridFileError*>(&e) || dynamic_cast<const RobotFileError*>(&e) ||
                     dynamic_cast<const ScatterFileError*>(&e) || dynamic_cast<const std::invalid_argument*>(&e);
  return output ? 3 : input ? 2 : 3;
}

// The defaults, then the grid file, then the flags given.
Options merged(const Options& flags, const std::vector<Override>& overrides) {
  if (flags.grid.empty()) return flags;
  Options o = readGridFile(flags.grid, Options{});
  for (const Override& f : overrides)
    if (f.option->count()) f.copy(o, flags);
  o.grid = flags.grid;
  o.out = flags.out;
  o.jobs = flags.jobs;
  o.resume = flags.resume;
  o.no_plots = flags.no_plots;
  return o;
}

// A mode's words as CLI11's transformer takes them.
template <class E>
std::map<std::string, E> word_map(const Words<E>& words) {
  return {words.begin(), words.end()};
}

// "lab", or "deck at x, y, z m".
std::string where_text(const Options& o) {
  if (o.mounting != Mounting::deck) return "lab";
  return fmt::format("deck at {:g}, {:g}, {:g} m", o.lever_arm[0], o.lever_arm[1], o.lever_arm[2]);
}

// What decides the results: a resumed sweep must have the same, or its
// journal is refused. Also recorded in the outputs' provenance.
std::string sweep_key(const Options& o, const DualStageModel& m) {
  return fmt::format(
      "gsp {} kernels {} | {} | lower {} {} | upper {} {} | hs {} | tp {} | headings {} | seeds {} | duration {} | "
      "law {} | scale {} | margin {} speed {} force {} condition {} position {} angle {} | crests {} components {}",
      gspVersion(), kernelsInputsHash(), where_text(o), m.lower.robot.name, m.lower.robot.text_sha256,
      m.upper.robot.name, m.upper.robot.text_sha256, fmt::join(o.hs, " "), fmt::join(o.tp, " "),
      fmt::join(o.headings, " "), o.seeds, o.duration, runKey(o.law), o.scale, o.limits.stroke_margin,
      o.limits.leg_speed, o.limits.leg_force, o.limits.condition, o.limits.position_error, o.angle_error_deg,
      o.short_crested ? "short" : "long", o.components);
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

void run_here(const Options& o, const OperabilitySetup& setup, const DualStageModel& m, std::vector<SweepCase>& cases,
              const MpiWorld* world);

// The sweep on this process, or on rank 0 of an MPI run (the others run
// cases as rank 0 hands them out, and write nothing).
void run(const Options& o) {
  std::unique_ptr<MpiWorld> world;
  if (launchedByMpi()) world = std::make_unique<MpiWorld>();
  std::vector<std::string> robot_warnings;
  const DualStageModel m = namedModel(o.mounting, o.lower, o.upper, o.lever_arm, robot_warnings);
  const OperabilitySetup setup = operabilitySetup(o, m);
  std::vector<SweepCase> cases = sweepCases(o);
  if (world && world->size() > 1 && world->rank() != 0) {
    runSweepOverRanks(*world, m, setup, cases, {});
    return;
  }
  // As gsp simulate says them; once, by rank 0.
  for (const std::string& w : robot_warnings)
    std::cerr << "warning: " << printable(w) << "\n";
  try {
    run_here(o, setup, m, cases, world.get());
  } catch (const std::exception& e) {
    if (!world || world->size() < 2) throw;
    // The other ranks wait on this one: end them all.
    std::cerr << "gsp operability: " << printable(e.what()) << "\n";
    world->abort(exitCodeOf(e));
  }
}

void run_here(const Options& o, const OperabilitySetup& setup, const DualStageModel& m, std::vector<SweepCase>& cases,
              const MpiWorld* world) {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<ScatterDiagram> scatter;
  if (!o.scatter.empty()) scatter = readScatterDiagram(o.scatter);
  const bool ranks = world && world->size() > 1;
  const int jobs = ranks        ? world->size() - 1
                   : o.jobs > 0 ? o.jobs
                                : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  prepareOutputDirectory(o.out);  // exit 2 when --out is a file or cannot be made
  const std::string journal = (std::filesystem::path(o.out) / "cases.journal.csv").string();
  const std::string key = sweep_key(o, m);
  size_t resumed = 0;
  if (o.resume) {
    resumed = resume_from(journal, key, cases);
  } else if (std::filesystem::exists(journal)) {
    throw CLI::ValidationError("--out", journal + " holds an interrupted sweep: --resume goes on with it");
  }
  fmt::print("gsp operability: {} cases ({} Hs x {} Tp x {} headings x {} seeds) of {:g} s, {}, {} on {} {}{}\n",
             cases.size(), o.hs.size(), o.tp.size(), o.headings.size(), o.seeds, o.duration, where_text(o),
             runKey(o.law), jobs, ranks ? "MPI ranks (and a coordinating one)" : "threads",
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
    runSweepOverRanks(*world, m, setup, cases, finished);
  else
    runSweep(m, setup, cases, jobs, finished);
  out.close();

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  OperabilityReport report{o.hs, o.tp, o.headings, o.seeds, key, o.scatter, scatter, cases};
  printOperabilityTable(report);
  std::vector<std::string> files = writeOperabilityFiles(report, o.out);
  if (!o.no_plots) {
    std::string problem;
    const std::string stages =
        m.mounting == Mounting::deck
            ? fmt::format("{} on the deck at ({:g}, {:g}, {:g}) m, {}; {:g} s cases", m.upper.robot.name,
                          o.lever_arm[0], o.lever_arm[1], o.lever_arm[2], runKey(o.law), o.duration)
            : fmt::format("{} below, {} above, {}; {:g} s cases at scale {}", m.lower.robot.name, m.upper.robot.name,
                          runKey(o.law), o.duration, o.scale);
    const std::string title =
        stages + (o.scatter.empty() ? "" : "; " + std::filesystem::path(o.scatter).filename().string());
    const std::vector<std::string> pngs = plotOperability(report, o.out, title, problem);
    if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
    files.insert(files.end(), pngs.begin(), pngs.end());
  }
  std::filesystem::remove(journal);
  fmt::print("\nfiles:\n");
  for (const std::string& f : files)
    fmt::print("  {}\n", printable(f));
  fmt::print("wall time {:.1f} s for {} cases ({:.3f} cases per core-second on {} {})\n", wall, cases.size() - resumed,
             static_cast<double>(cases.size() - resumed) / (wall * jobs), jobs, ranks ? "computing ranks" : "threads");
}

}  // namespace

void addOperabilityCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto table = std::make_shared<std::vector<Override>>();
  std::vector<Override>& t = *table;
  auto* cmd = app.add_subcommand(
      "operability",
      "Operability of the dual stage at sea: for each sea state (Hs, Tp), heading and seed of a grid, the E1500\n"
      "reproduces the ship's motion (at full scale unless --scale says otherwise) and the M600 holds plate 2 at\n"
      "its world goal under one law; with --mounting deck the M600 stands on the ship itself at --lever-arm and\n"
      "holds plate 2 above that point. A case is workable when it reaches no limit for its whole duration, else\n"
      "its outcome is the first limit reached. With a wave scatter diagram (--scatter), the share of time the\n"
      "system works at each heading. Writes cases.csv and cases.json under --out; an interrupted sweep resumes\n"
      "with --resume. Exit codes: 0 done (whatever the outcomes), 2 bad input, 3 an output cannot be written.");
  cmd->add_option("--hs", o->hs, "significant wave heights (m), comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--tp", o->tp, "peak periods (s)")->delimiter(',')->capture_default_str();
  cmd->add_option("--headings", o->headings, "wave headings in the ship frame (deg); 180 = head seas")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "seeds per sea state (1..N); a sea state works only if every seed does")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--duration", o->duration, "simulated time per case (s)")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--mounting", o->mounting,
                  "lab: the E1500 below reproduces the ship's motion; deck: the upper stage alone on the ship")
      ->transform(CLI::CheckedTransformer(word_map(mountingWords())))
      ->default_str("lab");
  cmd->add_option_function<std::string>(
         "--lever-arm",
         [o](const std::string& text) {
           try {
             o->lever_arm = parseLeverArm(text);
           } catch (const OptionValueError& e) {
             throw CLI::ValidationError("--lever-arm", e.what());
           }
         },
         "deck: the upper stage's base in the ship frame, X,Y,Z (m; x forward, y to port, z up, from midships at "
         "the waterline)")
      ->default_str("0,0,0");
  cmd->add_option("--law", o->law, "computed-torque, paper (coupled plant) or paper-decoupled")
      ->transform(CLI::CheckedTransformer(word_map(runWords())))
      ->default_str("computed-torque");
  cmd->add_option("--scale", o->scale, "the ship's motion in plate 1's reference: a number or TRANSLATIONS,ROTATIONS")
      ->capture_default_str();
  cmd->add_option("--stroke-margin", o->limits.stroke_margin, "fraction of each stroke kept free at both ends")
      ->check(CLI::Range(0.0, 0.49))
      ->capture_default_str();
  cmd->add_option("--max-leg-speed", o->limits.leg_speed, "largest |leg rate| of either stage (m/s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-leg-force", o->limits.leg_force, "largest |leg force| of either stage (N)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-condition", o->limits.condition, "largest cond(J_d) of either stage")
      ->check(CLI::Range(1.0, SimulateLimits::kMaxCondition))
      ->capture_default_str();
  cmd->add_option("--max-position-error", o->limits.position_error, "plate 2's largest distance from its goal (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-angle-error", o->angle_error_deg, "plate 2's largest rotation from its goal (deg)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--lower", o->lower, "lower stage: E1500, M600 or a robot file")->capture_default_str();
  cmd->add_option("--upper", o->upper, "upper stage")->capture_default_str();
  cmd->add_flag("--short-crested", o->short_crested, "short-crested waves (cos^2s spreading, s = 2)");
  cmd->add_option("--components", o->components, "wave components per sea")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--scatter", o->scatter,
                  "wave scatter diagram (CSV: hs_m/tz_s or hs_m/tp_s header, a row per Hs bin; e.g. "
                  "scatter/north_atlantic_iacs34.csv)");
  cmd->add_option("--jobs", o->jobs, "threads; default: every core")->check(CLI::Range(0, 4096));
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "skip the figures (PNG)");
  cmd->add_flag("--resume", o->resume, "go on with the interrupted sweep in --out (its cases.journal.csv)");
  cmd->add_option("--grid", o->grid,
                  "read the grid, the case, the limits and the scatter diagram from a TOML file "
                  "(operability_grid.h; scenarios/operability_north_atlantic.toml); flags given override it")
      ->check(CLI::ExistingFile);
  const auto over = [&](const char* flag, std::function<void(Options&, const Options&)> copy) {
    t.push_back({cmd->get_option(flag), std::move(copy)});
  };
  over("--hs", [](Options& to, const Options& from) { to.hs = from.hs; });
  over("--tp", [](Options& to, const Options& from) { to.tp = from.tp; });
  over("--headings", [](Options& to, const Options& from) { to.headings = from.headings; });
  over("--seeds", [](Options& to, const Options& from) { to.seeds = from.seeds; });
  over("--duration", [](Options& to, const Options& from) { to.duration = from.duration; });
  over("--mounting", [](Options& to, const Options& from) { to.mounting = from.mounting; });
  over("--lever-arm", [](Options& to, const Options& from) { to.lever_arm = from.lever_arm; });
  over("--law", [](Options& to, const Options& from) { to.law = from.law; });
  over("--scale", [](Options& to, const Options& from) { to.scale = from.scale; });
  over("--stroke-margin",
       [](Options& to, const Options& from) { to.limits.stroke_margin = from.limits.stroke_margin; });
  over("--max-leg-speed", [](Options& to, const Options& from) { to.limits.leg_speed = from.limits.leg_speed; });
  over("--max-leg-force", [](Options& to, const Options& from) { to.limits.leg_force = from.limits.leg_force; });
  over("--max-condition", [](Options& to, const Options& from) { to.limits.condition = from.limits.condition; });
  over("--max-position-error",
       [](Options& to, const Options& from) { to.limits.position_error = from.limits.position_error; });
  over("--max-angle-error", [](Options& to, const Options& from) { to.angle_error_deg = from.angle_error_deg; });
  over("--lower", [](Options& to, const Options& from) { to.lower = from.lower; });
  over("--upper", [](Options& to, const Options& from) { to.upper = from.upper; });
  over("--short-crested", [](Options& to, const Options& from) { to.short_crested = from.short_crested; });
  over("--components", [](Options& to, const Options& from) { to.components = from.components; });
  over("--scatter", [](Options& to, const Options& from) { to.scatter = from.scatter; });
  cmd->callback([o, table] {
    try {
      const Options merged_options = merged(*o, *table);
      checkOperabilityOptions(merged_options);
      run(merged_options);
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
