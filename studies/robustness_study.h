// gsp robustness as a library call: N plants drawn from a tolerance file
// (gsp/tolerances.h), plant k with seed first_seed + k, each run with both
// laws (the paper's on the coupled plant, computed torque) on estimated
// state as `gsp simulate` runs them (runScenario), the controllers keeping
// the nominal robots; the distribution of plate 2's error, of the leg forces
// and of the outcome over the plants.
#pragma once

#include "option_table.h"
#include "simulate_options.h"
#include "simulate_study.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gsp::studies {

struct RobustnessOptions {
  std::string tolerances;        // the tolerance file (required)
  int plants = 100;              // drawn
  std::uint64_t first_seed = 1;  // plant k's draw: first_seed + k
  Mounting mounting = Mounting::lab;
  std::vector<double> lever_arm{0, 0, 10.5};  // deck, m in the ship frame
  int sea_state = 6;                          // lab: at the main job's scale (auto); deck: at full scale
  double duration = 60;                       // s per plant
  std::uint64_t seed = 1;                     // of the sea and the noise
  Actuators actuators = Actuators::robot;
  FrictionCompensation friction_compensation = FrictionCompensation::desired;
  double ki1 = 0, ki2 = 0, ct_ki = 0;  // integral action (SimulateOptions'); 0: none
  StateSource state = StateSource::estimated;
  bool strict_inertia = false;
  // The command line's own:
  int jobs = 0;
  std::string out = "gsp-robustness";
  bool no_plots = false;
};

const OptionTable<RobustnessOptions>& robustnessOptionTable();
std::optional<OptionProblem> findRobustnessProblem(const RobustnessOptions& o);

// The scenario of plant k (0-based).
SimulateOptions robustnessScenario(const RobustnessOptions& o, int plant);

struct RobustnessCase {
  int plant = 0;
  std::uint64_t plant_seed = 0;
  RunKind run = RunKind::paper;
  SimulationResult result;
};

// Per law, over its plants: how many were workable, and the median, 95th
// percentile (nearest rank) and worst of plate 2's largest and mean error
// and of the largest leg force, over the workable ones.
struct Spread {
  double median = 0, p95 = 0, worst = 0;
};
struct RobustnessSummary {
  RunKind run = RunKind::paper;
  int plants = 0, workable = 0;
  Spread max_error, mean_error, max_force;
};

// Plant k (0-based) with both laws, into cases[2k] and cases[2k + 1];
// `warnings` (when given) gets its scenario's.
void runRobustnessPlant(const RobustnessOptions& o, size_t k, std::vector<RobustnessCase>& cases,
                        std::vector<std::string>* warnings = nullptr);
// Plant k's two cases as text and back, every number exactly (the metrics
// the study reports and the status), for a rank to send its plant.
std::string plantRecord(const std::vector<RobustnessCase>& cases, size_t k);
void readPlantRecord(const std::string& text, size_t k, std::vector<RobustnessCase>& cases);

// Every plant with both laws on `jobs` threads (0: every core), in plant
// order whatever the number of threads; `warnings` gets the first plant's.
std::vector<RobustnessCase> runRobustness(const RobustnessOptions& o, std::vector<std::string>& warnings);
std::vector<RobustnessSummary> summarise(const std::vector<RobustnessCase>& cases);

}  // namespace gsp::studies
