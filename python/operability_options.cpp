#include "operability_options.h"

#include "errors.h"

#include "scenario_file.h"

#include <cmath>

namespace gsp::python {

namespace py = pybind11;

void readScale(py::handle scale, studies::OperabilityOptions& o) {
  std::string text;
  if (py::isinstance<py::sequence>(scale) && !py::isinstance<py::str>(scale)) {
    for (py::handle v : scale)
      text += (text.empty() ? "" : ",") + py::str(v).cast<std::string>();
  } else {
    text = py::str(scale).cast<std::string>();
  }
  double t = NAN, r = NAN;
  try {
    studies::parseReferenceScale(text, t, r);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--scale: ") + e.what());
  }
  o.scale = text;
}

}  // namespace gsp::python
