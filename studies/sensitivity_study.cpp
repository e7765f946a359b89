#include "sensitivity_study.h"

#include "option_rows.h"
#include "parallel_cases.h"
#include "study_rows.h"

#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <thread>

namespace gsp::studies {

namespace {

using O = SensitivityOptions;

// --values: any finite numbers; their range is the parameter's (findSensitivityProblem).
OptionRow<O> values_row() {
  OptionRow<O> row = numberListRow<O>("values", "--values", &O::values, 1000, closed(0, 0), "",
                                      "the values, in the parameter's unit (--vary's)");
  row.range = "";
  row.default_words = "the parameter's typical values";
  row.parse = [](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 1, 1000, "1 to 1000 numbers");
    std::vector<double> v;
    v.reserve(t.size());
    for (const std::string& token : t)
      v.push_back(parseNumber(token, "a number"));
    o.values = v;
  };
  return row;
}

std::string vary_help() {
  std::string lab, deck;
  for (const SensitivityParameter& p : sensitivityParameters()) {
    std::string& list = p.mounting == Mounting::deck ? deck : lab;
    list += fmt::format("{}{} ({})", list.empty() ? "" : ", ", p.word, unitOf(p.parameter));
  }
  return fmt::format(
      "the parameter: {}; on the deck (the M600 midships, {:g} m up, sea state {}) the motion reference unit's {}", lab,
      SensitivityDeck::kLeverArm[2], SensitivityDeck::kSeaState, deck);
}

OptionTable<O> make_table() {
  Words<VariedParameter> words;
  for (const SensitivityParameter& p : sensitivityParameters())
    words.emplace_back(p.word, p.parameter);
  return {
      choiceRow<O, VariedParameter>("vary", "--vary", &O::vary, words, vary_help()),
      values_row(),
      numberRow<O>("duration", "--duration", &O::duration, closed(0.01, 3600), "s", "simulated time per case"),
      setScaleRow<O>("scale", &O::translation_scale, &O::rotation_scale,
                     "lab: the ship's motion in plate 1's reference times this: a number, or TRANSLATIONS,ROTATIONS"),
      integerRow<O, std::uint64_t>("seed", "--seed", &O::seed, 0, std::uint64_t{1} << 30,
                                   "random seed of the sea and the noise"),
      strictInertiaRow<O>("strict_inertia", &O::strict_inertia),
      actuatorsRow<O>("actuators", &O::actuators),
      integerRow<O, int>("", "--jobs", &O::jobs, 0, 4096, "threads; 0: every core"),
      outDirectoryRow<O>(&O::out),
      flagRow<O>("", "--no-plots", &O::no_plots, "skip the figure (PNG)"),
  };
}

const OptionRow<SimulateOptions>& option_row(VariedParameter p) {
  return *findRow(simulateOptionTable(), parameterOf(p).option_key);
}

}  // namespace

const std::vector<SensitivityParameter>& sensitivityParameters() {
  using V = VariedParameter;
  static const std::vector<SensitivityParameter> parameters{
      {V::latency, "latency", "latency", "measurement.latency", Mounting::lab, {0, 0.0005, 0.001, 0.002, 0.005}},
      {V::encoder_noise, "encoder-noise", "encoder noise", "measurement.encoder_noise", Mounting::lab, {0, 5e-8, 1e-6}},
      {V::corner, "corner", "estimator corner", "measurement.estimator_corner", Mounting::lab, {30, 50, 100, 300}},
      {V::mru_angle_noise,
       "mru-angle-noise",
       "the unit's angle error",
       "measurement.mru_angle_noise",
       Mounting::deck,
       {0, 0.02, 0.1, 0.2}},
      {V::mru_rate_noise,
       "mru-rate-noise",
       "the unit's gyro noise",
       "measurement.mru_rate_noise",
       Mounting::deck,
       {0, 0.01, 0.03, 0.1}},
      {V::mru_acceleration_noise,
       "mru-acceleration-noise",
       "the unit's accelerometer noise",
       "measurement.mru_acceleration_noise",
       Mounting::deck,
       {0, 0.003, 0.01, 0.1}},
      {V::mru_latency,
       "mru-latency",
       "the unit's latency",
       "measurement.mru_latency",
       Mounting::deck,
       {0, 0.002, 0.01, 0.05}},
  };
  return parameters;
}

