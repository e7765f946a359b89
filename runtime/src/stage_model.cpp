#include "gsp/stage_model.h"

#include "gsp/core/coupled_model.h"

#include <cmath>
#include <stdexcept>

namespace gsp {

namespace {

void put(StageParameters& p, int offset, const std::array<double, layout::kInertial>& v) {
  for (int k = 0; k < layout::kInertial; ++k)
    p[offset + k] = v[k];
}

void put(StageParameters& p, int offset, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k)
    p[offset + k] = v[k];
}

std::array<double, layout::kInertial> sum(const std::array<double, layout::kInertial>& a,
                                          const std::array<double, layout::kInertial>& b) {
  std::array<double, layout::kInertial> s;
  for (int k = 0; k < layout::kInertial; ++k)
    s[k] = a[k] + b[k];
  return s;
}

// Height of the level pose whose legs are, on average, at mid-stroke.
double mid_stroke_height(const RobotDescription& r) {
  const double target = 0.5 * (r.leg_min + r.leg_max);
  double z = target;
  for (int it = 0; it < 50; ++it) {
    double mean = 0, slope = 0;
    for (int i = 0; i < kLegs; ++i) {
      const Eigen::Vector3d l = Eigen::Vector3d(0, 0, z) + r.plate_joints[i] - r.base_joints[i];
      mean += l.norm() / kLegs;
      slope += l.z() / l.norm() / kLegs;
    }
    const double step = (mean - target) / slope;
    z -= step;
    if (std::abs(step) < 1e-15 * target) return z;
  }
  throw std::invalid_argument(r.source + ": no level pose puts the legs at mid-stroke");
}

}  // namespace

std::array<double, layout::kInertial> inertialParameters(const BodyInertia& b) {
  const Eigen::Vector3d& c = b.com;
  const Eigen::Matrix3d I = b.inertia + b.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  std::array<double, layout::kInertial> v{};
  v[layout::in_m] = b.mass;
  for (int k = 0; k < 3; ++k)
    v[layout::in_h + k] = b.mass * c[k];
  v[layout::in_Ixx] = I(0, 0);
  v[layout::in_Iyy] = I(1, 1);
  v[layout::in_Izz] = I(2, 2);
  v[layout::in_Ixy] = I(0, 1);
  v[layout::in_Ixz] = I(0, 2);
  v[layout::in_Iyz] = I(1, 2);
  return v;
}

void setBaseGravity(StageParameters& param, const Eigen::Vector3d& g_base) {
  core::setBaseGravity(param.data(), g_base);
}

void setMount(StageParameters& param, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  core::setMount(param.data(), core::Transform<double>{R, t});
}

bool StageModel::hasReflectedInertia() const {
  for (double m_r : reflected_mass)
    if (m_r > 0) return true;
  return false;
}

StageModel makeStageModel(const RobotDescription& robot) {
  StageModel m;
  m.robot = robot;
  StageParameters& p = m.param;
  for (int i = 0; i < kLegs; ++i) {
    const int off = layout::param_leg + i * layout::kLegStride;
    const LegBodies& legs = robot.legs[i];
    put(p, off + layout::leg_b, robot.base_joints[i]);
    p[off + layout::leg_cos_phi] = std::cos(robot.joint_frame_angle[i]);
    p[off + layout::leg_sin_phi] = std::sin(robot.joint_frame_angle[i]);
    put(p, off + layout::leg_a, robot.plate_joints[i]);
    put(p, off + layout::leg_cross, inertialParameters(legs.base_cross));
    put(p, off + layout::leg_cylinder, inertialParameters(legs.cylinder));
    // The top cross is fixed to the piston at the top joint (docs/model.md section 4).
    put(p, off + layout::leg_piston, sum(inertialParameters(legs.piston), inertialParameters(legs.top_cross)));
  }
  put(p, layout::param_plate, sum(inertialParameters(robot.plate), inertialParameters(robot.payload)));
  setBaseGravity(p, robot.gravity);
  put(p, layout::param_gravity_world, robot.gravity);
  setMount(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());

  m.leg_min = robot.leg_min;
  m.leg_max = robot.leg_max;
  m.leg_damping = robot.leg_damping;
  m.force_limit = robot.force_limit;
  for (int i = 0; i < kLegs; ++i)
    m.reflected_mass[i] = robot.actuators[i].reflectedMass();
  m.home[2] = mid_stroke_height(robot);
  return m;
}

}  // namespace gsp
