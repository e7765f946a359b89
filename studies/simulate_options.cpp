#include "simulate_options.h"

#include "option_rows.h"
#include "study_rows.h"

#include "gsp/robot_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <tuple>

namespace gsp::studies {

namespace {

using O = SimulateOptions;

// n when a / b is within 1e-9 of a whole number n >= 1 (as the simulation requires), else 0.
long whole_ratio(double a, double b) {
  const double r = a / b;
  if (!std::isfinite(r) || r < 0.5 || r > 1e15) return 0;
  const long n = std::lround(r);
  return std::abs(r - static_cast<double>(n)) <= 1e-9 * r ? n : 0;
}

// A row of the exact state's measurement: meaningless on estimated state.
OptionRow<O> exact_state(OptionRow<O> row) {
  row.unused_when = [](const O& o) -> std::optional<std::pair<std::string, std::string>> {
    if (o.state != StateSource::estimated) return std::nullopt;
    return std::pair{std::string("measurement.state"),
                     std::string("applies to the exact state (measurement.state = \"exact\", --state exact); on "
                                 "estimated state the encoders and the latency say what is measured")};
  };
  return row;
}

// A row of the deck's motion reference unit: read on the deck, on estimated state only.
OptionRow<O> deck_unit(OptionRow<O> row) {
  row.unused_when = [](const O& o) -> std::optional<std::pair<std::string, std::string>> {
    if (o.mounting != Mounting::deck)
      return std::pair{std::string("robots.mounting"),
                       std::string("is the deck's motion reference unit: it applies on the deck (robots.mounting = "
                                   "\"deck\", --mounting deck)")};
    if (o.state != StateSource::estimated)
      return std::pair{std::string("measurement.state"),
                       std::string("applies on estimated state: on exact state the controllers see the deck's "
                                   "motion as it is")};
    return std::nullopt;
  };
  return row;
}

// A key of the generated sea: not written when a recorded motion replaces it.
OptionRow<O> sea(OptionRow<O> row) {
  row.applies = [](const O& o) { return o.motion_file.empty(); };
  return row;
}

// motion.scale, --scale: "auto", a number, or translations and rotations.
OptionRow<O> scale_row() {
  OptionRow<O> row;
  row.key = "motion.scale";
  row.flag = "--scale";
  row.type = ValueType::number_or_text;
  row.max_tokens = 2;
  row.range = fmt::format("auto or [0, {:g}]", SimulateLimits::kMaxScale);
  row.help =
      "plate 1's reference as the motion times this: auto (1:1 where both stages stay inside their strokes, else the "
      "largest scale at which they do), a number in [0, 10], or TRANSLATIONS,ROTATIONS (each a number or auto)";
  row.parse = [](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 2, "auto, a number, or translations,rotations");
    parseReferenceScale(t.size() == 1 ? t[0] : t[0] + "," + t[1], o.translation_scale, o.rotation_scale);
  };
  row.format = [](const O& o) { return splitList(referenceScaleText(o.translation_scale, o.rotation_scale)); };
  row.copy = [](const O& from, O& to) {
    to.translation_scale = from.translation_scale;
    to.rotation_scale = from.rotation_scale;
  };
  return row;
}

// goal.plate2, --goal: x y z (m) alpha beta gamma (deg); its bounds depend
// on the mounting (findOptionProblem), the count is the row's.
OptionRow<O> goal_row() {
  OptionRow<O> row = numbersRow<O>("goal.plate2", "--goal", &O::goal, 6, false, closed(0, 0), "", "",
                                   "plate 2's world pose: x,y,z (m),alpha,beta,gamma (deg); on the deck by default "
                                   "over the mount");
  row.range = "";
  row.parse = [](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 6, 6, "6 numbers, x,y,z (m),alpha,beta,gamma (deg)");
    std::vector<double> v;
    v.reserve(t.size());
    for (const std::string& token : t)
      v.push_back(parseNumber(token, "a number"));
    o.goal = v;
  };
  return row;
}

