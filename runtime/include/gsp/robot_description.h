// What a robot file states about one stage (docs/model.md sections 2 and 4), in SI
// units. Read from TOML by readRobotFile(); the built-in E1500 and M600 are
// the files under robots/.
#pragma once

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace gsp {

constexpr int kLegs = 6;

// A rigid body: mass, centre of mass and inertia tensor about the centre of
// mass, both in the body's own frame (docs/model.md section 4).
struct BodyInertia {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// The four bodies of one leg (docs/model.md section 4, frames there).
struct LegBodies {
  BodyInertia base_cross, cylinder, piston, top_cross;
};

// One leg's drive (docs/model.md section 5, "Leg drives"): a motor turning
// a ball screw, its friction on the leg's length rate and its force loop.
// The defaults are an ideal force source, the paper's leg.
struct LegActuator {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double rotor_inertia = 0;      // kg m^2: rotor, coupling and screw about the screw's axis
  double screw_lead = 0;         // m per turn
  double viscous = 0;            // N s/m
  double coulomb = 0;            // N
  double breakaway = 0;          // N: the friction at rest, Coulomb plus Stribeck (>= coulomb)
  double stribeck_speed = 0;     // m/s: the Stribeck term's decay speed
  double friction_band = 1e-3;   // m/s: the regularisation's band (tanh(v / band))
  double force_bandwidth = 0;    // Hz, the first-order force loop's corner; 0: the force follows at once
  double peak_force = kNone;     // N: the most the drive gives at low speed
  double rated_force = kNone;    // N: what it gives continuously (the run's rms is checked against it)
  double knee_speed = kNone;     // m/s: the peak force holds up to here,
  double no_load_speed = kNone;  // m/s: and falls linearly to zero here

  // m_r = J (2 pi / lead)^2 (kg).
  double reflectedMass() const {
    return screw_lead > 0
               ? rotor_inertia * (2 * 3.14159265358979323846 / screw_lead) * (2 * 3.14159265358979323846 / screw_lead)
               : 0.0;
  }
  bool hasFriction() const { return viscous > 0 || coulomb > 0 || breakaway > 0; }

  bool operator==(const LegActuator& o) const {
    return rotor_inertia == o.rotor_inertia && screw_lead == o.screw_lead && viscous == o.viscous &&
           coulomb == o.coulomb && breakaway == o.breakaway && stribeck_speed == o.stribeck_speed &&
           friction_band == o.friction_band && force_bandwidth == o.force_bandwidth && peak_force == o.peak_force &&
           rated_force == o.rated_force && knee_speed == o.knee_speed && no_load_speed == o.no_load_speed;
  }
  bool operator!=(const LegActuator& o) const { return !(*this == o); }
};

struct RobotDescription {
  std::string name;
  std::string source;       // file it was read from
  std::string text_sha256;  // of the text it was parsed from (content_hash.h)

  // Joint centres: b_i in the base frame, a_i in the plate frame (m), and the
  // angle phi_b,i of each leg's joint frame about the base z axis (rad).
  std::array<Eigen::Vector3d, kLegs> base_joints;
  std::array<Eigen::Vector3d, kLegs> plate_joints;
  std::array<double, kLegs> joint_frame_angle{};

  std::array<LegBodies, kLegs> legs;
  BodyInertia plate;
  BodyInertia payload;  // fixed to the plate, in plate axes; zero mass when absent

  double leg_min = 0, leg_max = 0;                               // distance between the joint centres (m)
  double leg_damping = 0;                                        // viscous, N s/m
  double force_limit = std::numeric_limits<double>::infinity();  // |U_i| (N)
  // Each leg's drive, from the [actuator] table; without one, ideal legs.
  std::array<LegActuator, kLegs> actuators{};
  bool has_actuators = false;
  Eigen::Vector3d gravity{0, 0, -9.81};  // in the base frame (m/s^2)

  std::vector<std::string> warnings;  // e.g. inertia tensors that no real body has
};

}  // namespace gsp
