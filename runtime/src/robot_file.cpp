#include "gsp/robot_file.h"

#include "embedded_robots.h"
#include "robot_validation.h"

#include "gsp/units.h"

#include <toml++/toml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <variant>

namespace gsp {

namespace {

// A TOML table being read: reports unknown keys, missing keys and wrong types
// with the file, line and dotted key.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string file, std::string path)
      : t_(t), file_(std::move(file)), path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& problem) const {
    std::ostringstream os;
    os << file_;
    const toml::source_region& src = n ? n->source() : t_.source();
    if (src.begin.line) os << ":" << src.begin.line << ":" << src.begin.column;
    os << ": " << dotted(key) << ": " << problem;
    throw RobotFileError(os.str());
  }

  const toml::node* find(const std::string& key) {
    used_.insert(key);
    return t_.get(key);
  }

  const toml::node& require(const std::string& key) {
    const toml::node* n = find(key);
    if (!n) fail(nullptr, key, "missing");
    return *n;
  }

  double number(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) fail(&n, key, std::string("expected a number, got ") + type_name(n));
    const double v = n.is_integer() ? static_cast<double>(*n.value<int64_t>()) : *n.value<double>();
    if (!std::isfinite(v)) fail(&n, key, "must be finite");
    return v;
  }

  double number(const std::string& key) { return number(require(key), key); }
  double number_or(const std::string& key, double fallback) {
    const toml::node* n = find(key);
    return n ? number(*n, key) : fallback;
  }

  // A list of numbers of one of the allowed sizes.
  std::vector<double> numbers(const toml::node& n, const std::string& key, std::initializer_list<size_t> sizes) const {
    const toml::array* a = n.as_array();
    if (!a) fail(&n, key, std::string("expected an array of numbers, got ") + type_name(n));
    bool size_ok = false;
    for (size_t s : sizes) size_ok |= a->size() == s;
    if (!size_ok) fail(&n, key, "expected " + sizes_text(sizes) + " numbers, got " + std::to_string(a->size()));
    std::vector<double> v;
    for (size_t i = 0; i < a->size(); ++i) v.push_back(number(*a->get(i), key + "[" + std::to_string(i) + "]"));
    return v;
  }

  Eigen::Vector3d vector3(const toml::node& n, const std::string& key) const {
    const std::vector<double> v = numbers(n, key, {3});
    return {v[0], v[1], v[2]};
  }

  TableReader table(const std::string& key) {
    const toml::node& n = require(key);
    if (!n.is_table()) fail(&n, key, std::string("expected a table, got ") + type_name(n));
    return TableReader(*n.as_table(), file_, dotted(key));
  }

  std::optional<TableReader> optional_table(const std::string& key) {
    if (!t_.get(key)) {
      used_.insert(key);
      return std::nullopt;
    }
    return table(key);
  }

  std::string string(const std::string& key) {
    const toml::node& n = require(key);
    if (!n.is_string()) fail(&n, key, std::string("expected a string, got ") + type_name(n));
    return *n.value<std::string>();
  }

  // Every key of the table must have been read.
  void no_unknown_keys() const {
    for (auto&& [k, v] : t_)
      if (!used_.count(std::string(k.str()))) fail(&v, std::string(k.str()), "unknown key");
  }

  std::string dotted(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::table: return "a table";
      case toml::node_type::array: return "an array";
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      default: return "a date or time";
    }
  }
  static std::string sizes_text(std::initializer_list<size_t> sizes) {
    std::string s;
    size_t i = 0;
    for (size_t v : sizes) s += (i++ ? " or " : "") + std::to_string(v);
    return s;
  }

  const toml::table& t_;
  std::string file_, path_;
  std::set<std::string> used_;
};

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
std::array<BodyInertia, kLegs> read_body(TableReader t, bool per_leg_allowed) {
  std::array<BodyInertia, kLegs> b;
  const auto per_leg = [&](const std::string& key, auto read_one) {
    const toml::node& n = t.require(key);
    const toml::array* a = n.as_array();
    const bool is_list = a && a->size() == kLegs && (a->get(0)->is_array() || key == "mass");
    if (key == "mass" && a && !per_leg_allowed) t.fail(&n, key, "expected a number, got an array");
    if (is_list && per_leg_allowed) {
      for (int i = 0; i < kLegs; ++i) read_one(*a->get(i), key + "[" + std::to_string(i) + "]", b[i]);
    } else {
      for (int i = 0; i < kLegs; ++i) read_one(n, key, b[i]);
    }
  };
  per_leg("mass", [&](const toml::node& n, const std::string& k, BodyInertia& x) { x.mass = t.number(n, k); });
  per_leg("com", [&](const toml::node& n, const std::string& k, BodyInertia& x) { x.com = t.vector3(n, k); });
  per_leg("inertia", [&](const toml::node& n, const std::string& k, BodyInertia& x) {
    x.inertia = inertia_tensor(t.numbers(n, k, {3, 6}));
  });
  t.no_unknown_keys();
  return b;
}

