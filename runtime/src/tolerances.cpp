#include "gsp/tolerances.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"
#include "gsp/robot_file.h"
#include "gsp/toml_table_reader.h"

#include <cmath>
#include <sstream>

namespace gsp {

namespace {

// A parameter: its key, what it may deviate by, and its unit.
struct Parameter {
  const char* key;
  std::optional<Distribution> StageTolerances::*field;
  double lo, hi;
  const char* unit;
};

constexpr Parameter kParameters[] = {
    {"payload_mass", &StageTolerances::payload_mass, -1e5, 1e5, "kg"},
    {"payload_com", &StageTolerances::payload_com, -1e4, 1e4, "mm"},
    {"payload_inertia", &StageTolerances::payload_inertia, -100, 1e4, "%"},
    {"joint_position", &StageTolerances::joint_position, -100, 100, "mm"},
    {"leg_length_offset", &StageTolerances::leg_length_offset, -100, 100, "mm"},
    {"friction", &StageTolerances::friction, -100, 1e4, "%"},
    {"reflected_inertia", &StageTolerances::reflected_inertia, -100, 1e4, "%"},
};

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

Distribution read_distribution(TomlTableReader t, const Parameter& p) {
  Distribution d;
  const toml::node& kind = t.require("distribution");
  const std::string name = t.string(kind, "distribution");
  if (name == "normal")
    d.kind = Distribution::Kind::normal;
  else if (name != "uniform")
    t.fail(&kind, "distribution", "must be \"normal\" or \"uniform\", got \"" + printable(name) + "\"");
  const toml::node& bounds = t.require("bounds");
  const std::vector<double> b = t.numbers(bounds, "bounds", {2});
  d.lo = b[0];
  d.hi = b[1];
  const std::string range = "[" + number_text(p.lo) + ", " + number_text(p.hi) + "] " + p.unit;
  if (d.lo > d.hi)
    t.fail(&bounds, "bounds", "cross: the lower " + number_text(d.lo) + " is above the upper " + number_text(d.hi));
  if (d.lo < p.lo || d.hi > p.hi)
    t.fail(&bounds, "bounds", "must lie in " + range + ", got [" + number_text(d.lo) + ", " + number_text(d.hi) + "]");
  if (d.kind == Distribution::Kind::normal) {
    const toml::node& sigma = t.require("sigma");
    d.sigma = t.number(sigma, "sigma");
    if (!(d.sigma > 0) || d.sigma > p.hi - p.lo)
      t.fail(&sigma, "sigma", "must be in (0, " + number_text(p.hi - p.lo) + "] " + p.unit);
    if (const toml::node* mean = t.find("mean")) {
      d.mean = t.number(*mean, "mean");
      if (!(d.mean >= d.lo && d.mean <= d.hi)) t.fail(mean, "mean", "must lie within the bounds");
    }
    if (!(d.lo < d.hi)) t.fail(&bounds, "bounds", "of a normal distribution must not be one value (use uniform)");
    // The truncation must keep enough of the distribution to draw from.
    const double mass = 0.5 * (std::erf((d.hi - d.mean) / (d.sigma * std::sqrt(2.0))) -
                               std::erf((d.lo - d.mean) / (d.sigma * std::sqrt(2.0))));
    if (!(mass > 1e-6))
      t.fail(&bounds, "bounds",
             "hold " + number_text(mass) + " of the normal distribution: widen them or move the mean");
  }
  t.noUnknownKeys();
  return d;
}

void read_stage(TomlTableReader t, StageTolerances& s) {
  for (const Parameter& p : kParameters)
    if (auto table = t.optionalTable(p.key)) s.*p.field = read_distribution(*table, p);
  t.noUnknownKeys();
}

}  // namespace

bool StageTolerances::empty() const {
  for (const Parameter& p : kParameters)
    if ((this->*p.field).has_value()) return false;
  return true;
}

PlantTolerances parseToleranceText(const std::string& text, const std::string& source_name) {
  PlantTolerances t;
  t.source = source_name;
  readTomlText<ToleranceFileError>(text, source_name, [&](TomlTableReader& top) {
    if (auto lower = top.optionalTable("lower")) read_stage(*lower, t.lower);
    if (auto upper = top.optionalTable("upper")) read_stage(*upper, t.upper);
    top.noUnknownKeys();
  });
  if (t.lower.empty() && t.upper.empty())
    throw ToleranceFileError(source_name + ": no tolerance: give [lower.<parameter>] or [upper.<parameter>] tables");
  return t;
}

PlantTolerances readToleranceFile(const std::string& path) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxTextFileBytes, problem);
  if (!text) throw ToleranceFileError(printable(path) + ": cannot read the tolerance file: " + problem);
  return parseToleranceText(*text, printable(path));
}

double ToleranceDraws::uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double ToleranceDraws::draw(const Distribution& d) {
  if (d.kind == Distribution::Kind::uniform) return d.lo + (d.hi - d.lo) * uniform01();
  for (;;) {  // the bounds hold at least 1e-6 of the mass (checked on reading)
    const double u1 = 1 - uniform01(), u2 = uniform01();
    const double x = d.mean + d.sigma * std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    if (x >= d.lo && x <= d.hi) return x;
  }
}

RobotDescription drawRobot(const RobotDescription& nominal, const StageTolerances& t, ToleranceDraws& draws,
                           const std::string& source, const std::string& stage, Vector6d& leg_offsets) {
  RobotDescription r = nominal;
  leg_offsets.setZero();
  if (t.payload_mass) r.payload.mass += draws.draw(*t.payload_mass);
  if (t.payload_com)
    for (int k = 0; k < 3; ++k)
      r.payload.com[k] += 1e-3 * draws.draw(*t.payload_com);
  if (t.payload_inertia)
    for (int k = 0; k < 3; ++k)
      r.payload.inertia(k, k) *= 1 + draws.draw(*t.payload_inertia) / 100;
  if (t.joint_position) {
    for (Eigen::Vector3d& b : r.base_joints)
      for (int k = 0; k < 3; ++k)
        b[k] += 1e-3 * draws.draw(*t.joint_position);
    for (Eigen::Vector3d& a : r.plate_joints)
      for (int k = 0; k < 3; ++k)
        a[k] += 1e-3 * draws.draw(*t.joint_position);
  }
  if (t.leg_length_offset)
    for (int i = 0; i < kLegs; ++i)
      leg_offsets[i] = 1e-3 * draws.draw(*t.leg_length_offset);
  if (t.friction)
    for (LegActuator& a : r.actuators) {
      const double f = 1 + draws.draw(*t.friction) / 100;
      a.coulomb *= f;
      a.breakaway *= f;
      a.viscous *= f;
    }
  if (t.reflected_inertia)
    for (LegActuator& a : r.actuators)
      a.rotor_inertia *= 1 + draws.draw(*t.reflected_inertia) / 100;
  r.source = nominal.source + " with " + source + "'s " + stage + " tolerances";
  try {
    return checkedRobot(r);
  } catch (const RobotFileError& e) {
    throw ToleranceFileError(source + ": " + stage + ": the plant drawn is no robot: " + e.what());
  }
}

}  // namespace gsp
