#include "robot_validation.h"

#include "gsp/robot_file.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gsp {

namespace {

[[noreturn]] void fail(const RobotDescription& r, const std::string& item, const std::string& problem) {
  throw RobotFileError(r.source + ": " + item + ": " + problem);
}

// The ranges of a robot file's numbers: far beyond any hexapod of this kind,
// close enough that the model's products stay well inside double's range
// (a plate of 1e308 kg made every result Inf).
constexpr double kMaxMass = 1e6;        // kg
constexpr double kMaxMoment = 1e7;      // kg m^2
constexpr double kMaxCoordinate = 100;  // m: joints, centres of mass, leg lengths
constexpr double kMaxDamping = 1e8;     // N s/m
constexpr double kMaxForce = 1e8;       // N
constexpr double kMaxGravity = 100;     // m/s^2

void require_at_most(const RobotDescription& r, const std::string& item, double v, double max, const char* unit) {
  if (!(std::abs(v) <= max)) {
    std::ostringstream os;
    os << "must be within +-" << max << " " << unit << " (got " << v << ")";
    fail(r, item, os.str());
  }
}

std::string leg_name(int i) { return "leg " + std::to_string(i + 1); }

// `leg` >= 0 names the leg in errors; warnings stay one per distinct tensor.
void check_body(RobotDescription& r, const BodyInertia& b, const std::string& item, int leg, bool may_be_absent,
                bool strict) {
  if (may_be_absent && b.mass == 0 && b.inertia.isZero()) return;
  const std::string where = leg >= 0 ? " (" + leg_name(leg) + ")" : "";
  if (may_be_absent && b.inertia.isZero()) {  // a point mass (a payload drawn from tolerances on a robot without one)
    if (!(b.mass > 0)) fail(r, item + ".mass", "must be positive (got " + std::to_string(b.mass) + ")");
    require_at_most(r, item + ".mass", b.mass, kMaxMass, "kg");
    for (int k = 0; k < 3; ++k)
      require_at_most(r, item + ".com", b.com[k], kMaxCoordinate, "m");
    return;
  }
  if (!(b.mass > 0)) fail(r, item + ".mass" + where, "must be positive (got " + std::to_string(b.mass) + ")");
  require_at_most(r, item + ".mass" + where, b.mass, kMaxMass, "kg");
  for (int k = 0; k < 3; ++k)
    require_at_most(r, item + ".com" + where, b.com[k], kMaxCoordinate, "m");
  for (int k = 0; k < 9; ++k)
    require_at_most(r, item + ".inertia" + where, b.inertia(k), kMaxMoment, "kg m^2");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.inertia);
  const Eigen::Vector3d& m = eig.eigenvalues();
  if (!(m.minCoeff() > 0)) {
    std::ostringstream os;
    os << "inertia tensor is not positive definite (principal moments " << m.transpose() << ")";
    fail(r, item + ".inertia" + where, os.str());
  }
  // A real body's principal moments satisfy I_a <= I_b + I_c.
  const double slack = 1e-9 * m.sum();
  for (int a = 0; a < 3; ++a)
    if (m[a] > m[(a + 1) % 3] + m[(a + 2) % 3] + slack) {
      std::ostringstream os;
      os << r.source << ": " << item << ".inertia: principal moments " << m.transpose()
         << " break the triangle inequality (" << m[a] << " > " << m[(a + 1) % 3] << " + " << m[(a + 2) % 3]
         << "): no real body has this tensor";
      if (strict) throw RobotFileError(os.str());
      // Six identical leg bodies give one warning.
      if (std::find(r.warnings.begin(), r.warnings.end(), os.str()) == r.warnings.end()) r.warnings.push_back(os.str());
      return;
    }
}

