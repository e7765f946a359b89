// Everything `gsp simulate`, `gsp.simulate` and a scenario file can say,
// and its one table (simulateOptionTable): each option's key, flag, unit,
// range, default and help. The format of a scenario file is documented by
// example in scenarios/paper.toml (the default main job).
#pragma once

#include "named_model.h"
#include "option_table.h"

#include "gsp/controller.h"
#include "gsp/dual_stage.h"
#include "gsp/scenario.h"
#include "gsp/sensing.h"
#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gsp::studies {

// The ranges of `gsp simulate`'s numbers that the table and the checks
// between options share: wide enough for any machine of this kind, narrow
// enough that no value in them overflows the model or plans a run of days.
struct SimulateLimits {
  static constexpr double kMaxDuration = 864000;  // s (10 days)
  static constexpr double kMaxPlantSteps = 3e8;   // RK4 steps per run: about an hour of computing
  static constexpr double kMaxGoalOffset = 10;    // m, plate 2's goal from the world origin (deck: + lever arm)
  static constexpr double kMaxScale = 10;         // of the motion in plate 1's reference
  static constexpr double kMaxLeverArm = 500;     // m from the ship's motion reference point
  static constexpr double kMaxDelay = 1;          // s, the largest delay or latency
  static constexpr double kMaxEncoder = 1e-3;     // m, an encoder's count or noise
  static constexpr double kMinCorner = 0.1, kMaxCorner = 1e4;  // Hz, the estimator's
  static constexpr double kMaxNoiseAngle = 10;                 // deg
  static constexpr double kMaxNoiseRate = 100;                 // deg/s
  static constexpr double kMaxAccelerationNoise = 10;          // m/s^2, the motion reference unit's
  static constexpr double kMaxCondition = 1e8;                 // cond(J_d), the condition limit of every study
};

// A run of `gsp simulate`: a law on a plant.
enum class RunKind { paper_decoupled, paper, computed_torque };

// "paper-decoupled", "paper", "computed-torque": the run's key and folder.
const char* runKey(RunKind r);

// The words of the mountings ("lab", "deck") and of the runs
// ("paper-decoupled", "paper", "computed-torque"): the options' rows, the
// grid file and the flags of other studies read modes from these alone.
const Words<Mounting>& mountingWords();
const Words<RunKind>& runWords();

// The mounting of a name ("lab", "deck"), or none.
std::optional<Mounting> mountingOfName(const std::string& name);

// The run of a key, or none.
std::optional<RunKind> runOfKey(const std::string& key);

// Every run, in the order the report lists them.
const std::vector<RunKind>& allRuns();

