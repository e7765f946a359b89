// gsp sensitivity as a library call: both laws (the paper's on the coupled
// plant, computed torque) on estimated state, once per value of one
// measurement parameter, each value a `gsp simulate` scenario run by
// runScenario. A parameter is one of simulate's own options, so its unit
// and range are that option's row (the latency in s, as --latency takes it),
// and whether it runs in the lab or on the deck is the parameter's, not
// guessed from its name.
#pragma once

#include "option_table.h"
#include "simulate_options.h"
#include "simulate_study.h"

#include "gsp/simulation.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gsp::studies {

enum class VariedParameter {
  latency,
  encoder_noise,
  corner,
  mru_angle_noise,
  mru_rate_noise,
  mru_acceleration_noise,
  mru_latency
};

struct SensitivityParameter {
  VariedParameter parameter;
  std::string word;                    // --vary's value: "encoder-noise"
  std::string name;                    // as the table and the figure say it: "encoder noise"
  std::string option_key;              // the simulate option it sets: its unit and range ("measurement.encoder_noise")
  Mounting mounting;                   // lab, or deck for the motion reference unit's
  std::vector<double> typical_values;  // --values when not given: where the laws' behaviour changes
};

// Every parameter, in --vary's order.
const std::vector<SensitivityParameter>& sensitivityParameters();
const SensitivityParameter& parameterOf(VariedParameter p);
// The unit of the parameter's values (its simulate option's): "s", "Hz".
const std::string& unitOf(VariedParameter p);

// The deck's case: the M600 midships on the upper deck in sea state 3,
// which it holds.
struct SensitivityDeck {
  static constexpr double kLeverArm[3] = {0, 0, 10.5};  // m, in the ship frame
  static constexpr int kSeaState = 3;
};

struct SensitivityOptions {
  VariedParameter vary = VariedParameter::latency;
  std::vector<double> values;  // in the parameter's unit; empty: its typical values
  double duration = 10;        // s per case
  // Lab: the main job's sea at 1 % of its translations, where the paper's law holds.
  double translation_scale = 0.01, rotation_scale = 1;
  std::uint64_t seed = 1;  // of the sea and the noise, as gsp simulate's --seed
  bool strict_inertia = false;
  Actuators actuators = Actuators::none;  // the legs' drives, as gsp simulate's --actuators
  // The command line's own:
  int jobs = 0;
  std::string out = "gsp-sensitivity";
  bool no_plots = false;
};

// Every option of `gsp sensitivity`, one row each.
const OptionTable<SensitivityOptions>& sensitivityOptionTable();

// The values run: those given, or the parameter's typical ones.
const std::vector<double>& sensitivityValues(const SensitivityOptions& o);

// Every row's range, each value in its parameter's range, and no scale on the deck.
std::optional<OptionProblem> findSensitivityProblem(const SensitivityOptions& o);

// The scenario of one value: simulate's defaults, both laws, the
// parameter set to `value` through its own row.
SimulateOptions sensitivityScenario(const SensitivityOptions& o, double value);

struct SensitivityCase {
  double value = 0;
  RunKind run = RunKind::paper;
  SimulationResult result;
};

// Every value, each with both laws, on `jobs` threads (0: every core), in
// the values' order; `warnings` gets the first scenario's (the robots', as
// gsp simulate says them). Throws as runScenario does (WorkspaceError where
// the set scale leaves the workspace).
std::vector<SensitivityCase> runSensitivity(const SensitivityOptions& o, std::vector<std::string>& warnings);

}  // namespace gsp::studies
