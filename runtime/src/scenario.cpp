#include "gsp/scenario.h"

#include "gsp/core/fast_kernels.h"
#include "gsp/core/workspace_checks.h"
#include "gsp/ship_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace gsp {

namespace {

// Legs inside [min + margin, max - margin] with the plate at T (the core's
// stroke check on the margin-reduced strokes: six norms from T), and J_d at
// the pose well conditioned when `conditioning` (the fit checks it on every
// 10th sample, as the condition number changes slowly along a motion): only
// that needs the kinematics kernel, at the pose `pose()` gives. `slack`,
// when given, is set to the legs' least distance (m) to either end of
// those strokes when they hold.
template <class Pose>
Status check_stage(const StageModel& s, const Transform& T, const Pose& pose, double margin, bool conditioning,
                   double* slack) {
  const double room = margin * (s.leg_max - s.leg_min);
  const core::StageLimits<double> strokes{s.leg_min + room, s.leg_max - room};
  Vector6d d;
  core::legLengths(s.param.data(), T, d);
  if (Status st = core::checkStrokes(d, strokes, 0); !st.ok()) return st;
  if (slack) *slack = std::min((d.array() - strokes.leg_min).minCoeff(), (strokes.leg_max - d.array()).minCoeff());
  if (!conditioning) return Status::success();
  Vector6d lengths;
  RowMatrix6d Jd;
  const auto& p = pose();  // a reference, or the angles made for it
  core::taskJacobian(p.data(), s.param.data(), lengths.data(), Jd.data());
  if (!Jd.allFinite()) return Status::failure(StatusCode::unreachable);
  return checkSingularity(s, Jd);
}

struct Scales {
  double translations = 1, rotations = 1;
};

Vector6d pose_at(const MotionSample& s, const Vector6d& home1, Scales scale) {
  Vector6d p = home1;
  p.head<3>() += scale.translations * s.pose.head<3>();
  p.tail<3>() += scale.rotations * s.pose.tail<3>();
  return p;
}

PoseMotion reference_at(const MotionSample& s, const Vector6d& home1, Scales scale) {
  PoseMotion r;
  r.p = pose_at(s, home1, scale);
  r.pd << scale.translations * s.rate.head<3>(), scale.rotations * s.rate.tail<3>();
  r.pdd << scale.translations * s.accel.head<3>(), scale.rotations * s.accel.tail<3>();
  return r;
}

Scales scales_of(const PlateReference& r) { return {r.translation_scale, r.rotation_scale}; }

// The fitted scales at s: the plan's where it sets them.
Scales scales_at(const ReferencePlan& plan, double s) {
  return {plan.translation_scale.value_or(s), plan.rotation_scale.value_or(s)};
}

struct Check {
  Status status;
  size_t index = 0;
};

}  // namespace

Vector6d upperStagePose(const DualStageModel& m, const Vector6d& p1, const Vector6d& goal) {
  return poseOf(compose(inverse(compose(poseTransform(p1), m.mount)), poseTransform(goal)));
}

// The motion at start + k step for k = 0, 1, ... in order: a generated sea
// through ShipMotionSampler (within 1e-12 of each component's peak of
// ShipMotion::sample, 3x faster), any other motion through sample().
class MotionCursor {
 public:
  MotionCursor(const MotionSource& motion, double start, double step) : motion_(motion), start_(start), step_(step) {
    if (const auto* sea = dynamic_cast<const ShipMotion*>(&motion))
      sampler_ = std::make_unique<ShipMotionSampler>(*sea, start, step);
  }
  void next(MotionSample& out) {
    if (sampler_)
      sampler_->next(out);
    else
      motion_.sample(start_ + static_cast<double>(k_) * step_, out);
    ++k_;
  }

 private:
  const MotionSource& motion_;
  double start_, step_;
  long k_ = 0;
  std::unique_ptr<ShipMotionSampler> sampler_;
};

