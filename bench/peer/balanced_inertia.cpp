#include "balanced_inertia.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdio>

namespace gsp::peer {
namespace {

constexpr double kMargin = 1e-6;

std::string moments(const Eigen::Vector3d& l) {
  char text[96];
  std::snprintf(text, sizeof text, "%.6g %.6g %.6g", l[0], l[1], l[2]);
  return text;
}

void balance(const std::string& name, BodyInertia& body, std::vector<std::string>& changes) {
  const Eigen::Matrix3d before = body.inertia;
  body.inertia = balancedInertia(before);
  if (body.inertia == before) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> a(before), b(body.inertia);
  const std::string line =
      name + ": principal moments " + moments(a.eigenvalues()) + " -> " + moments(b.eigenvalues()) + " kg m^2";
  if (std::find(changes.begin(), changes.end(), line) == changes.end())  // once for six identical legs
    changes.push_back(line);
}

}  // namespace

Eigen::Matrix3d balancedInertia(const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Vector3d l = eig.eigenvalues();  // ascending
  if (l[2] <= l[0] + l[1]) return inertia;
  l[2] = (l[0] + l[1]) * (1 - kMargin);
  if (inertia.isDiagonal(0.0)) {
    // Keep the body's axes exactly: lower the diagonal entry that was largest.
    Eigen::Matrix3d out = inertia;
    Eigen::Index k = 0;
    inertia.diagonal().maxCoeff(&k);
    out(k, k) = l[2];
    return out;
  }
  return eig.eigenvectors() * l.asDiagonal() * eig.eigenvectors().transpose();
}

RobotDescription withBalancedInertia(RobotDescription r, std::vector<std::string>& changes) {
  const char* names[] = {"base cross", "cylinder", "piston", "top cross"};
  for (int i = 0; i < kLegs; ++i) {
    BodyInertia* bodies[] = {&r.legs[i].base_cross, &r.legs[i].cylinder, &r.legs[i].piston, &r.legs[i].top_cross};
    for (int b = 0; b < 4; ++b)
      balance(r.name + " " + names[b], *bodies[b], changes);
  }
  balance(r.name + " plate", r.plate, changes);
  if (r.payload.mass > 0) balance(r.name + " payload", r.payload, changes);
  return r;
}

}  // namespace gsp::peer
