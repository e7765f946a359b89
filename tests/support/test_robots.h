// Shared test fixtures: the shipped robots, random states and a matrix
// comparison that prints the worst mismatch.
#pragma once

#include "robot_fixtures.h"

#include "gsp/dual_stage.h"
#include "gsp/full_coordinates.h"
#include "gsp/stage_model.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace gsp::test {

using fixtures::dual;  // the E1500 carrying the M600 on the default mount
using fixtures::e1500;
using fixtures::m600;

// Both robots, for parameterised tests.
struct NamedRobot {
  std::string name;
  const StageModel* model;
};
std::vector<NamedRobot> bothRobots();

using Rng = std::mt19937_64;

// A state of the stage's 24 coordinates near the robot's home, not
// necessarily on the constraint manifold (the kernels are defined anywhere).
Vector24d randomCoordinates(const StageModel& m, Rng& rng);
Vector24d randomRates(Rng& rng, double scale = 0.5);
// A plate pose around home: +-0.1 m and +-0.1 rad.
Vector6d randomPose(const StageModel& m, Rng& rng, double scale = 1.0);
Vector6d randomVector6(Rng& rng, double scale);
double uniform(Rng& rng, double lo, double hi);

// Passes when |a - b| <= tol * max(1, |b|) entry by entry; the message names
// the worst entry.
template <class A, class B>
::testing::AssertionResult CompareMatrices(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double tol,
                                           const std::string& what = "") {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << what << ": sizes differ";
  double worst = -1;
  Eigen::Index wr = 0, wc = 0;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double scale = std::max(1.0, std::abs(double(b(r, c))));
      const double err = std::abs(double(a(r, c)) - double(b(r, c))) / scale;
      if (!(err <= worst) || std::isnan(err)) {
        worst = std::isnan(err) ? INFINITY : err;
        wr = r;
        wc = c;
      }
    }
  if (worst <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": entry (" << wr << ", " << wc << ") " << a(wr, wc) << " vs "
                                       << b(wr, wc) << ", scaled error " << worst << " > " << tol;
}

// Passes when max |a - b| <= tol * max(1, max |b|): for finite differences,
// whose error is absolute on the scale of the whole quantity.
template <class A, class B>
::testing::AssertionResult CompareToScale(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double tol,
                                          const std::string& what = "") {
  const double scale = std::max(1.0, double(b.cwiseAbs().maxCoeff()));
  return CompareMatrices(a / scale, b / scale, tol, what + " (relative to its largest entry)");
}

}  // namespace gsp::test
