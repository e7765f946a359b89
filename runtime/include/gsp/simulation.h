// Closed-loop simulation of the dual stage (docs/model.md sections 6-8): the
// plant integrated in the 12 independent plate coordinates with fixed-step
// RK4 (no constraint drift: legs follow from inverse kinematics), the
// controller at a fixed rate with the leg forces held between ticks, fed
// either the plates' exact world poses and rates (with optional noise and
// delay) or what the leg encoders give through the estimator
// (gsp/sensing.h), each measurement as old as the delay or latency says.
//
// On the deck (DualStageModel::mounting) only stage 2 is integrated: plate
// 1 is the ship's frame, its motion the reference itself, exact at each
// control tick and between them the quintic through both ticks' poses,
// rates and accelerations (interpolateMotion). Stage 1's legs and forces
// are then zero in every row and plate 1's error is zero.
#pragma once

#include "gsp/controller.h"
#include "gsp/leg_drives.h"
#include "gsp/motion_source.h"
#include "gsp/sensing.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace gsp {

struct MeasurementNoise {
  double position = 0;  // standard deviation, m
  double angle = 0;     // rad
  double velocity = 0;  // m/s
  double rate = 0;      // rad/s
};

// Where the paper holds plate 2: its world pose (m, rad), docs/model.md section 8.
constexpr std::array<double, 6> kPlate2Goal{0, 0, 2.403, 0, 0, 0};

// What computed torque adds for the legs' friction, from its model's
// drives (the controllers' robots' [actuator] tables): nothing, the
// friction at the legs' desired rates (feedforward: the reference's and the
// goal's motion through J_d at the measured pose), or at their measured rates.
enum class FrictionCompensation { none, desired, measured };

struct SimulationOptions {
  double duration = 60.0;        // s
  double dt = 1e-3;              // RK4 step, s
  double control_period = 1e-3;  // s, a whole number of steps
  double output_period = 0.01;   // time-series spacing, s, a whole number of control periods
  ControlLaw law = ControlLaw::paper_pd;
  ControllerGains gains = ControllerGains::paper();
  bool coupled_plant = true;  // false: the paper's decoupled model is the plant
  Vector6d plate2_goal = Eigen::Map<const Vector6d>(kPlate2Goal.data());  // world pose of plate 2
  StateSource state = StateSource::exact;
  MeasurementNoise noise;  // exact state only
  double delay = 0;        // s, exact state only: any time (between ticks the state is interpolated)
  SensorModel sensors;     // estimated state only
  std::uint64_t seed = 1;
  bool limit_forces = false;  // saturate |U_i| at each robot's force_limit
  FrictionCompensation friction_compensation = FrictionCompensation::none;  // computed torque only
  // Each leg's encoder zero error (m): the encoders read the plant's legs
  // this much short (estimated state; gsp/tolerances.h leg_length_offset).
  Vector12d encoder_offset = Vector12d::Zero();
  // The model the controllers and the estimator use (their robots'
  // parameters); null: the plant's own, the model controlling itself. It
  // must have the plant's mounting and mount.
  const DualStageModel* controller_model = nullptr;
  // Plate 2's desired pose about the upper stage's home in its base frame
  // (an excitation, gsp excite), its rate and acceleration, sampled at each
  // tick from t = 0; null: plate 2 holds plate2_goal in the world. Plate
  // 2's error is then against it, composed with plate 1's true pose.
  const MotionSource* upper_motion = nullptr;
};

// One row of the time series.
struct SimulationSample {
  double t = 0;
  Vector6d p1, p1_ref, p2_world;
  Vector12d legs, leg_rates, leg_accelerations, U;  // stage 1's six, then stage 2's
  // What each leg's drive gives (its force loop and torque-speed curve
  // applied to U) and what friction takes of it (N, along the leg's rate);
  // U and zero with ideal legs.
  Vector12d drive_force = Vector12d::Zero(), friction = Vector12d::Zero();
  double error1_position = 0, error1_angle = 0;  // plate 1 against its reference (m, rad)
  double error2_position = 0, error2_angle = 0;  // plate 2 against its world goal
  // On estimated state: the estimate the controller used minus the true
  // plate coordinates (p1 world, p2 relative), the standard deviations the
  // estimator claims for it, and the mean over the 12 coordinates of the
  // normalised squared error of (p, p') (2 when the claims are right).
  Vector12d estimation_error = Vector12d::Zero(), estimation_sigma = Vector12d::Zero();
  double estimation_nees = 0;
};

// docs/model.md section 8: position error as the norm of the position error,
// orientation error as the angle of R_d^T R, over the run.
struct StageMetrics {
  double mean_position_error = 0, mean_angle_error = 0;
  double max_position_error = 0, max_angle_error = 0;
  double max_leg_force = 0;
  // The largest over the stage's legs of the rms of the leg force command
  // above the sea's band (a 2 Hz second-order Butterworth high-pass: the
  // sea holds no energy there): the noise the measurements put in the legs.
  double leg_force_noise = 0;
  // The largest over the stage's legs of the rms of the drive's force over
  // its rated (continuous) force: above 1 the drive overheats. Zero when no
  // drive states a rated force.
  double rated_force_use = 0;
};

