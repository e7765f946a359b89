// 3-vectors and 3x3 matrices of GiNaC expressions, kept unexpanded so that
// derivatives stay small and the emitter's CSE can find the shared pieces.
#pragma once

#include <ginac/ginac.h>

#include <array>

namespace gsp::derive {

using GiNaC::ex;
using Vec3 = std::array<ex, 3>;
using Mat3 = std::array<Vec3, 3>;  // row-major: m[row][col]

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(const ex& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline Vec3 mul(const Mat3& m, const Vec3& v) { return {dot(m[0], v), dot(m[1], v), dot(m[2], v)}; }
inline Vec3 mul_transposed(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2], m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
          m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2]};
}
inline Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
inline Mat3 identity3() { return {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}; }
inline Vec3 zero3() { return {0, 0, 0}; }

enum class Axis { x, y, z };
inline Vec3 unit(Axis a) { return a == Axis::x ? Vec3{1, 0, 0} : a == Axis::y ? Vec3{0, 1, 0} : Vec3{0, 0, 1}; }
// Elementary rotation about a body axis, from the cosine and sine of its angle.
inline Mat3 rotation(Axis a, const ex& c, const ex& s) {
  switch (a) {
    case Axis::x: return {Vec3{1, 0, 0}, Vec3{0, c, -s}, Vec3{0, s, c}};
    case Axis::y: return {Vec3{c, 0, s}, Vec3{0, 1, 0}, Vec3{-s, 0, c}};
    default: return {Vec3{c, -s, 0}, Vec3{s, c, 0}, Vec3{0, 0, 1}};
  }
}

}  // namespace gsp::derive
