// A pack of N numbers with lane-wise arithmetic: the scalar type of the
// generated <kernel>_packed drivers, which compute Pack::lanes legs at once.
// GCC/Clang vector extensions map it to SSE2, AVX or AVX-512 as the build's
// target allows (-march); NativePack has as many double lanes as the
// target's widest vectors.
#pragma once

#include <cmath>

#if defined(__AVX512F__) || defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gsp::simd {

template <typename T, int N>
struct VectorOf;
template <>
struct VectorOf<double, 2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct VectorOf<double, 4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct VectorOf<double, 8> {
  typedef double type __attribute__((vector_size(64)));
};
template <>
struct VectorOf<float, 4> {
  typedef float type __attribute__((vector_size(16)));
};
template <>
struct VectorOf<float, 8> {
  typedef float type __attribute__((vector_size(32)));
};

template <typename T, int N>
struct Pack {
  using V = typename VectorOf<T, N>::type;
  static constexpr int lanes = N;
  V v;

  Pack() = default;
  Pack(T x) : v(V{} + x) {}  // broadcast
  static Pack of(V x) {
    Pack p;
    p.v = x;
    return p;
  }
  T lane(int i) const { return v[i]; }
  void set_lane(int i, T x) { v[i] = x; }

  friend Pack operator+(Pack a, Pack b) { return of(a.v + b.v); }
  friend Pack operator-(Pack a, Pack b) { return of(a.v - b.v); }
  friend Pack operator*(Pack a, Pack b) { return of(a.v * b.v); }
  friend Pack operator/(Pack a, Pack b) { return of(a.v / b.v); }
  friend Pack operator-(Pack a) { return of(-a.v); }
  Pack& operator+=(Pack b) {
    v += b.v;
    return *this;
  }

  // Lane-wise square root: the target's vector instruction where there is one.
  friend Pack sqrt(Pack a) {
#if defined(__AVX512F__)
    // The masked form: _mm512_sqrt_pd's undefined pass-through trips GCC 12's
    // -Wuninitialized.
    if constexpr (sizeof(V) == 64 && sizeof(T) == 8)
      return of(V(_mm512_mask_sqrt_pd(__m512d(a.v), __mmask8(0xFF), __m512d(a.v))));
#endif
#if defined(__AVX__)
    if constexpr (sizeof(V) == 32 && sizeof(T) == 8) return of(V(_mm256_sqrt_pd(__m256d(a.v))));
#endif
#if defined(__SSE2__)
    if constexpr (sizeof(V) == 16 && sizeof(T) == 8) return of(V(_mm_sqrt_pd(__m128d(a.v))));
#endif
    Pack r;
    for (int i = 0; i < N; ++i)
      r.v[i] = std::sqrt(a.v[i]);
    return r;
  }
};

namespace detail {

// r[i] lane j <-> r[j] lane i: an 8 x 8 (4 x 4) transpose in registers,
// three (two) rounds of pairwise shuffles. This and the two below are
// always inlined: called, their arrays would go through memory.
template <typename V>
__attribute__((always_inline)) inline void transpose(V (&r)[8]) {
  V a[8], b[8];
  for (int j = 0; j < 8; j += 2) {
    a[j] = __builtin_shufflevector(r[j], r[j + 1], 0, 8, 2, 10, 4, 12, 6, 14);
    a[j + 1] = __builtin_shufflevector(r[j], r[j + 1], 1, 9, 3, 11, 5, 13, 7, 15);
  }
  for (int j = 0; j < 8; j += 4)
    for (int h = 0; h < 2; ++h) {
      b[j + h] = __builtin_shufflevector(a[j + h], a[j + h + 2], 0, 1, 8, 9, 4, 5, 12, 13);
      b[j + h + 2] = __builtin_shufflevector(a[j + h], a[j + h + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    }
  for (int h = 0; h < 4; ++h) {
    r[h] = __builtin_shufflevector(b[h], b[h + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    r[h + 4] = __builtin_shufflevector(b[h], b[h + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}

template <typename V>
__attribute__((always_inline)) inline void transpose(V (&r)[4]) {
  V a[4];
  for (int j = 0; j < 4; j += 2) {
    a[j] = __builtin_shufflevector(r[j], r[j + 1], 0, 4, 2, 6);
    a[j + 1] = __builtin_shufflevector(r[j], r[j + 1], 1, 5, 3, 7);
  }
  for (int h = 0; h < 2; ++h) {
    r[h] = __builtin_shufflevector(a[h], a[h + 2], 0, 1, 4, 5);
    r[h + 2] = __builtin_shufflevector(a[h], a[h + 2], 2, 3, 6, 7);
  }
}

}  // namespace detail

// out[k] += in[k].lane(0) + in[k].lane(1) + ... + in[k].lane(valid - 1) for
// k < count, each sum in lane order (the rounding of adding lane by lane):
// the generated drivers' sum of the legs' contributions. N entries at a
// time through a transpose, one vector add per lane for N scalar ones.
template <typename T, int N>
__attribute__((always_inline)) inline void add_lanes(const Pack<T, N>* in, int count, int valid, T* out) {
  using V = typename Pack<T, N>::V;
  int k = 0;
  if constexpr (N == 4 || N == 8) {
    for (; k + N <= count; k += N) {
      V r[N];
      for (int j = 0; j < N; ++j)
        r[j] = in[k + j].v;
      detail::transpose(r);
      V sum;
      __builtin_memcpy(&sum, out + k, sizeof sum);
      for (int lane = 0; lane < valid; ++lane)
        sum += r[lane];
      __builtin_memcpy(out + k, &sum, sizeof sum);
    }
  }
  for (; k < count; ++k) {
    T sum = out[k];
    for (int lane = 0; lane < valid; ++lane)
      sum += in[k].v[lane];
    out[k] = sum;
  }
}

// out[k].lane(j) = rows[j][k] for k < count: each lane's numbers from its
// own row (a leg's parameters), N entries at a time through a transpose.
template <typename T, int N>
__attribute__((always_inline)) inline void load_lanes(const T* const (&rows)[N], int count, Pack<T, N>* out) {
  using V = typename Pack<T, N>::V;
  int k = 0;
  if constexpr (N == 4 || N == 8) {
    for (; k + N <= count; k += N) {
      V r[N];
      for (int j = 0; j < N; ++j)
        __builtin_memcpy(&r[j], rows[j] + k, sizeof r[j]);
      detail::transpose(r);
      for (int j = 0; j < N; ++j)
        out[k + j].v = r[j];
    }
  }
  for (; k < count; ++k)
    for (int j = 0; j < N; ++j)
      out[k].v[j] = rows[j][k];
}

#if defined(__AVX512F__)
using NativePack = Pack<double, 8>;
#elif defined(__AVX__)
using NativePack = Pack<double, 4>;
#else
using NativePack = Pack<double, 2>;
#endif

}  // namespace gsp::simd
