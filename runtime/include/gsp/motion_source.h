// What drives the lower plate: a ship's motion, generated (ship_motion.h) or
// recorded (motion_csv.h), sampled through one small interface.
#pragma once

#include "gsp/types.h"

namespace gsp {

// The six motion components of the ship frame (x, y, z in m; roll, pitch,
// yaw in rad; ship_motion.h defines the axes) and their first and second time
// derivatives. `rate` is d(pose)/dt component by component, not the angular
// velocity; to first order in the small angles of linear ship motion the two
// agree, and the angles are the pose's (alpha, beta, gamma) of docs/model.md.
struct MotionSample {
  Vector6d pose = Vector6d::Zero();
  Vector6d rate = Vector6d::Zero();   // m/s and rad/s
  Vector6d accel = Vector6d::Zero();  // m/s^2 and rad/s^2
};

// A motion that can be sampled at any time in [startTime(), endTime()] (s).
// sample() allocates nothing. One virtual call per sample; code that holds a
// concrete (final) source calls it directly.
class MotionSource {
 public:
  virtual ~MotionSource() = default;
  virtual double startTime() const = 0;
  virtual double endTime() const = 0;
  // Precondition: t in [startTime(), endTime()]; a recorded motion throws
  // std::out_of_range otherwise, so check the span of a run before it starts.
  virtual void sample(double t, MotionSample& out) const = 0;
};

}  // namespace gsp
