#include "gsp/robot_file.h"

#include "gsp/closest_names.h"
#include "gsp/content_hash.h"

#include "embedded_robots.h"
#include "robot_validation.h"
#include "gsp/toml_table_reader.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"
#include "gsp/units.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace gsp {

namespace {

Eigen::Matrix3d inertia_tensor(const std::vector<double>& v) {
  Eigen::Matrix3d I = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
  if (v.size() == 6) {
    I(0, 1) = I(1, 0) = v[3];
    I(0, 2) = I(2, 0) = v[4];
    I(1, 2) = I(2, 1) = v[5];
  }
  return I;
}

// A body table; leg bodies may give one value per leg.
std::array<BodyInertia, kLegs> read_body(TomlTableReader t, bool per_leg_allowed) {
  std::array<BodyInertia, kLegs> b;
  const auto per_leg = [&](const std::string& key, auto read_one) {
    const toml::node& n = t.require(key);
    const toml::array* a = n.as_array();
    const bool is_list = a && a->size() == kLegs && (a->get(0)->is_array() || key == "mass");
    if (key == "mass" && a && !per_leg_allowed) t.fail(&n, key, "expected a number, got an array");
    if (is_list && per_leg_allowed) {
      for (int i = 0; i < kLegs; ++i)
        read_one(*a->get(i), key + "[" + std::to_string(i) + "]", b[i]);
    } else {
      for (int i = 0; i < kLegs; ++i)
        read_one(n, key, b[i]);
    }
  };
  per_leg("mass", [&](const toml::node& n, const std::string& k, BodyInertia& x) { x.mass = t.number(n, k); });
  per_leg("com", [&](const toml::node& n, const std::string& k, BodyInertia& x) { x.com = t.vector3(n, k); });
  per_leg("inertia", [&](const toml::node& n, const std::string& k, BodyInertia& x) {
    x.inertia = inertia_tensor(t.numbers(n, k, {3, 6}));
  });
  t.noUnknownKeys();
  return b;
}

void read_geometry(TomlTableReader g, RobotDescription& r) {
  const bool circles = g.find("base_radius") != nullptr;
  if (circles) {
    // docs/model.md section 2: base pairs at 0, 120, 240 deg, plate pairs at 60, 180, 300 deg.
    const double rb = g.number("base_radius"), rp = g.number("plate_radius");
    const double sb = g.number("base_offset") * kDegToRad, sp = g.number("plate_offset") * kDegToRad;
    if (rb <= 0) g.fail(g.find("base_radius"), "base_radius", "must be positive");
    if (rp <= 0) g.fail(g.find("plate_radius"), "plate_radius", "must be positive");
    for (int k = 0; k < 3; ++k) {
      const double base_pair = 120.0 * k * kDegToRad, plate_pair = (60.0 + 120.0 * k) * kDegToRad;
      const double phi_b[2] = {base_pair - sb, base_pair + sb};  // legs 6|1, 2|3, 4|5 share a pair
      const double phi_p[2] = {plate_pair - sp, plate_pair + sp};
      const int base_leg[2] = {(2 * k + 5) % 6, 2 * k};
      for (int j = 0; j < 2; ++j) {
        r.base_joints[base_leg[j]] = rb * Eigen::Vector3d(std::cos(phi_b[j]), std::sin(phi_b[j]), 0);
        r.plate_joints[2 * k + j] = rp * Eigen::Vector3d(std::cos(phi_p[j]), std::sin(phi_p[j]), 0);
      }
    }
  } else {
    const auto joints = [&](const std::string& key, std::array<Eigen::Vector3d, kLegs>& out) {
      const toml::node& n = g.require(key);
      const toml::array* a = n.as_array();
      if (!a || a->size() != kLegs) g.fail(&n, key, "expected an array of six [x, y, z] joint centres");
      for (int i = 0; i < kLegs; ++i)
        out[i] = g.vector3(*a->get(i), key + "[" + std::to_string(i) + "]");
    };
    joints("base_joints", r.base_joints);
    joints("plate_joints", r.plate_joints);
  }
  for (int i = 0; i < kLegs; ++i)
    r.joint_frame_angle[i] = std::atan2(r.base_joints[i].y(), r.base_joints[i].x());
  if (const toml::node* n = g.find("joint_frame_angles")) {
    const std::vector<double> v = g.numbers(*n, "joint_frame_angles", {6});
    for (int i = 0; i < kLegs; ++i)
      r.joint_frame_angle[i] = v[i] * kDegToRad;
  }
  g.noUnknownKeys();
}

// One [actuator] value: a number for all six legs or a list of six, each
// in its range (in the key's unit), refused at its own line.
struct ActuatorKey {
  const char* key;
  double LegActuator::*field;
  double lo, hi;
  bool lo_open;  // (lo, hi] rather than [lo, hi]
  const char* unit;
};

constexpr ActuatorKey kActuatorKeys[] = {
    {"rotor_inertia", &LegActuator::rotor_inertia, 0, 10, false, "kg m^2"},
    {"screw_lead", &LegActuator::screw_lead, 0, 1, true, "m"},
    {"viscous", &LegActuator::viscous, 0, 1e6, false, "N s/m"},
    {"coulomb", &LegActuator::coulomb, 0, 1e6, false, "N"},
    {"breakaway", &LegActuator::breakaway, 0, 1e6, false, "N"},
    {"stribeck_speed", &LegActuator::stribeck_speed, 0, 10, true, "m/s"},
    {"friction_band", &LegActuator::friction_band, 0, 1, true, "m/s"},
    {"force_bandwidth", &LegActuator::force_bandwidth, 0, 1e5, true, "Hz"},
    {"peak_force", &LegActuator::peak_force, 0, 1e8, true, "N"},
    {"rated_force", &LegActuator::rated_force, 0, 1e8, true, "N"},
    {"knee_speed", &LegActuator::knee_speed, 0, 100, false, "m/s"},
    {"no_load_speed", &LegActuator::no_load_speed, 0, 100, true, "m/s"},
};

std::string range_text(const ActuatorKey& k) {
  std::ostringstream os;
  os << (k.lo_open ? "(" : "[") << k.lo << ", " << k.hi << "] " << k.unit;
  return os.str();
}

void read_actuator(TomlTableReader t, RobotDescription& r) {
  r.has_actuators = true;
  std::map<std::string, const toml::node*> given;
  for (const ActuatorKey& k : kActuatorKeys) {
    const toml::node* n = t.find(k.key);
    if (!n) continue;
    given[k.key] = n;
    const toml::array* a = n->as_array();
    if (a && a->size() != kLegs)
      t.fail(n, k.key, "expected a number (all legs) or a list of six, got a list of " + std::to_string(a->size()));
    for (int i = 0; i < kLegs; ++i) {
      const std::string key = a ? std::string(k.key) + "[" + std::to_string(i) + "]" : std::string(k.key);
      const toml::node& one = a ? *a->get(static_cast<size_t>(i)) : *n;
      const double v = t.number(one, key);
      if (!(k.lo_open ? v > k.lo : v >= k.lo) || !(v <= k.hi)) {
        std::ostringstream os;
        os << "must be in " << range_text(k) << ", got " << v;
        t.fail(&one, key, os.str());
      }
      r.actuators[i].*k.field = v;
    }
  }
  // What the values mean together, at the key that breaks it.
  const auto has = [&](const char* key) { return given.count(key) != 0; };
  const auto node = [&](const char* key) -> const toml::node* { return has(key) ? given.at(key) : nullptr; };
  for (int i = 0; i < kLegs; ++i) {
    LegActuator& a = r.actuators[i];
    const std::string leg = " (leg " + std::to_string(i + 1) + ")";
    if (a.rotor_inertia > 0 && !(a.screw_lead > 0))
      t.fail(node("rotor_inertia"), "screw_lead",
             "is needed with rotor_inertia (the reflected mass is J (2 pi / lead)^2)");
    if (!has("breakaway")) a.breakaway = a.coulomb;
    if (a.breakaway < a.coulomb)
      t.fail(node("breakaway"), "breakaway",
             "must be at least coulomb (" + std::to_string(a.coulomb) + " N): the friction at rest" + leg);
    if (a.breakaway > a.coulomb && !(a.stribeck_speed > 0))
      t.fail(node("breakaway"), "stribeck_speed", "is needed when breakaway exceeds coulomb");
    if (has("knee_speed") && !has("no_load_speed"))
      t.fail(node("knee_speed"), "no_load_speed", "is needed with knee_speed");
    if (has("no_load_speed") && !has("peak_force"))
      t.fail(node("no_load_speed"), "peak_force", "is needed with no_load_speed (the curve falls from it)");
    if (has("no_load_speed") && !has("knee_speed")) a.knee_speed = 0;
    if (has("no_load_speed") && !(a.knee_speed < a.no_load_speed))
      t.fail(node("knee_speed") ? node("knee_speed") : node("no_load_speed"), "knee_speed",
             "must be below no_load_speed (" + std::to_string(a.no_load_speed) + " m/s)" + leg);
    if (has("rated_force") && has("peak_force") && a.rated_force > a.peak_force)
      t.fail(node("rated_force"), "rated_force",
             "must not exceed peak_force (" + std::to_string(a.peak_force) + " N)" + leg);
  }
  t.noUnknownKeys();
}

void read_robot(TomlTableReader& top, RobotDescription& r) {
  r.name = top.string("name");
  if (const toml::node* g = top.find("gravity")) r.gravity = top.vector3(*g, "gravity");
  read_geometry(top.table("geometry"), r);

  TomlTableReader legs = top.table("legs");
  r.leg_min = legs.number("length_min");
  r.leg_max = legs.number("length_max");
  r.leg_damping = legs.numberOr("damping", 0.0);
  r.force_limit = legs.numberOr("force_limit", r.force_limit);
  legs.noUnknownKeys();

  TomlTableReader bodies = top.table("bodies");
  const auto base_cross = read_body(bodies.table("base_cross"), true);
  const auto cylinder = read_body(bodies.table("cylinder"), true);
  const auto piston = read_body(bodies.table("piston"), true);
  const auto top_cross = read_body(bodies.table("top_cross"), true);
  r.plate = read_body(bodies.table("plate"), false)[0];
  bodies.noUnknownKeys();
  for (int i = 0; i < kLegs; ++i)
    r.legs[i] = {base_cross[i], cylinder[i], piston[i], top_cross[i]};

  if (auto payload = top.optionalTable("payload")) r.payload = read_body(*payload, false)[0];
  if (auto actuator = top.optionalTable("actuator")) read_actuator(*actuator, r);
  top.noUnknownKeys();
}

}  // namespace

