// One stage's inverse and forward kinematics and the workspace check, one
// state or a batch, computed without the GIL; failures in gsp ik / gsp fk's
// words.
#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "workspace_check.h"
#include "models.h"
#include "text_output.h"

#include "gsp/kinematics.h"

#include <fmt/format.h>

#include <memory>

namespace gsp::python {

namespace {

const StageModel& requireStage(const System& s, const char* function) {
  if (!s.stage())
    throw py::type_error(std::string(function) +
                         " takes one stage: for the dual stage, call it with dual.lower on p[..., :6] and dual.upper "
                         "on p[..., 6:]");
  return *s.stage();
}

py::dict inverseKinematics(py::handle system, py::handle p, py::handle pd, bool check_workspace) {
  const System sys(system);
  const StageModel& m = requireStage(sys, "inverse_kinematics");
  const StateArray P = stateArray(p, "p", 6, kMaxPose, "m, rad");
  const StateArray PD = stateArrayOrZeros(pd, "pd", 6, kMaxRate, "m/s, rad/s");
  const Batch b = commonBatch({&P, &PD});
  py::array_t<double> lengths = outputArray(b, {6}), q = outputArray(b, {18}), qd = outputArray(b, {18}),
                      s = outputArray(b, {18}), H = outputArray(b, {18, 6}), Jd = outputArray(b, {6, 6});
  double *o_lengths = lengths.mutable_data(), *o_q = q.mutable_data(), *o_qd = qd.mutable_data(),
         *o_s = s.mutable_data(), *o_H = H.mutable_data(), *o_Jd = Jd.mutable_data();
  {
    py::gil_scoped_release release;
    StageKinematics k;
    for (long r = 0; r < b.rows; ++r) {
      const Vector6d pose = P.vec<6>(r);
      if (Status st = inverseKinematics(m, pose, PD.vec<6>(r), k); !st.ok())
        fail(st, fmt::format("{} inverse kinematics at the pose {}", m.robot.name, studies::poseText(pose)), b.row(r));
      if (check_workspace)
        if (Status st = checkWorkspaceQuickly(m, pose); !st.ok())
          fail(st, fmt::format("the pose {} is outside {}'s workspace", studies::poseText(pose), m.robot.name),
               b.row(r));
      Eigen::Map<Vector6d>(o_lengths + 6 * r) = k.lengths;
      Eigen::Map<Vector18d>(o_q + 18 * r) = k.q;
      Eigen::Map<Vector18d>(o_qd + 18 * r) = k.qd;
      Eigen::Map<Vector18d>(o_s + 18 * r) = k.s;
      writeRowMajor(k.H, o_H + 108 * r);
      writeRowMajor(k.Jd, o_Jd + 36 * r);
    }
  }
  py::dict out;
  out["lengths"] = lengths;
  out["q"] = q;
  out["qd"] = qd;
  out["s"] = s;
  out["H"] = H;
  out["Jd"] = Jd;
  return out;
}

py::object forwardKinematics(py::handle system, py::handle lengths, py::handle seed, int max_iterations,
                             double tolerance, bool full_output) {
  const System sys(system);
  const StageModel& m = requireStage(sys, "forward_kinematics");
  if (!(max_iterations >= 1 && max_iterations <= 1000))
    throw InputError("max_iterations must be within 1..1000, got " + std::to_string(max_iterations));
  if (!(tolerance > 0 && tolerance < 1))
    throw InputError(fmt::format("tolerance must be in (0, 1) m, got {}", tolerance));
  const StateArray D = stateArray(lengths, "lengths", 6, kMaxPose, "m");
  const StateArray S =
      seed.is_none() ? constantState(m.home.data(), 6) : stateArray(seed, "seed", 6, kMaxPose, "m, rad");
  const Batch b = commonBatch({&D, &S});
  py::array_t<double> p = outputArray(b, {6}), residual = outputArray(b, {});
  py::array_t<int> iterations(b.batch ? std::vector<py::ssize_t>{b.rows} : std::vector<py::ssize_t>{});
  double *o_p = p.mutable_data(), *o_residual = residual.mutable_data();
  int* o_iterations = iterations.mutable_data();
  {
    py::gil_scoped_release release;
    const ForwardKinematicsOptions options{max_iterations, tolerance};
    ForwardKinematicsResult result;
    for (long r = 0; r < b.rows; ++r) {
      const Vector6d d = D.vec<6>(r), start = S.vec<6>(r);
      if (Status st = gsp::forwardKinematics(m, d, start, result, options); !st.ok())
        fail(st,
             fmt::format("{} forward kinematics of the leg lengths ({:.6g}) from the seed {}", m.robot.name,
                         fmt::join(d.data(), d.data() + 6, ", "), studies::poseText(start)),
             b.row(r));
      Eigen::Map<Vector6d>(o_p + 6 * r) = result.p;
      o_residual[r] = result.residual;
      o_iterations[r] = result.iterations;
    }
  }
  if (!full_output) return std::move(p);
  return py::make_tuple(p, iterations, residual);
}

void checkWorkspaceOf(py::handle system, py::handle p) {
  const System sys(system);
  const int width = sys.dual() ? 12 : 6;
  const StateArray P = stateArray(p, "p", width, kMaxPose, "m, rad");
  const Batch b = commonBatch({&P});
  py::gil_scoped_release release;
  for (long r = 0; r < b.rows; ++r) {
    if (const DualStageModel* d = sys.dual()) {
      if (Status st = checkWorkspaceQuickly(d->lower, P.vec<12>(r).head<6>()); !st.ok())
        fail(st, "p[0..5] (plate 1 in the world) is outside " + d->lower.robot.name + "'s workspace", b.row(r), 1);
      if (Status st = checkWorkspaceQuickly(d->upper, P.vec<12>(r).tail<6>()); !st.ok())
        fail(st, "p[6..11] (plate 2 on plate 1) is outside " + d->upper.robot.name + "'s workspace", b.row(r), 2);
    } else if (Status st = checkWorkspaceQuickly(*sys.stage(), P.vec<6>(r)); !st.ok()) {
      fail(st, "the pose p is outside " + sys.stage()->robot.name + "'s workspace", b.row(r));
    }
  }
}

}  // namespace

void bindKinematics(py::module_& m) {
  // Each docstring starts with its Python signature: pybind11's would type
  // every array argument as "handle".
  py::options options;
  options.disable_function_signatures();
  m.def("inverse_kinematics", &inverseKinematics, py::arg("stage"), py::arg("p"), py::arg("pd") = py::none(),
        py::kw_only(), py::arg("check_workspace") = true,
        R"(inverse_kinematics(stage, p, pd=None, *, check_workspace=True) -> dict

Closed-form inverse kinematics of one stage (docs/model.md section 3; paper eq. 9 and 12).

stage: a gsp.Stage (or a robot's name or file).
p:  (6,) or (N, 6): the plate pose in the base frame, x y z (m), alpha beta gamma (rad),
    R = Rx(alpha) Ry(beta) Rz(gamma).
pd: (6,) or (N, 6): its time derivative (m/s, rad/s); default zero.
check_workspace: also refuse a pose with a leg outside its stroke or cond(J_d) over the stage's
    max_condition (gsp.WorkspaceError, as `gsp ik`).

Returns a dict of arrays, each with the batch's leading N when p or pd is a batch:
  lengths (6,)   the leg lengths d (m, between the joint centres)
  q (18,)        d, theta, psi (m, rad) in the order of docs/model.md's X
  qd (18,)       q' = H p'
  s (18,)        q'' = H p'' + s
  H (18, 6)      dq/dp
  Jd (6, 6)      J_d = dd/dp (m/m, m/rad), the rows of H for d
Raises gsp.WorkspaceError when no leg configuration reaches the pose, naming the leg.
Computed without the GIL.)");

  m.def(
      "forward_kinematics", &forwardKinematics, py::arg("stage"), py::arg("lengths"), py::arg("seed") = py::none(),
      py::kw_only(), py::arg("max_iterations") = 30, py::arg("tolerance") = 1e-13, py::arg("full_output") = false,
      R"(forward_kinematics(stage, lengths, seed=None, *, max_iterations=30, tolerance=1e-13, full_output=False) -> numpy.ndarray

Forward kinematics of one stage: the plate pose from its six leg lengths (Newton on the loop equations).

stage:   a gsp.Stage (or a robot's name or file).
lengths: (6,) or (N, 6): leg lengths d (m), within the strokes [leg_min, leg_max].
seed:    (6,) or (N, 6): the starting pose (x y z in m, alpha beta gamma in rad); default the stage's home.
max_iterations, tolerance: Newton's limits; tolerance on the largest leg-length residual (m).

Returns p, (6,) or (N, 6): the plate pose in the base frame (m, rad); with full_output=True the tuple
(p, iterations, residual). Raises gsp.WorkspaceError for lengths outside the strokes or no convergence,
in `gsp fk`'s words. Computed without the GIL.)");

  m.def("check_workspace", &checkWorkspaceOf, py::arg("system"), py::arg("p"),
        R"(check_workspace(system, p) -> None

Raises gsp.WorkspaceError when a pose is outside the workspace: a leg outside its stroke, cond(J_d)
over max_condition, or unreachable; naming the leg as `gsp dynamics` does. Returns None otherwise.

system: a gsp.Stage (p: (6,) or (N, 6)) or a gsp.DualStage (p: (12,) or (N, 12), p1 in the world then p2 on
plate 1), or a name as forward_dynamics takes it. Units m and rad.)");
}

}  // namespace gsp::python
