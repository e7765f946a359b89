// gsp.excite and gsp.identify: an excitation designed for one stage and its
// parameters identified from a record (docs/model.md section 13), on numpy
// arrays, with gsp excite's and gsp identify's checks.
#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "models.h"
#include "option_keywords.h"

#include "excite_study.h"
#include "option_merge.h"

#include "identify_study.h"

#include "gsp/excitation_design.h"
#include "gsp/identification.h"
#include "gsp/kinematics.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

namespace gsp::python {

namespace {

py::array_t<double> rows_of(const std::vector<Vector6d>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{6}});
  double* o = out.mutable_data();
  for (size_t k = 0; k < v.size(); ++k)
    for (int c = 0; c < 6; ++c)
      o[6 * k + static_cast<size_t>(c)] = v[k][c];
  return out;
}

py::array_t<double> vector_of(const Eigen::VectorXd& v) { return vectorArray(v.data(), v.size()); }

// The CLI's own: the stage is the positional argument, the files are the CLI's.
const std::vector<std::string> kExciteRefused{"stage", "robot", "strict_inertia", "out"};
const std::vector<std::string> kIdentifyRefused{"record",         "stage",          "robot",
                                                "time_column",    "length_columns", "force_columns",
                                                "force_constant", "strict_inertia", "out"};

// `kwargs` read and checked through `table`, as the CLI's flags are.
template <class Options, class FindProblem>
Options optionsOf(const char* function, const studies::OptionTable<Options>& table, const py::kwargs& kwargs,
                  const std::vector<std::string>& refused, FindProblem find_problem) {
  Options o;
  std::vector<studies::GivenRow<Options>> rows;
  readKeywords(function, table, kwargs, refused, o, rows);
  try {
    studies::checkGivenOptions(table, o, rows, find_problem);
  } catch (const studies::OptionError& e) {
    throw studies::OptionError(std::string(function) + "(): " + e.source(), e.problem());
  }
  return o;
}

py::dict excite(py::handle stage, const py::kwargs& kwargs) {
  const StageModel m = stageOf(stage);
  const studies::ExciteOptions o =
      optionsOf("excite", studies::exciteOptionTable(), kwargs, kExciteRefused, studies::findExciteProblem);
  const double period = o.period, rate = o.rate;
  const int periods = o.periods;
  ExcitationDesign d;
  std::vector<double> t;
  std::vector<Vector6d> p, pd, pdd;
  {
    py::gil_scoped_release release;
    d = designExcitation(m, studies::designOptions(o));
    const long n = std::lround(periods * period * rate);
    for (long k = 0; k <= n; ++k) {
      Vector6d a, b, c;
      t.push_back(static_cast<double>(k) / rate);
      d.excitation.sample(t.back(), a, b, c);
      p.push_back(a);
      pd.push_back(b);
      pdd.push_back(c);
    }
  }
  py::dict out;
  out["t"] = vectorArray(t.data(), static_cast<py::ssize_t>(t.size()));
  out["p"] = rows_of(p);
  out["pd"] = rows_of(pd);
  out["pdd"] = rows_of(pdd);
  out["condition"] = d.condition;
  out["start_condition"] = d.start_condition;
  out["stroke_use"] = d.stroke_use;
  out["max_speed"] = d.max_speed;
  out["max_force"] = d.max_force;
  out["speed_limit"] = d.speed_limit;
  out["force_limit"] = d.force_limit;
  out["within_limits"] = d.within_limits;
  return out;
}

