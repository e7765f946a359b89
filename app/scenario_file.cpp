#include "scenario_file.h"

#include "gsp/input_file.h"

#include "toml_table_reader.h"

#include "gsp/ship_motion.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>
#include <tuple>
#include <sstream>

namespace gsp::app {

namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// A string the file may set, and not to an empty one.
std::string non_empty(TomlTableReader& t, const std::string& key, const std::string& fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  std::string v = t.string(key);
  if (v.empty()) t.fail(n, key, "must not be empty");
  return v;
}

// One number for both stages, or [stage 1, stage 2].
std::vector<double> per_stage(TomlTableReader& t, const std::string& key, const std::vector<double>& fallback) {
  const toml::node* n = t.find(key);
  if (!n) return fallback;
  if (n->is_number()) return std::vector<double>(2, t.number(*n, key));
  return t.numbers(*n, key, {2});
}

// motion.scale: "auto", a number, or [translations, rotations], each a
// number or "auto".
void read_scale(TomlTableReader& t, const toml::node& n, SimulateOptions& o) {
  std::string text;
  const auto part = [&](const toml::node& v) {
    if (const auto* word = v.as_string()) return std::string(word->get());
    if (v.is_number()) return fmt::format("{}", t.number(v, "scale"));
    t.fail(&v, "scale", "expected \"auto\" or a number");
  };
  if (const auto* both = n.as_array()) {
    if (both->size() != 2)
      t.fail(&n, "scale", "expected [translations, rotations], got " + std::to_string(both->size()) + " entries");
    text = part(*both->get(0)) + "," + part(*both->get(1));
  } else {
    text = part(n);
  }
  try {
    parseReferenceScale(text, o.translation_scale, o.rotation_scale);
  } catch (const std::invalid_argument& e) {
    t.fail(&n, "scale", e.what());
  }
}

void read_tables(TomlTableReader& top, const std::string& directory, SimulateOptions& o) {
  if (auto t = top.optionalTable("robots")) {
    o.lower = pathFromInputFile(directory, non_empty(*t, "lower", o.lower), true);
    o.upper = pathFromInputFile(directory, non_empty(*t, "upper", o.upper), true);
    o.mounting = non_empty(*t, "mounting", o.mounting);
    if (const toml::node* n = t->find("lever_arm")) o.lever_arm = t->numbers(*n, "lever_arm", {3});
    t->noUnknownKeys();
  }
  const bool has_sea = top.optionalTable("sea").has_value();
  if (auto t = top.optionalTable("sea")) {
    const std::int64_t max_seed = std::numeric_limits<std::int64_t>::max();
    o.sea_state = static_cast<int>(t->integerOr("sea_state", 0, 8, o.sea_state));
    o.hs = t->numberOr("significant_height", o.hs);
    o.tp = t->numberOr("peak_period", o.tp);
    o.heading_deg = t->numberOr("heading", o.heading_deg);
    const std::string crests = non_empty(*t, "crests", o.short_crested ? "short" : "long");
    if (crests != "long" && crests != "short")
      t->fail(t->find("crests"), "crests", "expected \"long\" or \"short\", got \"" + crests + "\"");
    o.short_crested = crests == "short";
    o.spreading = t->numberOr("spreading", o.spreading);
    o.components = static_cast<int>(t->integerOr("components", 1, 100000, o.components));
    o.seed = static_cast<std::uint64_t>(
        t->integerOr("seed", 0, max_seed, static_cast<std::int64_t>(std::min<std::uint64_t>(o.seed, max_seed))));
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("motion")) {
    if (const toml::node* n = t->find("file")) {
      if (has_sea)
        t->fail(n, "file", "a recorded motion replaces the generated sea: give [sea] or motion.file, not both");
      o.motion_file = pathFromInputFile(directory, non_empty(*t, "file", o.motion_file), false);
      if (!std::filesystem::is_regular_file(o.motion_file)) t->fail(n, "file", "no such file: " + o.motion_file);
    }
    if (const toml::node* n = t->find("scale")) read_scale(*t, *n, o);
    o.margin = t->numberOr("margin", o.margin);
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("goal")) {
    if (const toml::node* n = t->find("plate2")) o.goal = t->numbers(*n, "plate2", {6});
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("control")) {
    o.runs = t->stringsOr("runs", o.runs);
    o.control_rate = t->numberOr("rate", o.control_rate);
    if (auto paper = t->optionalTable("paper")) {
      o.kp1 = paper->numberOr("kp1", o.kp1);
      o.kd1 = paper->numberOr("kd1", o.kd1);
      o.kp2 = paper->numberOr("kp2", o.kp2);
      o.kd2 = paper->numberOr("kd2", o.kd2);
      paper->noUnknownKeys();
    }
    if (auto ct = t->optionalTable("computed_torque")) {
      o.ct_kp = ct->numberOr("kp", o.ct_kp);
      o.ct_kd = ct->numberOr("kd", o.ct_kd);
      ct->noUnknownKeys();
    }
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("measurement")) {
    o.state = non_empty(*t, "state", o.state);
    o.encoder_resolution = per_stage(*t, "encoder_resolution", o.encoder_resolution);
    o.encoder_noise = per_stage(*t, "encoder_noise", o.encoder_noise);
    o.latency = t->numberOr("latency", o.latency);
    o.estimator_corner = t->numberOr("estimator_corner", o.estimator_corner);
    o.mru_angle_noise_deg = t->numberOr("mru_angle_noise", o.mru_angle_noise_deg);
    o.mru_angle_noise_time = t->numberOr("mru_angle_noise_time", o.mru_angle_noise_time);
    o.mru_rate_noise_deg = t->numberOr("mru_rate_noise", o.mru_rate_noise_deg);
    o.mru_rate_bias_deg = t->numberOr("mru_rate_bias", o.mru_rate_bias_deg);
    o.mru_acceleration_noise = t->numberOr("mru_acceleration_noise", o.mru_acceleration_noise);
    o.mru_heave_period = t->numberOr("mru_heave_period", o.mru_heave_period);
    o.mru_latency = t->numberOr("mru_latency", o.mru_latency);
    o.deck_estimator_corner = t->numberOr("deck_estimator_corner", o.deck_estimator_corner);
    o.noise_position = t->numberOr("noise_position", o.noise_position);
    o.noise_angle_deg = t->numberOr("noise_angle", o.noise_angle_deg);
    o.noise_velocity = t->numberOr("noise_velocity", o.noise_velocity);
    o.noise_rate_deg = t->numberOr("noise_rate", o.noise_rate_deg);
    o.delay = t->numberOr("delay", o.delay);
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("limits")) {
    o.force_limits = t->booleanOr("force_limits", o.force_limits);
    o.max_condition = t->numberOr("max_condition", o.max_condition);
    t->noUnknownKeys();
  }
  if (auto t = top.optionalTable("time")) {
    o.duration = t->numberOr("duration", o.duration);
    o.dt = t->numberOr("dt", o.dt);
    o.output_period = t->numberOr("output_period", o.output_period);
    t->noUnknownKeys();
  }
  top.noUnknownKeys();
}

// n when a / b is within 1e-9 of a whole number n >= 1 (as the simulation requires), else 0.
long whole_ratio(double a, double b) {
  const double r = a / b;
  if (!std::isfinite(r) || r < 0.5 || r > 1e15) return 0;
  const long n = std::lround(r);
  return std::abs(r - static_cast<double>(n)) <= 1e-9 * r ? n : 0;
}

}  // namespace

