// The ship-motion generator: the spectrum and the sea drawn from it, the
// seed, the exact derivatives, the fast sampler, the RAOs' closed-form
// limits, the symmetry of head seas, a calm sea and the option checks.
#include "test_robots.h"

#include "gsp/ship_motion.h"

#include <cmath>
#include <functional>

namespace gsp::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

// An option set that moves every component: short-crested bow-quartering
// seas, underway.
ShipMotionOptions allDegreesOfFreedom() {
  ShipMotionOptions o;
  o.crests = Crests::short_crested;
  o.heading = 135 * kDeg;
  o.ship.speed = 6.0;
  return o;
}

// Largest |value| of each motion component over samples.
Vector6d peak(const std::vector<MotionSample>& s, Vector6d MotionSample::*field) {
  Vector6d m = Vector6d::Zero();
  for (const MotionSample& x : s)
    m = m.cwiseMax((x.*field).cwiseAbs());
  return m;
}

// Passes when every component of a stays within tol times that component's
// own peak (so small motions such as roll are held to the same relative
// standard as heave).
::testing::AssertionResult CloseToPeak(const std::vector<Vector6d>& a, const std::vector<Vector6d>& b,
                                       const Vector6d& peaks, double tol, const std::string& what) {
  for (std::size_t n = 0; n < a.size(); ++n)
    for (int j = 0; j < 6; ++j)
      if (std::abs(a[n][j] - b[n][j]) > tol * peaks[j])
        return ::testing::AssertionFailure() << what << ": sample " << n << " component " << j << ": " << a[n][j]
                                             << " vs " << b[n][j] << ", more than " << tol << " x peak " << peaks[j];
  return ::testing::AssertionSuccess();
}

TEST(SeaState, MiddleOfTheWmoRangesAndFullyDevelopedPeriods) {
  const double expected[9] = {0, 0.05, 0.3, 0.875, 1.875, 3.25, 5.0, 7.5, 11.5};
  for (int s = 0; s <= 8; ++s)
    EXPECT_EQ(seaStateSignificantHeight(s), expected[s]) << "sea state " << s;
  // w_p = 0.4 sqrt(g/Hs): 11.21 s at Hs = 5 m.
  EXPECT_NEAR(fullyDevelopedPeakPeriod(5.0), 2 * kPi / (0.4 * std::sqrt(9.81 / 5.0)), 1e-12);
  EXPECT_NEAR(fullyDevelopedPeakPeriod(5.0), 11.2143, 1e-4);
  EXPECT_EQ(fullyDevelopedPeakPeriod(0.0), 0.0);
  const ShipMotion m;  // the paper's sea state 6
  EXPECT_EQ(m.significantHeight(), 5.0);
  EXPECT_EQ(m.peakPeriod(), fullyDevelopedPeakPeriod(5.0));
}

TEST(Bretschneider, IntegratesToHsSquaredOver16) {
  for (const auto& [hs, tp] : {std::pair{5.0, 11.2}, {1.0, 5.0}, {11.5, 17.0}}) {
    // Simpson over [0.2, 40] w_p: below, exp(-5/4 5^4) = 0; above, the
    // missing fraction is 1 - exp(-5/4 / 40^4) = 4.9e-7, and Simpson's error
    // with 4e5 intervals is far smaller, so 1e-6 of m0 bounds both.
    const double wp = 2 * kPi / tp, a = 0.2 * wp, b = 40 * wp;
    const int n = 400000;
    const double h = (b - a) / n;
    double sum = bretschneiderSpectrum(a, hs, tp) + bretschneiderSpectrum(b, hs, tp);
    for (int i = 1; i < n; ++i)
      sum += (i % 2 ? 4 : 2) * bretschneiderSpectrum(a + i * h, hs, tp);
    const double m0 = sum * h / 3;
    EXPECT_NEAR(m0 / (hs * hs / 16), 1.0, 1e-6) << "Hs " << hs << " Tp " << tp;
    // The spectrum peaks at w_p.
    EXPECT_GT(bretschneiderSpectrum(wp, hs, tp), bretschneiderSpectrum(wp * 1.001, hs, tp));
    EXPECT_GT(bretschneiderSpectrum(wp, hs, tp), bretschneiderSpectrum(wp * 0.999, hs, tp));
  }
}

