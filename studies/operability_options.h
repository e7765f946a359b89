// Everything `gsp operability`, `gsp.operability` and a grid file can say,
// and its one table (operabilityOptionTable): each option's grid-file key,
// flag, unit, range, default and help. The grid file's format is
// documented by example in scenarios/operability_north_atlantic.toml and
// in operability_grid.h.
#pragma once

#include "option_table.h"
#include "simulate_options.h"

#include "gsp/operability.h"
#include "gsp/sea_screening.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gsp::studies {

// The bounds of a sweep: each list and the whole grid refused by its count
// before a case is made.
struct OperabilityBounds {
  static constexpr std::size_t kMaxListValues = 1000;  // Hs, Tp or headings
  static constexpr int kMaxSeeds = 1000;
  static constexpr std::size_t kMaxCases = 100000;                    // about 3 core-days of 60 s cases
  static constexpr double kMinDuration = 0.01, kMaxDuration = 86400;  // s per case: up to a day's sea
  static constexpr int kMaxWindows = 1000;
  static constexpr double kMaxSeaDuration = 7 * 86400;  // s: a week's storm at most
};

// How the sweep decides a case (gsp/sea_screening.h for the screening).
enum class SweepMethod {
  time,       // every case by its time-domain run
  screen,     // every case by the screening of the strokes and leg speeds alone (plate 2's tracking unchecked)
  automatic,  // screened where the screening is beyond those limits by more than the band, else its run
};

const std::vector<std::pair<std::string, SweepMethod>>& sweepMethodWords();  // time, screen, auto

class ScreeningMoments;

struct OperabilityOptions {
  std::vector<double> hs{1, 2, 3, 4, 5}, tp{6, 8, 10, 12}, headings{180, 150, 120, 90};  // m, s, deg
  int seeds = 1;
  double duration = 60;  // s per case
  SweepMethod method = SweepMethod::time;
  // auto: a case whose screened use exceeds 1 + band is decided by the
  // screening; the MPM's error against the time domain (6 % on the 32
  // sea states of tests/sea_screening_test.cpp) and one record's largest
  // below its MPM by more than 17 % (probability about 1e-5 over 3 h)
  // both stay inside 0.2.
  double band = 0.2;
  double sea_duration = 10800;  // s: the sea state's, over which the screening takes its MPM (3 h)
  bool bins = false;            // the cases are the scatter diagram's bins, not the hs and tp lists
  // >= 2: a case runs its whole duration cut into this many windows and
  // its outcome is the Gumbel estimate over sea_duration of each limit
  // (gsp/extreme_value.h); 0: the first limit reached ends it.
  int windows = 0;
  Mounting mounting = Mounting::lab;
  // Deck: stage 2's base in the ship frame (m; x forward, y to port, z up
  // from the motion reference point, midships at the waterline).
  std::vector<double> lever_arm{0, 0, 0};
  RunKind law = RunKind::computed_torque;  // the law on its plant
  // What the controllers are fed: the sensors (the leg encoders through the
  // estimator; on the deck also the motion reference unit), as gsp
  // simulate's default, or the simulator's exact state, for comparison.
  StateSource state = StateSource::estimated;
  // Plate 1's reference: the ship's translations and rotations times these.
  double translation_scale = 1, rotation_scale = 1;
  std::string lower = "E1500", upper = "M600";
  GivenRobots robots;                     // set in code (gsp.Robot objects): they stand for the names above
  bool strict_inertia = false;            // an inertia tensor no real body has is an error, not a warning
  Actuators actuators = Actuators::none;  // the legs' drives (named_model.h)
  Crests crests = Crests::long_crested;
  double spreading = ShipMotionOptions{}.spreading_exponent;  // s of cos^2s, short-crested only
  int components = 200;
  // A vessel's RAO table instead of the closed-form frigate: its file, or
  // the table loaded (loadSweepInputs; set in code it stands for the file).
  std::string vessel;
  std::shared_ptr<const VesselRaos> vessel_raos;
  // The stack linearised at home for the screening (loadSweepInputs, when
  // the method screens): its legs per unit of the ship's motion.
  std::shared_ptr<const LinearLegModel> linear_legs;
  // The legs' spectral moments per (Tp, heading) at Hs 1 m, shared by the
  // sweep's threads (operability_screening.h): a sweep over many heights
  // screens each period and heading once.
  std::shared_ptr<ScreeningMoments> screening_moments;
  // The limits, in the flags' units (the angle in degrees).
  double stroke_margin = OperabilityLimits{}.stroke_margin;
  double max_leg_speed = OperabilityLimits{}.leg_speed;            // m/s
  double max_leg_force = OperabilityLimits{}.leg_force;            // N
  double max_condition = OperabilityLimits{}.condition;            // cond(J_d)
  double max_position_error = OperabilityLimits{}.position_error;  // m
  double max_angle_error_deg = 0.5;
  std::string scatter;  // a wave scatter diagram, empty when none
  bool size = false;    // the workability over the upper stage's stroke (operability_sizing.h)
  double target = 90;   // percent of the time the sizing asks for
  // The command line's own (no grid key):
  std::string out = "gsp-operability";
  int jobs = 0;  // threads, 0: every core
  bool resume = false, no_plots = false;
  int replay = -1;  // --replay: a case (cases.csv's case column) run as gsp simulate with its replay page; -1: none
};

// Every option of `gsp operability`, one row each (operability_options.cpp).
const OptionTable<OperabilityOptions>& operabilityOptionTable();

// Every row's range (options set in code), the grid's size, then what only
// the lab has (a decoupled plant, a scale, a lower stage) refused on the deck.
std::optional<OptionProblem> findOperabilityProblem(const OperabilityOptions& o);

// The limits as a case checks them (the angle in radians).
OperabilityLimits operabilityLimits(const OperabilityOptions& o);

// Every grid-file key and its value, "grid.hs=1,2,3 | ...": what decides
// the results, for the sweep's journal and provenance.
std::string operabilityOptionsText(const OperabilityOptions& o);

}  // namespace gsp::studies
