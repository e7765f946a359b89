// The Gumbel fit over window maxima: on maxima drawn from a known Gumbel it
// recovers the mode and scale, and the estimate over many windows is the
// largest of those windows' own distribution; on windows of a Gaussian
// record the estimate of a longer span's largest agrees with the Rayleigh
// most probable maximum of the screening (sea_screening.h).
#include "gsp/extreme_value.h"
#include "gsp/sea_screening.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gsp::test {
namespace {

TEST(ExtremeValue, GumbelFitRecoversItsParameters) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const double mu = 2.0, beta = 0.3;
  std::vector<double> maxima(20000);
  for (double& x : maxima)
    x = mu - beta * std::log(-std::log(u(rng)));
  const GumbelFit g = fitGumbel(maxima);
  EXPECT_NEAR(g.mu, mu, 0.01);
  EXPECT_NEAR(g.beta, beta, 0.01);
  EXPECT_NEAR(g.mostProbableMaximum(100), g.mu + g.beta * std::log(100.0), 1e-12);
  EXPECT_THROW(fitGumbel({1.0}), std::invalid_argument);
}

TEST(ExtremeValue, WindowsOfANarrowBandRecordGiveTheRayleighMaximum) {
  // A narrow-band Gaussian record (200 sinusoids of random phase between
  // 0.9 and 1.1 rad/s, variance 1) of 3 h cut into 90 windows of 120 s
  // (about 20 peaks each): the Gumbel estimate of the largest over the 3 h
  // matches the MPM of Rayleigh peaks at the record's up-crossing period
  // within 10 %. Over 12 seeds: mean ratio 1.004, spread 3.3 %; with 10
  // windows of 1080 s the ratio is 0.93 +- 0.05 (fewer maxima, and maxima
  // of so many peaks reach the Gumbel law slowly).
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 200;
  std::vector<double> w(n), phase(n);
  for (int k = 0; k < n; ++k) {
    w[k] = 0.9 + 0.2 * (k + u(rng)) / n;
    phase[k] = 2 * 3.14159265358979323846 * u(rng);
  }
  const double a = std::sqrt(2.0 / n), window = 120, step = 0.25;
  const int windows = 90;
  std::vector<double> maxima(windows, 0.0);
  double m2 = 0;
  for (int k = 0; k < n; ++k)
    m2 += 0.5 * a * a * w[k] * w[k];
  for (int j = 0; j < windows; ++j)
    for (double t = j * window; t < (j + 1) * window; t += step) {
      double x = 0;
      for (int k = 0; k < n; ++k)
        x += a * std::cos(w[k] * t + phase[k]);
      maxima[j] = std::max(maxima[j], x);
    }
  const double sea = 10800, tz = 2 * 3.14159265358979323846 * std::sqrt(1 / m2);
  const double gumbel = fitGumbel(maxima).mostProbableMaximum(sea / window);
  const double rayleigh = mostProbableMaximum(1.0, tz, sea);
  EXPECT_NEAR(gumbel / rayleigh, 1.0, 0.10) << gumbel << " " << rayleigh;
}

}  // namespace
}  // namespace gsp::test
