#include "simulate_command.h"

#include "run_files.h"
#include "scenario_file.h"

#include "gsp/motion_csv.h"
#include "gsp/robot_file.h"
#include "gsp/scenario.h"
#include "gsp/ship_motion.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <new>

namespace gsp::app {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

using Options = SimulateOptions;

struct Run {
  std::string key, label;
  SimulationOptions options;
  SimulationResult result;
  std::vector<std::string> files;
};

// The paper's section 5 figures (docs/model.md section 8).
struct Published {
  double mean_p_cm, mean_a_deg, max_p_cm, max_a_deg, max_force;
};
constexpr Published kPaper[2] = {{0.2201, 0.0705, 0.2432, 0.0754, 881.1206}, {0.0056, 0.0006, 0.0120, 0.0021, 103.2423}};

StageModel load_stage(const std::string& name) {
  const RobotDescription r = loadRobot(name);
  for (const std::string& w : r.warnings) std::cerr << "warning: " << w << "\n";
  return makeStageModel(r);
}

std::unique_ptr<MotionSource> make_motion(const Options& o, std::string& description) {
  if (!o.motion_file.empty()) {
    auto rec = std::make_unique<RecordedMotion>(readRecordedMotion(o.motion_file));
    description = fmt::format("recorded motion {} ({:.1f} to {:.1f} s)", o.motion_file, rec->startTime(),
                              rec->endTime());
    return rec;
  }
  ShipMotionOptions s;
  s.sea_state = o.sea_state;
  if (!std::isnan(o.hs)) s.significant_height = o.hs;
  if (!std::isnan(o.tp)) s.peak_period = o.tp;
  s.heading = o.heading_deg * kDeg;
  s.crests = o.short_crested ? Crests::short_crested : Crests::long_crested;
  s.spreading_exponent = o.spreading;
  s.components = o.components;
  s.seed = o.seed;
  auto ship = std::make_unique<ShipMotion>(s);
  description = fmt::format("sea state {} (Hs {:.2f} m, Tp {:.1f} s, Bretschneider), {}, waves at {:.0f} deg "
                            "({}), seed {}; ship {:.0f} x {:.0f} m",
                            s.sea_state, ship->significantHeight(), ship->peakPeriod(),
                            o.short_crested ? "short-crested" : "long-crested", o.heading_deg,
                            std::abs(o.heading_deg - 180) < 1e-9 ? "head seas" : "180 = head seas", o.seed,
                            s.ship.length, s.ship.beam);
  return ship;
}

Run make_run(const std::string& key, const Options& o) {
  Run r;
  r.key = key;
  SimulationOptions& s = r.options;
  s.duration = o.duration;
  s.dt = o.dt;
  s.control_period = 1.0 / o.control_rate;
  s.output_period = o.output_period;
  s.plate2_goal << o.goal[0], o.goal[1], o.goal[2], o.goal[3] * kDeg, o.goal[4] * kDeg, o.goal[5] * kDeg;
  s.noise = {o.noise_position, o.noise_angle_deg * kDeg, o.noise_velocity, o.noise_rate_deg * kDeg};
  s.delay_ticks = static_cast<int>(std::lround(o.delay * o.control_rate));
  s.seed = o.seed;
  s.limit_forces = o.force_limits;
  if (key == "computed-torque") {
    r.label = "computed torque, coupled plant";
    s.law = ControlLaw::computed_torque;
    s.gains = {o.ct_kp, o.ct_kd, o.ct_kp, o.ct_kd};
  } else {
    r.label = key == "paper" ? "paper's law, coupled plant" : "paper's law, decoupled plant";
    s.law = ControlLaw::paper_pd;
    s.gains = {o.kp1, o.kd1, o.kp2, o.kd2};
    s.coupled_plant = key == "paper";
  }
  return r;
}

// A progress bar on a terminal; a line every quarter otherwise.
std::function<void(double)> progress_bar(const std::string& label) {
  const bool tty = isatty(STDERR_FILENO);
  auto last = std::make_shared<int>(-1);
  return [=](double f) {
    const int pct = static_cast<int>(f * 100 + 0.5);
    if (pct == *last || (!tty && pct % 25 != 0)) return;
    *last = pct;
    if (tty) {
      const int w = 30, filled = pct * w / 100;
      std::cerr << fmt::format("\r  [{}{}] {:3d}% {}", std::string(filled, '#'), std::string(w - filled, ' '), pct,
                               label)
                << (pct == 100 ? "\n" : "") << std::flush;
    } else {
      std::cerr << fmt::format("  {:3d}% {}\n", pct, label);
    }
  };
}

// Four decimals like the paper, or four significant digits below 1e-3.
std::string figure(double v) { return v >= 1e-3 || v == 0 ? fmt::format("{:.4f}", v) : fmt::format("{:.3e}", v); }

void print_table(const std::vector<Run>& runs, const std::string& lower, const std::string& upper) {
  fmt::print("\n{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11}\n", "stage", "", "mean |e_p|", "mean e_R",
             "max |e_p|", "max e_R", "max |U|");
  fmt::print("{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11}\n", "", "", "(cm)", "(deg)", "(cm)", "(deg)", "(N)");
  for (int s = 0; s < 2; ++s) {
    const std::string name = s == 0 ? lower : upper;
    const Published& p = kPaper[s];
    fmt::print("{:<7} {:<34} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.4f} {:>11.4f}\n", name, "the paper (published)",
               p.mean_p_cm, p.mean_a_deg, p.max_p_cm, p.max_a_deg, p.max_force);
    for (const Run& r : runs) {
      if (!r.result.status.ok()) {
        fmt::print("{:<7} {:<34} failed at t = {:.3f} s: {}\n", name, r.label, r.result.failure_time,
                   describe(r.result.status));
        continue;
      }
      const StageMetrics& m = r.result.stage[s];
      fmt::print("{:<7} {:<34} {:>10} {:>10} {:>10} {:>10} {:>11.4f}\n", name, r.label,
                 figure(m.mean_position_error * 100), figure(m.mean_angle_error / kDeg),
                 figure(m.max_position_error * 100), figure(m.max_angle_error / kDeg), m.max_leg_force);
    }
  }
  fmt::print("\ncompensation rate (1 - rms of plate 2's world motion / rms of plate 1's):\n");
  for (const Run& r : runs)
    if (r.result.status.ok())
      fmt::print("  {:<34} position {:8.4f} %   orientation {:8.4f} %{}\n", r.label,
                 100 * r.result.compensation_position, 100 * r.result.compensation_angle,
                 r.result.saturated_commands ? fmt::format("   ({} saturated commands)", r.result.saturated_commands)
                                             : "");
}

// Bad input that only shows once the robots and the motion are known: exit 2.
class RunInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A recorded motion must cover the whole run; the span check of
// planPlateReference would otherwise stop it with a less helpful message.
void check_motion_span(const Options& o, const MotionSource& motion, const ReferencePlan& plan) {
  if (o.motion_file.empty()) return;
  const double needed = std::lround(plan.duration / plan.period) * plan.period;
  const double end = plan.start_time + needed;
  if (motion.endTime() < end)
    throw RunInputError(fmt::format(
        "the recorded motion {} ends at t = {:.3f} s ({:.3f} s after its start at {:.3f} s); the run needs {:.3f} s, "
        "to t = {:.3f} s: shorten the run (--duration, time.duration) or record more",
        o.motion_file, motion.endTime(), motion.endTime() - plan.start_time, plan.start_time, needed, end));
}

// What a refused reference means, and which option changes it.
std::string workspace_hint(const Options& o, const Status& s) {
  if (s.code == StatusCode::near_singularity) return " (the limit is --max-condition, limits.max_condition)";
  if (s.code != StatusCode::leg_too_short && s.code != StatusCode::leg_too_long) return "";
  std::string hint = fmt::format(" (each stroke kept {:.0f} % clear at both ends: --margin, motion.margin", 100 * o.margin);
  hint += o.no_scale ? "; translations are not scaled: --no-scale)"
                     : "; the rotations alone leave the workspace, so no translation scale helps)";
  return hint;
}

// Leg force limits the runs will clip at, or a warning that there are none.
void warn_missing_force_limits(const Options& o, const DualStageModel& m) {
  if (!o.force_limits) return;
  for (const StageModel* s : {&m.lower, &m.upper})
    if (!std::isfinite(s->force_limit))
      std::cerr << fmt::format("warning: --force-limits: {}'s robot file sets no legs.force_limit, so its leg forces "
                               "are not limited\n",
                               s->robot.name);
}

// Saturation is --force-limits' documented behaviour; it is never silent:
// the count, and the first recorded row where a leg sat at its limit.
void report_saturation(const Run& r, const DualStageModel& m) {
  const SimulationResult& res = r.result;
  if (res.saturated_commands == 0) return;
  std::string first = "between the recorded rows";
  for (const SimulationSample& row : res.samples) {
    int leg = -1;
    for (int i = 0; i < 12 && leg < 0; ++i)
      if (std::abs(row.U[i]) >= (i < 6 ? m.lower.force_limit : m.upper.force_limit)) leg = i;
    if (leg >= 0) {
      first = fmt::format("first recorded at t = {:.3f} s, stage {} leg {} at {:.1f} N", row.t, leg / 6 + 1,
                          leg % 6 + 1, row.U[leg]);
      break;
    }
  }
  std::cerr << fmt::format("warning: {}: {} leg force commands saturated at the force limits (--force-limits; {})\n",
                           r.label, res.saturated_commands, first);
}

int run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DualStageModel m = makeDualStageModel(load_stage(o.lower), load_stage(o.upper));
  m.lower.max_condition = m.upper.max_condition = o.max_condition;
  warn_missing_force_limits(o, m);
  std::string description;
  const std::unique_ptr<MotionSource> motion = make_motion(o, description);

