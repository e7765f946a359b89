// gsp.ship_motion: a ship's motion from a sea state, with `gsp ship-motion`'s
// options and checks, as NumPy arrays.
#include "bindings.h"
#include "errors.h"
#include "option_keywords.h"

#include "option_merge.h"
#include "ship_motion_options.h"

#include "gsp/ship_motion.h"

#include <pybind11/numpy.h>

#include <cmath>

namespace gsp::python {

namespace {

const std::vector<std::string> kRefused{"out", "deg"};  // the CSV's: the arrays are in rad

// Times given by the caller: finite, one dimension.
py::array_t<double, py::array::c_style | py::array::forcecast> timesFrom(py::handle t) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(t);
  if (!a || a.ndim() != 1) throw InputError("\"t\" must be a 1-D array of times (s)");
  for (py::ssize_t k = 0; k < a.shape(0); ++k)
    if (!std::isfinite(a.data()[k])) throw InputError("\"t\"[" + std::to_string(k) + "] is not finite");
  return a;
}

py::dict shipMotion(const py::object& t, const py::kwargs& kwargs) {
  using Options = studies::ShipMotionRecordOptions;
  Options o;
  std::vector<studies::GivenRow<Options>> rows;
  readKeywords("ship_motion", studies::shipMotionOptionTable(), kwargs, kRefused, o, rows);
  try {
    studies::checkGivenOptions(studies::shipMotionOptionTable(), o, rows, studies::findShipMotionProblem);
  } catch (const studies::OptionError& e) {
    throw studies::OptionError("ship_motion(): " + e.source(), e.problem());
  }
  const studies::ShipMotionRecord request = studies::shipMotionRecord(o);
  const bool given_times = !t.is_none();
  const bool given_span = std::any_of(rows.begin(), rows.end(),
                                      [](const auto& g) { return g.row->key == "duration" || g.row->key == "step"; });
  if (given_times && given_span) throw InputError("ship_motion(): give the times \"t\" or duration and step, not both");
  py::array_t<double, py::array::c_style | py::array::forcecast> times;
  if (given_times) times = timesFrom(t);
  const py::ssize_t n = given_times ? times.shape(0) : static_cast<py::ssize_t>(request.samples);
  py::array_t<double> time(n), pose({n, py::ssize_t{6}}), rate({n, py::ssize_t{6}}), accel({n, py::ssize_t{6}}),
      elevation(n);
  double *o_t = time.mutable_data(), *o_pose = pose.mutable_data(), *o_rate = rate.mutable_data(),
         *o_accel = accel.mutable_data(), *o_elevation = elevation.mutable_data();
  const double* given = given_times ? times.data() : nullptr;
  double hs = 0, tp = 0;
  {
    py::gil_scoped_release release;
    const ShipMotion motion(request.motion);
    hs = motion.significantHeight();
    tp = motion.peakPeriod();
    // The CLI's times and sampler on its grid (n / rate when the step divides a second evenly).
    const double per_second = 1 / request.step;
    const bool whole_rate = std::abs(per_second - std::round(per_second)) <= 1e-9 * per_second;
    ShipMotionSampler sampler(motion, 0.0, request.step);
    MotionSample s;
    for (py::ssize_t k = 0; k < n; ++k) {
      if (given) {
        o_t[k] = given[k];
        motion.sample(given[k], s);
      } else {
        o_t[k] = whole_rate ? static_cast<double>(k) / std::round(per_second) : static_cast<double>(k) * request.step;
        sampler.next(s);
      }
      Eigen::Map<Vector6d>(o_pose + 6 * k) = s.pose;
      Eigen::Map<Vector6d>(o_rate + 6 * k) = s.rate;
      Eigen::Map<Vector6d>(o_accel + 6 * k) = s.accel;
      o_elevation[k] = motion.waveElevation(o_t[k]);
    }
  }
  py::dict out;
  out["t"] = time;
  out["pose"] = pose;
  out["rate"] = rate;
  out["accel"] = accel;
  out["elevation"] = elevation;
  out["significant_height"] = hs;
  out["peak_period"] = tp;
  return out;
}

}  // namespace

void bindShipMotion(py::module_& m) {
  std::vector<std::string> names{"t"};
  std::vector<py::object> defaults{py::none()};
  std::string keywords;
  keywordsOf(studies::shipMotionOptionTable(), kRefused, names, defaults, keywords);
  const std::string doc =
      R"(A ship's motion at sea (docs/model.md section 8): a Bretschneider sea, long- or short-crested, through
closed-form responses of the ship (or a vessel's RAO table: vessel=); the options of `gsp ship-motion`, as keywords of the same names.

Ship frame: origin midships at the calm waterline, x forward, y to port, z up. Components: surge x,
sway y, heave z (m); roll about x (port up > 0), pitch about y (bow down > 0), yaw about z (bow to
port > 0) (rad). The motion is a sum of sinusoids with exact derivatives.

t: times (s), a 1-D array, sampled exactly; default the CLI's grid, 0, step, ... duration.

Returns a dict: t (N,) (s), pose (N, 6) (m, rad), rate (N, 6) and accel (N, 6) (their time derivatives,
component by component), elevation (N,) (the wave elevation at the origin, m), significant_height (m) and
peak_period (s) of the sea. A value of the wrong type is TypeError, a bad one ValueError, each naming
the keyword. Computed without the GIL.

Keywords (the CLI's flags, in their units; a value of None keeps the default):
)" + keywords;
  m.attr("ship_motion") = withSignature(py::cpp_function(&shipMotion), "ship_motion", names, defaults, doc, 1);
}

}  // namespace gsp::python
