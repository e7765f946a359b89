// gsp.Stage (one stage's constant model) and gsp.DualStage (the E1500 below
// the M600 in the lab, or a stage alone on a ship's deck).
#include "models.h"

#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "warnings.h"

#include "gsp/robot_file.h"
#include "gsp/simulation.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace gsp::python {

namespace {

StageModel stageFromName(const std::string& name) {
  RobotDescription robot = loadRobot(name);
  if (namesARobotFile(name)) warnAboutRobot(robot.warnings);  // the shipped robots' are in Robot.warnings
  return makeStageModel(robot);
}

Vector6d poseFrom(py::handle value, const char* name) {
  return stateArray(value, name, 6, kMaxPose, "m, rad").vec<6>(0);
}

void checkCondition(double max_condition) {
  if (!(max_condition >= 1 && max_condition <= 1e8))
    throw InputError("max_condition must be within 1..1e8, got " + std::to_string(max_condition));
}

DualStageModel labModel(py::handle lower, py::handle upper, py::handle mount, double max_condition) {
  checkCondition(max_condition);
  Transform base;  // stage 2's base frame in plate 1's
  if (!mount.is_none()) base = poseTransform(poseFrom(mount, "mount"));
  const StageModel below = stageOf(lower), above = stageOf(upper);
  DualStageModel m;
  try {
    m = makeDualStageModel(below, above, base);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("\"lower\" and \"upper\": ") + e.what());  // gsp dynamics' words
  }
  m.lower.max_condition = m.upper.max_condition = max_condition;
  return m;
}

DualStageModel deckModel(py::handle upper, py::handle lever_arm, double max_condition) {
  checkCondition(max_condition);
  const StateArray arm = stateArray(lever_arm, "lever_arm", 3, 500, "m");
  Transform lever;
  lever.t = arm.vec<3>(0);
  DualStageModel m = makeDeckModel(stageOf(upper), lever);
  m.upper.max_condition = max_condition;
  return m;
}

}  // namespace

StageModel stageOf(py::handle value) {
  if (py::isinstance<StageModel>(value)) return value.cast<StageModel>();
  if (py::isinstance<RobotDescription>(value)) return makeStageModel(value.cast<RobotDescription>());
  if (py::isinstance<py::str>(value)) return stageFromName(value.cast<std::string>());
  throw py::type_error("expected a gsp.Stage, a gsp.Robot or a robot's name or file, got " +
                       py::str(value.get_type()).cast<std::string>());
}

System::System(py::handle value) {
  if (py::isinstance<StageModel>(value)) {
    stage_ = &value.cast<const StageModel&>();
  } else if (py::isinstance<DualStageModel>(value)) {
    dual_ = &value.cast<const DualStageModel&>();
  } else if (py::isinstance<py::str>(value) && value.cast<std::string>() == "dual") {
    own_dual_ = std::make_unique<DualStageModel>(labModel(py::str("E1500"), py::str("M600"), py::none(), 1e3));
    dual_ = own_dual_.get();
  } else if (py::isinstance<py::str>(value) || py::isinstance<RobotDescription>(value)) {
    try {
      own_stage_ = std::make_unique<StageModel>(stageOf(value));
    } catch (const RobotFileError& e) {
      throw InputError(std::string("\"system\": ") + e.what());  // gsp dynamics' words
    }
    stage_ = own_stage_.get();
  } else {
    throw py::type_error(
        "\"system\" must be a gsp.Stage, a gsp.DualStage or a name (\"E1500\", \"M600\", a robot "
        "file, \"dual\"), got " +
        py::str(value.get_type()).cast<std::string>());
  }
}

