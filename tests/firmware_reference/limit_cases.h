// The C ABI's limits (gsp_stage_limits) tripped one by one: the robot
// files' strokes, force limits and a condition limit set from the poses
// below, for a sequence of steps of which each good one is served and each
// other one trips one limit. The host's core decides the same steps
// (controller_core_test.cpp, CAbi.EachLimitTripsAsOnTheHost); the emulated
// firmware replays them (write_cases.h).
#pragma once

#include "c_abi_inputs.h"

#include "gsp/kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gsp::test {

struct LimitStep {
  const char* what;
  PlateMeasurement measurement;
  PoseMotion reference1;
  Vector6d goal2;
  StatusCode expected;  // the limit it trips (ok: served)
};

// Both plates still: plate 1 at `p1` (world), plate 2 at `p2` (world).
inline PlateMeasurement stillPlates(const Vector6d& p1, const Vector6d& p2) {
  PlateMeasurement m;
  m.p1 = p1;
  m.p2_world = p2;
  return m;
}

// cond_2(J_d) of stage 2 with plate 1 at `p1` and plate 2 at `p2` (world).
inline double upperCondition(const DualStageModel& m, const Vector6d& p1, const Vector6d& p2) {
  Vector12d p, pd;
  measuredPlateState(m, stillPlates(p1, p2), p, pd);
  StageKinematics k;
  if (!inverseKinematics(m.upper, p.tail<6>(), Vector6d::Zero(), k).ok()) return INFINITY;
  return conditionNumber(k.Jd);
}

// The model with the limits the sequence runs under: the robot files'
// strokes and force limits, stage 2's condition limit halfway (geometric)
// between its home's and a pose turned 40 deg about z, and for the paper's law and
// computed torque alike a force limit 1.5 times the good step's largest.
struct LimitSequence {
  DualStageModel model;
  std::vector<LimitStep> steps;
};

inline LimitSequence limitSequence(const DualStageModel& dual, ControlLaw law, const ControllerGains& g,
                                   const Vector6d& goal) {
  LimitSequence seq{dual, {}};
  DualStageModel& m = seq.model;
  const Vector12d home = dualHome(m, goal);
  const Vector6d p1 = home.head<6>();
  Vector6d p1_off = p1;
  p1_off[0] += 1e-3;
  const PoseMotion ref1 = stillPose(p1);
  Vector6d turned = goal;
  turned[5] += 40 * M_PI / 180;  // cond_2 from 13.5 to 18.0
  m.upper.max_condition = std::sqrt(upperCondition(m, p1, goal) * upperCondition(m, p1, turned));

  // The good step's forces set the force limits.
  const auto forces = [&](const PlateMeasurement& meas, const Vector6d& goal2) {
    ControllerData data;
    EXPECT_TRUE(initController(m, data, home).ok());
    Vector12d U = Vector12d::Zero();
    EXPECT_TRUE(controllerStep(m, law, g, data, meas, ref1, goal2, U).ok());
    return U;
  };
  const Vector12d good = forces(stillPlates(p1_off, goal), goal);
  m.lower.force_limit = 1.5 * good.head<6>().cwiseAbs().maxCoeff();
  m.upper.force_limit = 1.5 * good.tail<6>().cwiseAbs().maxCoeff();

  Vector6d raised1 = p1, raised2 = goal, lowered2 = goal, far_goal = goal;
  raised1[2] += 0.6;    // the E1500's legs ~1.9 m at home, at most 2.256 m
  raised2[2] += 0.3;    // the M600's 0.64 m at home, at most 0.814 m
  lowered2[2] -= 0.2;   // at least 0.4636 m
  far_goal[1] += 0.05;  // plate 2's goal 5 cm away: the law asks for more force
  Vector6d raised1_p2 = goal;
  raised1_p2[2] += 0.6;  // plate 2 rides along, stage 2 at home
  using S = StatusCode;
  seq.steps = {
      {"good", stillPlates(p1_off, goal), ref1, goal, S::ok},
      {"plate 1 raised 0.6 m", stillPlates(raised1, raised1_p2), ref1, goal, S::leg_too_long},
      {"plate 2 raised 0.3 m", stillPlates(p1, raised2), ref1, goal, S::leg_too_long},
      {"plate 2 lowered 0.2 m", stillPlates(p1, lowered2), ref1, goal, S::leg_too_short},
      {"plate 2 turned 40 deg about z", stillPlates(p1, turned), ref1, goal, S::near_singularity},
      {"plate 2's goal 5 cm away", stillPlates(p1_off, goal), ref1, far_goal, S::force_limit},
      {"good again", stillPlates(p1_off, goal), ref1, goal, S::ok},
  };
  return seq;
}

// A stage's limits as the C ABI takes them (0: none).
template <class Limits>
Limits cAbiLimits(const StageModel& s) {
  using real = std::remove_reference_t<decltype(Limits{}.leg_max)>;
  Limits l{};
  l.leg_min = static_cast<real>(s.leg_min);
  l.leg_max = static_cast<real>(s.leg_max);
  l.force_limit = std::isfinite(s.force_limit) ? static_cast<real>(s.force_limit) : 0;
  l.max_condition = std::isfinite(s.max_condition) ? static_cast<real>(s.max_condition) : 0;
  return l;
}

}  // namespace gsp::test
