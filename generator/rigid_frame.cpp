#include "rigid_frame.h"

namespace gsp::derive {

RigidFrame RigidFrame::rotated(Axis axis, const ex& c, const ex& s, const ex& rate) const {
  const Mat3 rot = rotation(axis, c, s);
  RigidFrame f = *this;
  f.R = mul(R, rot);
  f.w = mul_transposed(rot, w) + rate * unit(axis);
  f.v = mul_transposed(rot, v);
  f.g = mul_transposed(rot, g);
  return f;
}

RigidFrame RigidFrame::rotated(const Mat3& constant) const {
  RigidFrame f = *this;
  f.R = mul(R, constant);
  f.w = mul_transposed(constant, w);
  f.v = mul_transposed(constant, v);
  f.g = mul_transposed(constant, g);
  return f;
}

RigidFrame RigidFrame::translated(const Vec3& u, const Vec3& u_dot) const {
  RigidFrame f = *this;
  f.o = o + mul(R, u);
  f.v = v + cross(w, u) + u_dot;
  f.g_dot_o = g_dot_o + dot(g, u);
  return f;
}

ex kinetic_energy(const Body& b) {
  const RigidFrame& f = b.frame;
  const InertialParameters& p = b.inertia;
  return ex(1) / 2 * p.m * dot(f.v, f.v) + dot(f.v, cross(f.w, p.h)) + ex(1) / 2 * dot(f.w, mul(p.I, f.w));
}

ex potential_energy(const Body& b) { return -(b.inertia.m * b.frame.g_dot_o + dot(b.frame.g, b.inertia.h)); }

}  // namespace gsp::derive
