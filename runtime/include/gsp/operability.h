// Operability (workability) of the dual stage at sea: one case is a sea
// state (Hs, Tp), a heading and a seed; the E1500 reproduces the ship's
// motion at a set scale (1:1 unless told), the M600 holds plate 2 at its
// world goal under one law, and the case is workable when no limit is
// reached for its whole duration. The first limit reached (in time; at one
// instant, in the order of OperabilityLimit) is the case's outcome, with its
// value, bound, time, stage and leg. The scatter diagram that weighs cases
// into a percentage of time is scatter_diagram.h. On the deck
// (makeDeckModel) the M600 stands on the ship itself: the ship's motion
// moves its base at full scale, and only its own legs are limits. Here are
// the limits, the outcome and the monitor that checks a run against them;
// a case itself is a gsp simulate scenario (studies/operability_case.h).
#pragma once

#include "gsp/controller.h"
#include "gsp/scenario.h"
#include "gsp/ship_motion.h"
#include "gsp/simulation.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>
#include <string>

namespace gsp {

// The criteria a case must meet throughout, each with its default.
struct OperabilityLimits {
  double stroke_margin = 0.05;                  // fraction of each stroke kept free at both ends
  double leg_speed = 0.5;                       // m/s, |leg rate| of either stage
  double leg_force = 1e4;                       // N, |leg force command| of either stage
  double condition = 1e3;                       // cond(J_d) of either stage
  double position_error = 0.01;                 // m, plate 2's distance from its world goal
  double angle_error = 0.00872664625997164788;  // rad (0.5 deg), plate 2's rotation from its goal
};

// Which limit ended a case, in the order they are checked at one instant.
enum class OperabilityLimit {
  none,       // workable
  reference,  // the commanded motion itself leaves a stroke (with its margin) or nears a singularity
  stroke,     // a leg outside its margin-reduced stroke during the run
  leg_speed,
  leg_force,
  condition,  // cond(J_d) over the limit during the run
  plate2_position,
  plate2_angle,
  fault,  // the plant or the controller failed otherwise (named in `cause`)
};

const char* toString(OperabilityLimit l);  // "workable", "reference", "stroke", ...

// How a case was decided: its time-domain run, or the frequency-domain
// screening of its kinematic limits (gsp/sea_screening.h).
enum class CaseMethod { simulated, screened };

const char* toString(CaseMethod m);  // "simulated", "screened"

struct OperabilityCase {
  double hs = 0, tp = 0;     // m, s
  double heading_deg = 180;  // wave heading in the ship frame; 180 = head seas
  std::uint64_t seed = 1;
};

struct CaseOutcome {
  OperabilityLimit limit = OperabilityLimit::none;
  std::string cause;       // the limit in words ("stage 2 leg 4 rate 0.61 m/s over 0.5 m/s"), empty when workable
  double time = 0;         // s, when the limit was reached
  int stage = 0, leg = 0;  // 1-based where one is named, else 0
  double value = 0, bound = 0;
  // Over the ticks run (all of them when workable):
  double max_position_error = 0, max_angle_error = 0;  // plate 2 from its goal (m, rad)
  double rms_position_error = 0, rms_angle_error = 0;
  double max_leg_speed = 0, max_leg_force = 0;  // either stage (m/s, N)
  double max_stroke_use = 0;                    // largest |leg - mid-stroke| / half its stroke, either stage
  double simulated = 0;                         // s actually run
  CaseMethod method = CaseMethod::simulated;
  // Where screened: the largest of each leg's most probable largest
  // excursion over its room to the margin-reduced stroke (lab: at the
  // case's scale) and of its speed's over the speed limit; 0 when not.
  double screened_use = 0;
  // With extremes estimated (OperabilityMonitor's ExtremeEstimate): the
  // windows fitted (0: none, the case ended at its first limit), and per
  // EstimatedLimit the largest over the run and the most probable largest
  // over the sea state's duration (stroke use as a fraction of the
  // margin-reduced half-stroke on the side reached; m/s, N, m, rad).
  int windows = 0;
  std::array<double, 5> largest{}, estimate{};
  bool workable() const { return limit == OperabilityLimit::none; }
};

// The limits whose extremes a long case estimates, in OperabilityLimit's order.
enum EstimatedLimit { kStrokeUse, kLegSpeed, kLegForce, kPositionError, kAngleError, kEstimatedLimits };

// A case's extremes estimated from its run cut into windows: the largest
// of each limit's quantity per window, a Gumbel fit over them
// (gsp/extreme_value.h), and the most probable largest over the sea
// state's duration; the case's outcome is the first limit whose estimate
// exceeds its bound.
struct ExtremeEstimate {
  int windows = 10;             // >= 2, of duration / windows each
  double duration = 60;         // s: the run's
  double sea_duration = 10800;  // s: the span the estimate is for
};

// Thrown by OperabilityMonitor::add at a case's first limit: the rest of
// the run cannot change the outcome.
struct OperabilityLimitReached {};

// Watches every control tick's row of a case's run (a stage on `m`) against
// the limits and keeps the case's metrics in `out`. The study that runs the
// case (studies/operability_case.h) feeds it the rows.
class OperabilityMonitor {
 public:
  // With `extremes`, add() never ends the case at the five estimated
  // limits: finish() takes the outcome from their estimates.
  OperabilityMonitor(const DualStageModel& m, const OperabilityLimits& limits, CaseOutcome& out,
                     std::optional<ExtremeEstimate> extremes = std::nullopt);
  // Throws OperabilityLimitReached with `out` set to the first limit the row reaches.
  void add(const SimulationSample& row);
  // The rms over the rows seen, once the case has ended; with extremes the
  // fit and the outcome.
  void finish();

 private:
  void reach(OperabilityLimit limit, double t, int stage, int leg, double value, double bound, std::string cause);

  OperabilityLimits limits_;
  CaseOutcome& out_;
  int first_leg_;  // on the deck stage 1's six are not legs
  double lo_[2], hi_[2], mid_[2], half_[2];
  void track(int quantity, double value, double t, int stage, int leg);
  void estimate();

  long rows_ = 0;
  double sum_p_ = 0, sum_a_ = 0;
  std::optional<ExtremeEstimate> extremes_;
  // Per estimated limit: each window's largest, and where the run's largest was.
  std::array<std::vector<double>, kEstimatedLimits> window_max_;
  std::array<double, kEstimatedLimits> largest_time_{};
  std::array<int, kEstimatedLimits> largest_stage_{}, largest_leg_{};
  int window_ = 0;
};

// A case ended by a status (the reference refused, the run failed): `out`
// names it, at time `t`.
void takeCaseStatus(CaseOutcome& out, OperabilityLimit limit, const Status& s, double t);

// The limit a failed run's status is: a stroke, the condition, or a fault.
OperabilityLimit limitOfRunFailure(const Status& s);

}  // namespace gsp
