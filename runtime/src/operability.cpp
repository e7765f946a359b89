#include "gsp/operability.h"

#include "gsp/units.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace gsp {

namespace {

// Thrown from the row sink to end a case at its first limit: the rest of
// the run cannot change the outcome.
struct LimitReached {};

std::string stage_leg(int stage, int leg) { return "stage " + std::to_string(stage) + " leg " + std::to_string(leg); }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Watches every control tick's row against the limits and keeps the
// case's metrics.
class Monitor {
 public:
  Monitor(const DualStageModel& m, const OperabilityLimits& limits, CaseOutcome& out)
      : limits_(limits), out_(out), first_leg_(m.mounting == Mounting::deck ? 6 : 0) {
    const StageModel* stages[2] = {&m.lower, &m.upper};
    for (int k = 0; k < 2; ++k) {
      const double range = stages[k]->leg_max - stages[k]->leg_min;
      lo_[k] = stages[k]->leg_min + limits.stroke_margin * range;
      hi_[k] = stages[k]->leg_max - limits.stroke_margin * range;
      mid_[k] = 0.5 * (stages[k]->leg_max + stages[k]->leg_min);
      half_[k] = 0.5 * range;
    }
  }

  void add(const SimulationSample& row) {
    out_.simulated = row.t;
    ++rows_;
    sum_p_ += row.error2_position * row.error2_position;
    sum_a_ += row.error2_angle * row.error2_angle;
    out_.max_position_error = std::max(out_.max_position_error, row.error2_position);
    out_.max_angle_error = std::max(out_.max_angle_error, row.error2_angle);
    for (int j = first_leg_; j < 12; ++j) {
      const int k = j / 6;
      out_.max_leg_speed = std::max(out_.max_leg_speed, std::abs(row.leg_rates[j]));
      out_.max_leg_force = std::max(out_.max_leg_force, std::abs(row.U[j]));
      out_.max_stroke_use = std::max(out_.max_stroke_use, std::abs(row.legs[j] - mid_[k]) / half_[k]);
    }
    // The first limit in the order of OperabilityLimit, per leg within each.
    for (int j = first_leg_; j < 12; ++j) {
      const int k = j / 6;
      if (row.legs[j] < lo_[k] || row.legs[j] > hi_[k]) {
        const bool low = row.legs[j] < lo_[k];
        reach(OperabilityLimit::stroke, row.t, k + 1, j % 6 + 1, row.legs[j], low ? lo_[k] : hi_[k],
              stage_leg(k + 1, j % 6 + 1) + " is " + number(row.legs[j]) + " m, " + (low ? "below" : "above") +
                  " its stroke with its margin (" + (low ? "min " : "max ") + number(low ? lo_[k] : hi_[k]) + " m)");
      }
    }
    for (int j = first_leg_; j < 12; ++j)
      if (std::abs(row.leg_rates[j]) > limits_.leg_speed)
        reach(OperabilityLimit::leg_speed, row.t, j / 6 + 1, j % 6 + 1, std::abs(row.leg_rates[j]), limits_.leg_speed,
              stage_leg(j / 6 + 1, j % 6 + 1) + " moves at " + number(std::abs(row.leg_rates[j])) + " m/s, over " +
                  number(limits_.leg_speed) + " m/s");
    for (int j = first_leg_; j < 12; ++j)
      if (std::abs(row.U[j]) > limits_.leg_force)
        reach(OperabilityLimit::leg_force, row.t, j / 6 + 1, j % 6 + 1, std::abs(row.U[j]), limits_.leg_force,
              stage_leg(j / 6 + 1, j % 6 + 1) + " force " + number(std::abs(row.U[j])) + " N, over " +
                  number(limits_.leg_force) + " N");
    if (row.error2_position > limits_.position_error)
      reach(OperabilityLimit::plate2_position, row.t, 2, 0, row.error2_position, limits_.position_error,
            "plate 2 is " + number(row.error2_position * 1e3) + " mm from its goal, over " +
                number(limits_.position_error * 1e3) + " mm");
    if (row.error2_angle > limits_.angle_error)
      reach(OperabilityLimit::plate2_angle, row.t, 2, 0, row.error2_angle, limits_.angle_error,
            "plate 2 is turned " + number(row.error2_angle * kRadToDeg) + " deg from its goal, over " +
                number(limits_.angle_error * kRadToDeg) + " deg");
  }

  // The rms over the rows seen, once the case has ended.
  void finish() {
    if (rows_ == 0) return;
    out_.rms_position_error = std::sqrt(sum_p_ / static_cast<double>(rows_));
    out_.rms_angle_error = std::sqrt(sum_a_ / static_cast<double>(rows_));
  }

