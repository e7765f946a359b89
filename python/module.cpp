// The Python module gsp: the runtime's robots, models, kinematics, dynamics,
// ship motion, simulation and operability sweep on NumPy arrays.
#include "bindings.h"
#include "warnings.h"

#include "version.h"

namespace gsp::python {
namespace {

constexpr const char* kModuleDoc =
    R"(gsp: dynamics and control of a dual-stage Gough-Stewart platform (E1500 below, M600 above).

Units are SI (m, kg, s, N, rad) unless a name says deg. The world is inertial, z up, gravity (0, 0, -9.81).
A plate pose is (x, y, z, alpha, beta, gamma) in its base frame with R = Rx(alpha) Ry(beta) Rz(gamma);
stage 2's base is plate 1 (docs/model.md). The dual stage's vectors have 12 entries, stage 1 first.

Every call that takes a state takes one, shape (6,) or (12,), or a batch, (N, 6) or (N, 12), and returns
arrays with the batch's N first; batches are computed without the GIL. Bad input is ValueError with the
CLI's message; a state outside the workspace is gsp.WorkspaceError (a ValueError) naming the leg.

    >>> import gsp, numpy as np
    >>> dual = gsp.DualStage()                      # the E1500 below the M600
    >>> p = dual.home()                             # (12,): plate 2 at the paper's goal
    >>> U = gsp.inverse_dynamics(dual, p, np.zeros(12), np.zeros(12))   # forces that hold it still
    >>> gsp.forward_dynamics(dual, p, np.zeros(12), U)                   # ~0: it stays
    >>> r = gsp.simulate(duration=5, runs=["computed-torque"])          # gsp simulate's runs as arrays
)";

}  // namespace
}  // namespace gsp::python

PYBIND11_MODULE(gsp, m) {
  using namespace gsp::python;
  m.doc() = kModuleDoc;
  m.attr("__version__") = gsp::studies::gspVersion();
  m.attr("version_text") = gsp::studies::versionText();  // as gsp --version prints it
  bindErrors(m);
  bindWarnings(m);
  bindRobots(m);
  bindModels(m);
  bindKinematics(m);
  bindDynamics(m);
  bindRegressor(m);
  bindIdentification(m);
  bindShipMotion(m);
  bindSimulate(m);
  bindOperability(m);
  bindReplay(m);
  bindSpeedBaseline(m);
  shortenTypeErrors(m);
}
