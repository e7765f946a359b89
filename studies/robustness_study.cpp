#include "robustness_study.h"

#include "option_rows.h"
#include "parallel_cases.h"
#include "study_rows.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <cmath>
#include <thread>

namespace gsp::studies {

namespace {

using O = RobustnessOptions;

OptionTable<O> make_table() {
  return {
      inputFileRow<O>("tolerances", "--tolerances", &O::tolerances,
                      "the tolerance file the plants are drawn from (docs/model.md section 5, \"Tolerances\")"),
      integerRow<O, int>("plants", "--plants", &O::plants, 1, 100000, "plants drawn"),
      integerRow<O, std::uint64_t>("first_seed", "--first-seed", &O::first_seed, 0, std::uint64_t{1} << 40,
                                   "plant k (from 0) is drawn with seed first_seed + k"),
      mountingRow<O>("mounting", &O::mounting, "lab: the E1500 under the M600; deck: the M600 on the ship"),
      leverArmRow<O>("lever_arm", &O::lever_arm),
      integerRow<O, int>("sea_state", "--sea-state", &O::sea_state, 0, 8,
                         "WMO sea state (lab: at the main job's scale, auto; deck: at full scale)"),
      numberRow<O>("duration", "--duration", &O::duration, closed(0.01, 3600), "s", "simulated time per plant"),
      integerRow<O, std::uint64_t>("seed", "--seed", &O::seed, 0, std::uint64_t{1} << 30,
                                   "random seed of the sea and the noise"),
      actuatorsRow<O>("actuators", &O::actuators),
      frictionCompensationRow<O>("friction_compensation", &O::friction_compensation),
      paperIntegralRow<O>("ki1", "--ki", &O::ki1, 1),
      paperIntegralRow<O>("ki2", "--ki2", &O::ki2, 2),
      computedTorqueIntegralRow<O>("ct_ki", &O::ct_ki),
      stateRow<O>("state", &O::state, "what the controllers see: estimated (the sensors) or exact"),
      strictInertiaRow<O>("strict_inertia", &O::strict_inertia),
      integerRow<O, int>("", "--jobs", &O::jobs, 0, 4096, "threads; 0: every core"),
      outDirectoryRow<O>(&O::out),
      flagRow<O>("", "--no-plots", &O::no_plots, "skip the figure (PNG)"),
  };
}

// Nearest rank: the smallest value with at least q of them at or below it.
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::max<size_t>(rank, 1) - 1];
}

Spread spread(const std::vector<double>& v) {
  if (v.empty()) return {NAN, NAN, NAN};
  return {quantile(v, 0.5), quantile(v, 0.95), *std::max_element(v.begin(), v.end())};
}

}  // namespace

const OptionTable<RobustnessOptions>& robustnessOptionTable() {
  static const OptionTable<RobustnessOptions> table = make_table();
  return table;
}

std::optional<OptionProblem> findRobustnessProblem(const RobustnessOptions& o) {
  const auto problem = [](std::vector<std::string> keys, std::string text) {
    return std::optional<OptionProblem>(OptionProblem{std::move(keys), std::move(text)});
  };
  if (auto p = findRowProblem(robustnessOptionTable(), o)) return problem({p->first}, p->second);
  if (o.tolerances.empty()) return problem({"tolerances"}, "is needed: the plants are drawn from it");
  if (o.friction_compensation != FrictionCompensation::none && o.actuators == Actuators::none)
    return problem({"friction_compensation", "actuators"},
                   "the legs are ideal (--actuators none): there is no drive friction to compensate");
  const SimulateOptions defaults;
  if (std::string p = computedTorqueIntegralProblem(defaults.ct_kp, defaults.ct_kd, o.ct_ki); !p.empty())
    return problem({"ct_ki"}, p);
  if (o.mounting == Mounting::deck && o.ki1 != 0)
    return problem({"ki1", "mounting"}, "on the deck there is no lower stage to integrate");
  return std::nullopt;
}

SimulateOptions robustnessScenario(const RobustnessOptions& o, int plant) {
  SimulateOptions s;
  s.duration = o.duration;
  s.output_period = std::min(0.1, o.duration);
  s.seed = o.seed;
  s.sea_state = o.sea_state;
  s.runs = {RunKind::paper, RunKind::computed_torque};
  s.state = o.state;
  s.actuators = o.actuators;
  s.friction_compensation = o.friction_compensation;
  s.ki1 = o.ki1;
  s.ki2 = o.ki2;
  s.ct_ki = o.ct_ki;
  s.strict_inertia = o.strict_inertia;
  s.plant_tolerances = o.tolerances;
  s.plant_seed = o.first_seed + static_cast<std::uint64_t>(plant);
  s.mounting = o.mounting;
  if (o.mounting == Mounting::deck) {
    s.lever_arm = o.lever_arm;
    s.goal.clear();  // over the mount
    s.translation_scale = s.rotation_scale = 1;
  }
  return s;
}