// makeStageModel's home is the level pose whose mean leg length is mid-stroke.
// The mean length over the height z is convex, so such a pose exists (and
// its Newton search converges) when the mean's minimum is below mid-stroke;
// otherwise the legs are too short for the joint circles.
void check_mid_stroke_reachable(const RobotDescription& r) {
  const double target = 0.5 * (r.leg_min + r.leg_max);
  const auto mean_length = [&](double z) {
    double mean = 0;
    for (int i = 0; i < kLegs; ++i)
      mean += (Eigen::Vector3d(0, 0, z) + r.plate_joints[i] - r.base_joints[i]).norm();
    return mean / kLegs;
  };
  double lo = -1e3, hi = 1e3;  // m: the minimum lies between the joints' heights
  for (int it = 0; it < 200; ++it) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (mean_length(a) < mean_length(b))
      hi = b;
    else
      lo = a;
  }
  const double shortest = mean_length(0.5 * (lo + hi));
  if (!(shortest < target * (1 - 1e-9))) {
    std::ostringstream os;
    os << "no level pose puts the legs at mid-stroke: mid-stroke is " << target << " m but the joints are at least "
       << shortest
       << " m apart on average (the joint circles' radii and offsets); lengthen the legs or bring the circles closer";
    fail(r, "legs", os.str());
  }
}

}  // namespace

void validateRobot(RobotDescription& r, bool strict) {
  if (r.name.empty()) fail(r, "name", "must not be empty");
  if (!(r.leg_min > 0)) fail(r, "legs.length_min", "must be positive");
  if (!(r.leg_min < r.leg_max))
    fail(r, "legs",
         "length_min (" + std::to_string(r.leg_min) + ") must be less than length_max (" + std::to_string(r.leg_max) +
             ")");
  require_at_most(r, "legs.length_max", r.leg_max, kMaxCoordinate, "m");
  if (r.leg_damping < 0) fail(r, "legs.damping", "must not be negative");
  require_at_most(r, "legs.damping", r.leg_damping, kMaxDamping, "N s/m");
  if (!(r.force_limit > 0)) fail(r, "legs.force_limit", "must be positive");
  if (!std::isinf(r.force_limit)) require_at_most(r, "legs.force_limit", r.force_limit, kMaxForce, "N");  // inf: none
  if (!(r.gravity.allFinite())) fail(r, "gravity", "must be finite");
  require_at_most(r, "gravity", r.gravity.norm(), kMaxGravity, "m/s^2 in magnitude");
  for (int i = 0; i < kLegs; ++i)
    for (int k = 0; k < 3; ++k) {
      require_at_most(r, "geometry (" + leg_name(i) + "'s base joint)", r.base_joints[i][k], kMaxCoordinate, "m");
      require_at_most(r, "geometry (" + leg_name(i) + "'s plate joint)", r.plate_joints[i][k], kMaxCoordinate, "m");
    }

  const double tol = 1e-6;  // m: joints closer than this are one joint
  for (int i = 0; i < kLegs; ++i)
    for (int j = i + 1; j < kLegs; ++j) {
      if ((r.base_joints[i] - r.base_joints[j]).norm() < tol)
        fail(r, "geometry", "base joints of " + leg_name(i) + " and " + leg_name(j) + " coincide");
      if ((r.plate_joints[i] - r.plate_joints[j]).norm() < tol)
        fail(r, "geometry", "plate joints of " + leg_name(i) + " and " + leg_name(j) + " coincide");
    }

  for (int i = 0; i < kLegs; ++i) {
    const LegBodies& l = r.legs[i];
    check_body(r, l.base_cross, "bodies.base_cross", i, false, strict);
    check_body(r, l.cylinder, "bodies.cylinder", i, false, strict);
    check_body(r, l.piston, "bodies.piston", i, false, strict);
    check_body(r, l.top_cross, "bodies.top_cross", i, false, strict);
  }
  check_mid_stroke_reachable(r);
  check_body(r, r.plate, "bodies.plate", -1, false, strict);
  check_body(r, r.payload, "payload", -1, true, strict);
}

}  // namespace gsp
