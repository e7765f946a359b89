// Frequency-domain screening against the time domain: the linearised legs
// against the exact inverse kinematics, and on 32 sea states near the
// limits (the MSS semisubmersible and the closed-form frigate, the deck
// stack and the lab stack, long- and short-crested, each at the Hs whose
// screened MPM fills the stroke) the screened MPM of the stroke-deciding
// leg's excursion within 10 % of the time domain's own (Rayleigh from the
// exact legs' variance and up-crossings over 1 h of a sea of 400
// components, 2000 short-crested), (the variances
// are printed: an hour's record of a sea whose components beat over longer
// than that scatters by about 10 % in variance, 5 % in the MPM), and the records' largest excursions scattered about
// the MPM as extremes should.
#include "robot_fixtures.h"

#include "gsp/scenario.h"
#include "gsp/sea_screening.h"
#include "gsp/ship_motion.h"
#include "gsp/vessel_rao.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace gsp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
const std::string kSemisub = std::string(GSP_SOURCE_DIR) + "/vessels/mss_semisub/semisub.toml";

DualStageModel deck_stack() {
  Transform lever;
  lever.t << 0, 0, 10.5;
  return makeDeckModel(fixtures::m600(), lever);
}

TEST(SeaScreening, LinearLegsAreTheKinematicsDerivative) {
  for (const DualStageModel& m : {deck_stack(), fixtures::dual()}) {
    const bool deck = m.mounting == Mounting::deck;
    const Vector6d goal = deck ? deckGoal(m) : Vector6d(kPlate2Goal.data());
    const LinearLegModel lin = linearLegModel(m, goal, 0.05);
    const Vector6d home1 = deck ? Vector6d::Zero() : Vector6d(dualHome(m, goal).head<6>());
    EXPECT_LT((stackLegLengths(m, home1, goal, Vector6d::Zero()) - lin.home).norm(), 1e-15);
    // The linear legs' error falls with the square of the motion: a
    // derivative, not a secant (100 times smaller for a motion 10 times).
    Vector6d xi;
    xi << 1e-2, -2e-2, 1.5e-2, 1e-2, -1e-2, 2e-2;
    const auto error = [&](double f) {
      return (stackLegLengths(m, home1, goal, f * xi) - lin.home - lin.per_motion * (f * xi)).cwiseAbs().maxCoeff();
    };
    EXPECT_GT(error(1) / error(0.1), 70) << deck;
    EXPECT_LT(error(1) / error(0.1), 130) << deck;
    // The ship rising lifts stage 2's base under a plate held still: every
    // upper leg shortens, by at most the rise.
    for (int i = 6; i < 12; ++i) {
      EXPECT_LT(lin.per_motion(i, 2), 0) << i;
      EXPECT_GT(lin.per_motion(i, 2), -1) << i;
    }
    for (int i = 0; i < 12; ++i)
      if (!deck || i >= 6) {
        EXPECT_GT(lin.room[i], 0) << i;
      }
  }
}

TEST(SeaScreening, RayleighMostProbableMaximum) {
  // One peak: the Rayleigh mode, sigma; many: sqrt(2 ln N) and the next
  // term of the mode's expansion (the root moves by about 1 / (2 ln N)^(3/2)).
  EXPECT_NEAR(mostProbableMaximum(4.0, 10, 10), 2.0, 1e-12);
  const double n = 1e6, u = mostProbableMaximum(1.0, 1, n);
  EXPECT_NEAR(u, std::sqrt(2 * std::log(n)), 0.02);
  EXPECT_GT(u, std::sqrt(2 * std::log(n)) - 1e-3);
  EXPECT_EQ(mostProbableMaximum(0.0, 1, 100), 0.0);
}

struct Case {
  bool semisub, deck, short_crested;
  double hs, tp, heading_deg;
};

struct TimeDomain {
  LegVector variance = LegVector::Zero(), mpm = LegVector::Zero(), largest = LegVector::Zero();
};

// The legs over `duration` at 4 Hz from a 200-component sea, exactly.
TimeDomain time_domain(const DualStageModel& m, const Vector6d& goal, const LinearLegModel& lin,
                       const ShipMotionOptions& o, double duration) {
  const ShipMotion sea(o);
  const double step = 0.25;
  const long n = std::lround(duration / step);
  ShipMotionSampler sampler(sea, 0.0, step);
  const Vector6d home1 = m.mounting == Mounting::deck ? Vector6d::Zero() : Vector6d(dualHome(m, goal).head<6>());
  LegVector sum = LegVector::Zero(), sum2 = LegVector::Zero(), largest = LegVector::Zero();
  Eigen::Matrix<long, 12, 1> crossings = Eigen::Matrix<long, 12, 1>::Zero();
  std::vector<LegVector> x(n);
  MotionSample s;
  for (long k = 0; k < n; ++k) {
    sampler.next(s);
    x[k] = stackLegLengths(m, home1, goal, s.pose) - lin.home;
    sum += x[k];
  }
  const LegVector mean = sum / static_cast<double>(n);
  for (long k = 0; k < n; ++k) {
    const LegVector d = x[k] - mean;
    sum2 += d.cwiseAbs2();
    largest = largest.cwiseMax(x[k].cwiseAbs());
    if (k > 0)
      for (int i = 0; i < 12; ++i)
        if (x[k - 1][i] - mean[i] <= 0 && d[i] > 0) ++crossings[i];
  }
  TimeDomain t;
  t.variance = sum2 / static_cast<double>(n);
  t.largest = largest;
  for (int i = 0; i < 12; ++i)
    if (crossings[i] > 0) t.mpm[i] = mostProbableMaximum(t.variance[i], duration / crossings[i], duration);
  return t;
}