OptionTable<O> make_table() {
  using S = ShipOptionRanges;
  using L = SimulateLimits;
  OptionTable<O> t{
      robotRow<O>("robots.lower", "--lower", &O::lower, "lower stage: E1500, M600 or a robot file (at most 16 MiB)"),
      robotRow<O>("robots.upper", "--upper", &O::upper, "upper stage"),
      plantRobotRow<O>("robots.plant_lower", "--plant-lower", &O::plant_lower,
                       "the simulated lower stage where it is not the controllers' robot (a robot file, or a "
                       "shipped robot): the controllers and the estimator keep --lower's parameters"),
      plantRobotRow<O>("robots.plant_upper", "--plant-upper", &O::plant_upper,
                       "the simulated upper stage where it is not the controllers' (--upper's) robot"),
      strictInertiaRow<O>("robots.strict_inertia", &O::strict_inertia),
      actuatorsRow<O>("robots.actuators", &O::actuators),
      inputFileRow<O>("robots.plant_tolerances", "--plant-tolerances", &O::plant_tolerances,
                      "the plant is its robots with deviations drawn from this tolerance file (payload, joints, "
                      "encoder zeros, drive friction and inertia; docs/model.md section 5), seeded by --plant-seed"),
      integerRow<O, std::uint64_t>("robots.plant_seed", "--plant-seed", &O::plant_seed, 0,
                                   static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                                   "random seed of the plant's draw from --plant-tolerances"),
      mountingRow<O>("robots.mounting", &O::mounting,
                     "lab: the lower stage reproduces the motion under the upper one; deck: the upper stage alone on "
                     "the ship at --lever-arm (runs paper and computed-torque)"),
      leverArmRow<O>("robots.lever_arm", &O::lever_arm),
      numberRow<O>("time.duration", "--duration", &O::duration, openLow(0, L::kMaxDuration), "s", "simulated time"),
      numberRow<O>("time.dt", "--dt", &O::dt, closed(1e-6, 0.01), "s", "RK4 step"),
      numberRow<O>("control.rate", "--control-rate", &O::control_rate, closed(1, 1e5), "Hz",
                   "controller rate; 1/rate a multiple of dt"),
      numberRow<O>("time.output_period", "--output-period", &O::output_period, openLow(0, L::kMaxDuration), "s",
                   "time-series spacing"),
      sea(integerRow<O, int>("sea.sea_state", "--sea-state", &O::sea_state, 0, 8, "WMO sea state")),
      sea(optionalNumberRow<O>("sea.significant_height", "--hs", &O::hs, closed(0, S::kMaxHs), "m",
                               "significant wave height", "the sea state's")),
      sea(optionalNumberRow<O>("sea.peak_period", "--tp", &O::tp, closed(S::kMinTp, S::kMaxTp), "s", "peak period",
                               "fully developed sea")),
      sea(numberRow<O>("sea.heading", "--heading", &O::heading_deg, closed(-360, 360), "deg",
                       "wave heading in the ship frame; 180 = head seas")),
      sea(crestsRow<O>("sea.crests", &O::crests,
                       "short-crested waves (cos^2s spreading); the file's crests = \"long\" or \"short\"")),
      sea(spreadingRow<O>("sea.spreading", &O::spreading)),
      sea(vesselRow<O>("sea.vessel", &O::vessel)),
      sea(numberRow<O>("sea.duration", "--sea-duration", &O::sea_duration, closed(0, 7 * 86400), "s",
                       "lab, scale auto: the sea state's duration whose most probable largest leg excursions cap the "
                       "scale, so every run of one sea state shares it (0: the run's own motion alone)")),
      sea(integerRow<O, int>("sea.components", "--components", &O::components, 1, 100000, "wave components")),
      sea(integerRow<O, std::uint64_t>("sea.seed", "--seed", &O::seed, 0,
                                       static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                                       "random seed of the sea and the noise")),
      inputFileRow<O>(
          "motion.file", "--motion", &O::motion_file,
          "recorded motion CSV instead (time_s,x_m,y_m,z_m,roll,pitch,yaw; at most 1 GiB); it must cover the whole "
          "run"),
      inputFileRow<O>(
          "motion.upper_file", "--upper-motion", &O::upper_motion_file,
          "plate 2 follows this motion CSV about the upper stage's home on plate 1 (gsp excite's "
          "excitation.csv; x, y, z and roll, pitch, yaw as alpha, beta, gamma) instead of holding its world "
          "goal; plate 2's error is against it; it must cover the whole run"),
      scale_row(),
      numberRow<O>("motion.margin", "--margin", &O::margin, openHigh(0, 0.5), "",
                   "fraction of each stroke the reference keeps free at both ends"),
      goal_row(),
      choicesRow<O, RunKind>("control.runs", "--runs", &O::runs, runWords(),
                             "which runs: paper-decoupled, paper, computed-torque (on the deck by default paper, "
                             "computed-torque)"),
      numberRow<O>("control.paper.kp1", "--kp", &O::kp1, openLow(0, 1e8), "N/m",
                   "paper's law K_P, stage 1 (and N m/rad)"),
      numberRow<O>("control.paper.kd1", "--kd", &O::kd1, closed(0, 1e7), "N s/m",
                   "paper's law K_D, stage 1 (and N m s/rad)"),
      numberRow<O>("control.paper.kp2", "--kp2", &O::kp2, openLow(0, 1e8), "N/m", "paper's law K_P, stage 2"),
      numberRow<O>("control.paper.kd2", "--kd2", &O::kd2, closed(0, 1e7), "N s/m", "paper's law K_D, stage 2"),
      paperIntegralRow<O>("control.paper.ki1", "--ki", &O::ki1, 1),
      paperIntegralRow<O>("control.paper.ki2", "--ki2", &O::ki2, 2),
      numberRow<O>("control.computed_torque.kp", "--ct-kp", &O::ct_kp, openLow(0, 1e6), "1/s^2",
                   "computed-torque K_P (up to 1 kHz bandwidth)"),
      numberRow<O>("control.computed_torque.kd", "--ct-kd", &O::ct_kd, closed(0, 2e3), "1/s", "computed-torque K_D"),
      computedTorqueIntegralRow<O>("control.computed_torque.ki", &O::ct_ki),
      frictionCompensationRow<O>("control.computed_torque.friction", &O::friction_compensation),
      stateRow<O>("measurement.state", &O::state,
                  "what the controllers are fed: estimated (the leg encoders through the estimator) or exact (the "
                  "simulator's state, with --noise-* and --delay)"),
      numbersRow<O>("measurement.encoder_resolution", "--encoder-resolution", &O::encoder_resolution, 2, true,
                    closed(0, L::kMaxEncoder), "m", "one number, or stage 1,stage 2",
                    "leg encoders' count: one for both stages, or STAGE1,STAGE2"),
      numbersRow<O>("measurement.encoder_noise", "--encoder-noise", &O::encoder_noise, 2, true,
                    closed(0, L::kMaxEncoder), "m", "one number, or stage 1,stage 2",
                    "leg encoders' white noise, standard deviation: one, or STAGE1,STAGE2"),
      numberRow<O>("measurement.latency", "--latency", &O::latency, closed(0, L::kMaxDelay), "s",
                   "age of the measurements when the controller reads them (any time); the estimate is predicted "
                   "over it"),
      numberRow<O>("measurement.estimator_corner", "--estimator-corner", &O::estimator_corner,
                   closed(L::kMinCorner, L::kMaxCorner), "Hz",
                   "the estimator's corner: faster follows better, slower passes less noise"),
      // The deck's motion reference unit (gsp/sensing.h, MruModel).
      deck_unit(numberRow<O>("measurement.mru_angle_noise", "--mru-angle-noise", &O::mru_angle_noise_deg,
                             closed(0, L::kMaxNoiseAngle), "deg",
                             "deck: the motion reference unit's angle error, rms")),
      deck_unit(numberRow<O>("measurement.mru_angle_noise_time", "--mru-angle-time", &O::mru_angle_noise_time,
                             closed(0, 1e4), "s", "deck: that error's correlation time (0: white)")),
      deck_unit(numberRow<O>("measurement.mru_rate_noise", "--mru-rate-noise", &O::mru_rate_noise_deg,
                             closed(0, L::kMaxNoiseRate), "deg/s", "deck: its gyros' white noise, standard deviation")),
      deck_unit(numberRow<O>("measurement.mru_rate_bias", "--mru-rate-bias", &O::mru_rate_bias_deg,
                             closed(-L::kMaxNoiseRate, L::kMaxNoiseRate), "deg/s", "deck: its gyros' bias")),
      deck_unit(numberRow<O>("measurement.mru_acceleration_noise", "--mru-acceleration-noise",
                             &O::mru_acceleration_noise, closed(0, L::kMaxAccelerationNoise), "m/s^2",
                             "deck: its accelerometers' white noise, standard deviation")),
      deck_unit(numberRow<O>("measurement.mru_heave_period", "--mru-heave-period", &O::mru_heave_period, closed(1, 1e5),
                             "s", "deck: the corner period of its heave integration's high-pass")),
      deck_unit(numberRow<O>("measurement.mru_latency", "--mru-latency", &O::mru_latency, closed(0, L::kMaxDelay), "s",
                             "deck: the age of its outputs when the controller reads them")),
      deck_unit(numberRow<O>("measurement.deck_estimator_corner", "--deck-estimator-corner", &O::deck_estimator_corner,
                             closed(0.01, L::kMaxCorner), "Hz", "deck: the estimator's corner for the deck's motion")),
      exact_state(numberRow<O>("measurement.noise_position", "--noise-position", &O::noise_position, closed(0, 0.1),
                               "m", "exact state: measurement noise std, positions")),
      exact_state(numberRow<O>("measurement.noise_angle", "--noise-angle", &O::noise_angle_deg,
                               closed(0, L::kMaxNoiseAngle), "deg", "exact state: measurement noise std, angles")),
      exact_state(numberRow<O>("measurement.noise_velocity", "--noise-velocity", &O::noise_velocity, closed(0, 1),
                               "m/s", "exact state: measurement noise std, velocities")),
      exact_state(numberRow<O>("measurement.noise_rate", "--noise-rate", &O::noise_rate_deg,
                               closed(0, L::kMaxNoiseRate), "deg/s",
                               "exact state: measurement noise std, angle rates")),
      exact_state(numberRow<O>("measurement.delay", "--delay", &O::delay, closed(0, L::kMaxDelay), "s",
                               "exact state: measurement delay, any time")),
      flagRow<O>("limits.force_limits", "--force-limits", &O::force_limits,
                 "saturate leg forces at the robot files' legs.force_limit; the saturated commands are counted and "
                 "reported (stderr, metrics.json)"),
      numberRow<O>("limits.max_condition", "--max-condition", &O::max_condition, closed(1, L::kMaxCondition), "",
                   "refuse commanded poses whose cond(J_d) exceeds this (either stage)"),
      outDirectoryRow<O>(&O::out),
      flagRow<O>("", "--no-plots", &O::no_plots, "skip the PNG plots"),
      flagRow<O>("", "--no-replay", &O::no_replay,
                 "skip each run folder's replay page (replay.html: the run in 3D in a browser; gsp replay writes one "
                 "later)"),
  };
  return t;
}

}  // namespace