  std::vector<Run> runs;
  for (const std::string& key : o.runs) runs.push_back(make_run(key, o));
  ReferencePlan plan;
  plan.duration = o.duration;
  plan.period = 1.0 / o.control_rate;
  plan.start_time = std::isfinite(motion->startTime()) ? motion->startTime() : 0.0;
  plan.plate2_goal = runs.front().options.plate2_goal;
  plan.scale_translations = !o.no_scale;
  plan.stroke_margin = o.margin;
  for (const Run& r : runs)
    if (r.key == "paper")
      plan.plate1_sag = paperLawSag(m, dualHome(m, plan.plate2_goal), o.kp1);
  check_motion_span(o, *motion, plan);
  PlateReference reference;
  double failure_time = 0;
  if (Status s = planPlateReference(m, *motion, plan, reference, failure_time); !s.ok()) {
    const std::string motion_time =
        plan.start_time != 0 ? fmt::format(" (motion time {:.3f} s)", plan.start_time + failure_time) : "";
    std::cerr << fmt::format("gsp simulate: the commanded motion leaves the workspace at t = {:.3f} s{}: {}{}\n",
                             failure_time, motion_time, describe(s), workspace_hint(o, s));
    return 3;
  }
  fmt::print("gsp simulate: {:.0f} s of {}\n", o.duration, description);
  fmt::print("{} below, {} above; plate 2 held at ({:.3f}, {:.3f}, {:.3f}) m in the world; control {:.0f} Hz, "
             "RK4 {:.3g} ms\n",
             m.lower.robot.name, m.upper.robot.name, plan.plate2_goal[0], plan.plate2_goal[1], plan.plate2_goal[2],
             o.control_rate, o.dt * 1e3);
  fmt::print("translations scaled by {:.4f} to keep both stages inside their strokes ({:.0f} % margin{}); "
             "rotations 1:1\n",
             reference.translation_scale, 100 * o.margin,
             plan.plate1_sag.norm() > 0 ? fmt::format(", room for the paper's law's {:.1f} cm sag", 100 * plan.plate1_sag[2])
                                        : "");

