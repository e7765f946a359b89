// Identification of one stage (gsp/identification.h, docs/model.md section
// 13): the zero-phase filter against its closed-form response, the
// excitation's derivatives against finite differences, and the estimator on
// records of a plant that is not the nominal robot, with encoder and force
// noise: its estimates against the plant's own base parameters within the
// deviations it reports, and those deviations against the scatter over
// seeds.
#include "identification_records.h"
#include "test_robots.h"

#include "gsp/excitation.h"
#include "gsp/excitation_design.h"
#include "gsp/identification.h"
#include "gsp/kinematics.h"
#include "gsp/robot_file.h"
#include "gsp/zero_phase_filter.h"

#include <cmath>
#include <iostream>

namespace gsp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ZeroPhaseFilter, PassesTheBandWithoutPhaseAndStopsAboveIt) {
  const double rate = 1000, corner = 4;
  // |H|^2 of the fourth-order Butterworth, run twice: 1 / (1 + (f/fc)^8),
  // in the bilinear transform's warped frequency.
  const auto gain = [&](double f) {
    const double r = std::tan(kPi * f / rate) / std::tan(kPi * corner / rate);
    return 1 / (1 + std::pow(r, 8));
  };
  for (double f : {0.5, 4.0, 16.0}) {
    std::vector<double> x(20000);
    for (size_t k = 0; k < x.size(); ++k)
      x[k] = std::sin(2 * kPi * f * static_cast<double>(k) / rate);
    zeroPhaseLowPass(x, rate, corner);
    // Away from the ends: the same sine times the gain, no lag.
    double worst = 0;
    for (size_t k = 5000; k < 15000; ++k)
      worst = std::max(worst, std::abs(x[k] - gain(f) * std::sin(2 * kPi * f * static_cast<double>(k) / rate)));
    EXPECT_LT(worst, 1e-6) << f << " Hz";
  }
  std::vector<double> ramp(3000);
  for (size_t k = 0; k < ramp.size(); ++k)
    ramp[k] = 0.3 + 2e-3 * static_cast<double>(k);
  std::vector<double> filtered = ramp;
  zeroPhaseLowPass(filtered, rate, corner);
  for (size_t k = 0; k < ramp.size(); ++k)
    ASSERT_NEAR(filtered[k], ramp[k], 1e-8 * (1 + std::abs(ramp[k]))) << k;
  EXPECT_THROW(zeroPhaseLowPass(filtered, rate, 600), std::invalid_argument);
}

