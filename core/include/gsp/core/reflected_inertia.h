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
template <typename real>
void legLengthBias(const real* p, const real* pd, const real* param, real* bias) {
  namespace layout = gen::layout;
  // R, w and, at p'' = 0, w' = E'(alpha', beta', gamma') and t'' = 0: the
  // frame motion every controller step computes anyway (one copy of the code
  // in a firmware's image).
  const FrameMotion<real> f =
      frameMotion(poseWithRate<real>(Eigen::Map<const Vec6<real>>(p), Eigen::Map<const Vec6<real>>(pd)));
  for (int i = 0; i < layout::kLegs; ++i) {
    const real* leg = param + layout::param_leg + i * layout::kLegStride;
    const Eigen::Map<const Vec3<real>> a(leg + layout::leg_a), b(leg + layout::leg_b);
    const Vec3<real> ra = f.T.R * a, wr = f.w.cross(ra);
    const Vec3<real> l = f.T.t + ra - b;
    const Vec3<real> ld = f.v + wr;
    const Vec3<real> ldd = f.w_dot.cross(ra) + f.w.cross(wr);
    const real d2 = l.squaredNorm(), d = std::sqrt(d2), ul = l.dot(ld);
    // u . l'' + (|l'|^2 - (u . l')^2) / d with u = l / d: one division.
    bias[i] = (l.dot(ldd) + ld.squaredNorm() - ul * ul / d2) / d;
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