TEST(Bretschneider, EnergyFractionAndItsInverse) {
  const double tp = 11.2;
  // The fraction below w_p is exp(-5/4) exactly.
  EXPECT_NEAR(bretschneiderEnergyFraction(2 * kPi / tp, tp), std::exp(-1.25), 1e-15);
  // A round trip through pow/log/exp: a few ulps.
  for (double u : {1e-6, 0.01, 0.5, 0.99, 0.999999})
    EXPECT_NEAR(bretschneiderEnergyFraction(bretschneiderFrequencyAt(u, tp), tp), u, 1e-14) << u;
}

TEST(ShipMotion, EqualEnergyComponentsCarryM0) {
  for (const ShipMotionOptions& o : {ShipMotionOptions{}, allDegreesOfFreedom()}) {
    const ShipMotion m(o);
    ASSERT_EQ(m.components().size(), 200u);
    double variance = 0, last = 0;
    for (const WaveComponent& c : m.components()) {
      variance += c.amplitude * c.amplitude / 2;
      // Bands in increasing order, so frequencies strictly increase.
      EXPECT_GT(c.frequency, last);
      last = c.frequency;
    }
    // 200 equal terms: rounding only.
    EXPECT_NEAR(variance, 5.0 * 5.0 / 16, 1e-13);
  }
}

TEST(ShipMotion, WaveElevationVarianceMatchesM0OverALongRecord) {
  // The sample variance of a sum of sinusoids tends to sum a^2/2 = m0; the
  // cross terms of two components decay as 1/(|w_i - w_j| T). With 50
  // components (bands ~0.008 rad/s apart near the peak) over 40000 s, seeds
  // 1..20 stay within 0.3% of m0, so 1.5% is a safe bound.
  ShipMotionOptions o;
  o.components = 50;
  const double m0 = 5.0 * 5.0 / 16, dt = 0.5;
  const int n = 80000;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    o.seed = seed;
    const ShipMotion m(o);
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const double e = m.waveElevation(i * dt);
      sum += e;
      sum2 += e * e;
    }
    const double mean = sum / n, variance = sum2 / n - mean * mean;
    EXPECT_NEAR(variance / m0, 1.0, 0.015) << "seed " << seed;
    // Hs = 4 sqrt(m0), to half the variance's relative bound.
    EXPECT_NEAR(4 * std::sqrt(variance), 5.0, 5.0 * 0.0075) << "seed " << seed;
  }
}

TEST(ShipMotion, SameSeedSameMotionBitForBit) {
  const ShipMotionOptions o = allDegreesOfFreedom();
  const ShipMotion a(o), b(o);
  ShipMotionOptions other = o;
  other.seed = o.seed + 1;
  const ShipMotion c(other);
  double difference = 0;
  for (double t : {0.0, 0.37, 12.5, 59.99, 3600.0}) {
    MotionSample sa, sb, sc;
    a.sample(t, sa);
    b.sample(t, sb);
    c.sample(t, sc);
    EXPECT_TRUE(sa.pose == sb.pose && sa.rate == sb.rate && sa.accel == sb.accel) << "t = " << t;
    difference = std::max(difference, (sa.pose - sc.pose).cwiseAbs().maxCoeff());
  }
  // Another seed is another sea: metres of heave apart, not rounding.
  EXPECT_GT(difference, 0.1);
}

TEST(ShipMotion, DerivativesMatchCentralDifferences) {
  const ShipMotion m(allDegreesOfFreedom());
  // Central differences with h = 1e-3 s: truncation (h w)^2 / 6 of the
  // derivative with w_e up to 5.2 rad/s here (4.5e-6 for that component,
  // whose share is small: ~1.5e-7 is measured), rounding eps |q| / h^2 ~ 2e-10
  // for the second difference; 1e-5 of each component's peak bounds both.
  const double h = 1e-3;
  std::vector<MotionSample> exact;
  std::vector<Vector6d> rate_fd, accel_fd, rate, accel;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.3 * i;
    MotionSample s0, sp, sm;
    m.sample(t, s0);
    m.sample(t + h, sp);
    m.sample(t - h, sm);
    exact.push_back(s0);
    rate.push_back(s0.rate);
    accel.push_back(s0.accel);
    rate_fd.push_back((sp.pose - sm.pose) / (2 * h));
    accel_fd.push_back((sp.pose - 2 * s0.pose + sm.pose) / (h * h));
  }
  EXPECT_TRUE(CloseToPeak(rate, rate_fd, peak(exact, &MotionSample::rate), 1e-5, "rate"));
  EXPECT_TRUE(CloseToPeak(accel, accel_fd, peak(exact, &MotionSample::accel), 1e-5, "accel"));
  // The accelerations of the rates: the same differences one order up.
  std::vector<Vector6d> accel_from_rate;
  for (int i = 0; i < 200; ++i) {
    MotionSample sp, sm;
    m.sample(0.3 * i + h, sp);
    m.sample(0.3 * i - h, sm);
    accel_from_rate.push_back((sp.rate - sm.rate) / (2 * h));
  }
  EXPECT_TRUE(CloseToPeak(accel, accel_from_rate, peak(exact, &MotionSample::accel), 1e-5, "accel from rate"));
}

