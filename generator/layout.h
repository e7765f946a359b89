// Argument layouts of the stage kernels: which index of x and param is what.
// The generated header repeats these as constexpr values and comments, so the
// runtime and the generator share one definition.
#pragma once

#include <string>
#include <vector>

namespace gsp::derive::layout {

constexpr int kLegs = 6;

// Stage coordinates X (docs/model.md eq. 2-3): d_1..d_6, theta_1..theta_6,
// psi_1..psi_6, then the plate pose x, y, z, alpha, beta, gamma.
constexpr int kX = 24;
constexpr int kQ = 18;
constexpr int x_d = 0, x_theta = 6, x_psi = 12, x_plate = 18;
// Moving-base kernels prepend the base pose (the pose of the frame the stage
// stands on: plate 1's pose in the world for stage 2) to X.
constexpr int kBase = 6;
constexpr int kXMoving = kBase + kX;

// Inertial parameters of one body, about its frame's origin, in its axes.
constexpr int kInertial = 10;
constexpr int in_m = 0, in_h = 1, in_Ixx = 4, in_Iyy = 5, in_Izz = 6, in_Ixy = 7, in_Ixz = 8, in_Iyz = 9;

// Per-leg parameters.
constexpr int leg_b = 0;                              // base joint centre b_i, base frame (3)
constexpr int leg_cos_phi = 3;                        // cos and sin of the angle of the leg's joint frame
constexpr int leg_sin_phi = 4;                        //   about the base z axis (phi_b,i)
constexpr int leg_a = 5;                              // plate joint centre a_i, plate frame (3)
constexpr int leg_cross = 8;                          // base cross: frame (b_i, Rz(phi) Rx(theta))
constexpr int leg_cylinder = leg_cross + kInertial;   // cylinder: frame (b_i, R_leg)
constexpr int leg_piston = leg_cylinder + kInertial;  // piston and top cross: (c_i, R_leg)
constexpr int kLegStride = leg_piston + kInertial;    // 38

// Stage parameters.
constexpr int param_leg = 0;
constexpr int param_plate = kLegs * kLegStride;         // plate and payload, frame (O, R)
constexpr int param_gravity = param_plate + kInertial;  // gravity in the base frame (fixed-base kernels)
constexpr int param_gravity_world = param_gravity + 3;  // gravity in the world (moving-base kernels)
constexpr int param_mount_R = param_gravity_world + 3;  // mount rotation, row-major (moving-base kernels)
constexpr int param_mount_t = param_mount_R + 9;        // mount translation (moving-base kernels)
constexpr int kParam = param_mount_t + 3;               // 256

// Human-readable names of every index, for the generated header.
std::vector<std::string> x_names();
std::vector<std::string> x_moving_names();
std::vector<std::string> param_names();

}  // namespace gsp::derive::layout
