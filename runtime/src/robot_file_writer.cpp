#include "gsp/robot_file_writer.h"

#include "gsp/units.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace gsp {

namespace {

// A TOML basic string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += std::string("\\") + c;
    else if (u < 0x20 || u == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", u);
      out += escaped;
    } else
      out += c;
  }
  return out + "\"";
}

// The shortest text that reads back as v.
std::string number(double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  std::string s(buf, end);
  // TOML wants a float to look like one.
  if (s.find_first_of(".eE") == std::string::npos && s.find_first_of("ni") == std::string::npos) s += ".0";
  return s;
}

std::string vector3(const Eigen::Vector3d& v) {
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

std::string tensor(const Eigen::Matrix3d& I) {
  return "[" + number(I(0, 0)) + ", " + number(I(1, 1)) + ", " + number(I(2, 2)) + ", " + number(I(0, 1)) + ", " +
         number(I(0, 2)) + ", " + number(I(1, 2)) + "]";
}

template <class F>
std::string per_leg(F value) {
  std::string s = "[";
  for (int i = 0; i < kLegs; ++i)
    s += (i ? ", " : "") + value(i);
  return s + "]";
}

void body_table(std::ostringstream& out, const std::string& name, const BodyInertia& b) {
  out << "\n[" << name << "]\nmass = " << number(b.mass) << "\ncom = " << vector3(b.com)
      << "\ninertia = " << tensor(b.inertia) << "\n";
}

void leg_body_table(std::ostringstream& out, const std::string& name, const RobotDescription& r,
                    BodyInertia LegBodies::*body) {
  out << "\n[bodies." << name << "]\n";
  out << "mass = " << per_leg([&](int i) { return number((r.legs[i].*body).mass); }) << "\n";
  out << "com = " << per_leg([&](int i) { return vector3((r.legs[i].*body).com); }) << "\n";
  out << "inertia = " << per_leg([&](int i) { return tensor((r.legs[i].*body).inertia); }) << "\n";
}

}  // namespace

std::string robotFileText(const RobotDescription& r, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    out << (line.empty() ? "#" : "# " + line) << "\n";
  out << "#\n# Units: lengths m, angles deg, masses kg, inertia kg m^2, damping N s/m,\n"
         "# forces N, gravity m/s^2. Frames: docs/model.md section 1.\n\n";
  out << "name = " << quoted(r.name) << "\ngravity = " << vector3(r.gravity) << "\n";
  out << "\n[geometry]\nbase_joints = " << per_leg([&](int i) { return vector3(r.base_joints[i]); })
      << "\nplate_joints = " << per_leg([&](int i) { return vector3(r.plate_joints[i]); })
      << "\njoint_frame_angles = " << per_leg([&](int i) { return number(r.joint_frame_angle[i] / kDegToRad); })
      << "\n";
  out << "\n[legs]\nlength_min = " << number(r.leg_min) << "\nlength_max = " << number(r.leg_max)
      << "\ndamping = " << number(r.leg_damping) << "\n";
  if (std::isfinite(r.force_limit)) out << "force_limit = " << number(r.force_limit) << "\n";
  leg_body_table(out, "base_cross", r, &LegBodies::base_cross);
  leg_body_table(out, "cylinder", r, &LegBodies::cylinder);
  leg_body_table(out, "piston", r, &LegBodies::piston);
  leg_body_table(out, "top_cross", r, &LegBodies::top_cross);
  body_table(out, "bodies.plate", r.plate);
  if (r.payload.mass > 0) body_table(out, "payload", r.payload);
  if (r.has_actuators) {
    out << "\n[actuator]\n";
    // A key whose value has no meaning on every leg (zero or infinite where the reader takes it as absent) is left out.
    const auto key = [&](const char* name, double LegActuator::*field, bool zero_is_absent) {
      for (int i = 0; i < kLegs; ++i) {
        const double v = r.actuators[i].*field;
        if (!std::isfinite(v) || (zero_is_absent && v == 0)) return;
      }
      out << name << " = " << per_leg([&](int i) { return number(r.actuators[i].*field); }) << "\n";
    };
    key("rotor_inertia", &LegActuator::rotor_inertia, false);
    key("screw_lead", &LegActuator::screw_lead, true);
    key("viscous", &LegActuator::viscous, false);
    key("coulomb", &LegActuator::coulomb, false);
    key("breakaway", &LegActuator::breakaway, false);
    key("stribeck_speed", &LegActuator::stribeck_speed, true);
    key("friction_band", &LegActuator::friction_band, true);
    key("force_bandwidth", &LegActuator::force_bandwidth, true);
    key("peak_force", &LegActuator::peak_force, false);
    key("rated_force", &LegActuator::rated_force, false);
    key("knee_speed", &LegActuator::knee_speed, false);
    key("no_load_speed", &LegActuator::no_load_speed, false);
  }
  return out.str();
}

}  // namespace gsp
