#include "gsp/physical_consistency.h"

#include "gsp/stage_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <nlopt.hpp>

#include <cmath>
#include <sstream>

namespace gsp {

namespace {

constexpr int kBodies = 6 * 3 + 1;  // each leg's cross, cylinder and piston; the plate

int body_start(int b) { return b < 18 ? kRegressorLegColumns * (b / 3) + 10 * (b % 3) : 6 * kRegressorLegColumns; }

// The ten parameters of J (the inverse of pseudoInertia).
void from_pseudo_inertia(const Eigen::Matrix4d& J, double* v) {
  const Eigen::Matrix3d S = J.topLeftCorner<3, 3>();
  const Eigen::Matrix3d I = S.trace() * Eigen::Matrix3d::Identity() - S;
  v[0] = J(3, 3);
  for (int k = 0; k < 3; ++k)
    v[1 + k] = J(k, 3);
  v[4] = I(0, 0);
  v[5] = I(1, 1);
  v[6] = I(2, 2);
  v[7] = I(0, 1);
  v[8] = I(0, 2);
  v[9] = I(1, 2);
}

BodyInertia body_of(const double* v) {
  BodyInertia b;
  b.mass = v[0];
  b.com = Eigen::Vector3d(v[1], v[2], v[3]) / v[0];
  Eigen::Matrix3d I;
  I << v[4], v[7], v[8], v[7], v[5], v[9], v[8], v[9], v[6];
  const Eigen::Vector3d& c = b.com;
  b.inertia = I - b.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  return b;
}

}  // namespace

BodyInertia physicalTopCross(const BodyInertia& b) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.inertia);
  Eigen::Vector3d m = eig.eigenvalues();  // ascending
  if (!(m[2] > m[0] + m[1])) return b;
  // Raise the two smaller moments in proportion until they sum to the largest (and a millionth).
  const double raise = m[2] * (1 + 1e-6) / (m[0] + m[1]);
  m[0] *= raise;
  m[1] *= raise;
  BodyInertia out = b;
  out.inertia = eig.eigenvectors() * m.asDiagonal() * eig.eigenvectors().transpose();
  return out;
}

Eigen::Matrix4d pseudoInertia(const double* v) {
  Eigen::Matrix3d I;
  I << v[4], v[7], v[8], v[7], v[5], v[9], v[8], v[9], v[6];
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
  J.topRightCorner<3, 1>() = Eigen::Vector3d(v[1], v[2], v[3]);
  J.bottomLeftCorner<1, 3>() = Eigen::RowVector3d(v[1], v[2], v[3]);
  J(3, 3) = v[0];
  return J;
}

StandardParameters writtenOffsets(const RobotDescription& nominal) {
  StandardParameters offsets = StandardParameters::Zero();
  for (int i = 0; i < kLegs; ++i) {
    const auto top = inertialParameters(physicalTopCross(nominal.legs[i].top_cross));
    for (int k = 0; k < 10; ++k)
      offsets[kRegressorLegColumns * i + 20 + k] = top[static_cast<size_t>(k)];
  }
  return offsets;
}

namespace {

// The parameters of a body's pseudo-inertia J = L L^T (L lower triangular,
// its ten entries in x) and the drives' terms as squares: every point a
// physical robot.
struct Parametrisation {
  static constexpr int kVariables = kBodies * 10 + 12;
  StandardParameters offsets;

