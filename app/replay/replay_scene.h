// What a replay page shows of one run: its robots' joints and strokes, the
// mounting, plate 2's goal, the ship, and the samples kept for display
// (every `stride`-th row of the run's time series, and its last). Filled
// from a run folder (replay_run_folder.h) or from a run in memory (the
// Python module), written as a page by replay_page.h.
#pragma once

#include "gsp/pose.h"
#include "gsp/robot_description.h"
#include "gsp/types.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace gsp::replay {

struct ReplayStage {
  std::string name;
  std::array<Eigen::Vector3d, kLegs> base_joints, plate_joints;  // b_i in the base frame, a_i in the plate frame (m)
  double leg_min = 0, leg_max = 0;                               // the strokes the run checked (m)
  double force_limit = 0;                                        // N; infinite: none stated
};

ReplayStage replayStage(const RobotDescription& r);

// One kept row of the time series (SI, angles in rad).
struct ReplaySample {
  double t = 0;
  Vector6d p1 = Vector6d::Zero();  // plate 1 in the world; on the deck the ship frame
  Vector6d p1_ref = Vector6d::Zero();
  Vector6d p2_world = Vector6d::Zero();
  Vector12d U = Vector12d::Zero();  // the legs' force commands, stage 1's six then stage 2's
  double error2_position = 0, error2_angle = 0;
};

struct ReplayShip {
  double length = 0, beam = 0, depth = 0, draft = 0;  // m
};

// One wave component of the run's sea, for the deck's sea surface in the
// ship's mean frame (docs/model.md section 8): the elevation
// a cos(w_e t + phase - k (x cos beta + y sin beta)), deep water k = w^2 / g.
struct ReplayWave {
  double amplitude = 0, wavenumber = 0, heading = 0, phase = 0, encounter_frequency = 0;  // m, rad/m, rad, rad, rad/s
};

struct ReplayScene {
  std::string label;    // the run: "computed torque, coupled plant"
  std::string setting;  // the sea, the heading and the scale
  std::string outcome;  // "workable", or "not workable: <the limit>"
  bool on_deck = false;
  ReplayStage lower, upper;  // `lower` unused on the deck
  Transform mount;           // stage 2's base in plate 1's frame (on the deck, the ship frame's lever arm)
  Vector6d home1 = Vector6d::Zero(), goal2 = Vector6d::Zero();  // plate 1's home, plate 2's goal in the world (rad)
  double translation_scale = 1, rotation_scale = 1;             // plate 1's reference over the ship's motion
  std::optional<ReplayShip> ship;                               // the hull, when the run's ship is known
  std::vector<ReplayWave> sea;                                  // on the deck, a generated sea's components
  std::vector<ReplaySample> samples;
  int stride = 1;  // rows of the time series per sample kept
};

// How many rows of a time series with rows every `period` s over a run of
// `duration` s are one displayed sample: at most 50 samples a second and at
// most kMaxReplaySamples in all (a 60 s run keeps every second row of 100 Hz,
// an hour every 12th), never below 1.
constexpr long kMaxReplaySamples = 30000;
int replayStride(double duration, double period);

}  // namespace gsp::replay

namespace gsp::studies {
struct SimulateOptions;
struct ScenarioPlan;
}  // namespace gsp::studies
namespace gsp {
struct DualStageModel;
class MotionSource;
}  // namespace gsp

namespace gsp::replay {

// The sea a run had, for the caption: a generated sea state, or a record.
struct ReplaySea {
  bool generated = true;
  int sea_state = 0;
  double hs = 0, tp = 0, heading_deg = 0;  // m, s, deg
  std::string record;                      // a recorded motion's file name
};

// A scene without samples from the scenario as run (`o`: the goal, the
// duration and row period), its model, plate 1's reference scales, the
// run's label and outcome: the one way both the run folder's reader and the
// Python module fill it, so that their pages agree.
ReplayScene sceneOfRun(const studies::SimulateOptions& o, const DualStageModel& m, double translation_scale,
                       double rotation_scale, const ReplaySea& sea, const std::optional<ReplayShip>& ship,
                       const std::string& label, const std::string& outcome);

// The scene of one run of a planned scenario (the Python module's runs in
// memory): its sea, ship and scales as the run's provenance.json states them.
ReplayScene sceneOfPlan(const studies::ScenarioPlan& p, const std::string& label, const std::string& outcome);

// On the deck, the sea surface of a generated sea (`motion` a ShipMotion);
// nothing otherwise.
void addSea(ReplayScene& scene, const MotionSource& motion);

// `s` as the time series writes it (time_series.csv's digits: t to 1 us,
// poses to 10 significant digits, forces to 9, errors to 6), so a page
// from a run in memory holds what one from its folder does.
ReplaySample asWritten(const ReplaySample& s);

}  // namespace gsp::replay
