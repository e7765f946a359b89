// Identification of one stage on a still base from what a rig records,
// its legs' lengths and its drives' forces (docs/model.md section 13):
//   1. the plate's pose from the lengths by forward kinematics, each sample
//      seeded by the one before;
//   2. the pose through a zero-phase low-pass (gsp/zero_phase_filter.h),
//      the rate and acceleration by central differences of the filtered
//      pose;
//   3. per leg and sample, U_i = (J_d^-T Y_base)_i beta + (F_c,i + R_i
//      exp(-(l'_i / v_s)^2)) tanh(l'_i / band): the base parameters
//      (gsp/regressor.h), each leg's Coulomb friction and, where the
//      nominal robot's drives have a Stribeck speed v_s, its rise R (the
//      breakaway over the Coulomb force), the shapes as the plant's friction
//      law has them (gsp/leg_drives.h) with the nominal speeds; these rows and the measured forces both through one
//      windowed-sinc low-pass of the same corner (parallel filtering: the
//      equations are linear in the unknowns, so a filter on both sides
//      leaves them exact and only takes the noise off), evaluated at
//      samples thinned to twice the corner, where the filtered noise is
//      about white; the first part fitted, the last kept for validation;
//   4. least squares, then again weighted by each leg's residual deviation;
//      the deviations of the estimates from (A^T W A)^-1.
// A record that does not excite every base parameter is refused with the
// condition number and the directions it leaves unexcited.
#pragma once

#include "gsp/regressor.h"
#include "gsp/stage_model.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gsp {

class IdentificationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a rig records of one stage: uniformly spaced samples.
struct StageRecord {
  std::vector<double> time;       // s
  std::vector<Vector6d> lengths;  // m, each leg's length between its joints' centres
  std::vector<Vector6d> forces;   // N, each drive's force along its leg
};

struct IdentificationOptions {
  double corner = 4.0;                // Hz, the zero-phase low-pass
  double validation_fraction = 0.25;  // the record's last part, not fitted
  double edge = 1.0;                  // s left out at the record's ends (the filter's transients)
  double max_condition = 1e6;         // of the column-scaled weighted regressor; refused above
  bool coulomb = true;                // dry friction per leg among the unknowns (Coulomb, and the Stribeck rise)
};

// The plate's motion, filtered, at every sample.
struct EstimatedMotion {
  std::vector<double> time;
  std::vector<Vector6d> p, pd, pdd;
  // Each leg's rate for the dry friction's shapes, from the lengths through
  // a wider low-pass (kFrictionCorner): a 4 Hz filter rounds off how fast a
  // leg reverses, where the friction law switches within a few mm/s.
  std::vector<Vector6d> leg_rates;
  double rate = 0;  // Hz
};

inline constexpr double kFrictionCorner = 25;  // Hz (at most a quarter of the record's rate)

// Steps 1 and 2. Throws IdentificationError for a record that is too short,
// not uniformly sampled, or whose lengths have no pose.
EstimatedMotion estimateMotion(const StageModel& m, const StageRecord& r, double corner);

struct IdentifiedStage {
  BaseParameters basis;  // the map from standard to base parameters
  // Of each unknown: the base parameters, then each leg's Coulomb force,
  // then (dry_friction_terms 2) each leg's Stribeck rise.
  std::vector<std::string> names;
  int dry_friction_terms = 0;                // per leg: 0, 1 (Coulomb) or 2 (and the Stribeck rise)
  Eigen::VectorXd estimate, sigma;           // per unknown, in its unit; sigma its standard deviation
  Eigen::MatrixXd covariance;                // of the estimates, sigma its diagonal's roots
  Eigen::VectorXd nominal;                   // the same combinations of the nominal robot
  Vector6d residual_rms = Vector6d::Zero();  // N, per leg over the fitted part
  double condition = 0;
  double fit_rate = 0;  // Hz, after thinning
  int fitted_samples = 0, validation_samples = 0;
  // N, per leg over the validation part: the nominal robot's prediction and the identified one's.
  Vector6d validation_rms_nominal = Vector6d::Zero(), validation_rms_identified = Vector6d::Zero();
  double validation_force_rms = 0;  // N, the measured forces' rms there (for scale)
  int base_count() const { return static_cast<int>(basis.base.size()); }
};

// Steps 1-4 against the nominal robot `m` (its basis, its friction band,
// its prediction for comparison).
IdentifiedStage identifyStage(const StageModel& m, const StageRecord& r, const IdentificationOptions& o = {});

// Dry friction among the unknowns: 0 (none), 1 (each leg's Coulomb force)
// or 2 (and its Stribeck rise, where the nominal robot's drives state a
// Stribeck speed and a breakaway above the Coulomb force on every leg).
int dryFrictionTerms(const StageModel& m, bool coulomb);

// One sample's rows of step 3 (6 x (base parameters + 6 dry)): per leg the
// base columns through J_d^-T, then the dry friction's shapes at the legs'
// `rates`; false where J_d is singular. gsp excite designs on the same rows.
bool identificationRows(const StageModel& m, const BaseParameters& basis, int dry, const Vector6d& p,
                        const Vector6d& pd, const Vector6d& pdd, const Vector6d& rates,
                        Eigen::Ref<Eigen::MatrixXd> rows);

// The drive forces a stage's robot predicts along an estimated motion: the
// reduced model with the drives' reflected inertia and their friction law.
void predictedForces(const StageModel& m, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd, Vector6d& U);

}  // namespace gsp
