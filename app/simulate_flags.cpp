#include "simulate_flags.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

namespace gsp::app {

namespace {

using Options = SimulateOptions;

template <class T>
CLI::Option* overriding(std::vector<FlagOverride>& table, CLI::Option* option, const char* key, T Options::*field) {
  table.push_back({option, key, [field](Options& to, const Options& from) { to.*field = from.*field; }});
  return option;
}

}  // namespace

void addSimulateFlags(CLI::App& command, SimulateFlags& flags) {
  std::vector<FlagOverride>& t = flags.overrides;
  Options& o = flags.given;
  command
      .add_option(
          "--scenario", flags.scenario,
          "read the options from a scenario file (TOML, see scenarios/paper.toml, at most 16 MiB); flags given as well "
          "override it")
      ->check(CLI::ExistingFile);
  overriding(t, command.add_option("--lower", o.lower, "lower stage: E1500, M600 or a robot file (at most 16 MiB)"),
             "robots.lower", &Options::lower)
      ->capture_default_str();
  overriding(t, command.add_option("--upper", o.upper, "upper stage"), "robots.upper", &Options::upper)
      ->capture_default_str();
  overriding(t,
             command.add_option("--mounting", o.mounting,
                                "lab: the lower stage reproduces the motion under the upper one; deck: the upper "
                                "stage alone on the ship at --lever-arm (runs paper and computed-torque)"),
             "robots.mounting", &Options::mounting)
      ->check(CLI::IsMember({"lab", "deck"}))
      ->capture_default_str();
  overriding(t,
             command.add_option_function<std::string>(
                 "--lever-arm",
                 [&o](const std::string& text) {
                   try {
                     o.lever_arm = parseLeverArm(text);
                   } catch (const std::invalid_argument& e) {
                     throw CLI::ValidationError("--lever-arm", e.what());
                   }
                 },
                 "deck: the upper stage's base in the ship frame, X,Y,Z (m; x forward, y to port, z up, from "
                 "midships at the waterline)"),
             "robots.lever_arm", &Options::lever_arm)
      ->default_str("0,0,0");
  overriding(t, command.add_option("--duration", o.duration, "simulated time (s)"), "time.duration", &Options::duration)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  overriding(t, command.add_option("--dt", o.dt, "RK4 step (s)"), "time.dt", &Options::dt)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  overriding(t, command.add_option("--control-rate", o.control_rate, "controller rate (Hz); 1/rate a multiple of dt"),
             "control.rate", &Options::control_rate)
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  overriding(t, command.add_option("--output-period", o.output_period, "time-series spacing (s)"), "time.output_period",
             &Options::output_period)
      ->capture_default_str();
  overriding(t, command.add_option("--sea-state", o.sea_state, "WMO sea state 0..8"), "sea.sea_state",
             &Options::sea_state)
      ->capture_default_str()
      ->check(CLI::Range(0, 8));
  overriding(t, command.add_option("--hs", o.hs, "significant wave height (m); default: the sea state's"),
             "sea.significant_height", &Options::hs);
  overriding(t, command.add_option("--tp", o.tp, "peak period (s); default: fully developed sea"), "sea.peak_period",
             &Options::tp);
  overriding(t, command.add_option("--heading", o.heading_deg, "wave heading in the ship frame (deg); 180 = head seas"),
             "sea.heading", &Options::heading_deg)
      ->capture_default_str();
  overriding(t, command.add_flag("--short-crested", o.short_crested, "short-crested waves (cos^2s spreading)"),
             "sea.crests", &Options::short_crested);
  overriding(t, command.add_option("--spreading", o.spreading, "spreading exponent s"), "sea.spreading",
             &Options::spreading)
      ->capture_default_str();
  overriding(t, command.add_option("--components", o.components, "wave components"), "sea.components",
             &Options::components)
      ->capture_default_str();
  overriding(t, command.add_option("--seed", o.seed, "random seed of the sea and the noise"), "sea.seed",
             &Options::seed)
      ->capture_default_str();
  overriding(t,
             command.add_option(
                 "--motion", o.motion_file,
                 "recorded motion CSV instead (time_s,x_m,y_m,z_m,roll,pitch,yaw; at most 1 GiB); it must cover "
                 "the whole run"),
             "motion.file", &Options::motion_file)
      ->check(CLI::ExistingFile);
  overriding(t, command.add_option("--goal", o.goal, "plate 2's world pose: x y z (m) alpha beta gamma (deg)"),
             "goal.plate2", &Options::goal)
      ->expected(6)
      ->capture_default_str();
  overriding(t, command.add_option("--runs", o.runs, "which runs: paper-decoupled, paper, computed-torque"),
             "control.runs", &Options::runs)
      ->check(CLI::IsMember(simulateRunNames()))
      ->capture_default_str();
  overriding(t, command.add_option("--kp", o.kp1, "paper's law K_P, stage 1 (N/m, N m/rad)"), "control.paper.kp1",
             &Options::kp1)
      ->capture_default_str();
  overriding(t, command.add_option("--kd", o.kd1, "paper's law K_D, stage 1 (N s/m, N m s/rad)"), "control.paper.kd1",
             &Options::kd1)
      ->capture_default_str();
  overriding(t, command.add_option("--kp2", o.kp2, "paper's law K_P, stage 2"), "control.paper.kp2", &Options::kp2)
      ->capture_default_str();
  overriding(t, command.add_option("--kd2", o.kd2, "paper's law K_D, stage 2"), "control.paper.kd2", &Options::kd2)
      ->capture_default_str();
  overriding(t, command.add_option("--ct-kp", o.ct_kp, "computed-torque K_P (1/s^2)"), "control.computed_torque.kp",
             &Options::ct_kp)
      ->capture_default_str();
  overriding(t, command.add_option("--ct-kd", o.ct_kd, "computed-torque K_D (1/s)"), "control.computed_torque.kd",
             &Options::ct_kd)
      ->capture_default_str();
  overriding(t,
             command.add_option("--state", o.state,
                                "what the controllers are fed: estimated (the leg encoders through the estimator) or "
                                "exact (the simulator's state, with --noise-* and --delay)"),
             "measurement.state", &Options::state)
      ->check(CLI::IsMember({"estimated", "exact"}))
      ->capture_default_str();
  overriding(t,
             command
                 .add_option("--encoder-resolution", o.encoder_resolution,
                             "leg encoders' count (m): one for both stages, or STAGE1,STAGE2")
                 ->delimiter(',')
                 ->expected(1, 2),
             "measurement.encoder_resolution", &Options::encoder_resolution)
      ->capture_default_str();
  overriding(t,
             command
                 .add_option("--encoder-noise", o.encoder_noise,
                             "leg encoders' white noise, standard deviation (m): one, or STAGE1,STAGE2")
                 ->delimiter(',')
                 ->expected(1, 2),
             "measurement.encoder_noise", &Options::encoder_noise)
      ->capture_default_str();
  overriding(t,
             command.add_option("--latency", o.latency,
                                "age of the measurements when the controller reads them (s, any time); the estimate "
                                "is predicted over it"),
             "measurement.latency", &Options::latency)
      ->capture_default_str();
  overriding(t,
             command.add_option("--estimator-corner", o.estimator_corner,
                                "the estimator's corner (Hz): faster follows better, slower passes less noise"),
             "measurement.estimator_corner", &Options::estimator_corner)
      ->capture_default_str();
  // The deck's motion reference unit (gsp/sensing.h, MruModel).
  const auto mru = [&](const char* flag, double& value, const char* what, const char* key, double Options::*field) {
    overriding(t, command.add_option(flag, value, what), key, field)->capture_default_str();
  };
  mru("--mru-angle-noise", o.mru_angle_noise_deg, "deck: the motion reference unit's angle error, rms (deg)",
      "measurement.mru_angle_noise", &Options::mru_angle_noise_deg);
  mru("--mru-angle-time", o.mru_angle_noise_time, "deck: that error's correlation time (s; 0: white)",
      "measurement.mru_angle_noise_time", &Options::mru_angle_noise_time);
  mru("--mru-rate-noise", o.mru_rate_noise_deg, "deck: its gyros' white noise, standard deviation (deg/s)",
      "measurement.mru_rate_noise", &Options::mru_rate_noise_deg);
  mru("--mru-rate-bias", o.mru_rate_bias_deg, "deck: its gyros' bias (deg/s)", "measurement.mru_rate_bias",
      &Options::mru_rate_bias_deg);
  mru("--mru-acceleration-noise", o.mru_acceleration_noise,
      "deck: its accelerometers' white noise, standard deviation (m/s^2)", "measurement.mru_acceleration_noise",
      &Options::mru_acceleration_noise);
  mru("--mru-heave-period", o.mru_heave_period, "deck: the corner period of its heave integration's high-pass (s)",
      "measurement.mru_heave_period", &Options::mru_heave_period);
  mru("--mru-latency", o.mru_latency, "deck: the age of its outputs when the controller reads them (s)",
      "measurement.mru_latency", &Options::mru_latency);
  mru("--deck-estimator-corner", o.deck_estimator_corner, "deck: the estimator's corner for the deck's motion (Hz)",
      "measurement.deck_estimator_corner", &Options::deck_estimator_corner);
  overriding(t, command.add_option("--noise-position", o.noise_position, "measurement noise std, positions (m)"),
             "measurement.noise_position", &Options::noise_position);
  overriding(t, command.add_option("--noise-angle", o.noise_angle_deg, "measurement noise std, angles (deg)"),
             "measurement.noise_angle", &Options::noise_angle_deg);
  overriding(t, command.add_option("--noise-velocity", o.noise_velocity, "measurement noise std, velocities (m/s)"),
             "measurement.noise_velocity", &Options::noise_velocity);
  overriding(t, command.add_option("--noise-rate", o.noise_rate_deg, "measurement noise std, angle rates (deg/s)"),
             "measurement.noise_rate", &Options::noise_rate_deg);
  overriding(t, command.add_option("--delay", o.delay, "exact state: measurement delay (s), any time"),
             "measurement.delay", &Options::delay);
  overriding(t,
             command.add_flag("--force-limits", o.force_limits,
                              "saturate leg forces at the robot files' legs.force_limit; the saturated commands "
                              "are counted and reported (stderr, metrics.json)"),
             "limits.force_limits", &Options::force_limits);
  overriding(t,
             command.add_option("--max-condition", o.max_condition,
                                "refuse commanded poses whose cond(J_d) exceeds this (either stage)"),
             "limits.max_condition", &Options::max_condition)
      ->capture_default_str();
  CLI::Option* scale =
      command
          .add_option_function<std::string>(
              "--scale",
              [&o](const std::string& text) {
                try {
                  parseReferenceScale(text, o.translation_scale, o.rotation_scale);
                } catch (const std::invalid_argument& e) {
                  throw CLI::ValidationError("--scale", e.what());
                }
              },
              "plate 1's reference as the motion times this: auto (1:1 where both stages stay inside their strokes, "
              "else the largest scale at which they do), a number in [0, 10], or TRANSLATIONS,ROTATIONS (each a "
              "number or auto)")
          ->default_str("auto");
  t.push_back({scale, "motion.scale", [](Options& to, const Options& from) {
                 to.translation_scale = from.translation_scale;
                 to.rotation_scale = from.rotation_scale;
               }});
  overriding(t,
             command.add_option("--margin", o.margin, "fraction of each stroke the reference keeps free at both ends"),
             "motion.margin", &Options::margin)
      ->capture_default_str();
  command.add_option("--out", o.out, "output directory")->capture_default_str();
  command.add_flag("--no-plots", o.no_plots, "skip the PNG plots");
}

// The defaults, then the scenario file, then the flags given; checked once
// merged, naming the flag or the file line that set the offending value.
SimulateOptions mergedOptions(const SimulateFlags& flags) {
  Options o;
  std::map<std::string, std::string> where;
  if (!flags.scenario.empty()) {
    Scenario s = readScenarioFile(flags.scenario);
    o = std::move(s.options);
    where = std::move(s.where);
  }
  for (const FlagOverride& ov : flags.overrides)
    if (ov.option->count()) {
      ov.copy(o, flags.given);
      where[ov.key] = ov.option->get_name();
    }
  o.out = flags.given.out;
  o.no_plots = flags.given.no_plots;
  applyMountingDefaults(o, where);
  // One encoder value given stands for both stages.
  for (std::vector<double>* v : {&o.encoder_resolution, &o.encoder_noise})
    if (v->size() == 1) v->push_back(v->front());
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

void prepareOutputDirectory(const std::string& out) {
  namespace fs = std::filesystem;
  if (out.empty()) throw std::invalid_argument("--out: must name a directory, got an empty path");
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw std::invalid_argument("--out: " + out + " exists and is not a directory");
  if (!fs::exists(st) && !fs::create_directories(out, ec) && ec)
    throw std::invalid_argument("--out: cannot create the directory " + out + ": " + ec.message());
  if (::access(out.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument("--out: cannot write into " + out + ": " + std::strerror(errno));
}

}  // namespace gsp::app
