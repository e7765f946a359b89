#include "sensitivity_command.h"

#include "atomic_file.h"
#include "gnuplot_figures.h"
#include "parallel_cases.h"
#include "gsp/printable_text.h"
#include "scenario_file.h"
#include "simulate_flags.h"

#include "gsp/robot_file.h"
#include "gsp/scenario.h"
#include "gsp/ship_motion.h"
#include "gsp/simulation.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

namespace {

struct Options {
  std::string vary = "latency";
  std::vector<double> values{0, 0.0005, 0.001, 0.002, 0.005};
  double duration = 10;
  std::string scale = "0.01,1";
  int seed = 1;
  int jobs = 0;
  std::string out = "gsp-sensitivity";
  bool no_plots = false;
};

// What each parameter is, its unit as printed and its range.
struct Parameter {
  const char* name;
  const char* unit;
  double lo, hi;
};

Parameter parameter(const std::string& vary) {
  using L = SimulateLimits;
  if (vary == "latency") return {"latency", "s", 0, L::kMaxDelay};
  if (vary == "encoder-noise") return {"encoder noise", "m", 0, L::kMaxEncoder};
  if (vary == "mru-angle-noise") return {"the unit's angle error", "deg", 0, L::kMaxNoiseAngle};
  if (vary == "mru-rate-noise") return {"the unit's gyro noise", "deg/s", 0, L::kMaxNoiseRate};
  if (vary == "mru-acceleration-noise") return {"the unit's accelerometer noise", "m/s^2", 0, L::kMaxAccelerationNoise};
  if (vary == "mru-latency") return {"the unit's latency", "s", 0, L::kMaxDelay};
  return {"estimator corner", "Hz", L::kMinCorner, L::kMaxCorner};
}

// The motion reference unit's parameters are the deck's: those cases run
// the M600 midships on the upper deck, as the README's deck runs.
bool on_deck(const std::string& vary) { return vary.rfind("mru-", 0) == 0; }

constexpr double kDeckLeverArm[3] = {0, 0, 10.5};  // m, in the ship frame
constexpr int kDeckSeaState = 3;

struct Case {
  double value = 0;
  ControlLaw law = ControlLaw::paper_pd;
  SimulationResult result;
};

const char* law_name(ControlLaw l) { return l == ControlLaw::paper_pd ? "paper" : "computed-torque"; }

SimulationOptions case_options(const Options& o, const Case& c) {
  SimulationOptions s;
  s.duration = o.duration;
  s.law = c.law;
  s.gains = c.law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
  s.state = StateSource::estimated;
  s.seed = static_cast<std::uint64_t>(o.seed);
  s.output_period = 0.1;
  if (o.vary == "latency") s.sensors.latency = c.value;
  if (o.vary == "encoder-noise")
    for (EncoderModel& e : s.sensors.encoders)
      e.noise = c.value;
  if (o.vary == "corner") s.sensors.estimator_corner_hz = c.value;
  MruModel& unit = s.sensors.mru;
  if (o.vary == "mru-angle-noise") unit.angle_noise = c.value * kDegToRad;
  if (o.vary == "mru-rate-noise") unit.rate_noise = c.value * kDegToRad;
  if (o.vary == "mru-acceleration-noise") unit.acceleration_noise = c.value;
  if (o.vary == "mru-latency") unit.latency = c.value;
  return s;
}

std::string status_text(const SimulationResult& r) {
  if (r.status.ok()) return "stable";
  return fmt::format("unstable: {} at t = {:.3f} s", describe(r.status), r.failure_time);
}

void write_csv(const Options& o, const std::vector<Case>& cases, const std::string& path) {
  std::string text =
      "parameter,value,law,status,failure_time_s,max_position_error_m,max_angle_error_rad,"
      "leg_force_noise_stage1_N,leg_force_noise_stage2_N,controller_faults\n";
  for (const Case& c : cases) {
    const SimulationResult& r = c.result;
    text += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", o.vary, c.value, law_name(c.law),
                        r.status.ok() ? "stable" : "unstable", r.status.ok() ? 0.0 : r.failure_time,
                        r.stage[1].max_position_error, r.stage[1].max_angle_error, r.stage[0].leg_force_noise,
                        r.stage[1].leg_force_noise, r.controller_faults);
  }
  writeFileAtomically(path, text);
}

// Plate 2's error and the M600's force noise against the value, one curve
// per law from a data block of its stable cases: an unstable one has no
// point.
std::vector<std::string> plot(const Options& o, const std::vector<Case>& cases, const std::string& dir,
                              std::string& problem) {
  const Parameter p = parameter(o.vary);
  std::string blocks;
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    blocks += fmt::format("${} << EOD\n", law == ControlLaw::paper_pd ? "paper" : "ct");
    for (const Case& c : cases)
      if (c.law == law && c.result.status.ok())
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
    body += "set xlabel " + gnuplotString(fmt::format("{} ({})", p.name, p.unit)) + "\nset ylabel " +
            gnuplotString(label) + "\n";
    body += fmt::format(
        "plot $paper using 1:{0} with linespoints title 'paper''s law', $ct using 1:{0} with linespoints title "
        "'computed torque'\n",
        column);
  }
  body += "unset multiplot\n";
  gp.figure("sensitivity_" + fileNamePart(o.vary), body);
  return gp.draw(dir, "sensitivity.gp", problem);
}

