#include "mjcf_dual_stage.h"

#include "gsp/kinematics.h"

#include <Eigen/Geometry>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace gsp::peer {
namespace {

std::string num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string vec(const Eigen::Vector3d& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

std::string inertial(const BodyInertia& b) {
  const Eigen::Matrix3d& I = b.inertia;
  std::string s = "<inertial pos=\"" + vec(b.com) + "\" mass=\"" + num(b.mass) + "\" ";
  if (I.isDiagonal(0.0))
    s += "diaginertia=\"" + vec(I.diagonal()) + "\"/>";
  else
    s += "fullinertia=\"" + vec(I.diagonal()) + " " + num(I(0, 1)) + " " + num(I(0, 2)) + " " + num(I(1, 2)) + "\"/>";
  return s;
}

Vector18d homeJoints(const StageModel& s, const char* stage) {
  StageKinematics k;
  if (!inverseKinematics(s, s.home, Vector6d::Zero(), k).ok())
    throw std::invalid_argument(std::string("MJCF: no inverse kinematics at the home pose of ") + stage);
  return k.q;
}

// One stage's six legs, their base joints in the parent body's frame through
// `base` (the world for stage 1, the mount in plate 1 for stage 2).
void writeLegs(std::ostream& out, int stage, const StageModel& s, const Transform& base, const char* indent) {
  const Vector18d q = homeJoints(s, s.robot.name.c_str());
  for (int i = 0; i < kLegs; ++i) {
    const LegBodies& b = s.robot.legs[i];
    const double d = q[i], theta = q[6 + i], psi = q[12 + i];
    const Eigen::Matrix3d R_cross =
        base.R * rot(s.robot.joint_frame_angle[i], Eigen::Vector3d::UnitZ()) * rot(theta, Eigen::Vector3d::UnitX());
    const std::string leg = "s" + std::to_string(stage) + "_leg" + std::to_string(i + 1);
    const std::string in = indent;
    out << in << "<body name=\"" << leg << "_base_cross\" pos=\"" << vec(base.t + base.R * s.robot.base_joints[i])
        << "\" quat=\"" << quat(R_cross) << "\">\n"
        << in << "  <joint name=\"" << legJointName(stage, i + 1, "theta") << "\" type=\"hinge\" axis=\"1 0 0\" ref=\""
        << num(theta) << "\"/>\n"
        << in << "  " << inertial(b.base_cross) << "\n"
        << in << "  <body name=\"" << leg << "_cylinder\" quat=\"" << quat(rot(psi, Eigen::Vector3d::UnitY()))
        << "\">\n"
        << in << "    <joint name=\"" << legJointName(stage, i + 1, "psi") << "\" type=\"hinge\" axis=\"0 1 0\" ref=\""
        << num(psi) << "\"/>\n"
        << in << "    " << inertial(b.cylinder) << "\n"
        << in << "    <body name=\"" << leg << "_piston\" pos=\"0 0 " << num(d) << "\">\n"
        << in << "      <joint name=\"" << legJointName(stage, i + 1, "d") << "\" type=\"slide\" axis=\"0 0 1\" ref=\""
        << num(d) << "\" damping=\"" << num(s.leg_damping) << "\" armature=\"" << num(s.reflected_mass[i]) << "\"/>\n"
        << in << "      " << inertial(b.piston) << "\n"
        << in << "      <body name=\"" << leg << "_top_cross\">" << inertial(b.top_cross) << "</body>\n"
        << in << "    </body>\n"
        << in << "  </body>\n"
        << in << "</body>\n";
  }
}

void writePlateInertia(std::ostream& out, int stage, const StageModel& s) {
  out << "      " << inertial(s.robot.plate) << "\n";
  if (s.robot.payload.mass > 0)
    out << "      <body name=\"payload" << stage << "\">" << inertial(s.robot.payload) << "</body>\n";
}

void writeClosures(std::ostream& out, int stage, Closures closures) {
  const char* solimp = closures == Closures::stiffest ? " solimp=\"0.9999 0.9999 0.001\"" : "";
  for (int i = 1; i <= kLegs; ++i) {
    const std::string leg = "s" + std::to_string(stage) + "_leg" + std::to_string(i);
    out << "    <connect name=\"" << leg << "_top_joint\" body1=\"" << leg << "_piston\" body2=\"" << plateName(stage)
        << "\" anchor=\"0 0 0\"" << solimp << "/>\n";
  }
}

}  // namespace

std::string legJointName(int stage, int leg, const char* coordinate) {
  return "s" + std::to_string(stage) + "_leg" + std::to_string(leg) + "_" + coordinate;
}

std::string plateName(int stage) { return "plate" + std::to_string(stage); }

std::string mjcfDualStage(const DualStageModel& m, Closures closures) {
  const Transform T1 = poseTransform(m.lower.home);
  const Transform T2 = compose(compose(T1, m.mount), poseTransform(m.upper.home));
  std::ostringstream out;
  out << "<!-- Written by gsp (bench/peer/mjcf_dual_stage.cpp) from the robots " << m.lower.robot.name << " and "
      << m.upper.robot.name << ", at both stages' home poses. -->\n"
      << "<mujoco model=\"" << m.lower.robot.name << " carrying " << m.upper.robot.name << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option gravity=\"" << vec(m.lower.robot.gravity) << "\">\n"
      << "    <flag contact=\"disable\"/>\n"
      << "  </option>\n"
      << "  <worldbody>\n";
  writeLegs(out, 1, m.lower, Transform{}, "    ");
  out << "    <body name=\"" << plateName(1) << "\" pos=\"" << vec(T1.t) << "\" quat=\"" << quat(T1.R) << "\">\n"
      << "      <freejoint name=\"" << plateName(1) << "\"/>\n";
  writePlateInertia(out, 1, m.lower);
  writeLegs(out, 2, m.upper, m.mount, "      ");
  out << "    </body>\n"
      << "    <body name=\"" << plateName(2) << "\" pos=\"" << vec(T2.t) << "\" quat=\"" << quat(T2.R) << "\">\n"
      << "      <freejoint name=\"" << plateName(2) << "\"/>\n";
  writePlateInertia(out, 2, m.upper);
  out << "    </body>\n"
      << "  </worldbody>\n"
      << "  <equality>\n";
  writeClosures(out, 1, closures);
  writeClosures(out, 2, closures);
  out << "  </equality>\n"
      << "</mujoco>\n";
  return out.str();
}

}  // namespace gsp::peer