TEST(SeaScreening, AgreesWithTheTimeDomainOn32SeaStates) {
  const auto semisub = std::make_shared<const VesselRaos>(readVessel(kSemisub));
  std::vector<Case> cases;
  const double tps[] = {6, 8, 10, 13};
  const double headings[] = {180, 135, 90, 30};
  for (bool semi : {true, false})
    for (int k = 0; k < 16; ++k) {
      const double tp = tps[k % 4], heading = headings[(k / 4 + (semi ? 0 : 1)) % 4];
      cases.push_back({semi, k % 2 == 0, k % 3 == 0, 0.0, tp, heading});
    }
  const double duration = 3600;
  double worst_mpm = 0, worst_variance = 0, ratio_sum = 0;
  int counted = 0;
  for (const Case& c : cases) {
    const DualStageModel m = c.deck ? deck_stack() : fixtures::dual();
    const Vector6d goal = c.deck ? deckGoal(m) : Vector6d(kPlate2Goal.data());
    const LinearLegModel lin = linearLegModel(m, goal, 0.05);
    ShipMotionOptions o;
    o.significant_height = c.hs;
    o.peak_period = c.tp;
    o.heading = c.heading_deg * kDeg;
    o.crests = c.short_crested ? Crests::short_crested : Crests::long_crested;
    o.seed = 7;
    // Enough components that the record samples the spectrum (and, short-
    // crested, its directions: a narrow roll resonance met by oblique waves
    // is otherwise a few components' lottery).
    o.components = c.short_crested ? 2000 : 400;
    if (c.semisub) o.vessel = semisub;
    const LegMoments unit = legMoments(lin, o, c.tp, o.heading, o.crests, o.spreading_exponent);
    // At the height whose screened MPM just fills the stroke: the sea states
    // near the limits, where the screening must decide and the legs are in
    // their stroke (far beyond it the exact legs bend away from the linear).
    const LegScreening at1 = legScreening(unit, 1.0, duration);
    const double hs = 1 / largestStrokeUse(lin, at1).use;
    o.significant_height = hs;
    const LegScreening fd = legScreening(unit, hs, duration);
    const TimeDomain td = time_domain(m, goal, lin, o, duration);
    // The stroke-deciding leg: the largest screened excursion over room.
    const int leg = largestStrokeUse(lin, fd).leg;
    const double mpm_error = std::abs(fd.excursion_mpm[leg] / td.mpm[leg] - 1);
    const double variance_error = std::abs(fd.excursion_rms[leg] * fd.excursion_rms[leg] / td.variance[leg] - 1);
    std::printf("%-8s %-4s %-5s Hs %.2f Tp %4.1f %5.0f deg  leg %2d  MPM fd %.4f td %.4f (%+.1f %%), largest %.4f\n",
                c.semisub ? "semisub" : "frigate", c.deck ? "deck" : "lab", c.short_crested ? "short" : "long", hs,
                c.tp, c.heading_deg, leg, fd.excursion_mpm[leg], td.mpm[leg],
                100 * (fd.excursion_mpm[leg] / td.mpm[leg] - 1), td.largest[leg]);
    EXPECT_LT(mpm_error, 0.10) << c.tp << " " << c.heading_deg;
    worst_mpm = std::max(worst_mpm, mpm_error);
    worst_variance = std::max(worst_variance, variance_error);
    ratio_sum += td.largest[leg] / fd.excursion_mpm[leg];
    ++counted;
  }
  // One record's largest scatters about the MPM (a Gumbel spread of about
  // 1 / (2 ln N) of it); over 32 records the mean ratio is near 1, a little
  // above it (the largest's mean exceeds its mode).
  const double mean_ratio = ratio_sum / counted;
  std::printf("worst MPM difference %.1f %%, worst variance difference %.1f %%, mean largest / MPM %.3f\n",
              100 * worst_mpm, 100 * worst_variance, mean_ratio);
  EXPECT_GT(mean_ratio, 0.97);
  EXPECT_LT(mean_ratio, 1.12);
}

}  // namespace
}  // namespace gsp::test