RobotDescription parseRobotText(std::string_view text, const std::string& source_name,
                                const RobotFileOptions& options) {
  RobotDescription r;
  r.source = source_name;
  r.text_sha256 = sha256Text(text);
  readTomlText<RobotFileError>(text, source_name, [&](TomlTableReader& top) { read_robot(top, r); });
  validateRobot(r, options.strict_inertia);
  return r;
}

RobotDescription readRobotFile(const std::string& path, const RobotFileOptions& options) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxTextFileBytes, problem);
  // The path as messages show it: a NUL or a control byte in it visible, not the end of what().
  if (!text) throw RobotFileError(printable(path) + ": cannot read the robot file: " + problem);
  return parseRobotText(*text, printable(path), options);
}

RobotDescription checkedRobot(RobotDescription r, const RobotFileOptions& options) {
  r.warnings.clear();
  validateRobot(r, options.strict_inertia);
  return r;
}

RobotDescription withoutDrives(RobotDescription r) {
  r.actuators = {};
  r.has_actuators = false;
  return r;
}

bool namesARobotFile(const std::string& name_or_path) {
  const std::string& s = name_or_path;
  return s.find('/') != std::string::npos || (s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0);
}

std::vector<std::string> shippedRobotNames() {
  std::vector<std::string> names;
  for (const EmbeddedRobot& e : embeddedRobots())
    names.emplace_back(e.name);
  return names;
}

RobotDescription loadRobot(const std::string& name_or_path, const RobotFileOptions& options) {
  for (const EmbeddedRobot& e : embeddedRobots())
    if (name_or_path == e.name) return parseRobotText(e.text, std::string(e.name) + ".toml (built in)", options);
  const std::string& s = name_or_path;
  if (!namesARobotFile(s) && !std::filesystem::exists(s)) {
    std::string names;
    for (const std::string& n : shippedRobotNames())
      names += (names.empty() ? "" : ", ") + n;
    throw RobotFileError("no robot named \"" + s + "\": the shipped robots are " + names +
                         " (or give a robot file, a path ending in .toml)" + suggestion(s, shippedRobotNames()));
  }
  return readRobotFile(name_or_path, options);
}

}  // namespace gsp