void run(const Options& o) {
  const Parameter p = parameter(o.vary);
  for (double v : o.values)
    if (!(v >= p.lo && v <= p.hi))
      throw CLI::ValidationError("--values",
                                 fmt::format("{} is outside {:g}..{:g} {} for the {}", v, p.lo, p.hi, p.unit, p.name));
  const bool deck = on_deck(o.vary);
  if (deck && o.scale != Options{}.scale)
    throw CLI::ValidationError("--scale", "the deck moves with the ship's motion at full scale: no scale");
  prepareOutputDirectory(o.out);
  Transform lever;
  lever.t << kDeckLeverArm[0], kDeckLeverArm[1], kDeckLeverArm[2];
  const DualStageModel m =
      deck ? makeDeckModel(makeStageModel(loadRobot("M600")), lever)
           : makeDualStageModel(makeStageModel(loadRobot("E1500")), makeStageModel(loadRobot("M600")));
  // In the lab the main job's sea at a scale both laws hold on the coupled
  // plant; on the deck sea state 3, which the M600 there holds.
  ShipMotionOptions sea;
  if (deck) sea.sea_state = kDeckSeaState;
  ShipMotion ship(sea);
  ReferencePlan plan;
  plan.duration = o.duration;
  double t = NAN, r = NAN;
  parseReferenceScale(o.scale, t, r);
  if (std::isnan(t) || std::isnan(r)) throw CLI::ValidationError("--scale", "give a number or two, not auto");
  plan.translation_scale = deck ? 1 : t;
  plan.rotation_scale = deck ? 1 : r;
  if (deck) plan.plate2_goal = deckGoal(m);
  PlateReference reference;
  double failure = 0;
  if (Status s = planPlateReference(m, ship, plan, reference, failure); !s.ok())
    throw CLI::ValidationError(
        "--scale", fmt::format("the reference leaves the workspace at t = {:.3f} s: {}", failure, describe(s)));
  std::vector<Case> cases;
  for (double v : o.values)
    for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque})
      cases.push_back({v, law, {}});
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  forEachInParallel(cases.size(), jobs, [&](size_t k) {
    SimulationOptions s = case_options(o, cases[k]);
    s.plate2_goal = plan.plate2_goal;
    simulate(
        m, [&](long i, PoseMotion& pose) { pose = reference.samples[static_cast<size_t>(i)]; }, reference.home1, s,
        cases[k].result, [](const SimulationSample&) {});
  });

  const std::string where = deck ? fmt::format("sea state {} with the M600 on the deck at ({:g}, {:g}, {:g}) m",
                                               kDeckSeaState, kDeckLeverArm[0], kDeckLeverArm[1], kDeckLeverArm[2])
                                 : fmt::format("sea state 6 at scale {}", o.scale);
  fmt::print("both laws on estimated state, {} s of {}, {} varied:\n\n", o.duration, where, p.name);
  fmt::print("{:>12} {:<16} {:>14} {:>14} {:>12} {:>12}  {}\n", fmt::format("{} ({})", o.vary, p.unit), "law",
             "max e_p2 (m)", "max e_R2 (rad)", "noise 1 (N)", "noise 2 (N)", "status");
  for (const Case& c : cases) {
    const SimulationResult& res = c.result;
    fmt::print("{:>12g} {:<16} {:>14.3e} {:>14.3e} {:>12.3f} {:>12.3f}  {}\n", c.value, law_name(c.law),
               res.stage[1].max_position_error, res.stage[1].max_angle_error, res.stage[0].leg_force_noise,
               res.stage[1].leg_force_noise, status_text(res));
  }
  const std::string csv = (std::filesystem::path(o.out) / "sensitivity.csv").string();
  write_csv(o, cases, csv);
  std::vector<std::string> files{csv};
  if (!o.no_plots) {
    std::string problem;
    const std::vector<std::string> pngs = plot(o, cases, o.out, problem);
    if (!problem.empty()) std::cerr << "warning: " << problem << "\n";
    files.insert(files.end(), pngs.begin(), pngs.end());
  }
  fmt::print("\nfiles:\n");
  for (const std::string& f : files)
    fmt::print("  {}\n", printable(f));
}

}  // namespace

void addSensitivityCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "sensitivity",
      "Both laws on estimated state (the E1500 under the M600, the main job's sea; for the motion\n"
      "reference unit's parameters the M600 on the deck) while one measurement parameter takes each\n"
      "value of --values: plate 2's largest error, each stage's leg-force noise and whether the law\n"
      "stays stable. Writes sensitivity.csv and a figure under --out. Exit codes: 0 done\n"
      "(whatever the outcomes), 2 bad input, 3 an output cannot be written.");
  cmd->add_option("--vary", o->vary,
                  "latency (s), encoder-noise (m, both stages), corner (the estimator's, Hz); on the deck (the M600 "
                  "midships, 10.5 m up, sea state 3) the motion reference unit's mru-angle-noise (deg), "
                  "mru-rate-noise (deg/s), mru-acceleration-noise (m/s^2) or mru-latency (s)")
      ->check(CLI::IsMember({"latency", "encoder-noise", "corner", "mru-angle-noise", "mru-rate-noise",
                             "mru-acceleration-noise", "mru-latency"}))
      ->capture_default_str();
  cmd->add_option("--values", o->values, "the values, comma-separated")->delimiter(',')->capture_default_str();
  cmd->add_option("--duration", o->duration, "simulated time per case (s)")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--scale", o->scale, "the ship's motion in plate 1's reference: a number or TRANSLATIONS,ROTATIONS")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "the encoders' noise seed")->check(CLI::Range(0, 1 << 30))->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "threads; default: every core")->check(CLI::Range(0, 4096));
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "skip the figure (PNG)");
  cmd->callback([o] {
    try {
      run(*o);
    } catch (const CLI::Error&) {
      throw;
    } catch (const OutputFileError& e) {
      std::cerr << "gsp sensitivity: " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(3);
    } catch (const std::exception& e) {
      std::cerr << "gsp sensitivity: " << printable(e.what()) << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace gsp::app
