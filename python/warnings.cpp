#include "warnings.h"

#include <set>

namespace gsp::python {

namespace {

PyObject* robot_warning = nullptr;  // gsp.RobotWarning, alive as long as the module

void warn(PyObject* category, const std::string& text) {
  if (PyErr_WarnEx(category, text.c_str(), 1) != 0) throw pybind11::error_already_set();
}

}  // namespace

void bindWarnings(pybind11::module_& m) {
  robot_warning = PyErr_NewExceptionWithDoc(
      "gsp.RobotWarning",
      "A robot file's warning: an inertia tensor that breaks the triangle inequality (no real body has it). "
      "Each text is warned once per process; strict_inertia=True (Robot, simulate, operability) makes it an "
      "error. The shipped robots' known findings (three of the paper's tensors) are not warned: "
      "Robot('M600').warnings lists them, as `gsp robot check` does.",
      PyExc_UserWarning, nullptr);
  if (!robot_warning) throw pybind11::error_already_set();
  m.add_object("RobotWarning", pybind11::handle(robot_warning));
}

void warnAboutRobot(const std::vector<std::string>& warnings) {
  static std::set<std::string> warned;  // under the GIL
  for (const std::string& w : warnings)
    if (warned.insert(w).second) warn(robot_warning, w);
}

void warnAll(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    warn(PyExc_UserWarning, w);
}

}  // namespace gsp::python