  namespace fs = std::filesystem;
  fs::create_directories(o.out);
  int exit_code = 0;
  for (Run& r : runs) {
    simulate(m, reference.samples, reference.home1, r.options, r.result, progress_bar(r.label));
    if (!r.result.status.ok()) {
      exit_code = 3;
      std::cerr << fmt::format("gsp simulate: {}: failed at t = {:.3f} s: {}\n", r.label, r.result.failure_time,
                               describe(r.result.status));
    }
    report_saturation(r, m);
    if (r.result.controller_faults)
      std::cerr << fmt::format("warning: {}: the controller refused {} measurements and held its last output\n",
                               r.label, r.result.controller_faults);
    const fs::path dir = fs::path(o.out) / r.key;
    fs::create_directories(dir);
    const std::string csv = (dir / "time_series.csv").string();
    writeTimeSeries(csv, r.result);
    std::ofstream((dir / "metrics.json").string()) << metricsJson(r.result).dump(2) << "\n";
    r.files = {csv, (dir / "metrics.json").string()};
    if (!o.no_plots && !r.result.samples.empty()) {
      std::string problem;
      const auto pngs = plotRun(csv, dir.string(), r.label, m.lower.robot.name, m.upper.robot.name, problem);
      if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
      r.files.insert(r.files.end(), pngs.begin(), pngs.end());
    }
  }
  print_table(runs, m.lower.robot.name, m.upper.robot.name);
  fmt::print("\nfiles:\n");
  for (const Run& r : runs)
    for (const std::string& f : r.files) fmt::print("  {}\n", f);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("wall time {:.2f} s for {} runs of {:.0f} s\n", wall, runs.size(), o.duration);
  return exit_code;
}