namespace {

// The motion sampled at the plan's period, in order as a run's stream
// samples it (MotionCursor). A plan of up to kPlanSamplesHeld samples holds
// them (the fit passes over the samples several times);
// a longer one samples again on each pass, so that a day-long plan needs no
// more memory than a few minutes'.
// Each pass over them (a PlanCursor, the constructor's, the final one of
// planPlateReference) calls poll(k) at each sample k: the caller's poll
// every kPollStride samples.
class PlanSamples {
 public:
  // `whole`: each sample with its rates and accelerations, which the
  // reference needs (planPlateReference); otherwise the poses alone, all
  // the checks read (fitPlateReference).
  PlanSamples(const MotionSource& motion, const ReferencePlan& plan, size_t count, const PlanPoll& poll, bool whole)
      : motion_(motion), plan_(plan), count_(count), poll_(poll) {
    if (count > kPlanSamplesHeld) return;
    (whole ? held_.reserve(count) : poses_.reserve(count));
    MotionCursor cursor(motion, plan.start_time, plan.period);
    MotionSample sample;
    for (size_t k = 0; k < count; ++k) {
      this->poll(k);
      cursor.next(sample);
      if (whole)
        held_.push_back({sample.pose, sample.rate, sample.accel});
      else
        poses_.push_back(sample.pose);
    }
  }
  size_t count() const { return count_; }
  bool held() const { return !held_.empty() || !poses_.empty(); }
  // Sample k, held: its pose, and its rates and accelerations when whole.
  void get(size_t k, MotionSample& out) const {
    if (!poses_.empty()) {
      out.pose = poses_[k];
      return;
    }
    const PoseMotion& h = held_[k];
    out.pose = h.p;
    out.rate = h.pd;
    out.accel = h.pdd;
  }
  // The whole samples as poses (p the pose, pd its rate, pdd its
  // acceleration), for planPlateReference to scale into the reference where
  // they lie.
  std::vector<PoseMotion> take() { return std::move(held_); }
  const MotionSource& motion() const { return motion_; }
  const ReferencePlan& plan() const { return plan_; }
  void poll(size_t k) const {
    if (poll_ && k % kPollStride == 0) poll_();
  }

 private:
  static constexpr size_t kPollStride = 4096;  // a few ms of planning between polls
  const MotionSource& motion_;
  const ReferencePlan& plan_;
  size_t count_;
  const PlanPoll& poll_;
  std::vector<PoseMotion> held_;
  std::vector<Vector6d> poses_;
};

// Every stride-th sample of a plan from the first, in order.
class PlanCursor {
 public:
  PlanCursor(const PlanSamples& samples, size_t stride) : samples_(samples) {
    if (!samples.held())
      cursor_ = std::make_unique<MotionCursor>(samples.motion(), samples.plan().start_time,
                                               static_cast<double>(stride) * samples.plan().period);
  }
  // The sample at k (the cursor's position), then on by the stride.
  void next(size_t k, MotionSample& out) {
    samples_.poll(k);
    if (cursor_)
      cursor_->next(out);
    else
      samples_.get(k, out);
  }

 private:
  const PlanSamples& samples_;
  std::unique_ptr<MotionCursor> cursor_;
};

// Each stage's least distance (m) of a leg's length to its stroke's ends.
struct StrokeSlack {
  double lower = std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
};

// One sample's checks at a scale: stage 1 on plate 1's reference (not on
// the deck), stage 2 holding plate 2's goal over it.
class SampleCheck {
 public:
  SampleCheck(const DualStageModel& m, const ReferencePlan& plan, const Vector6d& home1)
      : m_(m), margin_(plan.stroke_margin), home1_(home1), goal_(poseTransform(Vector6d(plan.plate2_goal))) {
    namespace L = gen::layout;
    for (int i = 0; i < L::kLegs; ++i) {
      const double* lower = m.lower.param.data() + L::param_leg + i * L::kLegStride;
      const double* upper = m.upper.param.data() + L::param_leg + i * L::kLegStride;
      radius1_ = std::max(radius1_, Eigen::Map<const Eigen::Vector3d>(lower + L::leg_a).norm());
      radius2_ =
          std::max(radius2_, (m.mount.R * Eigen::Map<const Eigen::Vector3d>(upper + L::leg_b) + m.mount.t).norm());
    }
  }