py::dict identify(py::handle stage, py::handle t, py::handle lengths, py::handle forces, const py::kwargs& kwargs) {
  const studies::IdentifyOptions o =
      optionsOf("identify", studies::identifyOptionTable(), kwargs, kIdentifyRefused, studies::findIdentifyProblem);
  const StageModel m = stageOf(stage);
  const DoubleArray T = DoubleArray::ensure(t);
  if (!T || T.ndim() != 1) throw InputError("t must be a 1-D array of times (s)");
  const StateArray L = stateArray(lengths, "lengths", 6, kMaxPose, "m");
  const StateArray F = stateArray(forces, "forces", 6, kMaxLegForce, "N");
  const Batch b = commonBatch({&L, &F});
  if (!b.batch || !L.batch() || !F.batch() || b.rows != T.shape(0))
    throw InputError("t, lengths and forces must be one record: shapes (N,), (N, 6), (N, 6)");
  StageRecord r;
  for (long k = 0; k < b.rows; ++k) {
    r.time.push_back(T.data()[k]);
    if (!std::isfinite(r.time.back())) throw InputError("row " + std::to_string(k) + ": t is not finite");
    r.lengths.emplace_back(L.vec<6>(k));
    r.forces.emplace_back(F.vec<6>(k));
    if (k > 0 && !(r.time[static_cast<size_t>(k)] > r.time[static_cast<size_t>(k - 1)]))
      throw InputError("row " + std::to_string(k) + ": t does not increase");
    if (Status s = checkLegStrokes(m, r.lengths.back()); !s.ok())
      throw InputError("row " + std::to_string(k) + ": " + describe(s));
  }
  const IdentificationOptions io = studies::identificationOptions(o);
  studies::IdentifyResult res;
  {
    py::gil_scoped_release release;
    try {
      studies::identifyRecord(m.robot, r, io, "arrays given to gsp.identify", res);
    } catch (const IdentificationError& e) {
      throw InputError(e.what());
    }
  }
  const IdentifiedStage& f = res.fit;
  py::dict out;
  out["names"] = f.names;
  out["estimate"] = vector_of(f.estimate);
  out["sigma"] = vector_of(f.sigma);
  py::array_t<double> C({static_cast<py::ssize_t>(f.covariance.rows()), static_cast<py::ssize_t>(f.covariance.cols())});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      C.mutable_data(), f.covariance.rows(), f.covariance.cols()) = f.covariance;
  out["covariance"] = C;
  out["nominal"] = vector_of(f.nominal);
  out["written"] = vector_of(res.written_base);
  out["base"] = f.basis.base;
  out["condition"] = f.condition;
  out["fit_rate"] = f.fit_rate;
  out["fitted_samples"] = f.fitted_samples;
  out["validation_samples"] = f.validation_samples;
  out["residual_rms"] = vectorArray(f.residual_rms.data(), 6);
  out["validation_rms_nominal"] = vectorArray(f.validation_rms_nominal.data(), 6);
  out["validation_rms_identified"] = vectorArray(f.validation_rms_identified.data(), 6);
  out["unmet"] = res.written.unmet;
  out["robot"] = res.identified;
  out["robot_file_text"] = res.robot_file_text;
  return out;
}

}  // namespace

void bindIdentification(py::module_& m) {
  {
    std::vector<std::string> names{"stage"};
    std::vector<py::object> defaults{py::none()};
    std::string keywords;
    keywordsOf(studies::exciteOptionTable(), kExciteRefused, names, defaults, keywords);
    const std::string doc =
        "An excitation for identifying one stage on a still base, as gsp excite designs it (docs/model.md "
        "section 13): a Fourier series per plate coordinate minimising the condition number of gsp.identify's "
        "rows inside the strokes, a leg speed and a drive force. stage: a gsp.Stage, a gsp.Robot or a robot's "
        "name or file (the nominal robot). Returns t (s), p, pd, pdd ((N, 6), the plate in its base frame, "
        "`periods` periods at `rate` Hz), condition, start_condition, stroke_use, max_speed, max_force, "
        "speed_limit, force_limit, within_limits.\n\nKeywords (gsp excite's flags, in their units):\n" +
        keywords;
    m.attr("excite") = withSignature(py::cpp_function(&excite), "excite", names, defaults, doc, 1);
  }
  {
    std::vector<std::string> names{"stage", "t", "lengths", "forces"};
    std::vector<py::object> defaults{py::none(), py::none(), py::none(), py::none()};
    std::string keywords;
    keywordsOf(studies::identifyOptionTable(), kIdentifyRefused, names, defaults, keywords);
    const std::string doc =
        "One stage's parameters from a record on a still base, as gsp identify finds them (docs/model.md "
        "section 13): t (N,) in s, uniformly spaced; lengths (N, 6) in m, inside the stroke; forces (N, 6), each "
        "drive's force in N. `stage` is the nominal robot. Returns names, estimate, sigma, covariance, nominal "
        "and written (the robot file's) per unknown (the base parameters, then each leg's Coulomb force and "
        "Stribeck rise), base (their standard columns), condition, fit_rate, fitted_samples, "
        "validation_samples, residual_rms, validation_rms_nominal, validation_rms_identified (N per leg), "
        "unmet, robot (a gsp.Robot with physical bodies) and robot_file_text. A record that does not excite "
        "every base parameter raises ValueError with the condition number and the least excited "
        "directions.\n\nKeywords (gsp identify's flags, in their units):\n" +
        keywords;
    m.attr("identify") = withSignature(py::cpp_function(&identify), "identify", names, defaults, doc, 4);
  }
}

}  // namespace gsp::python