const SensitivityParameter& parameterOf(VariedParameter p) {
  const auto& all = sensitivityParameters();
  return *std::find_if(all.begin(), all.end(), [p](const SensitivityParameter& q) { return q.parameter == p; });
}

const std::string& unitOf(VariedParameter p) { return option_row(p).unit; }

const std::vector<double>& sensitivityValues(const SensitivityOptions& o) {
  return o.values.empty() ? parameterOf(o.vary).typical_values : o.values;
}

const OptionTable<SensitivityOptions>& sensitivityOptionTable() {
  static const OptionTable<SensitivityOptions> table = make_table();
  return table;
}

std::optional<OptionProblem> findSensitivityProblem(const SensitivityOptions& o) {
  const auto problem = [](std::vector<std::string> keys, std::string text) {
    return std::optional<OptionProblem>(OptionProblem{std::move(keys), std::move(text)});
  };
  if (auto p = findRowProblem(sensitivityOptionTable(), o)) return problem({p->first}, p->second);
  const SensitivityParameter& p = parameterOf(o.vary);
  // Each value as simulate's own option takes it: its range in its unit.
  for (double v : sensitivityValues(o)) {
    SimulateOptions scratch;
    try {
      option_row(o.vary).parse({exactNumber(v)}, scratch, {});
    } catch (const OptionValueError& e) {
      return problem({"values", "vary"},
                     fmt::format("the {} {} (as gsp simulate {} takes it)", p.name, e.what(), option_row(o.vary).flag));
    }
  }
  if (p.mounting == Mounting::deck &&
      (o.translation_scale != O{}.translation_scale || o.rotation_scale != O{}.rotation_scale))
    return problem({"scale", "vary"}, "the deck moves with the ship's motion at full scale: no scale");
  return std::nullopt;
}

SimulateOptions sensitivityScenario(const SensitivityOptions& o, double value) {
  SimulateOptions s;
  s.duration = o.duration;
  s.output_period = 0.1;
  s.seed = o.seed;
  s.runs = {RunKind::paper, RunKind::computed_torque};
  s.strict_inertia = o.strict_inertia;
  s.actuators = o.actuators;
  if (parameterOf(o.vary).mounting == Mounting::deck) {
    s.mounting = Mounting::deck;
    s.lever_arm.assign(std::begin(SensitivityDeck::kLeverArm), std::end(SensitivityDeck::kLeverArm));
    s.sea_state = SensitivityDeck::kSeaState;
    s.goal.clear();  // over the mount
    s.translation_scale = s.rotation_scale = 1;
  } else {
    s.translation_scale = o.translation_scale;
    s.rotation_scale = o.rotation_scale;
  }
  option_row(o.vary).parse({exactNumber(value)}, s, {});
  return s;
}

std::vector<SensitivityCase> runSensitivity(const SensitivityOptions& o, std::vector<std::string>& warnings) {
  // The first scenario's warnings: every value's are the same.
  struct Quiet : ScenarioObserver {
    std::vector<std::string>* warnings = nullptr;
    void warning(const std::string& text, bool) override {
      if (warnings) warnings->push_back(text);
    }
  };
  const std::vector<double>& values = sensitivityValues(o);
  std::vector<SensitivityCase> cases(values.size() * 2);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  forEachInParallel(values.size(), jobs, [&](size_t k) {
    Quiet observer;
    if (k == 0) observer.warnings = &warnings;
    ScenarioOutcome outcome = runScenario(sensitivityScenario(o, values[k]), observer);
    for (size_t r = 0; r < 2; ++r)
      cases[2 * k + r] = {values[k], outcome.runs[r].run, std::move(outcome.runs[r].result)};
  });
  return cases;
}

}  // namespace gsp::studies
