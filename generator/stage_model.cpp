#include "stage_model.h"

namespace gsp::derive {

namespace L = layout;

StageSymbols make_stage_symbols() {
  StageSymbols s;
  const char* const pose[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
  for (int k = 0; k < 6; ++k)
    s.base.push_back(k < 3 ? make_length(std::string("base_") + pose[k]) : make_angle(std::string("base_") + pose[k]));
  for (int i = 1; i <= L::kLegs; ++i)
    s.X.push_back(make_length("d" + std::to_string(i)));
  for (int i = 1; i <= L::kLegs; ++i)
    s.X.push_back(make_angle("theta" + std::to_string(i)));
  for (int i = 1; i <= L::kLegs; ++i)
    s.X.push_back(make_angle("psi" + std::to_string(i)));
  for (int k = 0; k < 6; ++k)
    s.X.push_back(k < 3 ? make_length(pose[k]) : make_angle(pose[k]));
  const char* const twist[6] = {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"};
  for (int k = 0; k < 6; ++k)
    s.twist.push_back(make_speed(twist[k], k < 3 ? "m/s" : "rad/s"));
  for (int k = 0; k < L::kParam; ++k)
    s.param.push_back(symbol("param" + std::to_string(k)));
  const char* const joint[6] = {"joint_vx", "joint_vy", "joint_vz", "joint_wx", "joint_wy", "joint_wz"};
  for (int k = 0; k < 6; ++k)
    s.joint_twist.push_back(make_speed(joint[k], k < 3 ? "m/s" : "rad/s"));
  for (const char* g : {"joint_gx", "joint_gy", "joint_gz"})
    s.joint_gravity.emplace_back(g);
  return s;
}

Vec3 StageSymbols::vec(int offset) const { return {param[offset], param[offset + 1], param[offset + 2]}; }

InertialParameters StageSymbols::inertial(int offset) const {
  const auto p = [&](int k) -> ex { return param[offset + k]; };
  InertialParameters in;
  in.m = p(L::in_m);
  in.h = {p(L::in_h), p(L::in_h + 1), p(L::in_h + 2)};
  in.I = {Vec3{p(L::in_Ixx), p(L::in_Ixy), p(L::in_Ixz)}, Vec3{p(L::in_Ixy), p(L::in_Iyy), p(L::in_Iyz)},
          Vec3{p(L::in_Ixz), p(L::in_Iyz), p(L::in_Izz)}};
  return in;
}

namespace {

Vec3 coordinate_values(const Coordinate& a, const Coordinate& b, const Coordinate& c) {
  return {a.value, b.value, c.value};
}
Vec3 coordinate_rates(const Coordinate& a, const Coordinate& b, const Coordinate& c) {
  return {a.rate, b.rate, c.rate};
}

// Pose coordinates (x, y, z, alpha, beta, gamma) applied to a frame:
// translation along its axes, then R = Rx(alpha) Ry(beta) Rz(gamma).
RigidFrame posed(const RigidFrame& f, const std::vector<const Coordinate*>& pose) {
  return f.translated(coordinate_values(*pose[0], *pose[1], *pose[2]), coordinate_rates(*pose[0], *pose[1], *pose[2]))
      .rotated(Axis::x, *pose[3])
      .rotated(Axis::y, *pose[4])
      .rotated(Axis::z, *pose[5]);
}

RigidFrame posed_base(const StageSymbols& s, std::vector<const Coordinate*>& base_coords) {
  RigidFrame f;
  f.g = s.vec(L::param_gravity_world);
  for (const Coordinate& c : s.base)
    base_coords.push_back(&c);
  Mat3 mount_R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      mount_R[r][c] = s.param[L::param_mount_R + 3 * r + c];
  return posed(f, base_coords).translated(s.vec(L::param_mount_t), zero3()).rotated(mount_R);
}

// The frame the stage's base joints are given in; `base_coords` receives the
// generalized coordinates or speeds of its motion.
RigidFrame base_frame(const StageSymbols& s, BaseMotion motion, std::vector<const Coordinate*>& base_coords) {
  RigidFrame f;
  switch (motion) {
    case BaseMotion::fixed: f.g = s.vec(L::param_gravity); return f;
    case BaseMotion::pose: return posed_base(s, base_coords);
    case BaseMotion::twist:
      f.g = s.vec(L::param_gravity);
      for (const Coordinate& c : s.twist)
        base_coords.push_back(&c);
      f.v = {s.twist[0].rate, s.twist[1].rate, s.twist[2].rate};
      f.w = {s.twist[3].rate, s.twist[4].rate, s.twist[5].rate};
      return f;
  }
  return f;
}

// Leg i's cross, cylinder and piston from its joint frame (b_i, Rz(phi_i)).
struct LegBodies {
  Body cross, cylinder, piston;
};

LegBodies leg_bodies(const StageSymbols& s, int i, const RigidFrame& joint) {
  const Coordinate &d = s.d(i), &theta = s.theta(i), &psi = s.psi(i);
  const RigidFrame cross = joint.rotated(Axis::x, theta);
  const RigidFrame cylinder = cross.rotated(Axis::y, psi);
  const RigidFrame piston = cylinder.translated({0, 0, d.value}, {0, 0, d.rate});
  const int off = L::param_leg + i * L::kLegStride;
  return {Body{cross, s.inertial(off + L::leg_cross)}, Body{cylinder, s.inertial(off + L::leg_cylinder)},
          Body{piston, s.inertial(off + L::leg_piston)}};
}

}  // namespace

RigidFrame posed_base_frame(const StageSymbols& s) {
  std::vector<const Coordinate*> unused;
  return posed_base(s, unused);
}

StageModel build_stage(const StageSymbols& s, BaseMotion motion) {
  StageModel m;
  m.base_motion = motion;
  std::vector<const Coordinate*> base_coords;
  const RigidFrame base = base_frame(s, motion, base_coords);

  std::vector<const Coordinate*> plate_pose;
  plate_pose.reserve(6);
  for (int k = 0; k < 6; ++k)
    plate_pose.push_back(&s.plate(k));
  const RigidFrame plate = posed(base, plate_pose);
  m.plate.coords = base_coords;
  m.plate.coords.insert(m.plate.coords.end(), plate_pose.begin(), plate_pose.end());
  m.plate.bodies = {Body{plate, s.inertial(L::param_plate)}};
  m.plate_R = plate.R;
  m.plate_t = plate.o;

  for (int i = 0; i < L::kLegs; ++i) {
    const auto p = [&](int k) -> ex { return s.leg_param(i, k); };
    const RigidFrame joint = base.translated(s.vec(L::param_leg + i * L::kLegStride + L::leg_b), zero3())
                                 .rotated(Axis::z, p(L::leg_cos_phi), p(L::leg_sin_phi), 0);
    const LegBodies leg = leg_bodies(s, i, joint);
    BodyGroup& g = m.legs[i];
    g.coords = base_coords;
    g.coords.insert(g.coords.end(), {&s.d(i), &s.theta(i), &s.psi(i)});
    g.bodies = {leg.cross, leg.cylinder, leg.piston};

    const Mat3& leg_R = leg.cylinder.frame.R;
    m.leg_axis[i] = {leg_R[0][2], leg_R[1][2], leg_R[2][2]};
    m.closure[i] = leg.piston.frame.o - (plate.o + mul(plate.R, s.vec(L::param_leg + i * L::kLegStride + L::leg_a)));
    m.closure_coords[i] = {&s.d(i), &s.theta(i), &s.psi(i)};
    m.closure_coords[i].insert(m.closure_coords[i].end(), plate_pose.begin(), plate_pose.end());
  }
  return m;
}

BodyGroup joint_frame_leg(const StageSymbols& s) {
  RigidFrame joint;
  joint.v = {s.joint_twist[0].rate, s.joint_twist[1].rate, s.joint_twist[2].rate};
  joint.w = {s.joint_twist[3].rate, s.joint_twist[4].rate, s.joint_twist[5].rate};
  joint.g = {s.joint_gravity[0], s.joint_gravity[1], s.joint_gravity[2]};
  const LegBodies leg = leg_bodies(s, 0, joint);
  BodyGroup g;
  for (const Coordinate& c : s.joint_twist)
    g.coords.push_back(&c);
  g.coords.insert(g.coords.end(), {&s.d(0), &s.theta(0), &s.psi(0)});
  g.bodies = {leg.cross, leg.cylinder, leg.piston};
  return g;
}

}  // namespace gsp::derive