void read_geometry(TableReader g, RobotDescription& r) {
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
      for (int i = 0; i < kLegs; ++i) out[i] = g.vector3(*a->get(i), key + "[" + std::to_string(i) + "]");
    };
    joints("base_joints", r.base_joints);
    joints("plate_joints", r.plate_joints);
  }
  for (int i = 0; i < kLegs; ++i) r.joint_frame_angle[i] = std::atan2(r.base_joints[i].y(), r.base_joints[i].x());
  if (const toml::node* n = g.find("joint_frame_angles")) {
    const std::vector<double> v = g.numbers(*n, "joint_frame_angles", {6});
    for (int i = 0; i < kLegs; ++i) r.joint_frame_angle[i] = v[i] * kDegToRad;
  }
  g.no_unknown_keys();
}

}  // namespace

RobotDescription parseRobotText(std::string_view text, const std::string& source_name,
                                const RobotFileOptions& options) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source_name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
       << e.description();
    throw RobotFileError(os.str());
  }
  TableReader top(root, source_name, "");
  RobotDescription r;
  r.source = source_name;
  r.name = top.string("name");
  if (const toml::node* g = top.find("gravity")) r.gravity = top.vector3(*g, "gravity");
  read_geometry(top.table("geometry"), r);

  TableReader legs = top.table("legs");
  r.leg_min = legs.number("length_min");
  r.leg_max = legs.number("length_max");
  r.leg_damping = legs.number_or("damping", 0.0);
  r.force_limit = legs.number_or("force_limit", r.force_limit);
  legs.no_unknown_keys();

  TableReader bodies = top.table("bodies");
  const auto base_cross = read_body(bodies.table("base_cross"), true);
  const auto cylinder = read_body(bodies.table("cylinder"), true);
  const auto piston = read_body(bodies.table("piston"), true);
  const auto top_cross = read_body(bodies.table("top_cross"), true);
  r.plate = read_body(bodies.table("plate"), false)[0];
  bodies.no_unknown_keys();
  for (int i = 0; i < kLegs; ++i) r.legs[i] = {base_cross[i], cylinder[i], piston[i], top_cross[i]};

  if (auto payload = top.optional_table("payload")) r.payload = read_body(*payload, false)[0];
  top.no_unknown_keys();

  validateRobot(r, options.strict_inertia);
  return r;
}

RobotDescription readRobotFile(const std::string& path, const RobotFileOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotFileError(path + ": cannot open the robot file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseRobotText(text.str(), path, options);
}

RobotDescription loadRobot(const std::string& name_or_path, const RobotFileOptions& options) {
  for (const EmbeddedRobot& e : embeddedRobots())
    if (name_or_path == e.name) return parseRobotText(e.text, std::string(e.name) + ".toml (built in)", options);
  return readRobotFile(name_or_path, options);
}

}  // namespace gsp
