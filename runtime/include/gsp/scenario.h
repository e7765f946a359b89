// The paper's scenario (docs/model.md section 8): a ship's motion applied to plate
// 1 about its home, at full scale where both stages stay inside their
// strokes and scaled down where they would not, with plate 2 held at a
// world goal.
#pragma once

#include "gsp/controller.h"
#include "gsp/motion_source.h"
#include "gsp/simulation.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace gsp {

struct ReferencePlan {
  double duration = 60.0;   // s
  double period = 1e-3;     // sample spacing: the control period (s)
  double start_time = 0.0;  // time in the motion that t = 0 maps to (s)
  Vector6d plate2_goal = Vector6d(kPlate2Goal.data());
  // The scales of the motion's translations (x, y, z) and rotations (roll,
  // pitch, yaw) in plate 1's reference. One left empty is fitted: 1 when the
  // reference at full scale is feasible, otherwise the largest s in [0, 1]
  // at which it is (shared by both when both are fitted). Feasible: every
  // sample keeps both stages' legs inside their margin-reduced strokes and
  // J_d conditioned, the lower stage on the reference and the upper one
  // holding plate 2's goal. The motion and the robots alone decide it,
  // never a law's tracking. On the deck (DualStageModel::mounting) plate 1
  // is the ship's frame about the world origin, an empty scale is 1 and only
  // stage 2 is checked.
  std::optional<double> translation_scale, rotation_scale;
  double stroke_margin = 0.1;  // fraction of each stroke kept free at both ends
  // The most a fitted scale may be (both fitted): the sea state's own
  // reference (studies' seaStateScale), so runs of one sea state share it
  // whatever their duration; the run's samples may still lower it.
  std::optional<double> scale_cap;
  // What set the cap, for the reports: the leg (stage 1 or 2, leg 1..6)
  // whose most probable largest excursion over `duration` (s) at full
  // scale, `excursion` (m), exceeds its `room` (m) the most.
  struct CapSource {
    int stage = 0, leg = 0;
    double excursion = 0, room = 0, duration = 0;
  };
  std::optional<CapSource> scale_cap_source;
};

// The most motion samples a plan holds while it fits (about 38 MB, 4.4 min at
// 1 kHz); a longer plan samples the motion again on each pass.
constexpr std::size_t kPlanSamplesHeld = std::size_t{1} << 18;

struct PlateReference {
  // Plate 1's reference, samples[k] at t = k * period: filled by
  // planPlateReference only; fitPlateReference leaves it empty.
  std::vector<PoseMotion> samples;
  Vector6d home1 = Vector6d::Zero();
  double translation_scale = 1.0, rotation_scale = 1.0;  // applied to the motion's x, y, z and its angles
  // When a fitted scale is below 1: the first limit the full-scale
  // reference reaches, and its time (s); success otherwise.
  Status full_scale_limit;
  double full_scale_limit_time = 0;
  // When a fitted scale is below its cap (1 or plan.scale_cap): the first
  // limit the run's samples reach just above it (0.1 % more), which sets
  // it, and its time (s); success when the cap set the scale.
  Status scale_limit;
  double scale_limit_time = 0;
  // The motion's largest |component| over the plan at full scale (m, rad).
  Vector6d motion_peak = Vector6d::Zero();
};

// Called every few thousand samples while a plan is fitted or sampled (a
// day's plan takes minutes), so that a caller can stop it: whatever it
// throws leaves the planning. Empty: not called.
using PlanPoll = std::function<void()>;

// Fails with the first leg outside its (margin-reduced) stroke or the first
// ill-conditioned pose, naming the stage and the leg; `failure_time` is its
// time. That is when the scales the plan sets are infeasible, or when even
// zero for a fitted one is (with both fitted: plate 2's goal cannot be held
// over plate 1's home). Throws std::invalid_argument when the motion does
// not cover the plan.
Status planPlateReference(const DualStageModel& m, const MotionSource& motion, const ReferencePlan& plan,
                          PlateReference& reference, double& failure_time, const PlanPoll& poll = {});

// The same checks and fit (home1, the scales, the peaks) without the samples;
// past kPlanSamplesHeld samples the motion is sampled again for each pass
// over it, so memory does not grow with the duration.
// PlateReferenceStream then gives the samples as a run goes.
Status fitPlateReference(const DualStageModel& m, const MotionSource& motion, const ReferencePlan& plan,
                         PlateReference& reference, double& failure_time, const PlanPoll& poll = {});

// Sample k of a fitted reference (t = k * plan.period) at random: what
// planPlateReference stores as samples[k] within 1e-12 of each motion
// component's peak (those step through a generated sea with
// ShipMotionSampler).
PoseMotion plateReferenceAt(const MotionSource& motion, const ReferencePlan& plan, const PlateReference& reference,
                            long k);

class MotionCursor;

// A fitted reference sample by sample, in order (t = k * plan.period for
// k = 0, 1, ...), for a run too long to hold it: planPlateReference's
// samples bit for bit (a generated sea through ShipMotionSampler, another
// motion through sample()).
// The motion, the plan and the reference must outlive it.
class PlateReferenceStream {
 public:
  PlateReferenceStream(const MotionSource& motion, const ReferencePlan& plan, const PlateReference& reference);
  ~PlateReferenceStream();
  PlateReferenceStream(const PlateReferenceStream&) = delete;
  PlateReferenceStream& operator=(const PlateReferenceStream&) = delete;
  void next(PoseMotion& out);

 private:
  const PlateReference& reference_;
  std::unique_ptr<MotionCursor> cursor_;
};

// Stage 2's pose relative to its base that holds plate 2 at `goal` (world)
// over plate 1 at p1: what the plan checks and the screening linearises.
Vector6d upperStagePose(const DualStageModel& m, const Vector6d& p1, const Vector6d& goal);

// The paper's law's static error of plate 1 at `p` on the coupled plant:
// K_P^-1 (Pbar_coupled - Pbar_own) over plate 1's rows.
Vector6d paperLawSag(const DualStageModel& m, const Vector12d& p, double kp1);

}  // namespace gsp
