#include "operability_options.h"

#include "errors.h"

#include "operability_setup.h"
#include "scenario_file.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::python {

namespace py = pybind11;

namespace {

void within(double v, double lo, double hi, const char* flag) {
  if (!(v >= lo && v <= hi)) throw InputError(fmt::format("{}: {} is outside {:g}..{:g}", flag, v, lo, hi));
}

}  // namespace

void checkOptions(const app::OperabilityOptions& o) {
  // What the CLI's flags refuse as they parse.
  within(o.seeds, 1, 1000, "--seeds");
  within(o.components, 1, 100000, "--components");
  within(o.jobs, 0, 4096, "--jobs");
  if (o.law != "computed-torque" && o.law != "paper" && o.law != "paper-decoupled")
    throw InputError("--law (case.law): expected computed-torque, paper or paper-decoupled, got " + o.law);
  app::checkOperabilityOptions(o);  // an app::OptionError is a ValueError
}

void readScale(py::handle scale, app::OperabilityOptions& o) {
  std::string text;
  if (py::isinstance<py::sequence>(scale) && !py::isinstance<py::str>(scale)) {
    for (py::handle v : scale)
      text += (text.empty() ? "" : ",") + py::str(v).cast<std::string>();
  } else {
    text = py::str(scale).cast<std::string>();
  }
  double t = NAN, r = NAN;
  try {
    app::parseReferenceScale(text, t, r);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--scale: ") + e.what());
  }
  o.scale = text;
}

}  // namespace gsp::python