const Words<Mounting>& mountingWords() {
  static const Words<Mounting> words{{"lab", Mounting::lab}, {"deck", Mounting::deck}};
  return words;
}

const Words<RunKind>& runWords() {
  static const Words<RunKind> words{{"paper-decoupled", RunKind::paper_decoupled},
                                    {"paper", RunKind::paper},
                                    {"computed-torque", RunKind::computed_torque}};
  return words;
}

const char* runKey(RunKind r) { return wordOf(runWords(), r).c_str(); }

std::optional<Mounting> mountingOfName(const std::string& name) { return valueOfWord(mountingWords(), name); }

std::optional<RunKind> runOfKey(const std::string& key) { return valueOfWord(runWords(), key); }

const std::vector<RunKind>& allRuns() {
  static const std::vector<RunKind> runs = [] {
    std::vector<RunKind> all;
    for (const auto& [name, run] : runWords())
      all.push_back(run);
    return all;
  }();
  return runs;
}

const OptionTable<SimulateOptions>& simulateOptionTable() {
  static const OptionTable<SimulateOptions> table = make_table();
  return table;
}

std::string pathFromInputFile(const std::string& directory, const std::string& path, bool may_be_a_robot_name) {
  const bool is_path = !may_be_a_robot_name || namesARobotFile(path);
  if (!is_path || directory.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(directory) / path).lexically_normal().string();
}

