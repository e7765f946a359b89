// Poses p = (x, y, z, alpha, beta, gamma) with R = Rx(alpha) Ry(beta) Rz(gamma)
// (docs/model.md section 3), their rates and accelerations, and rigid-body frame
// motion: the maths behind gsp/pose.h, on the scalar type.
#pragma once

#include "gsp/core/types.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace gsp::core {

template <typename real>
struct Transform {
  Mat3<real> R = Mat3<real>::Identity();
  Vec3<real> t = Vec3<real>::Zero();
};

// A pose with its first and second time derivatives.
template <typename real>
struct PoseMotion {
  Vec6<real> p = Vec6<real>::Zero(), pd = Vec6<real>::Zero(), pdd = Vec6<real>::Zero();
};

// A frame's motion as rigid-body quantities, all in the reference frame's
// axes: orientation and origin, angular velocity w, origin velocity v, and
// their derivatives.
template <typename real>
struct FrameMotion {
  Transform<real> T;
  Vec3<real> w = Vec3<real>::Zero(), v = Vec3<real>::Zero();
  Vec3<real> w_dot = Vec3<real>::Zero(), v_dot = Vec3<real>::Zero();
};

template <typename real>
PoseMotion<real> stillPose(const Vec6<real>& p) {
  return PoseMotion<real>{p, Vec6<real>::Zero(), Vec6<real>::Zero()};
}

template <typename real>
PoseMotion<real> poseWithRate(const Vec6<real>& p, const Vec6<real>& pd) {
  return PoseMotion<real>{p, pd, Vec6<real>::Zero()};
}

// The sines and cosines of a pose's angles, computed once: the rotation, the
// rate map and its derivative all use them (the trigonometric calls were the
// controller step's largest cost).
template <typename real>
struct AngleTrig {
  real sa, ca, sb, cb, sg, cg;
};

template <typename real>
AngleTrig<real> angleTrig(const Vec3<real>& a) {
  return {std::sin(a[0]), std::cos(a[0]), std::sin(a[1]), std::cos(a[1]), std::sin(a[2]), std::cos(a[2])};
}

// Rx(alpha) Ry(beta) Rz(gamma), multiplied out.
template <typename real>
Mat3<real> rotationXYZ(const AngleTrig<real>& t) {
  Mat3<real> R;
  R << t.cb * t.cg, -t.cb * t.sg, t.sb,                                                  //
      t.sa * t.sb * t.cg + t.ca * t.sg, t.ca * t.cg - t.sa * t.sb * t.sg, -t.sa * t.cb,  //
      t.sa * t.sg - t.ca * t.sb * t.cg, t.ca * t.sb * t.sg + t.sa * t.cg, t.ca * t.cb;
  return R;
}

template <typename real>
Mat3<real> rotationXYZ(const Vec3<real>& a) {
  return rotationXYZ(angleTrig(a));
}

// The angles of R, beta in [-pi/2, pi/2].
template <typename real>
Vec3<real> anglesXYZ(const Mat3<real>& R) {
  // R(0,2) = sin beta, R(1,2) = -sin alpha cos beta, R(2,2) = cos alpha cos beta,
  // R(0,1) = -cos beta sin gamma, R(0,0) = cos beta cos gamma.
  return {std::atan2(-R(1, 2), R(2, 2)), std::asin(std::clamp(R(0, 2), real(-1), real(1))),
          std::atan2(-R(0, 1), R(0, 0))};
}

template <typename real>
Transform<real> poseTransform(const Vec6<real>& p) {
  return {rotationXYZ<real>(Vec3<real>(p.template tail<3>())), p.template head<3>()};
}

template <typename real>
Vec6<real> poseOf(const Transform<real>& T) {
  Vec6<real> p;
  p << T.t, anglesXYZ(T.R);
  return p;
}

// a * b
// Angle (rad) of the rotation Ra^T Rb: the orientation error of docs/model.md section 10.
template <typename real>
real rotationAngle(const Mat3<real>& Ra, const Mat3<real>& Rb) {
  return Eigen::AngleAxis<real>(Ra.transpose() * Rb).angle();
}

template <typename real>
Transform<real> compose(const Transform<real>& a, const Transform<real>& b) {
  return {a.R * b.R, a.t + a.R * b.t};
}

template <typename real>
Transform<real> inverse(const Transform<real>& T) {
  return {T.R.transpose(), -(T.R.transpose() * T.t)};
}

