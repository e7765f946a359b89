// The deck tests' ship: a deck heaving and rolling as sines, and the M600
// on its aft deck.
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/pose.h"

#include <cmath>

namespace gsp::test {

// Heave `heave` sin(w t + heave_phase) (m) and roll `roll` sin(w t) (rad):
// plate 1's motion at tick time t.
struct Swell {
  double heave = 0, roll = 0, w = 0;
  double heave_phase = 0;
  PoseMotion at(double t) const {
    PoseMotion r;
    const double a = w * t + heave_phase;
    r.p[2] = heave * std::sin(a);
    r.pd[2] = heave * w * std::cos(a);
    r.pdd[2] = -heave * w * w * std::sin(a);
    r.p[3] = roll * std::sin(w * t);
    r.pd[3] = roll * w * std::cos(w * t);
    r.pdd[3] = -roll * w * w * std::sin(w * t);
    return r;
  }
};

// The M600's base 40 m aft of the motion reference point, 2 m to port, 6 m
// above it, turned 0.3 rad about z.
inline Transform aftDeck() {
  Transform t;
  t.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.t << -40, 2, 6;
  return t;
}

}  // namespace gsp::test
