// gsp.Robot (a robot file's description, readable), gsp.Body and
// gsp.robot_names().
#include "arrays.h"
#include "bindings.h"
#include "robot_objects.h"
#include "warnings.h"

#include "gsp/robot_file.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace gsp::python {

namespace {

// The six joint centres as rows of a (6, 3) array.
py::array_t<double> jointArray(const std::array<Eigen::Vector3d, kLegs>& joints) {
  py::array_t<double> out({kLegs, 3});
  double* o = out.mutable_data();
  for (const Eigen::Vector3d& j : joints)
    for (int k = 0; k < 3; ++k)
      *o++ = j[k];
  return out;
}

py::dict legBodies(const LegBodies& leg) {
  py::dict d;
  d["base_cross"] = leg.base_cross;
  d["cylinder"] = leg.cylinder;
  d["piston"] = leg.piston;
  d["top_cross"] = leg.top_cross;
  return d;
}

// A robot file's findings are warned; the shipped robots' are known (their
// warnings attribute, docs/model.md), not repeated at every load.
RobotDescription loadWithWarnings(const std::string& name_or_path, bool strict_inertia) {
  RobotDescription r = loadRobot(name_or_path, {strict_inertia});
  if (namesARobotFile(name_or_path)) warnAboutRobot(r.warnings);
  return r;
}

}  // namespace

void bindRobots(py::module_& m) {
  py::class_<BodyInertia>(m, "Body",
                          "A rigid body: mass (kg), centre of mass com (3,) (m) and inertia tensor (3, 3) (kg m^2) "
                          "about the centre of mass, both in the body's own frame (docs/model.md section 4).")
      .def_property_readonly("mass", [](const BodyInertia& b) { return b.mass; })
      .def_property_readonly("com", [](const BodyInertia& b) { return Eigen::Vector3d(b.com); })
      .def_property_readonly("inertia", [](const BodyInertia& b) { return matrixArray(b.inertia); })
      .def("__repr__", [](const BodyInertia& b) { return "<gsp.Body mass " + std::to_string(b.mass) + " kg>"; });

  py::class_<RobotDescription>(
      m, "Robot",
      "What a robot file states about one stage, in SI units (docs/model.md sections 2 and 4; the format in "
      "robots/E1500.toml). Robot(name_or_path, strict_inertia=False): a shipped robot ('E1500', 'M600', see "
      "robot_names()) or a robot file (TOML); a bad file is ValueError naming the file, line and key, as the CLI's. "
      "Inertia tensors that break the triangle inequality are a gsp.RobotWarning for a robot file (an error with "
      "strict_inertia); the shipped robots' known findings are in their warnings, not warned at each load. "
      "Read-only.")
      .def(py::init(&loadWithWarnings), py::arg("name_or_path"), py::arg("strict_inertia") = false)
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& source_name, bool strict_inertia) {
            RobotDescription r = parseRobotText(text, source_name, {strict_inertia});
            warnAboutRobot(r.warnings);
            return r;
          },
          py::arg("text"), py::arg("source_name") = "<text>", py::arg("strict_inertia") = false,
          "A robot from robot-file text (TOML); `source_name` names it in messages.")
      .def_property_readonly("name", [](const RobotDescription& r) { return r.name; })
      .def_property_readonly(
          "source", [](const RobotDescription& r) { return r.source; }, "the file it was read from")
      .def_property_readonly("text_sha256", [](const RobotDescription& r) { return r.text_sha256; })
      .def_property_readonly(
          "base_joints", [](const RobotDescription& r) { return jointArray(r.base_joints); },
          "(6, 3): the base joint centres b_i in the base frame (m)")
      .def_property_readonly(
          "plate_joints", [](const RobotDescription& r) { return jointArray(r.plate_joints); },
          "(6, 3): the plate joint centres a_i in the plate frame (m)")
      .def_property_readonly(
          "joint_frame_angle", [](const RobotDescription& r) { return vectorArray(r.joint_frame_angle.data(), kLegs); },
          "(6,): the angle phi_b,i of each leg's joint frame about the base z axis (rad)")
      .def_property_readonly(
          "legs",
          [](const RobotDescription& r) {
            py::list legs;
            for (const LegBodies& leg : r.legs)
              legs.append(legBodies(leg));
            return legs;
          },
          "six dicts of the leg's bodies: base_cross, cylinder, piston, top_cross (gsp.Body)")
      .def_property_readonly("plate", [](const RobotDescription& r) { return r.plate; })
      .def_property_readonly(
          "payload", [](const RobotDescription& r) { return r.payload; },
          "fixed to the plate, in plate axes; zero mass when absent")
      .def_property_readonly(
          "leg_min", [](const RobotDescription& r) { return r.leg_min; },
          "the shortest leg: distance between its joint centres (m)")
      .def_property_readonly(
          "leg_max", [](const RobotDescription& r) { return r.leg_max; }, "the longest leg (m)")
      .def_property_readonly(
          "leg_damping", [](const RobotDescription& r) { return r.leg_damping; }, "viscous (N s/m)")
      .def_property_readonly(
          "force_limit", [](const RobotDescription& r) { return r.force_limit; },
          "|U_i| (N); inf when the file sets none")
      .def_property_readonly(
          "gravity", [](const RobotDescription& r) { return Eigen::Vector3d(r.gravity); },
          "(3,): gravity in the base frame (m/s^2)")
      .def_property_readonly("warnings", [](const RobotDescription& r) { return r.warnings; })
      .def("replace", &replacedRobot,
           "A copy with some parameters changed, checked as a robot file is: replace(leg_max=0.9, "
           "payload={'mass': 20, 'com': [0, 0, 0.1], 'inertia': np.diag([0.2, 0.2, 0.3])}). Keywords: name, "
           "leg_min, leg_max (m), leg_damping (N s/m), force_limit (N), gravity (3,) (m/s^2), plate and payload "
           "(a gsp.Body or a dict of mass (kg), com (3,) (m) and inertia (3, 3) (kg m^2) about the centre of mass). "
           "Its source names the changes and its text_sha256 hashes them with the original's. A Robot is taken "
           "wherever a robot is: Stage, DualStage, simulate(lower=..., upper=...), operability(...).")
      .def("__repr__", [](const RobotDescription& r) { return "<gsp.Robot " + r.name + " from " + r.source + ">"; });

  m.def(
      "robot_names", [] { return shippedRobotNames(); },
      "The robots shipped with gsp, by the names Robot(), Stage() and DualStage() take.");
}

}  // namespace gsp::python
