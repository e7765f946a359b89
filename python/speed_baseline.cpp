// gsp._bench: the C++ loop a batch from Python is timed against
// (bench/python_forward_dynamics.py): the dual stage's forward dynamics over
// N states written as a C++ program would write it, straight on the
// runtime's calls (the same workspace check first as the Python call, when
// asked), timed inside C++ with the GIL released.
#include "bindings.h"
#include "errors.h"
#include "workspace_check.h"

#include "gsp/dual_stage.h"
#include "gsp/kinematics.h"

#include <pybind11/numpy.h>

#include <chrono>
#include <memory>

namespace gsp::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Returns (p'' (N, 12), the loop's seconds).
py::tuple forwardDynamicsLoop(const DualStageModel& m, const Array& p, const Array& pd, const Array& U, bool coupled,
                              bool check_workspace) {
  const py::ssize_t n = p.ndim() == 2 ? p.shape(0) : 0;
  if (p.ndim() != 2 || p.shape(1) != 12 || pd.ndim() != 2 || pd.shape(0) != n || pd.shape(1) != 12 || U.ndim() != 2 ||
      U.shape(0) != n || U.shape(1) != 12)
    throw InputError("p, pd and U must be (N, 12) arrays");
  py::array_t<double> pdd({n, py::ssize_t{12}});
  const double *P = p.data(), *PD = pd.data(), *F = U.data();
  double* out = pdd.mutable_data();
  double seconds = 0;
  {
    py::gil_scoped_release release;
    auto d = std::make_unique<DualStageData>();
    const auto forward = coupled ? coupledForwardDynamics : decoupledForwardDynamics;
    const auto t0 = std::chrono::steady_clock::now();
    for (py::ssize_t k = 0; k < n; ++k) {
      const Eigen::Map<const Vector12d> pk(P + 12 * k), pdk(PD + 12 * k), Uk(F + 12 * k);
      Eigen::Map<Vector12d> a(out + 12 * k);
      Vector12d x;
      Status s;
      if (check_workspace) {
        s = checkWorkspaceQuickly(m.lower, pk.head<6>());
        if (s.ok()) s = checkWorkspaceQuickly(m.upper, pk.tail<6>());
      }
      if (s.ok()) s = forward(m, *d, pk, pdk, Uk, x);
      if (!s.ok()) fail(s, "forward dynamics", static_cast<long>(k));
      a = x;
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return py::make_tuple(pdd, seconds);
}

}  // namespace

void bindSpeedBaseline(py::module_& m) {
  py::module_ bench = m.def_submodule("_bench", "What bench/python_forward_dynamics.py times the module against.");
  bench.def("forward_dynamics_loop", &forwardDynamicsLoop, py::arg("dual"), py::arg("p"), py::arg("pd"), py::arg("U"),
            py::arg("coupled") = true, py::arg("check_workspace") = true,
            "The dual stage's forward dynamics over (N, 12) states in a plain C++ loop; returns (p'' (N, 12), "
            "the loop's wall time in s, measured in C++).");
}

}  // namespace gsp::python