void runRobustnessPlant(const RobustnessOptions& o, size_t k, std::vector<RobustnessCase>& cases,
                        std::vector<std::string>* warnings) {
  struct Quiet : ScenarioObserver {
    std::vector<std::string>* warnings = nullptr;
    void warning(const std::string& text, bool) override {
      if (warnings) warnings->push_back(text);
    }
  };
  Quiet observer;
  observer.warnings = warnings;
  const SimulateOptions s = robustnessScenario(o, static_cast<int>(k));
  ScenarioOutcome outcome = runScenario(s, observer);
  for (size_t r = 0; r < 2; ++r)
    cases[2 * k + r] = {static_cast<int>(k), s.plant_seed, outcome.runs[r].run, std::move(outcome.runs[r].result)};
}

std::vector<RobustnessCase> runRobustness(const RobustnessOptions& o, std::vector<std::string>& warnings) {
  const size_t plants = static_cast<size_t>(o.plants);
  std::vector<RobustnessCase> cases(plants * 2);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  forEachInParallel(plants, jobs, [&](size_t k) { runRobustnessPlant(o, k, cases, k == 0 ? &warnings : nullptr); });
  return cases;
}

// Shortest round-trip decimals ({} of fmt): strtod reads back the same double.
std::string plantRecord(const std::vector<RobustnessCase>& cases, size_t k) {
  std::string text = fmt::format("{}", cases[2 * k].plant_seed);
  for (size_t r = 0; r < 2; ++r) {
    const RobustnessCase& c = cases[2 * k + r];
    const SimulationResult& res = c.result;
    const Status& st = res.status;
    text += fmt::format(" {} {} {} {} {} {} {} {}", static_cast<int>(c.run), static_cast<int>(st.code), st.leg,
                        st.stage, st.value, st.limit, res.failure_time, res.controller_faults);
    for (const StageMetrics& m : res.stage)
      text += fmt::format(" {} {} {} {} {} {}", m.mean_position_error, m.max_position_error, m.max_angle_error,
                          m.max_leg_force, m.leg_force_noise, m.rated_force_use);
  }
  return text;
}

void readPlantRecord(const std::string& text, size_t k, std::vector<RobustnessCase>& cases) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  std::vector<std::string> words{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
  if (words.size() != 1 + 2 * (8 + 12)) throw std::runtime_error("a robustness record that is not one: " + text);
  size_t w = 0;
  const auto number = [&] { return std::strtod(words[w++].c_str(), nullptr); };
  const auto integer = [&] { return std::stoll(words[w++]); };
  const std::uint64_t seed = std::stoull(words[w++]);
  for (size_t r = 0; r < 2; ++r) {
    RobustnessCase& c = cases[2 * k + r];
    c.plant = static_cast<int>(k);
    c.plant_seed = seed;
    c.run = static_cast<RunKind>(integer());
    Status& st = c.result.status;
    st.code = static_cast<StatusCode>(integer());
    st.leg = static_cast<int>(integer());
    st.stage = static_cast<int>(integer());
    st.value = number();
    st.limit = number();
    c.result.failure_time = number();
    c.result.controller_faults = static_cast<long>(integer());
    for (StageMetrics& m : c.result.stage) {
      m.mean_position_error = number();
      m.max_position_error = number();
      m.max_angle_error = number();
      m.max_leg_force = number();
      m.leg_force_noise = number();
      m.rated_force_use = number();
    }
  }
}

std::vector<RobustnessSummary> summarise(const std::vector<RobustnessCase>& cases) {
  std::vector<RobustnessSummary> out;
  for (RunKind run : {RunKind::paper, RunKind::computed_torque}) {
    RobustnessSummary s;
    s.run = run;
    std::vector<double> max_error, mean_error, force;
    for (const RobustnessCase& c : cases) {
      if (c.run != run) continue;
      ++s.plants;
      if (!c.result.status.ok()) continue;
      ++s.workable;
      max_error.push_back(c.result.stage[1].max_position_error);
      mean_error.push_back(c.result.stage[1].mean_position_error);
      force.push_back(std::max(c.result.stage[0].max_leg_force, c.result.stage[1].max_leg_force));
    }
    s.max_error = spread(max_error);
    s.mean_error = spread(mean_error);
    s.max_force = spread(force);
    out.push_back(s);
  }
  return out;
}

}  // namespace gsp::studies