TEST(FourierExcitation, StartsAtRestAndItsDerivativesAreItsPoses) {
  FourierExcitation x;
  Rng rng(3);
  std::vector<double> c(static_cast<size_t>(x.freeCoefficients()));
  for (double& v : c)
    v = uniform(rng, -0.02, 0.02);
  x.setFree(c.data());
  x.centre << 0.1, 0, 1.7, 0, 0.05, 0;
  Vector6d p, pd, pdd, pa, pb, unused;
  x.sample(0, p, pd, pdd);
  EXPECT_LT((p - x.centre).norm(), 1e-15);
  EXPECT_LT(pd.norm(), 1e-14);
  EXPECT_LT(pdd.norm(), 1e-13);
  x.sample(x.period, p, pd, pdd);
  EXPECT_LT((p - x.centre).norm() + pd.norm() + pdd.norm(), 1e-12);
  // Central differences, step 1e-4 s: truncation about h^2 |q'''| / 6.
  const double h = 1e-4;
  for (double t : {0.7, 3.3, 8.1}) {
    x.sample(t, p, pd, pdd);
    Vector6d da, db;
    x.sample(t - h, pa, da, unused);
    x.sample(t + h, pb, db, unused);
    EXPECT_LT(((pb - pa) / (2 * h) - pd).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT(((db - da) / (2 * h) - pdd).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Identification, RecoversAChangedPlantWithinItsOwnDeviations) {
  const StageModel nominal = makeStageModel(loadRobot("E1500"));
  const StageModel plant = makeStageModel(changedPlant(nominal.robot));
  const FourierExcitation x = testExcitation(nominal);
  // The plant's own base parameters, Coulomb forces and Stribeck rises
  // (none: its breakaway is its Coulomb force; the nominal robot's drives
  // have a Stribeck speed, so the estimator fits the rise too): the truth.
  const BaseParameters basis = baseParameters(nominal);
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(basis.base.size()) + 12);
  truth.head(basis.base.size()) = basis.combine(standardParameters(plant));
  for (int i = 0; i < 6; ++i)
    truth[static_cast<Eigen::Index>(basis.base.size()) + i] = plant.robot.actuators[i].coulomb;

  // Assumed noise of the class of the E1500's drives: a 1 um encoder
  // (an absolute multiturn encoder through a 20 mm lead reads 0.02 um) and
  // 20 N of motor current noise (0.2 % of the peak force).
  constexpr int kSeeds = 20;
  const int nu = static_cast<int>(truth.size());
  Eigen::MatrixXd estimates(nu, kSeeds), sigmas(nu, kSeeds);
  IdentifiedStage last;
  double nees = 0;  // mean over the seeds of the normalised squared error: nu when the covariance is right
  for (int s = 0; s < kSeeds; ++s) {
    last = identifyStage(nominal, recordOf(plant, x, 40, 500, 1e-6, 20, 100 + s));
    ASSERT_EQ(last.estimate.size(), nu);
    estimates.col(s) = last.estimate;
    sigmas.col(s) = last.sigma;
    const Eigen::VectorXd error = last.estimate - truth;
    nees += error.dot(last.covariance.ldlt().solve(error)) / kSeeds;
  }
  int outside = 0, ratio_off = 0;
  double worst_ratio = 1;
  for (int j = 0; j < nu; ++j) {
    for (int s = 0; s < kSeeds; ++s)
      if (std::abs(estimates(j, s) - truth[j]) > 3 * sigmas(j, s)) ++outside;
    const double mean = estimates.row(j).mean();
    const double scatter = std::sqrt((estimates.row(j).array() - mean).square().sum() / (kSeeds - 1));
    const double claimed = std::sqrt(sigmas.row(j).array().square().mean());
    const double ratio = claimed / scatter;
    if (ratio > 2 || ratio < 0.5) {
      ++ratio_off;
      std::cout << "[ info ] " << last.names[static_cast<size_t>(j)] << ": claimed " << claimed << ", scatter "
                << scatter << "\n";
    }
    worst_ratio = std::max({worst_ratio, ratio, 1 / ratio});
  }
  std::cout << "[ info ] " << nu << " unknowns, condition " << last.condition << ", " << last.fitted_samples
            << " samples fitted at " << last.fit_rate << " Hz; outside 3 sigma: " << outside << " of " << nu * kSeeds
            << "; claimed/scatter worst " << worst_ratio << "; mean NEES " << nees << "\n";
  std::cout << "[ info ] validation rms per leg: nominal " << last.validation_rms_nominal.transpose()
            << " N, identified " << last.validation_rms_identified.transpose() << " N\n";
  // A normal estimator puts 0.27 % outside 3 sigma; the estimates of one
  // seed are correlated, so an unlucky seed moves several at once: allow
  // 2 %, and check the covariance as a whole by the NEES (chi-squared with
  // nu degrees of freedom per seed when the covariance is right; its mean
  // over 20 seeds then has a deviation of sqrt(2 nu / 20) = 0.03 nu). The
  // bounds [0.7, 1.5] nu leave room for what the thinned, filtered noise
  // keeps of its correlation (measured: 1.13 nu, the deviations about 6 %
  // low).
  EXPECT_LE(outside, nu * kSeeds / 50);
  EXPECT_GT(nees, 0.7 * nu);
  EXPECT_LT(nees, 1.5 * nu);
  EXPECT_EQ(ratio_off, 0);
  EXPECT_LT(last.validation_rms_identified.maxCoeff(), 0.1 * last.validation_rms_nominal.maxCoeff());
}

TEST(Identification, RefusesARecordThatDoesNotExcite) {
  const StageModel nominal = makeStageModel(loadRobot("E1500"));
  FourierExcitation still;
  still.centre = nominal.home;
  FourierExcitation heave = still;
  heave.a[2][0] = 0.02;
  heave.b[2][1] = 0.01;
  for (const FourierExcitation* x : {&still, &heave}) {
    try {
      identifyStage(nominal, recordOf(nominal, *x, 30, 500, 1e-6, 20, 1));
      ADD_FAILURE() << "a record without excitation was identified";
    } catch (const IdentificationError& e) {
      const std::string what = e.what();
      std::cout << "[ info ] " << what.substr(0, 300) << "\n";
      EXPECT_NE(what.find("condition number"), std::string::npos) << what;
      EXPECT_NE(what.find("least excited directions"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace gsp::test

namespace gsp::test {
namespace {

// The search lowers the condition from its start and keeps every limit,
// checked again here on a finer grid than the search's own samples.
TEST(ExcitationDesign, LowersTheConditionInsideTheLimits) {
  for (const char* name : {"E1500", "M600"}) {
    const StageModel m = makeStageModel(loadRobot(name));
    ExcitationDesignOptions o;
    o.evaluations = 300;
    const ExcitationDesign d = designExcitation(m, o);
    std::cout << "[ info ] " << name << ": condition " << d.start_condition << " -> " << d.condition << " in "
              << d.evaluations << " evaluations; stroke use " << d.stroke_use << ", speed " << d.max_speed << " of "
              << d.speed_limit << " m/s, force " << d.max_force << " of " << d.force_limit << " N\n";
    EXPECT_TRUE(d.within_limits);
    EXPECT_LT(d.condition, d.start_condition);
    ExcitationDesignOptions fine = o;
    fine.samples = 1000;
    const ExcitationDesign again = assessExcitation(m, d.excitation, fine);
    EXPECT_LT(again.stroke_use, 1.02);
    EXPECT_LT(again.max_speed, 1.02 * d.speed_limit);
    EXPECT_LT(again.max_force, 1.02 * d.force_limit);
  }
}

}  // namespace
}  // namespace gsp::test