 private:
  void reach(OperabilityLimit limit, double t, int stage, int leg, double value, double bound, std::string cause) {
    out_.limit = limit;
    out_.time = t;
    out_.stage = stage;
    out_.leg = leg;
    out_.value = value;
    out_.bound = bound;
    out_.cause = std::move(cause);
    throw LimitReached{};
  }

  const OperabilityLimits& limits_;
  CaseOutcome& out_;
  int first_leg_;  // on the deck stage 1's six are not legs
  double lo_[2], hi_[2], mid_[2], half_[2];
  long rows_ = 0;
  double sum_p_ = 0, sum_a_ = 0;
};

void take_status(CaseOutcome& out, OperabilityLimit limit, const Status& s, double t) {
  out.limit = limit;
  out.time = t;
  out.stage = s.stage;
  out.leg = s.leg >= 0 ? s.leg + 1 : 0;
  out.value = s.value;
  out.bound = s.limit;
  out.cause = describe(s);
}

OperabilityLimit limit_of_run_failure(const Status& s) {
  switch (s.code) {
    case StatusCode::leg_too_short:
    case StatusCode::leg_too_long: return OperabilityLimit::stroke;
    case StatusCode::near_singularity: return OperabilityLimit::condition;
    default: return OperabilityLimit::fault;
  }
}

}  // namespace

const char* toString(OperabilityLimit l) {
  switch (l) {
    case OperabilityLimit::none: return "workable";
    case OperabilityLimit::reference: return "reference";
    case OperabilityLimit::stroke: return "stroke";
    case OperabilityLimit::leg_speed: return "leg speed";
    case OperabilityLimit::leg_force: return "leg force";
    case OperabilityLimit::condition: return "condition";
    case OperabilityLimit::plate2_position: return "plate 2 position";
    case OperabilityLimit::plate2_angle: return "plate 2 angle";
    case OperabilityLimit::fault: return "fault";
  }
  return "?";
}

CaseOutcome evaluateCase(DualStageModel m, const OperabilitySetup& setup, const OperabilityCase& c) {
  m.lower.max_condition = m.upper.max_condition = setup.limits.condition;
  ShipMotionOptions sea_options;
  sea_options.significant_height = c.hs;
  sea_options.peak_period = c.tp;
  sea_options.heading = c.heading_deg * kDegToRad;
  sea_options.crests = setup.crests;
  sea_options.spreading_exponent = setup.spreading_exponent;
  sea_options.components = setup.components;
  sea_options.seed = c.seed;
  sea_options.ship = setup.ship;
  const ShipMotion sea(sea_options);

  ReferencePlan plan;
  plan.duration = setup.duration;
  plan.period = setup.control_period;
  plan.plate2_goal = setup.plate2_goal;
  plan.translation_scale = setup.translation_scale;
  plan.rotation_scale = setup.rotation_scale;
  plan.stroke_margin = setup.limits.stroke_margin;
  const bool hold = std::lround(plan.duration / plan.period) + 1 <= static_cast<long>(kPlanSamplesHeld);
  PlateReference reference;
  double failure_time = 0;
  CaseOutcome out;
  const Status planned = (hold ? planPlateReference : fitPlateReference)(m, sea, plan, reference, failure_time, {});
  if (!planned.ok()) {
    take_status(out, OperabilityLimit::reference, planned, failure_time);
    out.cause = "the commanded motion: " + out.cause;
    return out;
  }

  SimulationOptions o;
  o.duration = setup.duration;
  o.dt = setup.dt;
  o.control_period = setup.control_period;
  o.output_period = setup.control_period;  // every tick is checked
  o.law = setup.law;
  o.gains = setup.gains;
  o.coupled_plant = setup.coupled_plant;
  o.plate2_goal = setup.plate2_goal;
  PlateReferenceStream stream(sea, plan, reference);
  const ReferenceAt reference_at = [&](long k, PoseMotion& p) {
    if (hold)
      p = reference.samples[static_cast<size_t>(k)];
    else
      stream.next(p);
  };
  Monitor monitor(m, setup.limits, out);
  SimulationResult result;
  try {
    simulate(m, reference_at, reference.home1, o, result, [&](const SimulationSample& row) { monitor.add(row); });
  } catch (const LimitReached&) {
    monitor.finish();
    return out;
  }
  monitor.finish();
  if (!result.status.ok()) take_status(out, limit_of_run_failure(result.status), result.status, result.failure_time);
  return out;
}

}  // namespace gsp
