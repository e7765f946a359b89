#include "operability_options.h"

#include "errors.h"

#include "scenario_file.h"

#include "gsp/ship_motion.h"

#include <fmt/format.h>

#include <cmath>
#include <tuple>

namespace gsp::python {

namespace py = pybind11;

namespace {

void within(double v, double lo, double hi, const char* flag) {
  if (!(v >= lo && v <= hi)) throw InputError(fmt::format("{}: {} is outside {:g}..{:g}", flag, v, lo, hi));
}

}  // namespace

void checkOptions(const SweepOptions& o) {
  for (const auto& [values, flag, lo, hi] :
       {std::tuple{&o.hs, "--hs (grid.hs)", 0.0, ShipOptionRanges::kMaxHs},
        std::tuple{&o.tp, "--tp (grid.tp)", ShipOptionRanges::kMinTp, ShipOptionRanges::kMaxTp},
        std::tuple{&o.headings, "--headings (grid.headings)", -360.0, 360.0}}) {
    if (values->empty()) throw InputError(std::string(flag) + ": give at least one value");
    for (double v : *values)
      if (!(v >= lo && v <= hi) || (values == &o.hs && v == 0))
        throw InputError(fmt::format("{}: {} is outside {:g}..{:g}", flag, v, lo, hi));
  }
  within(o.seeds, 1, 1000, "--seeds");
  within(o.duration, 0.01, 3600, "--duration (grid.duration)");
  within(o.limits.stroke_margin, 0, 0.49, "--stroke-margin (limits.stroke_margin)");
  within(o.limits.leg_speed, 1e-9, 1e3, "--max-leg-speed (limits.leg_speed)");
  within(o.limits.leg_force, 1e-9, 1e8, "--max-leg-force (limits.leg_force)");
  within(o.limits.condition, 1, 1e8, "--max-condition (limits.condition)");
  within(o.limits.position_error, 1e-12, 100, "--max-position-error (limits.position_error)");
  within(o.angle_error_deg, 1e-12, 180, "--max-angle-error (limits.angle_error)");
  within(o.components, 1, 100000, "--components");
  within(o.jobs, 0, 4096, "--jobs");
  if (o.law != "computed-torque" && o.law != "paper" && o.law != "paper-decoupled")
    throw InputError("--law (case.law): expected computed-torque, paper or paper-decoupled, got " + o.law);
  if (o.mounting != "lab" && o.mounting != "deck")
    throw InputError("--mounting (case.mounting): expected lab or deck, got " + o.mounting);
  if (o.lever_arm.size() != 3) throw InputError("--lever-arm (case.lever_arm): give x,y,z in metres");
  for (double v : o.lever_arm)
    within(v, -app::SimulateLimits::kMaxLeverArm, app::SimulateLimits::kMaxLeverArm, "--lever-arm (case.lever_arm)");
  if (o.mounting != "deck") return;
  if (o.law == "paper-decoupled")
    throw InputError(
        "--law (case.law): paper-decoupled puts stage 2 on a still base: on the deck the plant is the moving ship; "
        "use paper or computed-torque");
  if (o.translation_scale != 1 || o.rotation_scale != 1)
    throw InputError("--scale (case.scale): on the deck the ship's own motion moves the base: no scale");
  if (o.lower != "E1500") throw InputError("--lower (case.lower): on the deck there is no lower stage");
}

void readScale(py::handle scale, SweepOptions& o) {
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
  if (std::isnan(t) || std::isnan(r))
    throw InputError("--scale: an operability case runs at a set scale (a number, or two), not auto");
  o.translation_scale = t;
  o.rotation_scale = r;
}

}  // namespace gsp::python