void bindModels(py::module_& m) {
  py::class_<StageModel>(
      m, "Stage",
      "One stage's constant model: the kernels' parameter array built from a robot, its strokes and limits. "
      "Stage(robot, max_condition=1000): robot is a gsp.Robot or a robot's name or file. Poses whose J_d "
      "condition number (2-norm) exceeds max_condition are outside the workspace. Read-only.")
      .def(py::init([](py::handle robot, double max_condition) {
             checkCondition(max_condition);
             StageModel s = stageOf(robot);
             s.max_condition = max_condition;
             return s;
           }),
           py::arg("robot"), py::arg("max_condition") = 1e3)
      .def_property_readonly("robot", [](const StageModel& s) { return s.robot; })
      .def_property_readonly("name", [](const StageModel& s) { return s.robot.name; })
      .def_property_readonly(
          "param",
          [](const StageModel& s) { return vectorArray(s.param.data(), static_cast<py::ssize_t>(s.param.size())); },
          "(256,): the kernels' parameter array (layout in generated/gsp_kernels.h)")
      .def_property_readonly(
          "leg_min", [](const StageModel& s) { return s.leg_min; }, "m")
      .def_property_readonly(
          "leg_max", [](const StageModel& s) { return s.leg_max; }, "m")
      .def_property_readonly(
          "leg_damping", [](const StageModel& s) { return s.leg_damping; }, "N s/m")
      .def_property_readonly(
          "force_limit", [](const StageModel& s) { return s.force_limit; }, "N; inf when none")
      .def_property_readonly("max_condition", [](const StageModel& s) { return s.max_condition; })
      .def_property_readonly(
          "home", [](const StageModel& s) { return Vector6d(s.home); },
          "(6,): the level pose at mid-stroke, x y z (m) alpha beta gamma (rad) in the base frame")
      .def("__repr__", [](const StageModel& s) { return "<gsp.Stage " + s.robot.name + ">"; });

  py::class_<DualStageModel>(
      m, "DualStage",
      "The dual stage (docs/model.md section 6) in the 12 plate coordinates p = (p1, p2): p1 plate 1's pose in "
      "the world, p2 plate 2's pose in its base frame (plate 1's frame composed with `mount`), each x y z (m) "
      "alpha beta gamma (rad), R = Rx(alpha) Ry(beta) Rz(gamma). DualStage(lower='E1500', upper='M600', "
      "mount=None, max_condition=1000): lower and upper are gsp.Stage, gsp.Robot or robot names or files; mount "
      "(6,) is stage 2's base in plate 1's frame (default: coincident). DualStage.on_deck() puts the upper stage "
      "alone on a ship's deck. Read-only.")
      .def(py::init(&labModel), py::arg("lower") = "E1500", py::arg("upper") = "M600", py::arg("mount") = py::none(),
           py::arg("max_condition") = 1e3)
      .def_static("on_deck", &deckModel, py::arg("upper") = "M600", py::arg("lever_arm") = std::vector<double>{0, 0, 0},
                  py::arg("max_condition") = 1e3,
                  "The upper stage alone on a ship's deck, its base at lever_arm (3,) (m, in the ship frame from the "
                  "motion reference point: x forward, y to port, z up); plate 1 is then the ship's frame. Used by "
                  "simulate(mounting='deck') and operability(mounting='deck'); the dynamics calls take the lab's "
                  "dual stage.")
      .def_property_readonly("lower", [](const DualStageModel& d) { return d.lower; })
      .def_property_readonly("upper", [](const DualStageModel& d) { return d.upper; })
      .def_property_readonly(
          "mount", [](const DualStageModel& d) { return Vector6d(poseOf(d.mount)); },
          "(6,): stage 2's base frame in plate 1's frame (on the deck: the lever arm)")
      .def_property_readonly("mounting",
                             [](const DualStageModel& d) { return d.mounting == Mounting::deck ? "deck" : "lab"; })
      .def(
          "home",
          [](const DualStageModel& d, py::handle plate2_world) {
            const Vector6d goal = plate2_world.is_none() ? Vector6d(Eigen::Map<const Vector6d>(kPlate2Goal.data()))
                                                         : poseFrom(plate2_world, "plate2_world");
            return Vector12d(dualHome(d, goal));
          },
          py::arg("plate2_world") = py::none(),
          "(12,): plate poses putting plate 2 at plate2_world (6,) (default the paper's goal, (0, 0, 2.403 m, 0, 0, "
          "0)) with stage 2 at its home and plate 1 level below it.")
      .def(
          "deck_goal", [](const DualStageModel& d) { return Vector6d(deckGoal(d)); },
          "(6,): plate 2's world pose with the deck at rest and stage 2 at its home")
      .def("__repr__", [](const DualStageModel& d) {
        return d.mounting == Mounting::deck ? "<gsp.DualStage " + d.upper.robot.name + " on the deck>"
                                            : "<gsp.DualStage " + d.lower.robot.name + " + " + d.upper.robot.name + ">";
      });
}

}  // namespace gsp::python