TEST(ShipMotionSampler, MatchesDirectEvaluation) {
  for (const ShipMotionOptions& o : {ShipMotionOptions{}, allDegreesOfFreedom()}) {
    const ShipMotion m(o);
    // 60 s at 1 kHz, the simulation's use. Each resync restarts the phasors
    // exactly; between resyncs (1000 steps) their rounding grows like
    // sqrt(n) eps, and the direct sum has its own eps w t in the argument:
    // ~5e-14 of the peak is measured, 1e-12 is the documented bound.
    const std::size_t n = 60001;
    const std::vector<MotionSample> fast = sampleShipMotion(m, 0.0, 1e-3, n);
    std::vector<MotionSample> direct(n);
    for (std::size_t i = 0; i < n; ++i)
      m.sample(static_cast<double>(i) * 1e-3, direct[i]);
    for (Vector6d MotionSample::*f : {&MotionSample::pose, &MotionSample::rate, &MotionSample::accel}) {
      std::vector<Vector6d> a, b;
      for (std::size_t i = 0; i < n; ++i) {
        a.push_back(fast[i].*f);
        b.push_back(direct[i].*f);
      }
      // Components that are zero by symmetry (head seas) have no peak to
      // scale by; hold them to an absolute 1e-20 (they are exactly 0).
      const Vector6d peaks = peak(direct, f).cwiseMax(Vector6d::Constant(1e-8));
      EXPECT_TRUE(CloseToPeak(a, b, peaks, 1e-12, "sampler vs direct"));
    }
  }
}

TEST(ShipMotionSampler, StepsThroughTheGrid) {
  const ShipMotion m;
  ShipMotionSampler s(m, 10.0, 0.25, 3);
  MotionSample x, y;
  for (int n = 0; n < 10; ++n) {
    EXPECT_EQ(s.time(), 10.0 + 0.25 * n);
    s.next(x);
    m.sample(10.0 + 0.25 * n, y);
    EXPECT_TRUE(CompareMatrices(x.pose, y.pose, 1e-14, "pose"));
  }
}

TEST(ShipResponse, LongWavesFollowTheSurface) {
  // The limit w -> 0, taken at w = 1e-5 rad/s: the largest correction is
  // roll's damping phase 2 zeta w / w_n = 3.5e-6 (then speed's alpha - 1 ~
  // Fn sqrt(kL) = 8e-6 at 8 m/s, and kT ~ 6e-11), so 1e-5 relative bounds them.
  const std::complex<double> i(0, 1);
  const double w = 1e-5, k = w * w / 9.81, tol = 1e-5;
  for (double speed : {0.0, 8.0})
    for (double beta_deg : {0.0, 45.0, 90.0, 135.0, 180.0, 250.0}) {
      ShipParticulars ship;
      ship.speed = speed;
      const double beta = beta_deg * kDeg, c = std::cos(beta), s = std::sin(beta);
      const ShipResponse r = shipResponse(ship, w, beta);
      const std::string where = "heading " + std::to_string(beta_deg) + " deg, speed " + std::to_string(speed);
      EXPECT_LT(std::abs(r.rao[2] - 1.0), tol) << "heave, " << where;
      EXPECT_LT(std::abs(r.rao[4] - i * k * c), tol * k) << "pitch -> the slope, " << where;
      EXPECT_LT(std::abs(r.rao[3] + i * k * s), tol * k) << "roll -> the slope, " << where;
      if (speed != 0) continue;  // at speed the unrestrained modes scale by g k / w_e^2
      const double B = ship.block_coefficient * ship.beam, L = ship.length;
      EXPECT_LT(std::abs(r.rao[0] + i * c), tol) << "surge -> the particle orbit, " << where;
      EXPECT_LT(std::abs(r.rao[1] + i * s), tol) << "sway -> the particle orbit, " << where;
      EXPECT_LT(std::abs(r.rao[5] + k * s * c * L * L / (L * L + B * B)), tol * k) << "yaw, " << where;
    }
}

