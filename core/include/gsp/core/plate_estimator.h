// State estimation of the plates (docs/model.md section 7, "Measurements and
// estimation") on the scalar type: the one implementation the simulation
// and the firmware run. Each of the 12 plate coordinates (plate 1's pose,
// plate 2's relative pose) has its own Kalman filter on a constant-
// acceleration model, x = (p, p', p''), driven by white jerk of spectral
// density q, measured in p with variance r and, where a sensor gives it (a
// motion reference unit's gyros, its heave rate), in p':
//
//   x_k+1 = F x_k + w,  F = [1 T T^2/2; 0 1 T; 0 0 1],
//   Q = q [T^5/20 T^4/8 T^3/6; T^4/8 T^3/3 T^2/2; T^3/6 T^2/2 T],
//   z_k = p_k + v,      var v = r    (and p'_k with its own).
//
// A sample's variance r is a measurement noise of density r T, so in
// steady state (the continuous limit) the filter measuring p alone has the
// poles of a third-order Butterworth at w_c = (q / (r T))^(1/6) rad/s: the
// tuning sets q = r T w_c^6 from the measurement's variance and a chosen
// corner. The estimate follows the measurement's polynomials up to degree 2
// without error, so from the measurement to the estimate the gain is 1 well
// below w_c, sqrt(5/2) at it and falls as w_c 2 / w above it. A measured
// rate only adds information: the same q, sequential scalar updates.
// A measurement `latency` s old is filtered at its own time and the
// estimate's position predicted to now with its rate, p + p' d; the rate
// and the acceleration are left as estimated. The acceleration estimate of
// a filter fast enough for the laws is mostly noise: carried over d into
// the rate it reaches the laws' K_D and made computed torque's error at 5
// ms twice the first-order prediction's (tests/sensing_test.cpp).
// Fixed-size arrays only: no heap, no Eigen decompositions.
#pragma once

#include "gsp/core/types.h"

#include <cmath>

