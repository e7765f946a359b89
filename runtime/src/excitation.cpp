#include "gsp/excitation.h"

#include <cmath>

namespace gsp {

void FourierExcitation::setFree(const double* x) {
  const int n = harmonics - 1;
  for (int k = 0; k < 6; ++k)
    for (int l = 0; l < n; ++l) {
      a[k][l] = x[2 * n * k + l];
      b[k][l] = x[2 * n * k + n + l];
    }
}

void FourierExcitation::getFree(double* x) const {
  const int n = harmonics - 1;
  for (int k = 0; k < 6; ++k)
    for (int l = 0; l < n; ++l) {
      x[2 * n * k + l] = a[k][l];
      x[2 * n * k + n + l] = b[k][l];
    }
}

void FourierExcitation::sample(double t, Vector6d& p, Vector6d& pd, Vector6d& pdd) const {
  const double w = 2 * 3.14159265358979323846 / period;
  for (int k = 0; k < 6; ++k) {
    // q'(0) = w sum l a_l = 0 and q''(0) = -w^2 sum l^2 b_l = 0 fix a_1, b_1.
    double a1 = 0, b1 = 0;
    for (int l = 2; l <= harmonics; ++l) {
      a1 -= l * a[k][l - 2];
      b1 -= l * l * b[k][l - 2];
    }
    double q = centre[k], qd = 0, qdd = 0;
    for (int l = 1; l <= harmonics; ++l) {
      const double al = l == 1 ? a1 : a[k][l - 2], bl = l == 1 ? b1 : b[k][l - 2];
      const double lw = l * w, s = std::sin(lw * t), c = std::cos(lw * t);
      q += al * s + bl * (c - 1);
      qd += lw * (al * c - bl * s);
      qdd -= lw * lw * (al * s + bl * c);
    }
    p[k] = q;
    pd[k] = qd;
    pdd[k] = qdd;
  }
}

}  // namespace gsp
