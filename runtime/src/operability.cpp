#include "gsp/operability.h"

#include "gsp/extreme_value.h"
#include "gsp/units.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <string>

namespace gsp {

namespace {

std::string stage_leg(int stage, int leg) { return "stage " + std::to_string(stage) + " leg " + std::to_string(leg); }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

OperabilityMonitor::OperabilityMonitor(const DualStageModel& m, const OperabilityLimits& limits, CaseOutcome& out,
                                       std::optional<ExtremeEstimate> extremes)
    : limits_(limits), out_(out), first_leg_(m.mounting == Mounting::deck ? 6 : 0), extremes_(extremes) {
  if (extremes_) {
    if (extremes_->windows < 2 || !(extremes_->duration > 0) || !(extremes_->sea_duration > 0))
      throw std::invalid_argument("an extreme estimate needs two windows or more and durations > 0");
    for (auto& w : window_max_)
      w.assign(static_cast<std::size_t>(extremes_->windows), 0.0);
    out_.windows = extremes_->windows;
  }
  const StageModel* stages[2] = {&m.lower, &m.upper};
  for (int k = 0; k < 2; ++k) {
    const double range = stages[k]->leg_max - stages[k]->leg_min;
    lo_[k] = stages[k]->leg_min + limits.stroke_margin * range;
    hi_[k] = stages[k]->leg_max - limits.stroke_margin * range;
    mid_[k] = 0.5 * (stages[k]->leg_max + stages[k]->leg_min);
    half_[k] = 0.5 * range;
  }
}

void OperabilityMonitor::add(const SimulationSample& row) {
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
  if (extremes_) {
    // The row's window (the last takes the final row at t = duration).
    window_ = std::min(extremes_->windows - 1,
                       static_cast<int>(std::floor(row.t / extremes_->duration * extremes_->windows)));
    for (int j = first_leg_; j < 12; ++j) {
      const int k = j / 6;
      const double use = row.legs[j] >= mid_[k] ? (row.legs[j] - mid_[k]) / (hi_[k] - mid_[k])
                                                : (mid_[k] - row.legs[j]) / (mid_[k] - lo_[k]);
      track(kStrokeUse, use, row.t, k + 1, j % 6 + 1);
      track(kLegSpeed, std::abs(row.leg_rates[j]), row.t, k + 1, j % 6 + 1);
      track(kLegForce, std::abs(row.U[j]), row.t, k + 1, j % 6 + 1);
    }
    track(kPositionError, row.error2_position, row.t, 2, 0);
    track(kAngleError, row.error2_angle, row.t, 2, 0);
    return;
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

void OperabilityMonitor::finish() {
  if (rows_ == 0) return;
  out_.rms_position_error = std::sqrt(sum_p_ / static_cast<double>(rows_));
  out_.rms_angle_error = std::sqrt(sum_a_ / static_cast<double>(rows_));
  if (extremes_ && out_.limit == OperabilityLimit::none) estimate();
}

void OperabilityMonitor::track(int quantity, double value, double t, int stage, int leg) {
  double& w = window_max_[quantity][static_cast<std::size_t>(window_)];
  w = std::max(w, value);
  if (value > out_.largest[quantity]) {
    out_.largest[quantity] = value;
    largest_time_[quantity] = t;
    largest_stage_[quantity] = stage;
    largest_leg_[quantity] = leg;
  }
}

void OperabilityMonitor::estimate() {
  const ExtremeEstimate& e = *extremes_;
  const double window = e.duration / e.windows, spans = e.sea_duration / window;
  const double bounds[kEstimatedLimits] = {1.0, limits_.leg_speed, limits_.leg_force, limits_.position_error,
                                           limits_.angle_error};
  const OperabilityLimit limits[kEstimatedLimits] = {OperabilityLimit::stroke, OperabilityLimit::leg_speed,
                                                     OperabilityLimit::leg_force, OperabilityLimit::plate2_position,
                                                     OperabilityLimit::plate2_angle};
  const char* names[kEstimatedLimits] = {"stroke use", "leg speed", "leg force", "plate 2's distance from its goal",
                                         "plate 2's turn from its goal"};
  const char* units[kEstimatedLimits] = {"of the margin-reduced half-stroke", "m/s", "N", "m", "rad"};
  int first = -1;
  for (int q = 0; q < kEstimatedLimits; ++q) {
    out_.estimate[q] = fitGumbel(window_max_[q]).mostProbableMaximum(spans);
    if (first < 0 && out_.estimate[q] > bounds[q]) first = q;
  }
  if (first < 0) return;
  out_.limit = limits[first];
  out_.time = largest_time_[first];
  out_.stage = largest_stage_[first];
  out_.leg = largest_leg_[first];
  out_.value = out_.estimate[first];
  out_.bound = bounds[first];
  out_.cause = "estimated over " + number(e.sea_duration / 3600) + " h (a Gumbel fit to the largest of each of " +
               std::to_string(e.windows) + " windows of " + number(window) + " s): " + names[first] + " " +
               number(out_.estimate[first]) + " " + units[first] + ", over " + number(bounds[first]) +
               " (the run's largest " + number(out_.largest[first]) + ")";
}

void OperabilityMonitor::reach(OperabilityLimit limit, double t, int stage, int leg, double value, double bound,
                               std::string cause) {
  out_.limit = limit;
  out_.time = t;
  out_.stage = stage;
  out_.leg = leg;
  out_.value = value;
  out_.bound = bound;
  out_.cause = std::move(cause);
  throw OperabilityLimitReached{};
}

void takeCaseStatus(CaseOutcome& out, OperabilityLimit limit, const Status& s, double t) {
  out.limit = limit;
  out.time = t;
  out.stage = s.stage;
  out.leg = s.leg >= 0 ? s.leg + 1 : 0;
  out.value = s.value;
  out.bound = s.limit;
  out.cause = describe(s);
}

OperabilityLimit limitOfRunFailure(const Status& s) {
  switch (s.code) {
    case StatusCode::leg_too_short:
    case StatusCode::leg_too_long: return OperabilityLimit::stroke;
    case StatusCode::near_singularity: return OperabilityLimit::condition;
    default: return OperabilityLimit::fault;
  }
}

const char* toString(CaseMethod m) { return m == CaseMethod::screened ? "screened" : "simulated"; }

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

}  // namespace gsp