// A command-line flag and the scenario key it overrides.
struct Override {
  CLI::Option* option;
  std::string key;
  std::function<void(Options&, const Options&)> copy;
};

template <class T>
CLI::Option* overriding(std::vector<Override>& table, CLI::Option* option, const char* key, T Options::*field) {
  table.push_back({option, key, [field](Options& to, const Options& from) { to.*field = from.*field; }});
  return option;
}

// The defaults, then the scenario file, then the flags given; checked once
// merged, naming the flag or the file line that set the offending value.
Options merged_options(const Options& cli, const std::vector<Override>& table, const std::string& scenario_path) {
  Options o;
  std::map<std::string, std::string> where;
  if (!scenario_path.empty()) {
    Scenario s = readScenarioFile(scenario_path);
    o = std::move(s.options);
    where = std::move(s.where);
  }
  for (const Override& ov : table)
    if (ov.option->count()) {
      ov.copy(o, cli);
      where[ov.key] = ov.option->get_name();
    }
  o.out = cli.out;
  o.no_plots = cli.no_plots;
  if (const std::optional<OptionProblem> p = findOptionProblem(o)) {
    std::string key = p->keys.front();
    for (const std::string& k : p->keys)
      if (where.count(k)) {
        key = k;
        break;
      }
    const auto w = where.find(key);
    if (w == where.end()) throw std::invalid_argument(key + ": " + p->problem);
    if (w->second.rfind("--", 0) == 0) throw std::invalid_argument(w->second + ": " + p->problem);
    throw ScenarioFileError(w->second + ": " + key + ": " + p->problem);
  }
  return o;
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto table = std::make_shared<std::vector<Override>>();
  auto scenario = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "simulate",
      "The paper's scenario: plate 1 reproduces a ship's motion at sea about its home, plate 2 is held at a\n"
      "world pose. Runs the paper's PD law with forces compensation (on the decoupled plant, as the paper,\n"
      "and on the coupled plant) and a computed-torque law on the coupled plant; prints the metrics beside\n"
      "the paper's, writes time series (CSV), metrics (JSON) and the paper's figures (PNG) under --out.\n"
      "Exit codes: 0 done, 2 bad input (flags, scenario, robot or motion files), 3 the motion leaves the\n"
      "workspace or a run fails (the message names the time, the stage and the leg).");
  std::vector<Override>& t = *table;
  cmd->add_option("--scenario", *scenario,
                  "read the options from a scenario file (TOML, see scenarios/paper.toml); flags given as well "
                  "override it")
      ->check(CLI::ExistingFile);
  overriding(t, cmd->add_option("--lower", o->lower, "lower stage: E1500, M600 or a robot file"), "robots.lower",
             &Options::lower)
      ->capture_default_str();
  overriding(t, cmd->add_option("--upper", o->upper, "upper stage"), "robots.upper", &Options::upper)
      ->capture_default_str();
  overriding(t, cmd->add_option("--duration", o->duration, "simulated time (s)"), "time.duration", &Options::duration)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  overriding(t, cmd->add_option("--dt", o->dt, "RK4 step (s)"), "time.dt", &Options::dt)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  overriding(t, cmd->add_option("--control-rate", o->control_rate, "controller rate (Hz); 1/rate a multiple of dt"),
             "control.rate", &Options::control_rate)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  overriding(t, cmd->add_option("--output-period", o->output_period, "time-series spacing (s)"), "time.output_period",
             &Options::output_period)
      ->capture_default_str();
  overriding(t, cmd->add_option("--sea-state", o->sea_state, "WMO sea state 0..8"), "sea.sea_state",
             &Options::sea_state)
      ->capture_default_str()
      ->check(CLI::Range(0, 8));
  overriding(t, cmd->add_option("--hs", o->hs, "significant wave height (m); default: the sea state's"),
             "sea.significant_height", &Options::hs);
  overriding(t, cmd->add_option("--tp", o->tp, "peak period (s); default: fully developed sea"), "sea.peak_period",
             &Options::tp);
  overriding(t, cmd->add_option("--heading", o->heading_deg, "wave heading in the ship frame (deg); 180 = head seas"),
             "sea.heading", &Options::heading_deg)
      ->capture_default_str();
  overriding(t, cmd->add_flag("--short-crested", o->short_crested, "short-crested waves (cos^2s spreading)"),
             "sea.crests", &Options::short_crested);
  overriding(t, cmd->add_option("--spreading", o->spreading, "spreading exponent s"), "sea.spreading",
             &Options::spreading)
      ->capture_default_str();
  overriding(t, cmd->add_option("--components", o->components, "wave components"), "sea.components",
             &Options::components)
      ->capture_default_str();
  overriding(t, cmd->add_option("--seed", o->seed, "random seed of the sea and the noise"), "sea.seed", &Options::seed)
      ->capture_default_str();
  overriding(t, cmd->add_option("--motion", o->motion_file,
                                "recorded motion CSV instead (time_s,x_m,y_m,z_m,roll,pitch,yaw); it must cover "
                                "the whole run"),
             "motion.file", &Options::motion_file)
      ->check(CLI::ExistingFile);
  overriding(t, cmd->add_option("--goal", o->goal, "plate 2's world pose: x y z (m) alpha beta gamma (deg)"),
             "goal.plate2", &Options::goal)
      ->expected(6)
      ->capture_default_str();
  overriding(t, cmd->add_option("--runs", o->runs, "which runs: paper-decoupled, paper, computed-torque"),
             "control.runs", &Options::runs)
      ->check(CLI::IsMember(simulateRunNames()))
      ->capture_default_str();
  overriding(t, cmd->add_option("--kp", o->kp1, "paper's law K_P, stage 1 (N/m, N m/rad)"), "control.paper.kp1",
             &Options::kp1)
      ->capture_default_str();
  overriding(t, cmd->add_option("--kd", o->kd1, "paper's law K_D, stage 1 (N s/m, N m s/rad)"), "control.paper.kd1",
             &Options::kd1)
      ->capture_default_str();
  overriding(t, cmd->add_option("--kp2", o->kp2, "paper's law K_P, stage 2"), "control.paper.kp2", &Options::kp2)
      ->capture_default_str();
  overriding(t, cmd->add_option("--kd2", o->kd2, "paper's law K_D, stage 2"), "control.paper.kd2", &Options::kd2)
      ->capture_default_str();
  overriding(t, cmd->add_option("--ct-kp", o->ct_kp, "computed-torque K_P (1/s^2)"), "control.computed_torque.kp",
             &Options::ct_kp)
      ->capture_default_str();
  overriding(t, cmd->add_option("--ct-kd", o->ct_kd, "computed-torque K_D (1/s)"), "control.computed_torque.kd",
             &Options::ct_kd)
      ->capture_default_str();
  overriding(t, cmd->add_option("--noise-position", o->noise_position, "measurement noise std, positions (m)"),
             "measurement.noise_position", &Options::noise_position);
  overriding(t, cmd->add_option("--noise-angle", o->noise_angle_deg, "measurement noise std, angles (deg)"),
             "measurement.noise_angle", &Options::noise_angle_deg);
  overriding(t, cmd->add_option("--noise-velocity", o->noise_velocity, "measurement noise std, velocities (m/s)"),
             "measurement.noise_velocity", &Options::noise_velocity);
  overriding(t, cmd->add_option("--noise-rate", o->noise_rate_deg, "measurement noise std, angle rates (deg/s)"),
             "measurement.noise_rate", &Options::noise_rate_deg);
  overriding(t, cmd->add_option("--delay", o->delay, "measurement delay (s), whole control periods"),
             "measurement.delay", &Options::delay);
  overriding(t, cmd->add_flag("--force-limits", o->force_limits,
                              "saturate leg forces at the robot files' legs.force_limit; the saturated commands "
                              "are counted and reported (stderr, metrics.json)"),
             "limits.force_limits", &Options::force_limits);
  overriding(t, cmd->add_option("--max-condition", o->max_condition,
                                "refuse commanded poses whose cond(J_d) exceeds this (either stage)"),
             "limits.max_condition", &Options::max_condition)
      ->capture_default_str();
  overriding(t, cmd->add_flag("--no-scale", o->no_scale, "do not scale translations; leaving the workspace is an error"),
             "motion.scale_translations", &Options::no_scale);
  overriding(t, cmd->add_option("--margin", o->margin, "fraction of each stroke kept free by the scaling"),
             "motion.margin", &Options::margin)
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "skip the PNG plots");
  cmd->callback([o, table, scenario] {
    int rc;
    try {
      rc = run(merged_options(*o, *table, *scenario));
    } catch (const ScenarioFileError& e) {
      std::cerr << "gsp simulate: " << e.what() << "\n";
      rc = 2;
    } catch (const RunInputError& e) {
      std::cerr << "gsp simulate: " << e.what() << "\n";
      rc = 2;
    } catch (const RobotFileError& e) {
      std::cerr << "gsp simulate: " << e.what() << "\n";
      rc = 2;
    } catch (const MotionFileError& e) {
      std::cerr << "gsp simulate: " << e.what() << "\n";
      rc = 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << "gsp simulate: " << e.what() << "\n";
      rc = 2;
    } catch (const std::bad_alloc&) {
      std::cerr << "gsp simulate: not enough memory for the run (its reference holds one pose per control period)\n";
      rc = 2;
    }
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace gsp::app
