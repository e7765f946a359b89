#include "gsp/physical_consistency.h"

#include "gsp/stage_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace gsp {

namespace {

constexpr int kBodies = 6 * 3 + 1;  // each leg's cross, cylinder and piston; the plate

int body_start(int b) { return b < 18 ? kRegressorLegColumns * (b / 3) + 10 * (b % 3) : 6 * kRegressorLegColumns; }

std::string body_name(int b) {
  static const char* kinds[3] = {"cross", "cylinder", "piston"};
  return b < 18 ? "leg " + std::to_string(b / 3 + 1) + " " + kinds[b % 3] : std::string("plate");
}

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
    const auto top = inertialParameters(nominal.legs[i].top_cross);
    for (int k = 0; k < 10; ++k)
      offsets[kRegressorLegColumns * i + 20 + k] = top[static_cast<size_t>(k)];
  }
  return offsets;
}

ConsistentParameters consistentParameters(const StandardParameters& nominal, const StandardParameters& offsets,
                                          const BaseParameters& basis, const Eigen::VectorXd& beta,
                                          int max_iterations) {
  // Scales: each body's nominal mass (at least 1 kg), its first moments
  // over 0.5 m, its inertia over 0.25 m^2; the drives' terms their own.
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
  // beta = P theta; in scaled parameters z = theta / s, A = P diag(s).
  const int nb = static_cast<int>(basis.base.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nb, kStandardParameters);
  for (int r = 0; r < nb; ++r) {
    A(r, basis.base[static_cast<size_t>(r)]) = s[basis.base[static_cast<size_t>(r)]];
    for (size_t d = 0; d < basis.dependent.size(); ++d)
      A(r, basis.dependent[d]) = basis.K(r, static_cast<Eigen::Index>(d)) * s[basis.dependent[d]];
  }
  const Eigen::LDLT<Eigen::MatrixXd> AAt(A * A.transpose());
  const auto onto_base = [&](StandardParameters& z) {
    const Eigen::VectorXd gap = A * z - beta;
    z -= A.transpose() * AAt.solve(gap);
  };
  // Each body's floor: a millionth of its nominal scale in kg m^2.
  const auto onto_physical = [&](StandardParameters& z) {
    bool changed = false;
    for (int b = 0; b < kBodies; ++b) {
      const int j = body_start(b);
      double v[10], o[10];
      for (int k = 0; k < 10; ++k) {
        v[k] = z[j + k] * s[j + k] - offsets[j + k];
        o[k] = offsets[j + k];
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(pseudoInertia(v));
      const double floor = 1e-6 * 0.25 * s[j];
      if (eig.eigenvalues().minCoeff() >= floor) continue;
      const Eigen::Vector4d clipped = eig.eigenvalues().cwiseMax(floor);
      from_pseudo_inertia(eig.eigenvectors() * clipped.asDiagonal() * eig.eigenvectors().transpose(), v);
      for (int k = 0; k < 10; ++k)
        z[j + k] = (v[k] + o[k]) / s[j + k];
      changed = true;
    }
    for (int i = 0; i < 6; ++i)
      for (int k : {30, 31}) {
        double& x = z[kRegressorLegColumns * i + k];
        if (x < 0) {
          x = 0;
          changed = true;
        }
      }
    return changed;
  };

  ConsistentParameters out;
  StandardParameters z = nominal.cwiseQuotient(s);
  onto_base(z);
  while (out.iterations < max_iterations) {
    StandardParameters before = z;
    if (!onto_physical(z)) break;
    onto_base(z);
    ++out.iterations;
    if ((z - before).cwiseAbs().maxCoeff() < 1e-13) break;
  }
  out.theta = z.cwiseProduct(s);
  const Eigen::VectorXd mismatch = basis.combine(out.theta) - beta;
  out.base_mismatch = (mismatch.cwiseAbs().array() / beta.cwiseAbs().array().max(1e-9)).maxCoeff();
  for (int b = 0; b < kBodies; ++b) {
    const int j = body_start(b);
    double v[10];
    for (int k = 0; k < 10; ++k)
      v[k] = out.theta[j + k] - offsets[j + k];
    const double least = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(pseudoInertia(v)).eigenvalues().minCoeff();
    if (!(least > 0)) {
      std::ostringstream os;
      os << body_name(b) << ": smallest pseudo-inertia eigenvalue " << least << " kg m^2 (no real body)";
      out.violations.push_back(os.str());
    }
  }
  for (int i = 0; i < 6; ++i)
    for (int k : {30, 31})
      if (out.theta[kRegressorLegColumns * i + k] < 0) {
        std::ostringstream os;
        os << standardParameterName(kRegressorLegColumns * i + k) << " is " << out.theta[kRegressorLegColumns * i + k]
           << ", below zero";
        out.violations.push_back(os.str());
      }
  return out;
}

RobotDescription robotWithParameters(const RobotDescription& nominal, const StandardParameters& theta,
                                     const Vector6d& coulomb) {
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
    LegActuator& a = r.actuators[i];
    // m_r = J (2 pi / lead)^2 at the nominal lead (20 mm where it has none).
    if (!(a.screw_lead > 0)) a.screw_lead = 0.020;
    const double turn = a.screw_lead / (2 * 3.14159265358979323846);
    a.rotor_inertia = std::max(0.0, theta[kRegressorLegColumns * i + 30]) * turn * turn;
    a.viscous = std::max(0.0, theta[kRegressorLegColumns * i + 31]);
    const double rise = std::max(0.0, a.breakaway - a.coulomb);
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