  // With `slack`, the stages' stroke slack where their strokes hold.
  Status operator()(const MotionSample& sample, Scales scale, bool conditioning, StrokeSlack* slack = nullptr) const {
    const Vector6d p1 = pose_at(sample, home1_, scale);
    const Transform T1 = poseTransform(p1);
    if (m_.mounting != Mounting::deck) {
      Status s = check_stage(
          m_.lower, T1, [&]() -> const Vector6d& { return p1; }, margin_, conditioning,
          slack ? &slack->lower : nullptr);
      if (!s.ok()) return s.atStage(1);
    }
    // upperStagePose's transform, its angles only for the condition.
    const Transform T2 = compose(inverse(compose(T1, m_.mount)), goal_);
    const Status s = check_stage(
        m_.upper, T2, [&] { return poseOf(T2); }, margin_, conditioning, slack ? &slack->upper : nullptr);
    return s.ok() ? s : s.atStage(2);
  }

  // Whether both stages' strokes, holding at `scale` with `slack`, hold at
  // `above` too without computing them. Plate 1 moves from one scale's pose
  // to the other's by dt (its origin, m) and dtheta (the sum of its three
  // angles' changes, rad); a rotation matrix then changes by at most dtheta
  // in 2-norm (one product of three axis rotations, each changing by at
  // most its angle), so a point r from plate 1's origin moves at most dt +
  // r dtheta, and so does a leg's length: stage 1's plate joints ride on
  // plate 1, stage 2's base joints too (plate 2's goal stays still in the
  // world). The lengths' rounding (1e-15 m) is covered by kRounding.
  bool strokesHoldAbove(const MotionSample& sample, Scales scale, Scales above, const StrokeSlack& slack) const {
    constexpr double kRounding = 1e-9;  // m
    const double dt = (above.translations - scale.translations) * sample.pose.head<3>().norm();
    const double dtheta = (above.rotations - scale.rotations) * sample.pose.tail<3>().lpNorm<1>();
    return slack.lower >= dt + radius1_ * dtheta + kRounding && slack.upper >= dt + radius2_ * dtheta + kRounding;
  }

