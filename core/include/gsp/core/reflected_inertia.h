// The legs' drives as the reduced model sees them (docs/model.md section 5,
// "Leg drives"): each leg's motor rotor and ball screw spin with the leg's
// length rate, a mass m_r = J (2 pi / lead)^2 on the length coordinate
// d_i. Its kinetic energy 1/2 sum m_r,i d_i'^2 adds, through d' = J_d p'
// and d'' = J_d p'' + s_d,
//   Mbar    += J_d^T diag(m_r) J_d
//   Cbar p' += J_d^T diag(m_r) s_d
// to each stage's block (stage 2's legs depend on p2 alone, its base motion
// cancels in d2). s_d = J_d' p' comes from the leg vectors in closed form,
// not from the task_kinematics kernel (2,766 operations per stage).
#pragma once

#include "gsp/core/fast_kernels.h"
#include "gsp/core/pose_motion.h"
#include "gsp/core/types.h"

#include <gsp_kernels.h>

#include <cmath>

namespace gsp::core {

// s_d: each leg length's acceleration at p'' = 0 (m/s^2), for the plate at
// p with rates p' in its base frame. With l = t + R a - b, u = l / d and
// w = E(alpha, beta) (alpha', beta', gamma'):
//   l' = t' + w x R a,   l''|p''=0 = E'(alpha', beta', gamma') x R a + w x (w x R a),
//   d'' - J_d p'' = u . l''|p''=0 + (|l'|^2 - (u . l')^2) / d.
namespace detail {

// One leg's s_d from its joints a (plate) and b (base), or as many legs' as
// T has lanes (a SIMD pack): one formula for the scalar and the packed path.
template <typename T, typename real>
T legBias(const FrameMotion<real>& f, const T* a, const T* b) {
  using std::sqrt;  // a pack's own sqrt by argument-dependent lookup
  const auto cross = [](const T* x, const T* y, T* out) {
    out[0] = x[1] * y[2] - x[2] * y[1];
    out[1] = x[2] * y[0] - x[0] * y[2];
    out[2] = x[0] * y[1] - x[1] * y[0];
  };
  T w[3], wd[3], ra[3], wr[3], l[3], ld[3], ldd[3], t1[3], t2[3];
  for (int k = 0; k < 3; ++k) {
    w[k] = T(f.w[k]);
    wd[k] = T(f.w_dot[k]);
  }
  for (int r = 0; r < 3; ++r)
    ra[r] = T(f.T.R(r, 0)) * a[0] + T(f.T.R(r, 1)) * a[1] + T(f.T.R(r, 2)) * a[2];
  cross(w, ra, wr);
  cross(wd, ra, t1);
  cross(w, wr, t2);
  for (int k = 0; k < 3; ++k) {
    l[k] = T(f.T.t[k]) + ra[k] - b[k];
    ld[k] = T(f.v[k]) + wr[k];
    ldd[k] = t1[k] + t2[k];
  }
  const T d2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2], d = sqrt(d2);
  const T ul = l[0] * ld[0] + l[1] * ld[1] + l[2] * ld[2];
  // u . l'' + (|l'|^2 - (u . l')^2) / d with u = l / d: one division.
  return (l[0] * ldd[0] + l[1] * ldd[1] + l[2] * ldd[2] + (ld[0] * ld[0] + ld[1] * ld[1] + ld[2] * ld[2]) -
          ul * ul / d2) /
         d;
}

#if GSP_PACKED_KERNELS
// The legs in the SIMD lanes (the host's plant: a third of the time leg by
// leg); the last group's spare lanes repeat leg 0.
inline void legLengthBiasPacked(const FrameMotion<double>& f, const double* param, double* bias) {
  namespace layout = gen::layout;
  using P = KernelPack;
  for (int first = 0; first < layout::kLegs; first += P::lanes) {
    P a[3], b[3];
    for (int lane = 0; lane < P::lanes; ++lane) {
      const int i = first + lane < layout::kLegs ? first + lane : 0;
      const double* leg = param + layout::param_leg + i * layout::kLegStride;
      for (int k = 0; k < 3; ++k) {
        a[k].set_lane(lane, leg[layout::leg_a + k]);
        b[k].set_lane(lane, leg[layout::leg_b + k]);
      }
    }
    const P s = legBias<P>(f, a, b);
    for (int lane = 0; lane < P::lanes && first + lane < layout::kLegs; ++lane)
      bias[first + lane] = s.lane(lane);
  }
}
#endif

}  // namespace detail

template <typename real>
void legLengthBias(const real* p, const real* pd, const real* param, real* bias) {
  namespace layout = gen::layout;
  // R, w and, at p'' = 0, w' = E'(alpha', beta', gamma') and t'' = 0: the
  // frame motion every controller step computes anyway (one copy of the code
  // in a firmware's image).
  const FrameMotion<real> f =
      frameMotion(poseWithRate<real>(Eigen::Map<const Vec6<real>>(p), Eigen::Map<const Vec6<real>>(pd)));
#if GSP_PACKED_KERNELS
  if constexpr (kPacked<real>) {
    detail::legLengthBiasPacked(f, param, bias);
    return;
  }
#endif
  for (int i = 0; i < layout::kLegs; ++i) {
    const real* leg = param + layout::param_leg + i * layout::kLegStride;
    bias[i] = detail::legBias<real>(f, leg + layout::leg_a, leg + layout::leg_b);
  }
}

// Adds one stage's reflected inertia to its block of the reduced model,
// rows and columns from `at` (0: stage 1, 6: stage 2). Plain loops: with
// Eigen's unrolling off (the firmware) its products are calls per entry.
template <typename real, typename Matrix, typename Vector>
void addReflectedInertia(const real* reflected_mass, const RowMat6<real>& Jd, const real* p, const real* pd,
                         const real* param, int at, Matrix& Mbar, Vector& Cbar_pd) {
  real bias[6];
  legLengthBias(p, pd, param, bias);
  if constexpr (kPacked<real>) {
    // The host: Eigen's vectorised products, the lower triangle mirrored.
    const Eigen::Map<const Vec6<real>> mr(reflected_mass), s(bias);
    const RowMat6<real> JtM = Jd.transpose() * mr.asDiagonal();
    const Mat6<real> block = JtM * Jd;
    Cbar_pd.template segment<6>(at) += JtM * s;
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k <= j; ++k) {
        Mbar(at + j, at + k) += block(j, k);
        if (k != j) Mbar(at + k, at + j) += block(j, k);
      }
    return;
  }
  for (int j = 0; j < 6; ++j) {
    real c = 0;
    for (int i = 0; i < 6; ++i)
      c += Jd(i, j) * reflected_mass[i] * bias[i];
    Cbar_pd[at + j] += c;
    for (int k = 0; k <= j; ++k) {  // one triangle, mirrored: the block stays exactly symmetric
      real m = 0;
      for (int i = 0; i < 6; ++i)
        m += Jd(i, j) * reflected_mass[i] * Jd(i, k);
      Mbar(at + j, at + k) += m;
      if (k != j) Mbar(at + k, at + j) += m;
    }
  }
}

}  // namespace gsp::core