void parseReferenceScale(const std::string& text, double& translations, double& rotations) {
  const auto one = [&](const std::string& part, const char* what) {
    if (part == "auto") return double(NAN);
    const Range r = closed(0, SimulateLimits::kMaxScale);
    try {
      const double v = parseNumber(part, "auto or a number in " + r.words());
      if (!r.holds(v)) throw OptionValueError("must be in " + r.words() + ", got " + numberWords(v));
      return v;
    } catch (const OptionValueError& e) {
      throw OptionValueError(fmt::format("the {} scale {}", what, e.what()));
    }
  };
  const size_t comma = text.find(',');
  if (comma == std::string::npos) {
    translations = rotations = one(text, "reference");
    return;
  }
  translations = one(text.substr(0, comma), "translation");
  rotations = one(text.substr(comma + 1), "rotation");
}

std::string referenceScaleText(double translations, double rotations) {
  const auto one = [](double v) { return std::isnan(v) ? std::string("auto") : fmt::format("{}", v); };
  if (std::isnan(translations) && std::isnan(rotations)) return "auto";
  if (translations == rotations) return one(translations);
  return one(translations) + "," + one(rotations);
}

std::vector<double> parseLeverArm(const std::string& text) {
  SimulateOptions o;
  findRow(simulateOptionTable(), "robots.lever_arm")->parse(splitList(text), o, {});
  return o.lever_arm;
}