// Everything `gsp simulate` can be told, in the units of its flags (angles
// in degrees). The defaults are the paper's scenario: plate 2's goal is
// kPlate2Goal, the gains ControllerGains::paper() and ::computedTorque().
struct SimulateOptions {
  std::string lower = "E1500", upper = "M600";
  GivenRobots robots;  // set in code (gsp.Robot objects): they stand for the names above, no key of their own
  // The simulated plant's robots where they are not the controllers' (empty:
  // the plant is the robots above, the model controlling itself).
  std::string plant_lower, plant_upper;
  GivenRobots plant_robots;               // as `robots`, for the plant
  Actuators actuators = Actuators::none;  // the legs' drives: the plant's and, for computed torque, the nominal
  // The plant drawn from tolerances (gsp/tolerances.h) about its robots, with its seed.
  std::string plant_tolerances;
  std::uint64_t plant_seed = 1;
  // lab: the lower stage reproduces the motion under the upper one; deck:
  // the upper stage alone on the ship, its base at lever_arm (m, in the
  // ship frame from the motion reference point; x forward, y to port, z up).
  Mounting mounting = Mounting::lab;
  std::vector<double> lever_arm{0, 0, 0};
  double duration = 60, dt = 1e-3, control_rate = 1000, output_period = 0.01;
  int sea_state = 6;
  double hs = NAN, tp = NAN, heading_deg = 180, spreading = 2;  // NaN: the sea state's Hs, a fully developed Tp
  Crests crests = Crests::long_crested;
  int components = 200;
  std::uint64_t seed = 1;
  // The sea state's duration (s) whose statistics cap a fitted scale
  // (capBySeaState): 3 h, offshore practice's short-term reference; 0:
  // the run's own samples alone (then the scale depends on the run's length).
  double sea_duration = 10800;
  std::string motion_file;  // a recorded motion CSV instead of the generated sea
  // A vessel's RAO table (gsp/vessel_rao.h) instead of the closed-form
  // frigate: its file, or the table loaded (set in code; it stands for the file).
  std::string vessel;
  std::shared_ptr<const VesselRaos> vessel_raos;
  // Plate 2's pose about the upper stage's home on plate 1, a motion CSV
  // (gsp excite's), instead of plate 2 holding its world goal.
  std::string upper_motion_file;
  std::vector<double> goal{kPlate2Goal[0],
                           kPlate2Goal[1],
                           kPlate2Goal[2],
                           kPlate2Goal[3] * kRadToDeg,
                           kPlate2Goal[4] * kRadToDeg,
                           kPlate2Goal[5] * kRadToDeg};  // empty on the deck: over the mount
  std::vector<RunKind> runs = allRuns();
  double kp1 = ControllerGains::paper().kp1, kd1 = ControllerGains::paper().kd1;
  double kp2 = ControllerGains::paper().kp2, kd2 = ControllerGains::paper().kd2;
  double ct_kp = ControllerGains::computedTorque().kp1, ct_kd = ControllerGains::computedTorque().kd1;  // both stages
  double ki1 = 0, ki2 = 0, ct_ki = 0;  // integral action (N/(m s); computed torque: 1/s^3, both stages); 0: none
  FrictionCompensation friction_compensation = FrictionCompensation::none;  // computed torque's
  // What the controller is fed: the leg encoders through the estimator
  // (gsp/sensing.h), or the simulator's state with the optional noise and
  // delay below.
  StateSource state = StateSource::estimated;
  std::vector<double> encoder_resolution{SensorModel{}.encoders[0].resolution, SensorModel{}.encoders[1].resolution};
  std::vector<double> encoder_noise{SensorModel{}.encoders[0].noise, SensorModel{}.encoders[1].noise};
  double latency = SensorModel{}.latency;                       // s, estimated state
  double estimator_corner = SensorModel{}.estimator_corner_hz;  // Hz
  // On the deck, on estimated state: the motion reference unit
  // (MruModel), in degrees where it has angles, and the estimator's corner
  // for the deck's coordinates.
  double mru_angle_noise_deg = MruModel{}.angle_noise * kRadToDeg;
  double mru_angle_noise_time = MruModel{}.angle_noise_time;  // s
  double mru_rate_noise_deg = MruModel{}.rate_noise * kRadToDeg, mru_rate_bias_deg = MruModel{}.rate_bias * kRadToDeg;
  double mru_acceleration_noise = MruModel{}.acceleration_noise;                                      // m/s^2
  double mru_heave_period = MruModel{}.heave_period;                                                  // s
  double mru_latency = MruModel{}.latency;                                                            // s
  double deck_estimator_corner = SensorModel{}.deck_corner_hz;                                        // Hz
  double noise_position = 0, noise_angle_deg = 0, noise_velocity = 0, noise_rate_deg = 0, delay = 0;  // exact state
  bool force_limits = false;
  bool strict_inertia = false;  // an inertia tensor no real body has is an error, not a warning
  // Plate 1's reference: the motion's translations and rotations times
  // these; NaN: fitted (1 where feasible, else the largest feasible).
  double translation_scale = NAN, rotation_scale = NAN;
  double margin = 0.1;
  double max_condition = 1e3;  // cond(J_d) above which a commanded pose is refused
  // The command line's own (no scenario key).
  std::string out = "gsp-results";
  bool no_plots = false;
  bool no_replay = false;
};

// Every option of `gsp simulate`, one row each (simulate_options.cpp).
const OptionTable<SimulateOptions>& simulateOptionTable();

// A path written in an input file (a scenario, a grid), found from that
// file's directory; a shipped robot's name passes through when
// `may_be_a_robot_name`.
std::string pathFromInputFile(const std::string& directory, const std::string& path, bool may_be_a_robot_name);

// A reference scale as written (--scale, motion.scale): "auto" (both
// fitted), one number for both, or "translations,rotations", each a number
// or "auto". Throws OptionValueError saying what is wrong.
void parseReferenceScale(const std::string& text, double& translations, double& rotations);

// The scale as parseReferenceScale reads it ("auto", "0.5", "0.2,auto").
std::string referenceScaleText(double translations, double rotations);

// A lever arm as written (--lever-arm): "X,Y,Z" (or blanks), three numbers
// in metres, each within SimulateLimits::kMaxLeverArm: robots.lever_arm's
// row. Throws OptionValueError saying what is wrong.
std::vector<double> parseLeverArm(const std::string& text);

// The runs `gsp simulate` makes when none are named: all three in the lab;
// on the deck the two that have a meaning there (paper, computed-torque).
std::vector<RunKind> defaultRuns(Mounting mounting);

// On the deck, the runs and the goal that `sources` does not name become
// the deck's own: defaultRuns, and an empty goal (plate 2 over the mount,
// set once the robot is known).
void applyMountingDefaults(SimulateOptions& o, const OptionSources& sources);

// Every row's range (for options set in code), then the checks between
// options (the control period a whole number of steps, the duration,
// output period and delay whole numbers of control periods, what applies
// only on the deck or to one state source); the first problem found.
std::optional<OptionProblem> findOptionProblem(const SimulateOptions& o);

// Plate 2's world goal (m, rad) from the options' (m, deg).
Vector6d goalPose(const SimulateOptions& o);

// A run's simulation options: the law on its plant, its sensors, its goal.
SimulationOptions simulationOptions(RunKind run, const SimulateOptions& o);

}  // namespace gsp::studies