 private:
  const DualStageModel& m_;
  double margin_;
  Vector6d home1_;
  Transform goal_;
  double radius1_ = 0,
         radius2_ = 0;  // m: the farthest of stage 1's plate joints, stage 2's base joints from plate 1's origin
};

// Every stride-th sample in order, each with its conditioning on every 10th
// sample when `conditioning`: the first that fails. At a zero scale every
// sample is plate 1's home: the first decides.
Check check_reference(const PlanSamples& motion, const SampleCheck& check, Scales scale, size_t stride,
                      bool conditioning) {
  const size_t count = scale.translations == 0 && scale.rotations == 0 ? 1 : motion.count();
  PlanCursor cursor(motion, stride);
  MotionSample sample;
  for (size_t k = 0; k < count; k += stride) {
    cursor.next(k, sample);
    const Status s = check(sample, scale, conditioning && k % 10 == 0);
    if (!s.ok()) return {s, k};
  }
  return {};
}

// The fit's last pass: every sample at `scale` (the first failure ends it,
// as check_reference's), and alongside it the first sample that fails at
// `above` (as check_reference at `above` finds it): a sample whose strokes
// hold at `above` by SampleCheck::strokesHoldAbove is only checked there
// for its conditioning, on every 10th sample.
struct FinalCheck {
  Check at, above;
};
FinalCheck check_reference_and_above(const PlanSamples& motion, const SampleCheck& check, Scales scale, Scales above) {
  const size_t count = scale.translations == 0 && scale.rotations == 0 ? 1 : motion.count();
  PlanCursor cursor(motion, 1);
  MotionSample sample;
  FinalCheck result;
  bool above_holds = true;
  for (size_t k = 0; k < count; ++k) {
    cursor.next(k, sample);
    const bool conditioning = k % 10 == 0;
    StrokeSlack slack;
    if (const Status s = check(sample, scale, conditioning, &slack); !s.ok()) {
      result.at = {s, k};
      return result;
    }
    if (!above_holds || (!conditioning && check.strokesHoldAbove(sample, scale, above, slack))) continue;
    if (const Status s = check(sample, above, conditioning); !s.ok()) {
      result.above = {s, k};
      above_holds = false;
    }
  }
  return result;
}

// The largest scale in [0, cap] that keeps the strokes on every 10th sample,
// as 30 halvings of [0, cap] would find it judging whole passes over those
// samples (the release before this one did so; the scale is the same bit
// for bit). A sample's strokes hold at scales [0, s_k] (the plan checked 0);
// a pass holds at mid when mid <= min_k s_k, so the halvings' outcome is a
// function of that minimum alone, and the halvings judged on the sample
// that holds it give it. One pass finds that sample: the outcome B so far
// holds at every sample whose own s_k is above it (B is unchanged by it),
// and a sample that fails at B has the new minimum: halve on it alone.
double largest_stroke_scale(const PlanSamples& samples, const SampleCheck& check, const ReferencePlan& plan,
                            double cap) {
  const auto halvings = [&](const MotionSample& sample) {
    double lo = 0, hi = cap;
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (check(sample, scales_at(plan, mid), false).ok() ? lo : hi) = mid;
    }
    return lo;
  };
  PlanCursor cursor(samples, 10);
  MotionSample sample;
  double best = cap;
  for (size_t k = 0; k < samples.count(); k += 10) {
    cursor.next(k, sample);
    if (k == 0 || !check(sample, scales_at(plan, best), false).ok()) best = halvings(sample);
  }
  return best;
}

size_t sample_count(const ReferencePlan& plan) {
  return static_cast<size_t>(std::lround(plan.duration / plan.period)) + 1;
}

void check_span(const MotionSource& motion, const ReferencePlan& plan) {
  const double end = plan.start_time + (sample_count(plan) - 1) * plan.period;
  if (plan.start_time < motion.startTime() || end > motion.endTime())
    throw std::invalid_argument("the motion covers " + std::to_string(motion.startTime()) + " to " +
                                std::to_string(motion.endTime()) + " s; the run needs " +
                                std::to_string(plan.start_time) + " to " + std::to_string(end) + " s");
}

Vector6d motion_peak(const PlanSamples& samples) {
  Vector6d peak = Vector6d::Zero();
  PlanCursor cursor(samples, 1);
  MotionSample sample;
  for (size_t k = 0; k < samples.count(); ++k) {
    cursor.next(k, sample);
    peak = peak.cwiseMax(sample.pose.cwiseAbs());
  }
  return peak;
}

