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

#if defined(__AVX512F__)
using NativePack = Pack<double, 8>;
#elif defined(__AVX__)
using NativePack = Pack<double, 4>;
#else
using NativePack = Pack<double, 2>;
#endif

}  // namespace gsp::simd