  static void lower(const double* x, Eigen::Matrix4d& L) {
    L.setZero();
    int k = 0;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c <= r; ++c)
        L(r, c) = x[k++];
  }
  StandardParameters theta(const double* x) const {
    StandardParameters t;
    for (int b = 0; b < kBodies; ++b) {
      Eigen::Matrix4d L;
      lower(x + 10 * b, L);
      double v[10];
      from_pseudo_inertia(L * L.transpose(), v);
      for (int k = 0; k < 10; ++k)
        t[body_start(b) + k] = v[k] + offsets[body_start(b) + k];
    }
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 2; ++k) {
        const double u = x[10 * kBodies + 2 * i + k];
        t[kRegressorLegColumns * i + 30 + k] = u * u;
      }
    return t;
  }
  // df/dx from g = df/dtheta.
  void gradient(const double* x, const StandardParameters& g, double* grad) const {
    for (int b = 0; b < kBodies; ++b) {
      const double* gb = g.data() + body_start(b);
      // dtheta/dJ's adjoint: m = J33, h = J(0:3, 3), I = tr(S) 1 - S.
      Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
      G(3, 3) = gb[0];
      for (int k = 0; k < 3; ++k)
        G(k, 3) = G(3, k) = gb[1 + k] / 2;
      G(0, 0) = gb[5] + gb[6];
      G(1, 1) = gb[4] + gb[6];
      G(2, 2) = gb[4] + gb[5];
      G(0, 1) = G(1, 0) = -gb[7] / 2;
      G(0, 2) = G(2, 0) = -gb[8] / 2;
      G(1, 2) = G(2, 1) = -gb[9] / 2;
      Eigen::Matrix4d L;
      lower(x + 10 * b, L);
      const Eigen::Matrix4d dL = 2 * G * L;  // d tr(G L L^T) / dL
      int k = 0;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c <= r; ++c)
          grad[10 * b + k++] = dL(r, c);
    }
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 2; ++k) {
        const int j = 10 * kBodies + 2 * i + k;
        grad[j] = 2 * x[j] * g[kRegressorLegColumns * i + 30 + k];
      }
  }
  // A starting point: each body's J with its eigenvalues raised to `floor`.
  void start(const StandardParameters& theta, double* x) const {
    for (int b = 0; b < kBodies; ++b) {
      double v[10];
      for (int k = 0; k < 10; ++k)
        v[k] = theta[body_start(b) + k] - offsets[body_start(b) + k];
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(pseudoInertia(v));
      const double floor = 1e-6 * std::max(1e-9, eig.eigenvalues().cwiseAbs().maxCoeff());
      const Eigen::Matrix4d J =
          eig.eigenvectors() * eig.eigenvalues().cwiseMax(floor).asDiagonal() * eig.eigenvectors().transpose();
      const Eigen::Matrix4d L = J.llt().matrixL();
      int k = 0;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c <= r; ++c)
          x[10 * b + k++] = L(r, c);
    }
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 2; ++k)
        x[10 * kBodies + 2 * i + k] = std::sqrt(std::max(0.0, theta[kRegressorLegColumns * i + 30 + k]));
  }
};

}  // namespace

ConsistentParameters consistentParameters(const StandardParameters& nominal, const StandardParameters& offsets,
                                          const BaseParameters& basis, const Eigen::VectorXd& beta,
                                          const Eigen::MatrixXd* covariance) {
  const int nb = static_cast<int>(basis.base.size());
  // Each parameter's size: its body's nominal mass (at least 1 kg), over
  // 0.5 m for the first moments, over 0.25 m^2 for the inertia; the drives'
  // terms their own.
  StandardParameters s;
  for (int b = 0; b < kBodies; ++b) {
    const int j = body_start(b);
    const double mass = std::max(1.0, std::abs(nominal[j]));
    s[j] = mass;
    for (int k = 1; k < 4; ++k)
      s[j + k] = 0.5 * mass;
    for (int k = 4; k < 10; ++k)
      s[j + k] = 0.25 * mass;
  }
  for (int i = 0; i < 6; ++i) {
    s[kRegressorLegColumns * i + 30] = std::max(10.0, nominal[kRegressorLegColumns * i + 30]);
    s[kRegressorLegColumns * i + 31] = std::max(100.0, nominal[kRegressorLegColumns * i + 31]);
  }
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(nb, kStandardParameters);
  Eigen::VectorXd size(nb);
  for (int r = 0; r < nb; ++r) {
    P(r, basis.base[static_cast<size_t>(r)]) = 1;
    for (size_t d = 0; d < basis.dependent.size(); ++d)
      P(r, basis.dependent[d]) = basis.K(r, static_cast<Eigen::Index>(d));
    size[r] = std::max(std::abs(beta[r]), s[basis.base[static_cast<size_t>(r)]]);
  }
  // The misfit's weight W (f = r^T W r): the estimates' inverse covariance,
  // or, for exact base parameters, each one's size to the power -2.
  Eigen::MatrixXd W;
  if (covariance) {
    W = covariance->topLeftCorner(nb, nb).ldlt().solve(Eigen::MatrixXd::Identity(nb, nb));
    W = 0.5 * (W + W.transpose());
  } else {
    W = size.array().inverse().square().matrix().asDiagonal();
  }
  // The nominal robot as a prior: each standard parameter within a quarter
  // of its size of the nominal one (one deviation). It settles what the
  // base parameters leave free (the masses of the bodies that turn about a
  // base joint, which leg forces on a still base cannot see but a moving
  // base carries) and keeps a weakly excited estimate that no real body has
  // from inflating them; where the record is informative its inverse
  // covariance outweighs the prior by far. Exact base parameters (no
  // covariance) get a faint pull only, to settle the free ones.
  const double pull = covariance ? 1 / (0.25 * 0.25) : 1e-14 * W.diagonal().minCoeff() * std::pow(size.minCoeff(), 2);

  struct Problem {
    const Parametrisation* par;
    const Eigen::MatrixXd *P, *W;
    const Eigen::VectorXd* beta;
    const StandardParameters *nominal, *s;
    double pull;
    double unit = 1;  // f's value at the start: L-BFGS works on f / unit
  };
  Parametrisation par{offsets};
  Problem problem{&par, &P, &W, &beta, &nominal, &s, pull};
  const auto objective = [](unsigned n, const double* x, double* grad, void* data) {
    const Problem& p = *static_cast<const Problem*>(data);
    const StandardParameters theta = p.par->theta(x);
    const Eigen::VectorXd r = *p.P * theta - *p.beta;
    const Eigen::VectorXd Wr = *p.W * r;
    const StandardParameters d = (theta - *p.nominal).cwiseQuotient(*p.s);
    if (grad) {
      const StandardParameters g = (2 * (p.P->transpose() * Wr) + 2 * p.pull * d.cwiseQuotient(*p.s)) / p.unit;
      p.par->gradient(x, g, grad);
    }
    (void)n;
    return (r.dot(Wr) + p.pull * d.squaredNorm()) / p.unit;
  };
  std::vector<double> x(Parametrisation::kVariables);
  par.start(nominal, x.data());
  problem.unit = std::max(1e-300, objective(0, x.data(), nullptr, &problem));
  nlopt::opt opt(nlopt::LD_LBFGS, Parametrisation::kVariables);
  opt.set_min_objective(objective, &problem);
  opt.set_ftol_rel(1e-15);
  opt.set_xtol_rel(1e-13);
  opt.set_maxeval(20000);
  opt.set_vector_storage(20);
  double value = 0;
  ConsistentParameters out;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // The last point is as good as the arithmetic allows.
  } catch (const std::runtime_error&) {
    // NLopt's generic failure (a line search that cannot go on): x holds
    // the best point found, and what it misses is reported below.
  }
  out.iterations = opt.get_numevals();
  out.theta = par.theta(x.data());
  const Eigen::VectorXd met = basis.combine(out.theta), mismatch = met - beta;
  for (int r = 0; r < nb; ++r)
    out.base_mismatch = std::max(out.base_mismatch, std::abs(mismatch[r]) / size[r]);
  out.misfit = covariance ? mismatch.dot(W * mismatch) / nb : 0;
  for (int r = 0; r < nb; ++r) {
    const double sigma = covariance ? std::sqrt((*covariance)(r, r)) : 0;
    const double off = std::abs(mismatch[r]);
    if (!(off <= (covariance ? 2 * sigma : 1e-6 * size[r]))) {
      std::ostringstream os;
      os << standardParameterName(basis.base[static_cast<size_t>(r)]) << " (base parameter " << r + 1 << "): " << met[r]
         << " written against " << beta[r] << " identified";
      if (covariance) os << " (" << off / sigma << " sigma)";
      out.unmet.push_back(os.str());
    }
  }
  return out;
}

