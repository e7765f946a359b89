// The task-space kernels as the hot paths call them: through the generated
// SIMD-across-legs drivers (<kernel>_packed, several legs per instruction)
// where the target has double-precision vector units, the scalar kernels
// otherwise (the firmware's Cortex-M, float). Same arguments as the kernels.
#pragma once

#include <gsp_kernels.h>

#ifndef GSP_PACKED_KERNELS
#if defined(__SSE2__) || defined(__aarch64__)
#define GSP_PACKED_KERNELS 1
#else
#define GSP_PACKED_KERNELS 0
#endif
#endif

#if GSP_PACKED_KERNELS
#include "gsp/core/simd_pack.h"

#include <gsp_kernels_packed.h>
#endif

#include <type_traits>

namespace gsp::core {

#if GSP_PACKED_KERNELS
template <typename real>
constexpr bool kPacked = std::is_same_v<real, double>;
using KernelPack = simd::NativePack;
#else
template <typename real>
constexpr bool kPacked = false;
using KernelPack = void;
#endif

#if GSP_PACKED_KERNELS
#define GSP_FAST_KERNEL_CALL(kernel, ...)                  \
  do {                                                     \
    if constexpr (kPacked<real>)                           \
      gen::kernel##_packed<real, KernelPack>(__VA_ARGS__); \
    else                                                   \
      gen::kernel<real>(__VA_ARGS__);                      \
  } while (0)
#else
#define GSP_FAST_KERNEL_CALL(kernel, ...) gen::kernel<real>(__VA_ARGS__)
#endif

template <typename real>
inline void taskKinematics(const real* p, const real* pd, const real* param, real* lengths, real* trig, real* qd,
                           real* H, real* s) noexcept {
  GSP_FAST_KERNEL_CALL(task_kinematics, p, pd, param, lengths, trig, qd, H, s);
}

// Scalar: at 810 operations the packed driver's lane shuffling costs more
// than it saves (0.81x in bench_kernels on AVX-512).
template <typename real>
inline void taskJacobian(const real* p, const real* param, real* lengths, real* Jd) noexcept {
  gen::task_jacobian<real>(p, param, lengths, Jd);
}

template <typename real>
inline void taskGravity(const real* p, const real* param, real* Jd, real* Pbar) noexcept {
  GSP_FAST_KERNEL_CALL(task_gravity, p, param, Jd, Pbar);
}

template <typename real>
inline void taskSpace(const real* p, const real* pd, const real* param, real* Jd, real* Mbar, real* Cbar_pd, real* Pbar,
                      real* leg_bias) noexcept {
  GSP_FAST_KERNEL_CALL(task_space, p, pd, param, Jd, Mbar, Cbar_pd, Pbar, leg_bias);
}

template <typename real>
inline void movingTaskSpace(const real* p, const real* pd, const real* twist, const real* param, real* Jd, real* Mbar,
                            real* Cbar_pd, real* Pbar, real* leg_bias) noexcept {
  GSP_FAST_KERNEL_CALL(moving_task_space, p, pd, twist, param, Jd, Mbar, Cbar_pd, Pbar, leg_bias);
}

#undef GSP_FAST_KERNEL_CALL

}  // namespace gsp::core
