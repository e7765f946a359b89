// The symbolic model of one stage (docs/model.md sections 1-5): its coordinates,
// parameters, bodies and loop-closure constraints, on a fixed base or on a
// moving base.
#pragma once

#include "coordinates.h"
#include "layout.h"
#include "rigid_frame.h"

#include <array>
#include <vector>

namespace gsp::derive {

// Every symbol of the derivation, created once in a fixed order.
struct StageSymbols {
  std::vector<Coordinate> base;   // 6: pose of the base in the world (moving-base kernels)
  std::vector<Coordinate> twist;  // 6: the base's twist (v, w) in its own axes (speeds only)
  std::vector<Coordinate> X;      // 24: d, theta, psi, plate pose
  std::vector<symbol> param;      // layout::kParam
  // A leg's view of the base motion in its joint frame (b_i, Rz(phi_i)): the
  // twist there and gravity in its axes (moving_task_space's leg helper).
  std::vector<Coordinate> joint_twist;  // 6
  std::vector<symbol> joint_gravity;    // 3

  const Coordinate& d(int leg) const { return X[layout::x_d + leg]; }
  const Coordinate& theta(int leg) const { return X[layout::x_theta + leg]; }
  const Coordinate& psi(int leg) const { return X[layout::x_psi + leg]; }
  const Coordinate& plate(int k) const { return X[layout::x_plate + k]; }
  const symbol& leg_param(int leg, int k) const { return param[layout::param_leg + leg * layout::kLegStride + k]; }
  InertialParameters inertial(int offset) const;
  Vec3 vec(int offset) const;
};

StageSymbols make_stage_symbols();

// The bodies of one group (a leg or the plate) and the coordinates they
// depend on: each leg's bodies depend on its own three coordinates (and the
// base pose when the base moves), which makes M block-structured.
struct BodyGroup {
  std::vector<const Coordinate*> coords;
  std::vector<Body> bodies;
};

// How the stage's base moves.
enum class BaseMotion {
  fixed,  // the base frame is inertial; gravity param_gravity in its axes
  pose,   // the base pose (x, y, z, alpha, beta, gamma in the world) is six extra
          // coordinates; world gravity and the mount apply
  twist,  // the base moves with the twist `StageSymbols::twist` (quasi-velocities in
          // its own axes); gravity param_gravity in its axes. The energies then do
          // not depend on the base pose at all.
};

struct StageModel {
  BaseMotion base_motion = BaseMotion::fixed;
  std::array<BodyGroup, layout::kLegs> legs;
  BodyGroup plate;
  // Loop closure f_i = b_i + d_i u_i - (t + R a_i) in the base frame (3 per leg).
  std::array<Vec3, layout::kLegs> closure;
  // Coordinates each leg's closure depends on: d_i, theta_i, psi_i, then the plate pose.
  std::array<std::vector<const Coordinate*>, layout::kLegs> closure_coords;
  // Plate orientation and position in the base frame, and the leg axes u_i.
  Mat3 plate_R;
  Vec3 plate_t;
  std::array<Vec3, layout::kLegs> leg_axis;
};

StageModel build_stage(const StageSymbols& s, BaseMotion base_motion);

// Leg 1's bodies over (joint twist, d, theta, psi) in its joint frame, which
// moves with StageSymbols::joint_twist under gravity joint_gravity: the leg's
// dynamics free of b_1 and phi_1.
BodyGroup joint_frame_leg(const StageSymbols& s);

// The frame of the base itself when its pose is coordinates (BaseMotion::pose):
// its velocities give the twist map of the base_twist kernel.
RigidFrame posed_base_frame(const StageSymbols& s);

}  // namespace gsp::derive