RobotDescription robotWithParameters(const RobotDescription& nominal, const StandardParameters& theta,
                                     const Vector6d& coulomb, const Vector6d* stribeck_rise) {
  RobotDescription r = nominal;
  r.warnings.clear();
  const StandardParameters offsets = writtenOffsets(nominal);
  for (int i = 0; i < kLegs; ++i) {
    double v[10];
    const auto body = [&](int first) {
      for (int k = 0; k < 10; ++k)
        v[k] = theta[kRegressorLegColumns * i + first + k] - offsets[kRegressorLegColumns * i + first + k];
      return body_of(v);
    };
    r.legs[i].base_cross = body(0);
    r.legs[i].cylinder = body(10);
    r.legs[i].piston = body(20);
    r.legs[i].top_cross = physicalTopCross(nominal.legs[i].top_cross);
    LegActuator& a = r.actuators[i];
    // m_r = J (2 pi / lead)^2 at the nominal lead (20 mm where it has none).
    if (!(a.screw_lead > 0)) a.screw_lead = 0.020;
    const double turn = a.screw_lead / (2 * 3.14159265358979323846);
    a.rotor_inertia = std::max(0.0, theta[kRegressorLegColumns * i + 30]) * turn * turn;
    a.viscous = std::max(0.0, theta[kRegressorLegColumns * i + 31]);
    const double rise = std::max(0.0, stribeck_rise ? (*stribeck_rise)[i] : a.breakaway - a.coulomb);
    a.coulomb = std::max(0.0, coulomb[i]);
    a.breakaway = a.coulomb + rise;
  }
  r.has_actuators = true;
  double v[10];
  for (int k = 0; k < 10; ++k)
    v[k] = theta[6 * kRegressorLegColumns + k];
  r.plate = body_of(v);
  r.payload = BodyInertia{};  // in the plate's parameters
  r.leg_damping = 0;          // in the viscous friction
  return r;
}

}  // namespace gsp