Status fit(const DualStageModel& m, const PlanSamples& samples, const ReferencePlan& plan, PlateReference& reference,
           double& failure_time) {
  reference = PlateReference{};
  // On the deck plate 1 is the ship's frame, at rest at the world origin,
  // and the motion is the ship's own: a scale left empty is 1, not fitted.
  const bool deck = m.mounting == Mounting::deck;
  reference.home1 = deck ? Vector6d::Zero() : Vector6d(dualHome(m, plan.plate2_goal).head<6>());
  reference.motion_peak = motion_peak(samples);
  const SampleCheck sample_check(m, plan, reference.home1);
  const auto check = [&](double s, size_t stride, bool conditioning) {
    return check_reference(samples, sample_check, scales_at(plan, s), stride, conditioning);
  };
  const bool fitted = !deck && (!plan.translation_scale || !plan.rotation_scale);
  const double cap = fitted && plan.scale_cap ? std::clamp(*plan.scale_cap, 0.0, 1.0) : 1.0;
  double scale = 1.0;
  Check c = check(1.0, 1, true);
  if (!c.status.ok() && fitted) {
    reference.full_scale_limit = c.status;
    reference.full_scale_limit_time = c.index * plan.period;
  }
  if (fitted && (cap < 1 || !c.status.ok())) {
    // The cap where the run's samples allow it, else the largest below.
    if (cap < 1) c = check(cap, 1, true);
    scale = cap;
    if (!c.status.ok()) {
      c = check(0.0, 1, true);
      if (c.status.ok()) {
        // Largest scale that keeps the strokes on every 10th sample, then
        // backed off until every sample passes every check; what sets it:
        // the first limit just above.
        double lo = largest_stroke_scale(samples, sample_check, plan, cap);
        FinalCheck last;
        while (!(last = check_reference_and_above(samples, sample_check, scales_at(plan, lo),
                                                  scales_at(plan, std::min(cap, lo * 1.001))))
                    .at.status.ok())
          lo *= 0.98;
        c = last.at;
        scale = lo;
        reference.scale_limit = last.above.status;
        reference.scale_limit_time = last.above.index * plan.period;
      }
    }
  }
  if (!c.status.ok()) {
    failure_time = c.index * plan.period;
    return c.status;
  }
  const Scales s = scales_at(plan, scale);
  reference.translation_scale = s.translations;
  reference.rotation_scale = s.rotations;
  return Status::success();
}

}  // namespace

Status fitPlateReference(const DualStageModel& m, const MotionSource& motion, const ReferencePlan& plan,
                         PlateReference& reference, double& failure_time, const PlanPoll& poll) {
  check_span(motion, plan);
  return fit(m, PlanSamples(motion, plan, sample_count(plan), poll, false), plan, reference, failure_time);
}

PoseMotion plateReferenceAt(const MotionSource& motion, const ReferencePlan& plan, const PlateReference& reference,
                            long k) {
  MotionSample s;
  motion.sample(plan.start_time + k * plan.period, s);
  return reference_at(s, reference.home1, scales_of(reference));
}

PlateReferenceStream::PlateReferenceStream(const MotionSource& motion, const ReferencePlan& plan,
                                           const PlateReference& reference)
    : reference_(reference), cursor_(std::make_unique<MotionCursor>(motion, plan.start_time, plan.period)) {}

PlateReferenceStream::~PlateReferenceStream() = default;

void PlateReferenceStream::next(PoseMotion& out) {
  MotionSample s;
  cursor_->next(s);
  out = reference_at(s, reference_.home1, scales_of(reference_));
}

Status planPlateReference(const DualStageModel& m, const MotionSource& motion, const ReferencePlan& plan,
                          PlateReference& reference, double& failure_time, const PlanPoll& poll) {
  check_span(motion, plan);
  PlanSamples samples(motion, plan, sample_count(plan), poll, true);
  const Status s = fit(m, samples, plan, reference, failure_time);
  if (!s.ok()) return s;
  const Scales scale = scales_of(reference);
  if (samples.held()) {
    // The held motion becomes the reference where it lies.
    reference.samples = samples.take();
    for (size_t k = 0; k < reference.samples.size(); ++k) {
      samples.poll(k);
      PoseMotion& r = reference.samples[k];
      r = reference_at({r.p, r.pd, r.pdd}, reference.home1, scale);
    }
    return s;
  }
  reference.samples.reserve(samples.count());
  PlanCursor cursor(samples, 1);
  MotionSample sample;
  for (size_t k = 0; k < samples.count(); ++k) {
    cursor.next(k, sample);
    reference.samples.push_back(reference_at(sample, reference.home1, scale));
  }
  return s;
}

Vector6d paperLawSag(const DualStageModel& m, const Vector12d& p, double kp1) {
  auto d = std::make_unique<DualStageData>();
  if (!computeCoupledModel(m, *d, p, Vector12d::Zero()).ok()) return Vector6d::Zero();
  RowMatrix6d Jd;
  Vector6d own;
  core::taskGravity(p.data(), m.lower.param.data(), Jd.data(), own.data());
  return (d->model.Pbar.head<6>() - own) / kp1;
}

}  // namespace gsp