std::vector<RunKind> defaultRuns(Mounting mounting) {
  if (mounting == Mounting::deck) return {RunKind::paper, RunKind::computed_torque};
  return allRuns();
}

void applyMountingDefaults(SimulateOptions& o, const OptionSources& sources) {
  if (o.mounting != Mounting::deck) return;
  if (!sources.count("control.runs")) o.runs = defaultRuns(o.mounting);
  if (!sources.count("goal.plate2")) o.goal.clear();
}

std::optional<OptionProblem> findOptionProblem(const SimulateOptions& o) {
  const auto problem = [](std::vector<std::string> keys, std::string text) {
    return std::optional<OptionProblem>(OptionProblem{std::move(keys), std::move(text)});
  };
  using L = SimulateLimits;
  if (auto p = findRowProblem(simulateOptionTable(), o)) return problem({p->first}, p->second);

  // What only the other state source, or only the deck, reads: said, not silently ignored.
  if (auto p = findUnusedValue(simulateOptionTable(), o)) return p;
  if (o.friction_compensation != FrictionCompensation::none && o.actuators == Actuators::none)
    return problem({"control.computed_torque.friction", "robots.actuators"},
                   "the legs are ideal (--actuators none): there is no drive friction to compensate");
  if (o.friction_compensation != FrictionCompensation::none &&
      std::find(o.runs.begin(), o.runs.end(), RunKind::computed_torque) == o.runs.end())
    return problem({"control.computed_torque.friction", "control.runs"},
                   "only computed torque compensates friction, and it is not among the runs");
  if (std::string p = computedTorqueIntegralProblem(o.ct_kp, o.ct_kd, o.ct_ki); !p.empty())
    return problem({"control.computed_torque.ki", "control.computed_torque.kp", "control.computed_torque.kd"}, p);
  const bool deck = o.mounting == Mounting::deck;
  if (deck) {
    // What only the lab has: said, not silently ignored.
    if (o.ki1 != 0)
      return problem({"control.paper.ki1", "robots.mounting"}, "on the deck there is no lower stage to integrate");
    if (o.lower != SimulateOptions{}.lower)
      return problem({"robots.lower", "robots.mounting"}, "on the deck there is no lower stage");
    if (!o.plant_lower.empty())
      return problem({"robots.plant_lower", "robots.mounting"}, "on the deck there is no lower stage");
    if (std::find(o.runs.begin(), o.runs.end(), RunKind::paper_decoupled) != o.runs.end())
      return problem({"control.runs", "robots.mounting"},
                     "paper-decoupled puts stage 2 on a still base: on the deck the plant is the moving ship; run "
                     "paper or computed-torque");
    for (double v : {o.translation_scale, o.rotation_scale})
      if (!std::isnan(v) && v != 1)
        return problem({"motion.scale", "robots.mounting"},
                       "on the deck the ship's own motion moves the base: no scale");
  }
  if (o.goal.empty() && deck) {
    // Plate 2's goal over the mount, set once the robot is known.
  } else if (o.goal.size() != 6) {
    return problem({"goal.plate2"}, "expected 6 numbers, got " + std::to_string(o.goal.size()));
  }
  for (size_t k = 0; k < o.goal.size(); ++k) {
    // On the deck the goal is over the mount, as far out as the lever arm.
    const double limit = k >= 3 ? 180 : deck ? L::kMaxLeverArm + L::kMaxGoalOffset : L::kMaxGoalOffset;
    if (!(std::abs(o.goal[k]) <= limit))
      return problem({"goal.plate2"}, fmt::format("entry {} must be within +-{:g} {}, got {}", k + 1, limit,
                                                  k < 3 ? "m" : "deg", numberWords(o.goal[k])));
  }

  const double period = 1.0 / o.control_rate;
  if (!whole_ratio(period, o.dt))
    return problem({"control.rate", "time.dt"},
                   fmt::format("the control period 1/{:g} = {:g} s is not a whole multiple of dt = {:g} s",
                               o.control_rate, period, o.dt));
  if (!whole_ratio(o.duration, period))
    return problem(
        {"time.duration", "control.rate"},
        fmt::format("the duration {:g} s is not a whole number of control periods ({:g} s)", o.duration, period));
  if (!whole_ratio(o.output_period, period))
    return problem({"time.output_period", "control.rate"},
                   fmt::format("the output period {:g} s is not a whole multiple of the control period {:g} s",
                               o.output_period, period));
  // The work, refused up front rather than run for days: RK4 steps per run.
  const double plant_steps = o.duration / o.dt;
  if (plant_steps > L::kMaxPlantSteps)
    return problem({"time.dt", "time.duration"},
                   fmt::format("{:g} s at dt = {:g} s is {:.3g} RK4 steps per run, more than the limit of {:.0e} "
                               "(about an hour of computing per run)",
                               o.duration, o.dt, plant_steps, L::kMaxPlantSteps));
  return std::nullopt;
}

