// An excitation trajectory for identification (docs/model.md section 13):
// a finite Fourier series per plate coordinate about a centre pose,
//   q_k(t) = c_k + sum_{l=1..H} a_kl sin(l w t) + b_kl (cos(l w t) - 1),
// w = 2 pi / period, with a_k1 and b_k1 fixed by the others so that the
// plate starts and ends each period at rest at c (q = c, q' = 0, q'' = 0):
// a machine can play it from standstill and repeat it without a jerk step.
#pragma once

#include "gsp/types.h"

#include <array>

namespace gsp {

struct FourierExcitation {
  static constexpr int kMaxHarmonics = 10;
  double period = 10.0;  // s
  int harmonics = 5;     // H, at most kMaxHarmonics
  Vector6d centre = Vector6d::Zero();
  // a_kl, b_kl for l >= 2 (index l - 2); a_k1, b_k1 follow from them.
  std::array<std::array<double, kMaxHarmonics - 1>, 6> a{}, b{};

  // The free coefficients in one vector (a then b per coordinate, l >= 2), 12 (H - 1) of them.
  int freeCoefficients() const { return 12 * (harmonics - 1); }
  void setFree(const double* x);
  void getFree(double* x) const;

  // The plate's pose, rate and acceleration at time t (any t: periodic).
  void sample(double t, Vector6d& p, Vector6d& pd, Vector6d& pdd) const;
};

}  // namespace gsp
