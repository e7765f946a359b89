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
  using std::cos;
  using std::sin;
  using std::sqrt;
  const real sa = sin(p[3]), ca = cos(p[3]), sb = sin(p[4]), cb = cos(p[4]), sg = sin(p[5]), cg = cos(p[5]);
  Mat3<real> R;
  R << cb * cg, -cb * sg, sb, sa * sb * cg + ca * sg, ca * cg - sa * sb * sg, -sa * cb, sa * sg - ca * sb * cg,
      ca * sb * sg + sa * cg, ca * cb;
  const real ad = pd[3], bd = pd[4], gd = pd[5];
  const Vec3<real> w(ad + sb * gd, ca * bd - sa * cb * gd, sa * bd + ca * cb * gd);
  const Vec3<real> w_bias(cb * bd * gd, -sa * ad * bd + (-ca * cb * ad + sa * sb * bd) * gd,
                          ca * ad * bd + (-sa * cb * ad - ca * sb * bd) * gd);
  const Vec3<real> t(p[0], p[1], p[2]), td(pd[0], pd[1], pd[2]);
  for (int i = 0; i < layout::kLegs; ++i) {
    const real* leg = param + layout::param_leg + i * layout::kLegStride;
    const Vec3<real> a(leg[layout::leg_a], leg[layout::leg_a + 1], leg[layout::leg_a + 2]);
    const Vec3<real> b(leg[layout::leg_b], leg[layout::leg_b + 1], leg[layout::leg_b + 2]);
    const Vec3<real> ra = R * a, wr = w.cross(ra);
    const Vec3<real> l = t + ra - b;
    const Vec3<real> ld = td + wr;
    const Vec3<real> ldd = w_bias.cross(ra) + w.cross(wr);
    const real d2 = l.squaredNorm(), d = sqrt(d2), ul = l.dot(ld);
    // u . l'' + (|l'|^2 - (u . l')^2) / d with u = l / d: one division.
    bias[i] = (l.dot(ldd) + ld.squaredNorm() - ul * ul / d2) / d;
  }
}

// Adds one stage's reflected inertia to its block of the reduced model,
// rows and columns from `at` (0: stage 1, 6: stage 2).
template <typename real, typename Matrix, typename Vector>
void addReflectedInertia(const real* reflected_mass, const RowMat6<real>& Jd, const real* p, const real* pd,
                         const real* param, int at, Matrix& Mbar, Vector& Cbar_pd) {
  Vec6<real> bias;
  legLengthBias(p, pd, param, bias.data());
  const Eigen::Map<const Vec6<real>> m_r(reflected_mass);
  const RowMat6<real> weighted = m_r.asDiagonal() * Jd;  // diag(m_r) J_d
  Mbar.template block<6, 6>(at, at).noalias() += Jd.transpose() * weighted;
  Cbar_pd.template segment<6>(at).noalias() += weighted.transpose() * bias;
}

}  // namespace gsp::core