// A recorded row where a leg force command sat at its limit.
struct SaturatedRow {
  double t = 0;
  int leg = -1;  // 0..11: stage 1's six, then stage 2's; -1: no recorded row saturated
  double force = 0;
};

struct SimulationResult {
  // The time series, filled only by the overload of simulate() that takes
  // the reference as a vector; the streaming one hands each row to its sink.
  std::vector<SimulationSample> samples;
  StageMetrics stage[2];
  // 1 - rms(plate 2's world motion) / rms(plate 1's motion), for positions
  // and for orientations (deviations from plate 2's goal and plate 1's home).
  double compensation_position = 0, compensation_angle = 0;
  // Per axis of plate 2's goal frame (x, y, z in m; rotations about its x,
  // y, z in rad, the rotation vector of R_goal^T R): the rms of plate 2's
  // world deviation from its goal, and of the deviation it would have had
  // on its base uncompensated (stage 2 held at its home). Their ratio below
  // 1 is compensation (rate 1 - ratio), above 1 amplification.
  Vector6d plate2_rms = Vector6d::Zero(), uncompensated_rms = Vector6d::Zero();
  long saturated_commands = 0;       // leg force commands clipped at the limits
  long controller_faults = 0;        // ticks where the controller held its last output
  SaturatedRow first_saturated_row;  // with limit_forces, the first recorded row at a limit
  Status status;                     // the first failure, with failure_time
  double failure_time = 0;
};

// What the motion reference units measure of the plant state x = (p, p'):
// both plates' world poses and pose rates.
PlateMeasurement measurePlates(const DualStageModel& m, const Eigen::Matrix<double, 24, 1>& x);

// One RK4 step of the plant (state: p, then p') with the leg forces U held.
Status plantStep(const DualStageModel& m, DualStageData& d, bool coupled, const Vector12d& U, double dt,
                 Eigen::Matrix<double, 24, 1>& x);

// The same with the legs' drives (gsp/leg_drives.h): the force loop's
// output from t0 to t0 + dt after the tick, friction and the torque-speed
// curve applied.
Status drivenPlantStep(const DualStageModel& m, DualStageData& d, bool coupled, const LegDrives& drives, double t0,
                       double dt, Eigen::Matrix<double, 24, 1>& x);

// The quintic Hermite interpolant between a at t = 0 and b at t = h, at t
// (pose, rate and acceleration): exact for motions of degree 5, within
// h^6 max|p^(6)| / 720 of a smooth one (1e-21 m for a metre of heave at 1
// rad/s and h = 1 ms).
PoseMotion interpolateMotion(const PoseMotion& a, const PoseMotion& b, double h, double t);

// One RK4 step of the deck's plant (stage 2's p2, p2' in x's rows 6..11
// and 18..23) with the leg forces U held, from t0 to t0 + dt inside the
// control period [0, h] that `from` and `to` bound; plate 1's rows are set
// to the motion at t0 + dt.
Status deckPlantStep(const DualStageModel& m, DualStageData& d, const Vector12d& U, const PoseMotion& from,
                     const PoseMotion& to, double h, double t0, double dt, Eigen::Matrix<double, 24, 1>& x);

Status drivenDeckPlantStep(const DualStageModel& m, DualStageData& d, const LegDrives& drives, const PoseMotion& from,
                           const PoseMotion& to, double h, double t0, double dt, Eigen::Matrix<double, 24, 1>& x);

// Plate 1's reference at tick k (t = k * control_period), asked for once per
// tick in order k = 0, 1, ..., duration / control_period (on the deck: the
// deck's motion).
using ReferenceAt = std::function<void(long k, PoseMotion& reference)>;
// Takes each row of the time series as the run makes it.
using SampleSink = std::function<void(const SimulationSample& row)>;

// The run in memory independent of its duration: the reference comes from
// `reference1` as the run goes, the rows go to `sink`, the metrics are kept
// online (a failed run's means cover the ticks it ran). `home1` is the pose
// the reference moves about (for the compensation rate). `progress` gets the
// fraction done, each percent and at least every 1000 control ticks; what it
// throws stops the run.
Status simulate(const DualStageModel& m, const ReferenceAt& reference1, const Vector6d& home1,
                const SimulationOptions& options, SimulationResult& result, const SampleSink& sink,
                const std::function<void(double)>& progress = {});

// `reference1[k]` is plate 1's reference at t = k * control_period (at least
// duration / control_period + 1 entries); the rows go to result.samples.
Status simulate(const DualStageModel& m, const std::vector<PoseMotion>& reference1, const Vector6d& home1,
                const SimulationOptions& options, SimulationResult& result,
                const std::function<void(double)>& progress = {});

}  // namespace gsp