TEST(ShipResponse, ModuliAreJensensClosedForms) {
  // Jensen, Mansour & Olsen (2004) in the paper's own (modulus) form,
  // written out independently: heave eta |F|, pitch eta |G|.
  const double g = 9.81;
  for (double speed : {0.0, 6.0})
    for (double beta_deg : {180.0, 150.0, 120.0, 60.0})
      for (double w : {0.3, 0.5, 0.7, 1.0, 1.4}) {
        ShipParticulars ship;
        ship.speed = speed;
        const double L = ship.length, B = ship.block_coefficient * ship.beam, T = ship.draft;
        const double beta = beta_deg * kDeg, k = w * w / g, Fn = speed / std::sqrt(g * L);
        const double alpha = 1 - Fn * std::sqrt(k * L) * std::cos(beta), we = alpha * w;
        const double A = 2 * std::sin(we * we * B / (2 * g)) * std::exp(-we * we * T / g);
        const double ke = std::abs(k * std::cos(beta));
        const double f = std::hypot(1 - k * T, A * A / (k * B * alpha * alpha * alpha));
        const double kappa = std::exp(-k * T);
        const double F = kappa * f * 2 / (ke * L) * std::sin(ke * L / 2);
        const double x = ke * L / 2;
        const double G = kappa * f * 24 / (ke * L * ke * L * L) * (std::sin(x) - x * std::cos(x));
        const double eta = 1 / std::hypot(1 - 2 * k * T * alpha * alpha, A * A / (k * B * alpha * alpha));
        const ShipResponse r = shipResponse(ship, w, beta);
        EXPECT_NEAR(std::abs(r.rao[2]), eta * std::abs(F), 1e-12) << "heave at w " << w << ", beta " << beta_deg;
        EXPECT_NEAR(std::abs(r.rao[4]), eta * std::abs(G), 1e-12 * k) << "pitch at w " << w << ", beta " << beta_deg;
        EXPECT_DOUBLE_EQ(r.encounter_frequency, w - k * speed * std::cos(beta));
      }
}

TEST(ShipResponse, ShortWavesAreFilteredOut) {
  // 2.5 m waves (w = 5 rad/s) against a 137 m hull with 5.5 m draft: the
  // strip averages and exp(-kT) leave under 0.1% in heave, pitch and roll
  // (relative to the long-wave 1 and slope k) and under 1% in surge, sway
  // and yaw (0.9% in beam-sea sway), which see only the pressure's depth
  // average over the draft.
  const double w = 5.0, k = w * w / 9.81;
  for (double beta_deg : {180.0, 135.0, 90.0}) {
    const ShipResponse r = shipResponse(ShipParticulars{}, w, beta_deg * kDeg);
    EXPECT_LT(std::abs(r.rao[2]), 1e-3) << beta_deg;
    EXPECT_LT(std::abs(r.rao[3]), 1e-3 * k) << beta_deg;
    EXPECT_LT(std::abs(r.rao[4]), 1e-3 * k) << beta_deg;
    EXPECT_LT(std::abs(r.rao[0]), 0.01) << beta_deg;
    EXPECT_LT(std::abs(r.rao[1]), 0.01) << beta_deg;
    EXPECT_LT(std::abs(r.rao[5]), 0.01 * k) << beta_deg;
  }
}

TEST(ShipMotion, LongCrestedHeadSeasHaveNoRollSwayOrYaw) {
  const ShipMotion m;  // the paper's scenario
  const std::vector<MotionSample> s = sampleShipMotion(m, 0.0, 0.05, 1201);
  const Vector6d p = peak(s, &MotionSample::pose);
  // Exactly: sin(pi) = 1.2e-16 is taken as the 0 it stands for.
  EXPECT_EQ(p[1], 0.0) << "sway (m)";
  EXPECT_EQ(p[3], 0.0) << "roll (rad)";
  EXPECT_EQ(p[5], 0.0) << "yaw (rad)";
  EXPECT_GT(p[0], 0.1) << "surge (m)";
  EXPECT_GT(p[2], 0.3) << "heave (m)";
  EXPECT_GT(p[4], 1 * kDeg) << "pitch (rad)";
  // Short crests break the symmetry.
  ShipMotionOptions o;
  o.crests = Crests::short_crested;
  const Vector6d q = peak(sampleShipMotion(ShipMotion(o), 0.0, 0.05, 1201), &MotionSample::pose);
  EXPECT_GT(q[3], 0.1 * kDeg) << "roll in short-crested head seas";
}

