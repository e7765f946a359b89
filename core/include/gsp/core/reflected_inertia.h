// The legs' drives as the reduced model sees them (docs/model.md section 5,
// "Leg drives"): each leg's motor rotor and ball screw spin with the leg's
// length rate, a mass m_r = J (2 pi / lead)^2 on the length coordinate
// d_i. Its kinetic energy 1/2 sum m_r,i d_i'^2 adds, through d' = J_d p'
// and d'' = J_d p'' + s_d,
//   Mbar    += J_d^T diag(m_r) J_d
//   Cbar p' += J_d^T diag(m_r) s_d
// to each stage's block (stage 2's legs depend on p2 alone, its base motion
// cancels in d2). s_d is the d row of the legs' kinematic bias, which the
// task-space kernels output beside J_d (their leg_bias).
#pragma once

#include "gsp/core/fast_kernels.h"  // kPacked
#include "gsp/core/types.h"

namespace gsp::core {

// Adds one stage's reflected inertia to its block of the reduced model,
// rows and columns from `at` (0: stage 1, 6: stage 2), from its J_d and
// s_d. Plain loops: with Eigen's unrolling off (the firmware) its products
// are calls per entry.
template <typename real, typename Matrix, typename Vector>
void addReflectedInertia(const real* reflected_mass, const RowMat6<real>& Jd, const Vec6<real>& leg_bias, int at,
                         Matrix& Mbar, Vector& Cbar_pd) {
  if constexpr (kPacked<real>) {
    // The host: Eigen's vectorised products, the lower triangle mirrored.
    const Eigen::Map<const Vec6<real>> mr(reflected_mass);
    const RowMat6<real> JtM = Jd.transpose() * mr.asDiagonal();
    const Mat6<real> block = JtM * Jd;
    Cbar_pd.template segment<6>(at) += JtM * leg_bias;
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
      c += Jd(i, j) * reflected_mass[i] * leg_bias[i];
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
