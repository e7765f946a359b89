// The paper's scenario (docs/model.md section 8): a ship's motion applied to plate
// 1 about its home, rotations 1:1 and translations scaled when needed so that
// both stages stay inside their strokes, with plate 2 held at a world goal.
#pragma once

#include "gsp/controller.h"
#include "gsp/motion_source.h"
#include "gsp/simulation.h"

#include <array>
#include <memory>
#include <cstddef>
#include <vector>

namespace gsp {

struct ReferencePlan {
  double duration = 60.0;   // s
  double period = 1e-3;     // sample spacing: the control period (s)
  double start_time = 0.0;  // time in the motion that t = 0 maps to (s)
  Vector6d plate2_goal = Vector6d(kPlate2Goal.data());
  bool scale_translations = true;  // false: a command outside the workspace is an error
  double stroke_margin = 0.1;      // fraction of each stroke the fit keeps free at both ends
  // Plate 1's static error under the paper's law on the coupled plant (the
  // M600's weight it does not compensate): plate 2's legs must also reach
  // their goal from plate 1 sagged by it. Zero to ignore.
  Vector6d plate1_sag = Vector6d::Zero();
};

// The most motion samples a plan holds while it fits (about 38 MB, 4.4 min at
// 1 kHz); a longer plan samples the motion again on each pass.
constexpr std::size_t kPlanSamplesHeld = std::size_t{1} << 18;

struct PlateReference {
  // Plate 1's reference, samples[k] at t = k * period: filled by
  // planPlateReference only; fitPlateReference leaves it empty.
  std::vector<PoseMotion> samples;
  Vector6d home1 = Vector6d::Zero();
  double translation_scale = 1.0;  // applied to the motion's x, y, z
};

// Fails with the first leg outside its (margin-reduced) stroke, naming the
// stage and the leg; `failure_time` is its time. With scaling on, that is
// when no scale keeps both stages inside (the rotations alone are too much).
// Throws std::invalid_argument when the motion does not cover the plan.
Status planPlateReference(const DualStageModel& m, const MotionSource& motion, const ReferencePlan& plan,
                          PlateReference& reference, double& failure_time);

// The same checks and fit (home1, translation_scale) without the samples;
// past kPlanSamplesHeld samples the motion is sampled again for each pass
// over it (a generated sea through ShipMotionSampler: within 1e-12 of each
// component's peak), so memory does not grow with the duration.
// PlateReferenceStream then gives the samples as a run goes.
Status fitPlateReference(const DualStageModel& m, const MotionSource& motion, const ReferencePlan& plan,
                         PlateReference& reference, double& failure_time);

// Sample k of a fitted reference (t = k * plan.period), equal to what
// planPlateReference stores as samples[k].
PoseMotion plateReferenceAt(const MotionSource& motion, const ReferencePlan& plan, const PlateReference& reference,
                            long k);

class ShipMotionSampler;

// A fitted reference sample by sample, in order (t = k * plan.period for
// k = 0, 1, ...), for a run too long to hold it: a generated sea through
// ShipMotionSampler (within 1e-12 of each component's peak of
// plateReferenceAt's samples, 3x faster), another motion through sample().
// The motion, the plan and the reference must outlive it.
class PlateReferenceStream {
 public:
  PlateReferenceStream(const MotionSource& motion, const ReferencePlan& plan, const PlateReference& reference);
  ~PlateReferenceStream();
  PlateReferenceStream(const PlateReferenceStream&) = delete;
  PlateReferenceStream& operator=(const PlateReferenceStream&) = delete;
  void next(PoseMotion& out);

 private:
  const MotionSource& motion_;
  const ReferencePlan& plan_;
  const PlateReference& reference_;
  std::unique_ptr<ShipMotionSampler> sampler_;
  long k_ = 0;
};

// The paper's law's static error of plate 1 at `p` on the coupled plant:
// K_P^-1 (Pbar_coupled - Pbar_own) over plate 1's rows.
Vector6d paperLawSag(const DualStageModel& m, const Vector12d& p, double kp1);

}  // namespace gsp