bool namesARobotFile(const std::string& name_or_path) {
  const std::string& s = name_or_path;
  return s.find('/') != std::string::npos || (s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0);
}

std::string pathFromInputFile(const std::string& directory, const std::string& path, bool may_be_a_robot_name) {
  const bool is_path = !may_be_a_robot_name || namesARobotFile(path);
  if (!is_path || directory.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(directory) / path).lexically_normal().string();
}

void parseReferenceScale(const std::string& text, double& translations, double& rotations) {
  const auto one = [&](const std::string& part, const char* what) {
    if (part == "auto") return double(NAN);
    size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != part.size() || part.empty())
      throw std::invalid_argument(fmt::format("the {} scale must be \"auto\" or a number, got \"{}\"", what, part));
    if (!(v >= 0 && v <= SimulateLimits::kMaxScale))
      throw std::invalid_argument(
          fmt::format("the {} scale must be in [0, {:g}], got {}", what, SimulateLimits::kMaxScale, part));
    return v;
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
  std::vector<double> v;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t used = 0;
    double x = NAN;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size())
      throw std::invalid_argument(fmt::format("expected X,Y,Z in metres, got \"{}\"", text));
    if (!(std::abs(x) <= SimulateLimits::kMaxLeverArm))
      throw std::invalid_argument(
          fmt::format("{} is outside -{:g}..{:g} m", part, SimulateLimits::kMaxLeverArm, SimulateLimits::kMaxLeverArm));
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 3) throw std::invalid_argument(fmt::format("expected X,Y,Z in metres, got \"{}\"", text));
  return v;
}