TEST(ShipMotion, ShortCrestedDirectionsFollowTheCosine2sSpreading) {
  ShipMotionOptions o;
  o.crests = Crests::short_crested;
  o.spreading_exponent = 2;
  o.components = 4000;
  o.heading = 100 * kDeg;
  const ShipMotion m(o);
  double mean_cos2 = 0;
  for (const WaveComponent& c : m.components()) {
    const double psi = c.heading - o.heading;
    EXPECT_LT(std::abs(psi), kPi / 2);
    mean_cos2 += std::cos(psi) * std::cos(psi) / o.components;
  }
  // E[cos^2] under cos^(2s) is (2s+1)/(2s+2) = 5/6; its standard error with
  // 4000 draws is ~0.003, so 0.02 is a 6-sigma bound.
  EXPECT_NEAR(mean_cos2, 5.0 / 6.0, 0.02);
}

TEST(ShipMotion, CalmSeaHasNoMotion) {
  ShipMotionOptions calm;
  calm.sea_state = 0;
  ShipMotionOptions flat;  // sea state 6 with Hs overridden to 0
  flat.significant_height = 0.0;
  for (const ShipMotionOptions& o : {calm, flat}) {
    const ShipMotion m(o);
    EXPECT_TRUE(m.components().empty());
    for (double t : {0.0, 1.0, 30.0}) {
      MotionSample s;
      s.pose.setOnes();
      m.sample(t, s);
      EXPECT_TRUE(s.pose.isZero(0) && s.rate.isZero(0) && s.accel.isZero(0)) << t;
      EXPECT_EQ(m.waveElevation(t), 0.0);
    }
  }
}

TEST(ShipMotion, HsAndTpOverrideTheSeaState) {
  ShipMotionOptions o;
  o.significant_height = 2.0;
  o.peak_period = 8.0;
  const ShipMotion m(o);
  EXPECT_EQ(m.significantHeight(), 2.0);
  EXPECT_EQ(m.peakPeriod(), 8.0);
  double variance = 0;
  for (const WaveComponent& c : m.components())
    variance += c.amplitude * c.amplitude / 2;
  EXPECT_NEAR(variance, 0.25, 1e-14);
  o.peak_period.reset();
  EXPECT_EQ(ShipMotion(o).peakPeriod(), fullyDevelopedPeakPeriod(2.0));
}

TEST(ShipMotionOptions, BadOptionsThrowNamingTheOptionAndTheValue) {
  struct Case {
    std::function<void(ShipMotionOptions&)> change;
    std::string option, value;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {[](auto& o) { o.sea_state = 9; }, "sea_state", "9"},
      {[](auto& o) { o.sea_state = -1; }, "sea_state", "-1"},
      {[](auto& o) { o.significant_height = -1.0; }, "significant_height", "-1"},
      {[&](auto& o) { o.significant_height = nan; }, "significant_height", "nan"},
      {[](auto& o) { o.peak_period = 0.0; }, "peak_period", "0"},
      {[](auto& o) { o.peak_period = INFINITY; }, "peak_period", "inf"},
      {[&](auto& o) { o.heading = nan; }, "heading", "nan"},
      {[](auto& o) { o.spreading_exponent = 0; }, "spreading_exponent", "0"},
      {[](auto& o) { o.spreading_exponent = 101; }, "spreading_exponent", "101"},
      {[](auto& o) { o.components = 0; }, "components", "0"},
      {[](auto& o) { o.ship.length = -137; }, "ship.length", "-137"},
      {[](auto& o) { o.ship.beam = 0; }, "ship.beam", "0"},
      {[&](auto& o) { o.ship.depth = nan; }, "ship.depth", "nan"},
      {[](auto& o) { o.ship.draft = 17; }, "ship.draft", "17"},
      {[](auto& o) { o.ship.draft = -5; }, "ship.draft", "-5"},
      {[](auto& o) { o.ship.block_coefficient = 1.5; }, "ship.block_coefficient", "1.5"},
      {[](auto& o) { o.ship.speed = -1; }, "ship.speed", "-1"},
      {[](auto& o) { o.ship.roll_period = 0; }, "ship.roll_period", "0"},
      {[&](auto& o) { o.ship.roll_damping_ratio = nan; }, "ship.roll_damping_ratio", "nan"},
  };
  for (const Case& c : cases) {
    ShipMotionOptions o;
    c.change(o);
    try {
      const ShipMotion m(o);
      ADD_FAILURE() << c.option << " = " << c.value << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(c.option + " must be", 0), 0u) << what;
      EXPECT_NE(what.find("got " + c.value), std::string::npos) << what;
    }
  }
  const ShipMotion m;
  EXPECT_THROW(ShipMotionSampler(m, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ShipMotionSampler(m, nan, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace gsp::test
