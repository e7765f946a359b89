#include "robot_objects.h"

#include "option_keywords.h"
#include "warnings.h"

#include "gsp/content_hash.h"
#include "gsp/robot_file.h"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>

namespace gsp::python {

namespace {

const std::vector<std::string> kReplaceable{"name",        "leg_min", "leg_max", "leg_damping",
                                            "force_limit", "gravity", "plate",   "payload"};

double number(py::handle v, const std::string& key) {
  if (!py::isinstance<py::float_>(v) && !py::isinstance<py::int_>(v))
    throw py::type_error(
        fmt::format("replace(): {} must be a number, not {}", key, py::str(v.get_type()).cast<std::string>()));
  return v.cast<double>();
}

Eigen::Vector3d vector3(py::handle v, const std::string& key) {
  try {
    return v.cast<Eigen::Vector3d>();
  } catch (const py::cast_error&) {
    throw py::type_error("replace(): " + key + " must be 3 numbers");
  }
}

BodyInertia body(py::handle v, const std::string& key) {
  if (py::isinstance<BodyInertia>(v)) return v.cast<BodyInertia>();
  if (!py::isinstance<py::dict>(v))
    throw py::type_error("replace(): " + key + " must be a gsp.Body or a dict of mass, com, inertia");
  const py::dict d = py::reinterpret_borrow<py::dict>(v);
  for (const auto& [k, value] : d) {
    const std::string name = py::str(k).cast<std::string>();
    if (name != "mass" && name != "com" && name != "inertia")
      throw py::type_error("replace(): " + key + ": unknown entry '" + name + "' (mass, com, inertia)");
  }
  if (!d.contains("mass")) throw py::type_error("replace(): " + key + " needs a mass (kg)");
  BodyInertia b;
  b.mass = number(d["mass"], key + "[\"mass\"]");
  if (d.contains("com")) b.com = vector3(d["com"], key + "[\"com\"]");
  if (d.contains("inertia")) {
    try {
      b.inertia = d["inertia"].cast<Eigen::Matrix3d>();
    } catch (const py::cast_error&) {
      throw py::type_error("replace(): " + key + "[\"inertia\"] must be a 3 x 3 array (kg m^2)");
    }
  }
  return b;
}

}  // namespace

RobotDescription replacedRobot(const RobotDescription& r, const py::kwargs& changes) {
  RobotDescription out = r;
  std::string changed;
  for (const auto& [k, v] : changes) {
    const std::string key = py::str(k).cast<std::string>();
    if (std::find(kReplaceable.begin(), kReplaceable.end(), key) == kReplaceable.end())
      unknownKeyword("replace", key, kReplaceable);
    if (key == "name") {
      if (!py::isinstance<py::str>(v)) throw py::type_error("replace(): name must be a str");
      out.name = v.cast<std::string>();
    } else if (key == "leg_min") {
      out.leg_min = number(v, key);
    } else if (key == "leg_max") {
      out.leg_max = number(v, key);
    } else if (key == "leg_damping") {
      out.leg_damping = number(v, key);
    } else if (key == "force_limit") {
      out.force_limit = number(v, key);
    } else if (key == "gravity") {
      out.gravity = vector3(v, key);
    } else if (key == "plate") {
      out.plate = body(v, key);
    } else {
      out.payload = body(v, key);
    }
    changed += (changed.empty() ? "" : ", ") + key + "=" + py::repr(v).cast<std::string>();
  }
  if (changed.empty()) return out;
  // Named and hashed as what it is: the original's text with these changes.
  out.source = r.source + " with " + changed;
  out.text_sha256 = sha256Text(r.text_sha256 + "\n" + changed);
  out = checkedRobot(std::move(out));
  std::vector<std::string> fresh;
  for (const std::string& w : out.warnings) {
    const auto known = [&](const std::string& old) {
      return w.substr(w.find(": ") + 2) == old.substr(old.find(": ") + 2);  // the same finding, another source
    };
    if (std::none_of(r.warnings.begin(), r.warnings.end(), known)) fresh.push_back(w);
  }
  warnAboutRobot(fresh);
  return out;
}

studies::GivenRobots takeRobotObjects(py::kwargs& kwargs, const char* lower_key, const char* upper_key) {
  studies::GivenRobots given;
  for (const char* key : {lower_key, upper_key}) {
    if (!kwargs.contains(key)) continue;
    const py::object value = kwargs[key];
    if (!py::isinstance<RobotDescription>(value)) continue;
    auto robot = std::make_shared<const RobotDescription>(value.cast<RobotDescription>());
    kwargs[key] = "gsp.Robot(" + robot->name + ")";
    (key == lower_key ? given.lower : given.upper) = std::move(robot);
  }
  return given;
}

}  // namespace gsp::python