// w = E(alpha, beta) (alpha', beta', gamma') for R = Rx Ry Rz, w in the
// reference axes: the columns are e_x, Rx e_y and Rx Ry e_z.
template <typename real>
Mat3<real> rateMap(const AngleTrig<real>& t) {
  Mat3<real> E;
  E << 1, 0, t.sb, 0, t.ca, -t.sa * t.cb, 0, t.sa, t.ca * t.cb;
  return E;
}

// dE/dt along the rates.
template <typename real>
Mat3<real> rateMapDot(const AngleTrig<real>& t, real ad, real bd) {
  Mat3<real> Ed;
  Ed << 0, 0, t.cb * bd, 0, -t.sa * ad, -t.ca * t.cb * ad + t.sa * t.sb * bd, 0, t.ca * ad,
      -t.sa * t.cb * ad - t.ca * t.sb * bd;
  return Ed;
}

// E^-1 w in closed form (det E = cos beta: singular only at beta = +-90 deg,
// the angles' own singularity).
template <typename real>
Vec3<real> angleRates(const AngleTrig<real>& t, const Vec3<real>& w) {
  const real gd = (t.ca * w[2] - t.sa * w[1]) / t.cb;
  return {w[0] - t.sb * gd, t.ca * w[1] + t.sa * w[2], gd};
}

template <typename real>
FrameMotion<real> frameMotion(const PoseMotion<real>& m) {
  FrameMotion<real> f;
  const AngleTrig<real> t = angleTrig<real>(m.p.template tail<3>());
  f.T = {rotationXYZ(t), m.p.template head<3>()};
  const Mat3<real> E = rateMap(t);
  f.v = m.pd.template head<3>();
  f.v_dot = m.pdd.template head<3>();
  f.w = E * m.pd.template tail<3>();
  f.w_dot = E * m.pdd.template tail<3>() + rateMapDot(t, m.pd[3], m.pd[4]) * m.pd.template tail<3>();
  return f;
}

template <typename real>
PoseMotion<real> poseMotion(const FrameMotion<real>& f) {
  PoseMotion<real> m;
  m.p = poseOf(f.T);
  const AngleTrig<real> t = angleTrig<real>(m.p.template tail<3>());
  m.pd << f.v, angleRates(t, f.w);
  m.pdd << f.v_dot, angleRates<real>(t, f.w_dot - rateMapDot(t, m.pd[3], m.pd[4]) * m.pd.template tail<3>());
  return m;
}

// The frame `L` (given relative to the moving frame `P`) seen from the
// reference frame of `P`.
template <typename real>
FrameMotion<real> composeMotion(const FrameMotion<real>& P, const FrameMotion<real>& L) {
  FrameMotion<real> f;
  f.T = compose(P.T, L.T);
  const Vec3<real> r = P.T.R * L.T.t, wl = P.T.R * L.w, vl = P.T.R * L.v;
  f.w = P.w + wl;
  f.v = P.v + P.w.cross(r) + vl;
  f.w_dot = P.w_dot + P.w.cross(wl) + P.T.R * L.w_dot;
  f.v_dot = P.v_dot + P.w_dot.cross(r) + P.w.cross(P.w.cross(r)) + real(2) * P.w.cross(vl) + P.T.R * L.v_dot;
  return f;
}

// The frame `A` (absolute) described relative to the moving frame `P`.
template <typename real>
FrameMotion<real> relativeMotion(const FrameMotion<real>& P, const FrameMotion<real>& A) {
  FrameMotion<real> L;
  const Mat3<real> Rt = P.T.R.transpose();
  L.T = compose(inverse(P.T), A.T);
  const Vec3<real> d = A.T.t - P.T.t, dw = A.w - P.w;
  L.w = Rt * dw;
  L.v = Rt * (A.v - P.v - P.w.cross(d));
  L.w_dot = Rt * (A.w_dot - P.w_dot - P.w.cross(dw));
  const Vec3<real> vl = P.T.R * L.v;
  L.v_dot = Rt * (A.v_dot - P.v_dot - P.w_dot.cross(d) - P.w.cross(P.w.cross(d)) - real(2) * P.w.cross(vl));
  return L;
}

// Stage 2's base frame (plate 1's frame composed with the constant mount).
template <typename real>
FrameMotion<real> mountedMotion(const FrameMotion<real>& plate1, const Transform<real>& mount) {
  FrameMotion<real> m;
  m.T = mount;
  return composeMotion(plate1, m);
}

}  // namespace gsp::core