std::vector<std::string> defaultRuns(const std::string& mounting) {
  if (mounting == "deck") return {"paper", "computed-torque"};
  return simulateRunNames();
}

void applyMountingDefaults(SimulateOptions& o, const std::map<std::string, std::string>& where) {
  if (o.mounting != "deck") return;
  if (!where.count("control.runs")) o.runs = defaultRuns(o.mounting);
  if (!where.count("goal.plate2")) o.goal.clear();
}

const std::vector<std::string>& simulateRunNames() {
  static const std::vector<std::string> names{"paper-decoupled", "paper", "computed-torque"};
  return names;
}

std::optional<OptionProblem> findOptionProblem(const SimulateOptions& o) {
  const auto problem = [](std::vector<std::string> keys, std::string text) {
    return std::optional<OptionProblem>(OptionProblem{std::move(keys), std::move(text)});
  };
  // lo <= v <= hi (lo excluded with `open_low`); NaN is refused.
  const auto within = [&](const char* key, double v, double lo, double hi, const char* unit,
                          bool open_low = false) -> std::optional<OptionProblem> {
    if (open_low ? v > lo && v <= hi : v >= lo && v <= hi) return std::nullopt;
    return problem({key}, fmt::format("must be in {}{:g}, {:g}] ({}), got {}", open_low ? "(" : "[", lo, hi, unit,
                                      number_text(v)));
  };
  using L = SimulateLimits;
  using S = ShipOptionRanges;
  for (const auto& check : {
           within("time.duration", o.duration, 0, L::kMaxDuration, "s", true),
           within("time.dt", o.dt, L::kMinDt, L::kMaxDt, "s"),
           within("control.rate", o.control_rate, L::kMinRate, L::kMaxRate, "Hz"),
           within("time.output_period", o.output_period, 0, L::kMaxDuration, "s", true),
           within("control.paper.kp1", o.kp1, 0, L::kMaxKp, "N/m", true),
           within("control.paper.kd1", o.kd1, 0, L::kMaxKd, "N s/m"),
           within("control.paper.kp2", o.kp2, 0, L::kMaxKp, "N/m", true),
           within("control.paper.kd2", o.kd2, 0, L::kMaxKd, "N s/m"),
           within("control.computed_torque.kp", o.ct_kp, 0, L::kMaxCtKp, "1/s^2", true),
           within("control.computed_torque.kd", o.ct_kd, 0, L::kMaxCtKd, "1/s"),
           within("measurement.noise_position", o.noise_position, 0, L::kMaxNoisePosition, "m"),
           within("measurement.noise_angle", o.noise_angle_deg, 0, L::kMaxNoiseAngle, "deg"),
           within("measurement.noise_velocity", o.noise_velocity, 0, L::kMaxNoiseVelocity, "m/s"),
           within("measurement.noise_rate", o.noise_rate_deg, 0, L::kMaxNoiseRate, "deg/s"),
           within("measurement.delay", o.delay, 0, L::kMaxDelay, "s"),
           within("measurement.latency", o.latency, 0, L::kMaxDelay, "s"),
           within("measurement.estimator_corner", o.estimator_corner, L::kMinCorner, L::kMaxCorner, "Hz"),
           within("measurement.mru_angle_noise", o.mru_angle_noise_deg, 0, L::kMaxNoiseAngle, "deg"),
           within("measurement.mru_angle_noise_time", o.mru_angle_noise_time, 0, L::kMaxCorrelationTime, "s"),
           within("measurement.mru_rate_noise", o.mru_rate_noise_deg, 0, L::kMaxNoiseRate, "deg/s"),
           within("measurement.mru_rate_bias", o.mru_rate_bias_deg, -L::kMaxNoiseRate, L::kMaxNoiseRate, "deg/s"),
           within("measurement.mru_acceleration_noise", o.mru_acceleration_noise, 0, L::kMaxAccelerationNoise, "m/s^2"),
           within("measurement.mru_heave_period", o.mru_heave_period, L::kMinHeavePeriod, L::kMaxHeavePeriod, "s"),
           within("measurement.mru_latency", o.mru_latency, 0, L::kMaxDelay, "s"),
           within("measurement.deck_estimator_corner", o.deck_estimator_corner, L::kMinDeckCorner, L::kMaxCorner, "Hz"),
           within("sea.heading", o.heading_deg, -360, 360, "deg"),
       })
    if (check) return check;

  if (o.sea_state < 0 || o.sea_state > 8)
    return problem({"sea.sea_state"}, "must be in 0..8, got " + std::to_string(o.sea_state));
  // NaN is "not given" here: the flags and the file refuse a NaN they read.
  if (!std::isnan(o.hs))
    if (auto p = within("sea.significant_height", o.hs, 0, S::kMaxHs, "m")) return p;
  if (!std::isnan(o.tp))
    if (auto p = within("sea.peak_period", o.tp, S::kMinTp, S::kMaxTp, "s")) return p;
  if (!(o.spreading > 0 && o.spreading <= 100))
    return problem({"sea.spreading"}, "must be in (0, 100], got " + number_text(o.spreading));
  if (o.components < 1 || o.components > 100000)
    return problem({"sea.components"}, "must be in 1..100000, got " + std::to_string(o.components));
  for (const auto& [v, what] : {std::pair{o.translation_scale, "translation"}, std::pair{o.rotation_scale, "rotation"}})
    if (!std::isnan(v) && !(v >= 0 && v <= SimulateLimits::kMaxScale))
      return problem({"motion.scale"}, fmt::format("the {} scale must be in [0, {:g}], got {}", what,
                                                   SimulateLimits::kMaxScale, number_text(v)));
  if (!(o.margin >= 0 && o.margin < 0.5))
    return problem({"motion.margin"}, "must be in [0, 0.5) (a fraction of each stroke), got " + number_text(o.margin));
  if (auto p = within("limits.max_condition", o.max_condition, 1, L::kMaxCondition, "a condition number")) return p;
  if (o.state != "estimated" && o.state != "exact")
    return problem({"measurement.state"}, "expected \"estimated\" or \"exact\", got \"" + o.state + "\"");
  for (const auto& [key, values] : {std::pair{"measurement.encoder_resolution", &o.encoder_resolution},
                                    std::pair{"measurement.encoder_noise", &o.encoder_noise}}) {
    if (values->size() != 2)
      return problem({key}, "expected one number or [stage 1, stage 2], got " + std::to_string(values->size()));
    for (double v : *values)
      if (auto p = within(key, v, 0, L::kMaxEncoder, "m")) return p;
  }
  // What only the other state source reads: said, not silently ignored.
  if (o.state == "estimated")
    for (const auto& [key, v] :
         {std::pair{"measurement.noise_position", o.noise_position},
          std::pair{"measurement.noise_angle", o.noise_angle_deg},
          std::pair{"measurement.noise_velocity", o.noise_velocity},
          std::pair{"measurement.noise_rate", o.noise_rate_deg}, std::pair{"measurement.delay", o.delay}})
      if (v != 0)
        return problem({key, "measurement.state"},
                       "applies to the exact state (measurement.state = \"exact\", --state exact); on estimated "
                       "state the encoders and the latency say what is measured");
  if (o.mounting != "lab" && o.mounting != "deck")
    return problem({"robots.mounting"}, "expected \"lab\" or \"deck\", got \"" + o.mounting + "\"");
  // The motion reference unit is read on the deck, on estimated state only.
  if (o.mounting != "deck" || o.state != "estimated") {
    const SimulateOptions d;
    for (const auto& [key, v, v0] :
         {std::tuple{"measurement.mru_angle_noise", o.mru_angle_noise_deg, d.mru_angle_noise_deg},
          {"measurement.mru_angle_noise_time", o.mru_angle_noise_time, d.mru_angle_noise_time},
          {"measurement.mru_rate_noise", o.mru_rate_noise_deg, d.mru_rate_noise_deg},
          {"measurement.mru_rate_bias", o.mru_rate_bias_deg, d.mru_rate_bias_deg},
          {"measurement.mru_acceleration_noise", o.mru_acceleration_noise, d.mru_acceleration_noise},
          {"measurement.mru_heave_period", o.mru_heave_period, d.mru_heave_period},
          {"measurement.mru_latency", o.mru_latency, d.mru_latency},
          {"measurement.deck_estimator_corner", o.deck_estimator_corner, d.deck_estimator_corner}})
      if (v != v0)
        return o.mounting != "deck"
                   ? problem({key, "robots.mounting"},
                             "is the deck's motion reference unit: it applies on the deck (robots.mounting = "
                             "\"deck\", --mounting deck)")
                   : problem({key, "measurement.state"},
                             "applies on estimated state: on exact state the controllers see the deck's motion as "
                             "it is");
  }
  if (o.lever_arm.size() != 3)
    return problem({"robots.lever_arm"}, "expected 3 numbers, got " + std::to_string(o.lever_arm.size()));
  for (double v : o.lever_arm)
    if (auto p = within("robots.lever_arm", v, -L::kMaxLeverArm, L::kMaxLeverArm, "m")) return p;
  const bool deck = o.mounting == "deck";
  if (deck) {
    // What only the lab has: said, not silently ignored.
    if (o.lower != SimulateOptions{}.lower)
      return problem({"robots.lower", "robots.mounting"}, "on the deck there is no lower stage");
    if (std::find(o.runs.begin(), o.runs.end(), "paper-decoupled") != o.runs.end())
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
                                                  k < 3 ? "m" : "deg", number_text(o.goal[k])));
  }

  if (o.runs.empty()) return problem({"control.runs"}, "must name at least one run");
  std::set<std::string> seen;
  for (const std::string& r : o.runs) {
    const auto& names = simulateRunNames();
    if (std::find(names.begin(), names.end(), r) == names.end())
      return problem({"control.runs"},
                     "unknown run \"" + r + "\" (expected paper-decoupled, paper or computed-torque)");
    if (!seen.insert(r).second) return problem({"control.runs"}, "\"" + r + "\" is listed twice");
  }

  const double period = 1.0 / o.control_rate;
  if (!whole_ratio(period, o.dt))
    return problem({"control.rate", "time.dt"}, "the control period 1/" + number_text(o.control_rate) + " = " +
                                                    number_text(period) +
                                                    " s is not a whole multiple of dt = " + number_text(o.dt) + " s");
  if (!whole_ratio(o.duration, period))
    return problem({"time.duration", "control.rate"}, "the duration " + number_text(o.duration) +
                                                          " s is not a whole number of control periods (" +
                                                          number_text(period) + " s)");
  if (!whole_ratio(o.output_period, period))
    return problem({"time.output_period", "control.rate"}, "the output period " + number_text(o.output_period) +
                                                               " s is not a whole multiple of the control period " +
                                                               number_text(period) + " s");
  // The work, refused up front rather than run for days: RK4 steps per run.
  const double plant_steps = o.duration / o.dt;
  if (plant_steps > L::kMaxPlantSteps)
    return problem({"time.dt", "time.duration"},
                   fmt::format("{:g} s at dt = {:g} s is {:.3g} RK4 steps per run, more than the limit of {:.0e} "
                               "(about an hour of computing per run)",
                               o.duration, o.dt, plant_steps, L::kMaxPlantSteps));
  return std::nullopt;
}

Scenario parseScenarioText(std::string_view text, const std::string& source_name, const SimulateOptions& base,
                           const std::string& base_directory) {
  Scenario s;
  s.options = base;
  readTomlText<ScenarioFileError>(
      text, source_name, [&](TomlTableReader& top) { read_tables(top, base_directory, s.options); }, &s.where);
  applyMountingDefaults(s.options, s.where);
  if (const std::optional<OptionProblem> p = findOptionProblem(s.options)) {
    // Blame the first key involved that the file sets; the defaults are valid.
    for (const std::string& key : p->keys)
      if (auto w = s.where.find(key); w != s.where.end())
        throw ScenarioFileError(w->second + ": " + key + ": " + p->problem);
    throw ScenarioFileError(source_name + ": " + p->keys.front() + ": " + p->problem);
  }
  return s;
}

Scenario readScenarioFile(const std::string& path) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxTextFileBytes, problem);
  if (!text) throw ScenarioFileError(path + ": cannot read the scenario file: " + problem);
  return parseScenarioText(*text, path, {}, std::filesystem::path(path).parent_path().string());
}

}  // namespace gsp::app
