#include "kinematics_commands.h"

#include "text_output.h"

#include "gsp/kinematics.h"
#include "gsp/pose.h"
#include "gsp/printable_text.h"
#include "gsp/robot_file.h"
#include "gsp/units.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace gsp::app {

using namespace gsp::studies;  // the words of poses and matrices

namespace {

struct Options {
  std::string robot = "E1500";
  std::vector<double> pose, legs, seed, base_pose, mount;
  bool degrees = false, joints = false, in_world = false;
};

StageModel load(const std::string& robot) {
  try {
    const RobotDescription r = loadRobot(robot);
    if (namesARobotFile(robot))  // the shipped robots' findings: gsp robot check
      for (const std::string& w : r.warnings)
        std::cerr << "warning: " << printable(w) << "\n";
    return makeStageModel(r);
  } catch (const RobotFileError& e) {
    throw CLI::ValidationError("--robot", e.what());
  }
}

Vector6d as_pose(const std::vector<double>& v, bool degrees) {
  Vector6d p = Eigen::Map<const Vector6d>(v.data());
  if (degrees) p.tail<3>() *= kDegToRad;
  return p;
}

void fail(const Status& s, const std::string& what) {
  std::cerr << "gsp: " << what << ": " << describe(s) << "\n";
  throw CLI::RuntimeError(3);
}

// Each leg's base and plate joint centres in the world, the stage's base
// frame B in the world: B b_i and B T(p) a_i (what the replay page draws),
// to 1e-12 m.
void print_joints(const StageModel& m, const Vector6d& p, const Transform& B) {
  const Transform P = compose(B, poseTransform(p));
  std::cout << "\njoints in the world (m), the base at " << poseText(poseOf(B)) << ":";
  for (int i = 0; i < kLegs; ++i) {
    const Eigen::Vector3d b = B.R * m.robot.base_joints[i] + B.t;
    const Eigen::Vector3d a = P.R * m.robot.plate_joints[i] + P.t;
    std::cout << fmt::format("\n  leg {} base {:.12f} {:.12f} {:.12f} plate {:.12f} {:.12f} {:.12f}", i + 1, b[0], b[1],
                             b[2], a[0], a[1], a[2]);
  }
}

// The stage's base frame in the world: --base-pose composed with --mount.
Transform base_frame(const Options& o) {
  const Vector6d base = o.base_pose.empty() ? Vector6d::Zero() : as_pose(o.base_pose, o.degrees);
  const Vector6d mount = o.mount.empty() ? Vector6d::Zero() : as_pose(o.mount, o.degrees);
  return compose(poseTransform(base), poseTransform(mount));
}

void run_ik(const Options& o) {
  const StageModel m = load(o.robot);
  Vector6d p = o.pose.empty() ? m.home : as_pose(o.pose, o.degrees);
  if (o.in_world) p = poseOf(compose(inverse(base_frame(o)), poseTransform(p)));
  StageKinematics k;
  if (Status s = inverseKinematics(m, p, Vector6d::Zero(), k); !s.ok())
    fail(s, fmt::format("{} inverse kinematics at the pose {}", m.robot.name, poseText(p)));
  std::cout << fmt::format("{} inverse kinematics at {}\n", m.robot.name, poseText(p));
  std::cout << legLengthText("leg lengths d", k.lengths, m.leg_min, m.leg_max);
  std::cout << "theta (deg):\n ";
  for (int i = 0; i < kLegs; ++i)
    std::cout << fmt::format(" {:>11.4f}", k.q[6 + i] / kDegToRad);
  std::cout << "\npsi (deg):\n ";
  for (int i = 0; i < kLegs; ++i)
    std::cout << fmt::format(" {:>11.4f}", k.q[12 + i] / kDegToRad);
  if (o.joints) print_joints(m, p, base_frame(o));
  std::cout << fmt::format("\ncond(J_d) = {:.4f} (limit {:.4g})\n", conditionNumber(k.Jd), m.max_condition);
  if (Status s = checkWorkspace(m, p); !s.ok())
    fail(s, fmt::format("the pose {} is outside {}'s workspace", poseText(p), m.robot.name));
  std::cout << "inside the workspace\n";
}

void run_fk(const Options& o) {
  const StageModel m = load(o.robot);
  const Vector6d d = Eigen::Map<const Vector6d>(o.legs.data());
  const Vector6d seed = o.seed.empty() ? m.home : as_pose(o.seed, o.degrees);
  ForwardKinematicsResult r;
  if (Status s = forwardKinematics(m, d, seed, r); !s.ok())
    fail(s, fmt::format("{} forward kinematics of the leg lengths ({:.6g}) from the seed {}", m.robot.name,
                        fmt::join(d.data(), d.data() + 6, ", "), poseText(seed)));
  std::cout << fmt::format("{} forward kinematics: {}\n", m.robot.name, poseText(r.p));
  std::cout << fmt::format("{} Newton iterations, largest leg-length residual {:.3g} m\n", r.iterations, r.residual);
}

}  // namespace

void addKinematicsCommands(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* ik = app.add_subcommand("ik", "Inverse kinematics: leg lengths (m) and leg angles of a plate pose.");
  ik->add_option("--robot", o->robot, "E1500, M600 or a robot file (TOML, a regular file of at most 16 MiB)")
      ->capture_default_str();
  ik->add_option("--pose", o->pose, "x y z (m) alpha beta gamma (rad, or deg with --deg); default: home")->expected(6);
  ik->add_flag("--deg", o->degrees, "angles in degrees");
  ik->add_flag("--joints", o->joints, "also each leg's joint centres in the world (m), the base at --base-pose");
  ik->add_option("--base-pose", o->base_pose,
                 "with --joints: the stage's base frame in the world, x y z alpha beta gamma (the upper stage's: plate "
                 "1 composed with the mount); default: the world")
      ->expected(6);
  ik->add_option("--mount", o->mount,
                 "with --joints: the base frame on --base-pose, x y z alpha beta gamma (on the deck: the lever arm, "
                 "0 0 0); default: none")
      ->expected(6);
  ik->add_flag("--pose-in-world", o->in_world,
               "--pose is the plate's pose in the world (the base at --base-pose and --mount), not in the base frame");
  ik->callback([o] { run_ik(*o); });

  auto* fk = app.add_subcommand("fk", "Forward kinematics: the plate pose from six leg lengths (m).");
  fk->add_option("--robot", o->robot, "E1500, M600 or a robot file (TOML, a regular file of at most 16 MiB)")
      ->capture_default_str();
  fk->add_option("--legs", o->legs, "d1 .. d6 (m)")->expected(6)->required();
  fk->add_option("--seed", o->seed, "starting pose x y z alpha beta gamma; default: home")->expected(6);
  fk->add_flag("--deg", o->degrees, "seed angles in degrees");
  fk->callback([o] { run_fk(*o); });
}

}  // namespace gsp::app
