#include "baseline_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <vector>

namespace gsp::baseline {

namespace {

using Scalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;

// Constants carry empty derivative vectors, which Eigen's AutoDiff treats as zero.
Mat3 rot(int axis, const Scalar& angle) {
  const Scalar c = cos(angle), s = sin(angle), one(1.0), zero(0.0);
  Mat3 R;
  if (axis == 0) R << one, zero, zero, zero, c, -s, zero, s, c;
  if (axis == 1) R << c, zero, s, zero, one, zero, -s, zero, c;
  if (axis == 2) R << c, -s, zero, s, c, zero, zero, zero, one;
  return R;
}

Vec3 constant(const Eigen::Vector3d& v) { return v.cast<Scalar>(); }
Mat3 constant(const Eigen::Matrix3d& m) { return m.cast<Scalar>(); }

struct Body {
  Mat3 R;    // orientation in the world
  Vec3 com;  // centre of mass in the world
  double mass;
  Eigen::Matrix3d inertia;  // about the centre of mass, body axes
};

// The bodies of one stage whose base frame is (R_B, o_B) in the world and
// whose plate pose in that frame is p: the inverse kinematics in closed form.
void stage_bodies(const RobotDescription& r, const Eigen::Matrix<Scalar, 6, 1>& p, const Mat3& R_B, const Vec3& o_B,
                  std::vector<Body>& bodies, std::vector<Scalar>& lengths) {
  const Mat3 R = rot(0, p[3]) * rot(1, p[4]) * rot(2, p[5]);
  const Vec3 t(p[0], p[1], p[2]);
  const auto world = [&](const Mat3& R_local, const Vec3& origin, const BodyInertia& b) {
    bodies.push_back({R_B * R_local, o_B + R_B * (origin + R_local * constant(b.com)), b.mass, b.inertia});
  };
  for (int i = 0; i < kLegs; ++i) {
    const Vec3 b = constant(r.base_joints[i]);
    const Vec3 l = t + R * constant(r.plate_joints[i]) - b;
    const Scalar d = l.norm();
    const Mat3 joint = rot(2, Scalar(r.joint_frame_angle[i]));
    const Vec3 u = joint.transpose() * (l / d);  // (sin psi, -sin theta cos psi, cos theta cos psi)
    const Scalar theta = atan2(-u[1], u[2]), psi = asin(u[0]);
    const Mat3 cross = joint * rot(0, theta), leg = cross * rot(1, psi);
    const Vec3 top = b + leg.col(2) * d;
    const LegBodies& lb = r.legs[i];
    world(cross, b, lb.base_cross);
    world(leg, b, lb.cylinder);
    world(leg, top, lb.piston);
    world(leg, top, lb.top_cross);
    lengths.push_back(d);
  }
  world(R, t, r.plate);
  if (r.payload.mass > 0) world(R, t, r.payload);
}

// The derivative vector, zero for a constant (whose vector is empty).
Eigen::VectorXd derivative(const Scalar& s, int n) {
  return s.derivatives().size() ? Eigen::VectorXd(s.derivatives()) : Eigen::VectorXd::Zero(n);
}

struct Evaluated {
  Eigen::MatrixXd M, Jd;
  Eigen::VectorXd P;
};

// Mbar = sum m Jv^T Jv + Jw^T I_world Jw, Pbar = -sum m Jv^T g, at p.
Evaluated evaluate(const DualStageModel* dual, const StageModel& single, const Eigen::VectorXd& p) {
  const int n = static_cast<int>(p.size());
  Eigen::Matrix<Scalar, 12, 1> x;
  for (int k = 0; k < n; ++k)
    x[k] = Scalar(p[k], Eigen::VectorXd::Unit(n, k));
  std::vector<Body> bodies;
  std::vector<Scalar> lengths;
  const Mat3 I3 = constant(Eigen::Matrix3d(Eigen::Matrix3d::Identity()));
  const Vec3 O3 = constant(Eigen::Vector3d(Eigen::Vector3d::Zero()));
  const RobotDescription& lower = dual ? dual->lower.robot : single.robot;
  stage_bodies(lower, x.head<6>(), I3, O3, bodies, lengths);
  if (dual) {
    const Mat3 R1 = rot(0, x[3]) * rot(1, x[4]) * rot(2, x[5]);
    const Vec3 t1(x[0], x[1], x[2]);
    const Mat3 R_B = R1 * constant(dual->mount.R);
    const Vec3 o_B = t1 + R1 * constant(dual->mount.t);
    stage_bodies(dual->upper.robot, x.tail<6>(), R_B, o_B, bodies, lengths);
  }
  Evaluated e{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(static_cast<int>(lengths.size()), n),
              Eigen::VectorXd::Zero(n)};
  const Eigen::Vector3d g = lower.gravity;
  for (const Body& b : bodies) {
    Eigen::MatrixXd Jv(3, n), Jw(3, n);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i) {
      Jv.row(i) = derivative(b.com[i], n).transpose();
      for (int j = 0; j < 3; ++j)
        R(i, j) = b.R(i, j).value();
    }
    Eigen::MatrixXd dR_all(9, n);  // row 3i+j: d R(i,j) / dp
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        dR_all.row(3 * i + j) = derivative(b.R(i, j), n).transpose();
    for (int k = 0; k < n; ++k) {
      Eigen::Matrix3d dR;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          dR(i, j) = dR_all(3 * i + j, k);
      const Eigen::Matrix3d W = dR * R.transpose();  // [w_k]x
      Jw.col(k) = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
    }
    e.M += b.mass * Jv.transpose() * Jv + Jw.transpose() * (R * b.inertia * R.transpose()) * Jw;
    e.P -= b.mass * Jv.transpose() * g;
  }
  for (size_t i = 0; i < lengths.size(); ++i)
    e.Jd.row(static_cast<int>(i)) = derivative(lengths[i], n).transpose();
  return e;
}

void reduced(const DualStageModel* dual, const StageModel& single, const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
             ReducedModel& out) {
  const Evaluated e = evaluate(dual, single, p);
  out.M = e.M;
  out.P = e.P;
  out.Jd = e.Jd;
  // Lagrange: c = Mdot p' - 1/2 d(p'^T M p')/dp, Mdot along p' (central differences).
  const double h = 1e-6;
  const Eigen::MatrixXd Mdot = (evaluate(dual, single, p + h * pd).M - evaluate(dual, single, p - h * pd).M) / (2 * h);
  Eigen::VectorXd grad(p.size());
  for (int k = 0; k < p.size(); ++k) {
    const Eigen::VectorXd step = h * Eigen::VectorXd::Unit(p.size(), k);
    grad[k] =
        (pd.dot(evaluate(dual, single, p + step).M * pd) - pd.dot(evaluate(dual, single, p - step).M * pd)) / (2 * h);
  }
  out.c = Mdot * pd - 0.5 * grad;
}

}  // namespace

void stageModel(const StageModel& m, const Eigen::VectorXd& p, const Eigen::VectorXd& pd, ReducedModel& out) {
  reduced(nullptr, m, p, pd, out);
}

void coupledModel(const DualStageModel& m, const Eigen::VectorXd& p, const Eigen::VectorXd& pd, ReducedModel& out) {
  reduced(&m, m.lower, p, pd, out);
}

Eigen::VectorXd coupledForwardDynamics(const DualStageModel& m, const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                                       const Eigen::VectorXd& U) {
  ReducedModel r;
  coupledModel(m, p, pd, r);
  Eigen::VectorXd damping(12);
  damping << Eigen::VectorXd::Constant(6, m.lower.leg_damping), Eigen::VectorXd::Constant(6, m.upper.leg_damping);
  const Eigen::VectorXd leg_rates = r.Jd * pd;
  const Eigen::VectorXd rhs = r.Jd.transpose() * (U - damping.cwiseProduct(leg_rates)) - r.c - r.P;
  return r.M.ldlt().solve(rhs);
}

}  // namespace gsp::baseline