namespace gsp::core {

// Per coordinate (plate 1's pose, then plate 2's relative pose).
template <typename real>
struct EstimatorTuning {
  real period = real(1e-3);                                              // s between measurements
  Vec12<real> latency = Vec12<real>::Zero();                             // s, the measurements' age
  Vec12<real> corner = Vec12<real>::Constant(real(314.15926535897932));  // rad/s, w_c (50 Hz)
  Vec12<real> variance = Vec12<real>::Constant(real(1e-12));             // r of p (m^2, rad^2)
  Vec12<real> rate_variance = Vec12<real>::Zero();                       // of p' (0: not measured)
};

// Per coordinate: the state (p, p', p'') at the last measurement's time and
// its covariance (upper triangle: 00, 01, 02, 11, 12, 22).
template <typename real>
struct PlateEstimator {
  real x[12][3];
  real P[12][6];
  bool started = false;
};

namespace detail {

// P <- F(T) P F(T)^T + q Q(T), x <- F(T) x, for one coordinate.
template <typename real>
void predictCoordinate(real T, real q, real* x, real* P) {
  const real h = T * T / 2;
  x[0] += T * x[1] + h * x[2];
  x[1] += T * x[2];
  const real p00 = P[0], p01 = P[1], p02 = P[2], p11 = P[3], p12 = P[4], p22 = P[5];
  // F P: rows r0 = P0 + T P1 + h P2, r1 = P1 + T P2, r2 = P2 (P symmetric).
  const real a00 = p00 + T * p01 + h * p02, a01 = p01 + T * p11 + h * p12, a02 = p02 + T * p12 + h * p22;
  const real a11 = p11 + T * p12, a12 = p12 + T * p22;
  // (F P) F^T: columns combine the same way.
  const real T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  P[0] = a00 + T * a01 + h * a02 + q * T5 / 20;
  P[1] = a01 + T * a02 + q * T4 / 8;
  P[2] = a02 + q * T3 / 6;
  P[3] = a11 + T * a12 + q * T3 / 3;
  P[4] = a12 + q * T2 / 2;
  P[5] = p22 + q * T;
}

// Where P(a, b) is in the upper triangle 00 01 02 11 12 22.
constexpr int triangleIndex(int a, int b) {
  if (a > b) return triangleIndex(b, a);
  return a == 0 ? b : a == 1 ? b + 2 : 5;
}

// The measurement z of component j (0: p, 1: p', 2: p'') with variance r.
template <typename real>
void updateComponent(int j, real z, real r, real* x, real* P) {
  const real c0 = P[triangleIndex(0, j)], c1 = P[triangleIndex(1, j)], c2 = P[triangleIndex(2, j)];  // column j
  const real s = P[triangleIndex(j, j)] + r;
  const real k0 = c0 / s, k1 = c1 / s, k2 = c2 / s;
  const real innovation = z - x[j];
  x[0] += k0 * innovation;
  x[1] += k1 * innovation;
  x[2] += k2 * innovation;
  // P <- P - K (row j of P).
  P[0] -= k0 * c0;
  P[1] -= k0 * c1;
  P[2] -= k0 * c2;
  P[3] -= k1 * c1;
  P[4] -= k1 * c2;
  P[5] -= k2 * c2;
}

// Coordinate i's measurements: p, and p' where measured.
template <typename real>
void updateCoordinate(const EstimatorTuning<real>& t, int i, real z, real zd, real* x, real* P) {
  updateComponent(0, z, t.variance[i], x, P);
  if (t.rate_variance[i] > 0) updateComponent(1, zd, t.rate_variance[i], x, P);
}

}  // namespace detail

// q = r T w_c^6 for coordinate i.
template <typename real>
real jerkDensity(const EstimatorTuning<real>& t, int i) {
  const real w3 = t.corner[i] * t.corner[i] * t.corner[i];
  return t.variance[i] * t.period * w3 * w3;
}

// Starts every coordinate at the first measurement `z` with the rates `zd`
// (zero: at rest) and the accelerations `zdd`, with the filter's steady-state covariance (400 periods of
// the recursion from a wide start, many times its time constant), so the
// first estimates are already as good as the filter claims.
template <typename real>
void startEstimator(const EstimatorTuning<real>& t, PlateEstimator<real>& e, const Vec12<real>& z,
                    const Vec12<real>& zd = Vec12<real>::Zero(), const Vec12<real>& zdd = Vec12<real>::Zero()) {
  for (int i = 0; i < 12; ++i) {
    real* x = e.x[i];
    real* P = e.P[i];
    const real q = jerkDensity(t, i);
    const real w = t.corner[i];
    P[0] = t.variance[i];
    P[1] = P[2] = P[4] = 0;
    P[3] = t.variance[i] * w * w;
    P[5] = t.variance[i] * w * w * w * w;
    x[0] = z[i];
    x[1] = zd[i];
    x[2] = zdd[i];
    for (int n = 0; n < 400; ++n) {
      real dummy[3] = {0, 0, 0};
      detail::predictCoordinate(t.period, q, dummy, P);
      detail::updateCoordinate(t, i, real(0), real(0), dummy, P);
    }
  }
  e.started = true;
}

// One period on, then the measurement: the poses z and, for the
// coordinates whose tuning says they are measured, the rates zd.
template <typename real>
void estimatorStep(const EstimatorTuning<real>& t, PlateEstimator<real>& e, const Vec12<real>& z,
                   const Vec12<real>& zd = Vec12<real>::Zero()) {
  for (int i = 0; i < 12; ++i) {
    detail::predictCoordinate(t.period, jerkDensity(t, i), e.x[i], e.P[i]);
    detail::updateCoordinate(t, i, z[i], zd[i], e.x[i], e.P[i]);
  }
}

// One period on without a measurement (one that could not be taken).
template <typename real>
void estimatorPredict(const EstimatorTuning<real>& t, PlateEstimator<real>& e) {
  for (int i = 0; i < 12; ++i)
    detail::predictCoordinate(t.period, jerkDensity(t, i), e.x[i], e.P[i]);
}

// The estimate now: the filtered position predicted over the latency with
// its rate (p + p' d), with (when `P_now` is given) its covariance
// G P G^T + q Q(d), G = [1 d 0; 0 1 0; 0 0 1], per coordinate the upper
// triangle.
template <typename real>
void estimateNow(const EstimatorTuning<real>& t, const PlateEstimator<real>& e, Vec12<real>& p, Vec12<real>& pd,
                 Vec12<real>& pdd, real (*P_now)[6] = nullptr) {
  for (int i = 0; i < 12; ++i) {
    real x[3] = {e.x[i][0], e.x[i][1], e.x[i][2]};
    real P[6] = {e.P[i][0], e.P[i][1], e.P[i][2], e.P[i][3], e.P[i][4], e.P[i][5]};
    if (t.latency[i] > 0) {
      const real d = t.latency[i];
      x[0] += d * x[1];
      if (!P_now) {
        p[i] = x[0];
        pd[i] = x[1];
        pdd[i] = x[2];
        continue;  // the covariance is not asked for: the firmware's tick
      }
      P[0] += 2 * d * P[1] + d * d * P[3];
      P[1] += d * P[3];
      P[2] += d * P[4];
      // The model's own uncertainty over d, as a prediction through F would add it.
      real none[3] = {0, 0, 0}, Qd[6] = {0, 0, 0, 0, 0, 0};
      detail::predictCoordinate(d, jerkDensity(t, i), none, Qd);
      for (int k = 0; k < 6; ++k)
        P[k] += Qd[k];
    }
    p[i] = x[0];
    pd[i] = x[1];
    pdd[i] = x[2];
    if (P_now)
      for (int k = 0; k < 6; ++k)
        P_now[i][k] = P[k];
  }
}

}  // namespace gsp::core
