// gsp.regressor and gsp.base_parameters: one stage's dynamics linear in its
// standard parameters (docs/model.md section 12), as numpy arrays.
#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "models.h"
#include "workspace_check.h"

#include "gsp/regressor.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace gsp::python {

namespace {

py::array_t<double> regressor(py::handle system, py::handle p, py::handle pd, py::handle pdd, bool check_workspace) {
  const StageModel m = stageOf(system);
  const StateArray P = stateArray(p, "p", 6, kMaxPose, "m, rad");
  const StateArray PD = stateArrayOrZeros(pd, "pd", 6, kMaxRate, "m/s, rad/s");
  const StateArray PDD = stateArrayOrZeros(pdd, "pdd", 6, kMaxAcceleration, "m/s^2, rad/s^2");
  const Batch b = commonBatch({&P, &PD, &PDD});
  py::array_t<double> answer = outputArray(b, {6, kStandardParameters});
  double* o = answer.mutable_data();
  {
    py::gil_scoped_release release;
    RegressorMatrix Y;
    for (long r = 0; r < b.rows; ++r) {
      const Vector6d pose = P.vec<6>(r);
      if (check_workspace)
        if (Status s = checkWorkspaceQuickly(m, pose); !s.ok())
          fail(s, "the pose p is outside " + m.robot.name + "'s workspace", b.row(r));
      stageRegressor(m, pose, PD.vec<6>(r), PDD.vec<6>(r), Y);
      if (!Y.allFinite()) throw InputError(rowPrefix(b.row(r)) + "the regressor is not finite at p");
      // Row-major (6, 202) per state.
      Eigen::Map<Eigen::Matrix<double, 6, kStandardParameters, Eigen::RowMajor>>(o + 6 * kStandardParameters * r) = Y;
    }
  }
  return answer;
}

py::dict baseParametersOf(py::handle system, int samples, std::uint64_t seed) {
  const StageModel m = stageOf(system);
  if (samples < 40 || samples > 100000)
    throw InputError("samples must be in [40, 100000] (6 rows each for 202 columns), got " + std::to_string(samples));
  BaseParameters b;
  {
    py::gil_scoped_release release;
    b = baseParameters(m, samples, seed);
  }
  std::vector<std::string> names;
  names.reserve(kStandardParameters);
  for (int j = 0; j < kStandardParameters; ++j)
    names.push_back(standardParameterName(j));
  const StandardParameters theta = standardParameters(m);
  py::dict d;
  d["names"] = names;
  d["theta"] = py::array_t<double>(kStandardParameters, theta.data());
  d["base"] = b.base;
  d["dependent"] = b.dependent;
  d["no_effect"] = b.no_effect;
  py::array_t<double> K({static_cast<py::ssize_t>(b.K.rows()), static_cast<py::ssize_t>(b.K.cols())});
  Eigen::Map<Eigen::MatrixXd, 0, Eigen::Stride<1, Eigen::Dynamic>>(
      K.mutable_data(), b.K.rows(), b.K.cols(), Eigen::Stride<1, Eigen::Dynamic>(1, b.K.cols())) = b.K;
  d["K"] = K;
  const Eigen::VectorXd beta = b.combine(theta);
  d["beta"] = py::array_t<double>(beta.size(), beta.data());
  d["condition"] = b.condition;
  return d;
}

}  // namespace

void bindRegressor(py::module_& m) {
  py::options options;
  options.disable_function_signatures();
  m.def("regressor", &regressor, py::arg("stage"), py::arg("p"), py::arg("pd") = py::none(),
        py::arg("pdd") = py::none(), py::kw_only(), py::arg("check_workspace") = true,
        "regressor(stage, p, pd=None, pdd=None, *, check_workspace=True) -> numpy.ndarray\n\n"
        "One stage's regressor on a fixed base: J_d^T U = Y @ theta, linear in its 202 standard parameters "
        "(docs/model.md section 12: per leg its cross, cylinder and piston, 10 inertial parameters each, its "
        "reflected mass and viscous friction; then the plate's 10), from the generated task_regressor kernel.\n\n"
        "stage: a gsp.Stage or a robot name or file. p, pd, pdd: the plate's pose (m, rad), rates and "
        "accelerations in the base frame, (6,) or (N, 6); None: zeros. Returns (6, 202) or (N, 6, 202).");
  m.def("base_parameters", &baseParametersOf, py::arg("stage"), py::kw_only(), py::arg("samples") = 200,
        py::arg("seed") = 27,
        "base_parameters(stage, *, samples=200, seed=27) -> dict\n\n"
        "The combinations of the standard parameters the leg forces identify: beta = theta[base] + K @ "
        "theta[dependent], so that Y @ theta = Y[:, base] @ beta, by QR with column pivoting over `samples` "
        "random states about the home (docs/model.md section 12). Returns names (202), theta (the stage's "
        "standard parameters), base, dependent, no_effect (indices: no effect on any leg force), K, beta, "
        "condition.");
}

}  // namespace gsp::python
