// gsp.task_space_model, gsp.forward_dynamics, gsp.inverse_dynamics: one
// function each for one stage and the dual stage, as `gsp dynamics` takes
// its "system", with the documentation a caller needs.
#include "bindings.h"
#include "dynamics.h"
#include "errors.h"
#include "models.h"

#include <string>

namespace gsp::python {

namespace {

// "coupled" (the default) or "decoupled", the dual stage's only.
bool isCoupled(const System& s, py::handle model) {
  if (model.is_none()) return true;
  if (!py::isinstance<py::str>(model)) throw InputError("\"model\" must be \"coupled\" or \"decoupled\"");
  const std::string name = model.cast<std::string>();
  if (name != "coupled" && name != "decoupled")
    throw InputError("\"model\" must be \"coupled\" or \"decoupled\", got \"" + name + "\"");
  if (s.stage()) throw InputError("\"model\" is the dual stage's: one stage on a fixed base has one model");
  return name == "coupled";
}

void requireNoPlateForce(const System& s, py::handle Q_plate) {
  if (s.dual() && !Q_plate.is_none()) throw InputError("\"Q_plate\" is one stage's: the dual stage takes none");
}

py::dict taskSpaceModel(py::handle system, py::handle p, py::handle pd, py::handle model, py::handle Q_plate,
                        bool check_workspace) {
  const System s(system);
  const bool coupled = isCoupled(s, model);
  requireNoPlateForce(s, Q_plate);
  if (s.dual()) return dualTaskSpaceModel(*s.dual(), coupled, p, pd, check_workspace);
  return stageTaskSpaceModel(*s.stage(), p, pd, Q_plate, check_workspace);
}

py::array_t<double> dynamics(Direction direction, py::handle system, py::handle p, py::handle pd, py::handle given,
                             py::handle model, py::handle Q_plate, bool check_workspace) {
  const System s(system);
  const bool coupled = isCoupled(s, model);
  requireNoPlateForce(s, Q_plate);
  if (s.dual()) return dualDynamics(*s.dual(), coupled, direction, p, pd, given, check_workspace);
  return stageDynamics(*s.stage(), direction, p, pd, given, Q_plate, check_workspace);
}

// What every dynamics call's documentation says about its arguments.
constexpr const char* kSystemAndState = R"(
system: a gsp.Stage (one stage on a fixed base; vectors of 6) or a gsp.DualStage (vectors of 12, stage 1
    first), or a name as `gsp dynamics` takes it: "E1500", "M600", a robot file, "dual" (E1500 + M600).
p:  plate pose(s). One stage: (6,) or (N, 6), the plate in the base frame, x y z (m), alpha beta gamma
    (rad), R = Rx(alpha) Ry(beta) Rz(gamma). Dual stage: (12,) or (N, 12), p1 = plate 1 in the world,
    then p2 = plate 2 in its base frame on plate 1 (docs/model.md section 6).
pd: their time derivatives (m/s, rad/s), the same shape; None: at rest.)";

constexpr const char* kOptions = R"(
model: the dual stage's: "coupled" (default; stage 2's inertia and weight load plate 1, docs/model.md
    section 6) or "decoupled" (the paper's eq. 31: each stage on its own still base).
Q_plate: one stage's generalized forces on the plate (6,) or (N, 6): N on x, y, z and N m per rad on
    alpha, beta, gamma; None: none. Leg damping always comes from the robot.
check_workspace: first refuse a pose with a leg outside its stroke or cond(J_d) over max_condition,
    as `gsp dynamics` does (gsp.WorkspaceError naming the stage and the leg).

Any input may be one state or a batch of N (a single state then serves every row); the result has the
batch's leading N. Entries must be finite and within gsp dynamics' ranges (|p|, |pd| <= 100, |pdd| <= 1e5,
|U| <= 1e8 N): ValueError otherwise, in its words. Computed without the GIL.)";

std::string doc(const char* head, const char* returns) {
  return std::string(head) + "\n" + kSystemAndState + "\n" + returns + "\n" + kOptions;
}

}  // namespace

void bindDynamics(py::module_& m) {
  // Each docstring starts with its Python signature: pybind11's would type
  // every array argument as "handle".
  py::options options;
  options.disable_function_signatures();
  m.def("task_space_model", &taskSpaceModel, py::arg("system"), py::arg("p"), py::arg("pd") = py::none(), py::kw_only(),
        py::arg("model") = py::none(), py::arg("Q_plate") = py::none(), py::arg("check_workspace") = true,
        doc("task_space_model(system, p, pd=None, *, model=\"coupled\", Q_plate=None, check_workspace=True) -> dict\n\n"
            "The task-space model Mbar(p) p'' + Cbar_pd + Pbar = J_d^T U + Qbar (docs/model.md sections 5-6).",
            "Returns a dict of arrays (with the batch's N first): Jd (6, 6) or (12, 12) = dd/dp (m/m, m/rad; "
            "block-diagonal for the dual stage), Mbar (kg, kg m, kg m^2), Cbar_pd = Cbar(p, p') p' (N, N m/rad), "
            "Pbar (gravity, N, N m/rad), Qbar (leg damping and Q_plate), the last three (6,) or (12,).")
            .c_str());
  m.def(
      "forward_dynamics",
      [](py::handle system, py::handle p, py::handle pd, py::handle U, py::handle model, py::handle Q_plate,
         bool check_workspace) {
        return dynamics(Direction::forward, system, p, pd, U, model, Q_plate, check_workspace);
      },
      py::arg("system"), py::arg("p"), py::arg("pd"), py::arg("U"), py::kw_only(), py::arg("model") = py::none(),
      py::arg("Q_plate") = py::none(), py::arg("check_workspace") = true,
      doc("forward_dynamics(system, p, pd, U, *, model=\"coupled\", Q_plate=None, check_workspace=True) -> "
          "numpy.ndarray\n\nForward dynamics: the plates' accelerations p'' from the leg forces U, through the reduced "
          "model.\n\n"
          "    >>> gsp.forward_dynamics(dual, dual.home(), np.zeros(12), U)          # one state: (12,)\n"
          "    >>> gsp.forward_dynamics(dual, P, PD, U_batch)                        # (N, 12) in, (N, 12) out",
          "U:  leg forces (N, + extends the leg), (6,) or (N, 6); the dual stage's (12,) or (N, 12), the lower "
          "stage's six first.\n\nReturns p'' (m/s^2, rad/s^2), the shape of p.")
          .c_str());
  m.def(
      "inverse_dynamics",
      [](py::handle system, py::handle p, py::handle pd, py::handle pdd, py::handle model, py::handle Q_plate,
         bool check_workspace) {
        return dynamics(Direction::inverse, system, p, pd, pdd, model, Q_plate, check_workspace);
      },
      py::arg("system"), py::arg("p"), py::arg("pd"), py::arg("pdd"), py::kw_only(), py::arg("model") = py::none(),
      py::arg("Q_plate") = py::none(), py::arg("check_workspace") = true,
      doc("inverse_dynamics(system, p, pd, pdd, *, model=\"coupled\", Q_plate=None, check_workspace=True) -> "
          "numpy.ndarray\n\nInverse dynamics: the leg forces U = J_d^-T (Mbar p'' + Cbar p' + Pbar - Qbar) for a plate "
          "motion.",
          "pdd: the plates' accelerations (m/s^2, rad/s^2), the shape of p.\n\nReturns U (N, + extends the leg), "
          "the shape of p; the dual stage's lower six first. With pd = pdd = 0: the forces that hold p still.")
          .c_str());
}

}  // namespace gsp::python