Vector6d goalPose(const SimulateOptions& o) {
  Vector6d g;
  g << o.goal[0], o.goal[1], o.goal[2], o.goal[3] * kDegToRad, o.goal[4] * kDegToRad, o.goal[5] * kDegToRad;
  return g;
}

SimulationOptions simulationOptions(RunKind run, const SimulateOptions& o) {
  SimulationOptions s;
  s.duration = o.duration;
  s.dt = o.dt;
  s.control_period = 1.0 / o.control_rate;
  s.output_period = o.output_period;
  s.plate2_goal = goalPose(o);
  s.noise = {o.noise_position, o.noise_angle_deg * kDegToRad, o.noise_velocity, o.noise_rate_deg * kDegToRad};
  s.delay = o.delay;
  s.state = o.state;
  for (int k = 0; k < 2; ++k) {
    s.sensors.encoders[k].resolution = o.encoder_resolution[k];
    s.sensors.encoders[k].noise = o.encoder_noise[k];
  }
  s.sensors.latency = o.latency;
  s.sensors.estimator_corner_hz = o.estimator_corner;
  MruModel& mru = s.sensors.mru;
  mru.angle_noise = o.mru_angle_noise_deg * kDegToRad;
  mru.angle_noise_time = o.mru_angle_noise_time;
  mru.rate_noise = o.mru_rate_noise_deg * kDegToRad;
  mru.rate_bias = o.mru_rate_bias_deg * kDegToRad;
  mru.acceleration_noise = o.mru_acceleration_noise;
  mru.heave_period = o.mru_heave_period;
  mru.latency = o.mru_latency;
  s.sensors.deck_corner_hz = o.deck_estimator_corner;
  s.seed = o.seed;
  s.limit_forces = o.force_limits;
  s.friction_compensation = o.friction_compensation;
  if (run == RunKind::computed_torque) {
    s.law = ControlLaw::computed_torque;
    s.gains = {o.ct_kp, o.ct_kd, o.ct_kp, o.ct_kd, o.ct_ki, o.ct_ki};
  } else {
    s.law = ControlLaw::paper_pd;
    s.gains = {o.kp1, o.kd1, o.kp2, o.kd2, o.ki1, o.ki2};
    s.coupled_plant = run == RunKind::paper;
  }
  return s;
}

}  // namespace gsp::studies
