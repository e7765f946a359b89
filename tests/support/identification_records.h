// Records of a stage following an excitation exactly, for the
// identification tests: the lengths by inverse kinematics, the forces from
// the plant's own model (predictedForces), each with seeded noise.
#pragma once

#include "test_robots.h"

#include "gsp/excitation.h"
#include "gsp/identification.h"

#include <cstdint>
#include <string>

namespace gsp::test {

// The plant of issue 27's check: the E1500 with its drives, its pistons
// 30 % heavier, its plate's inertia changed, a payload the nominal robot
// does not know and its friction set (no Stribeck rise: the estimator
// models Coulomb and viscous friction, not the rise).
RobotDescription changedPlant(const RobotDescription& nominal);

// A hand-set excitation, all six axes, inside the E1500's strokes.
FourierExcitation testExcitation(const StageModel& m);

// What the rig records following x exactly for `seconds` at `rate`.
StageRecord recordOf(const StageModel& plant, const FourierExcitation& x, double seconds, double rate,
                     double encoder_noise, double force_noise, std::uint64_t seed);

// The record as gsp simulate's time series would hold it for `stage` (1 or
// 2): its columns t_s, leg_length_S_i_m and drive_force_S_i_N.
std::string recordCsv(const StageRecord& r, int stage);

}  // namespace gsp::test
