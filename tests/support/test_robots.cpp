#include "test_robots.h"

namespace gsp::test {

std::vector<NamedRobot> bothRobots() { return {{"E1500", &e1500()}, {"M600", &m600()}}; }

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Vector6d randomVector6(Rng& rng, double scale) {
  Vector6d v;
  for (int k = 0; k < 6; ++k)
    v[k] = uniform(rng, -scale, scale);
  return v;
}

Vector6d randomPose(const StageModel& m, Rng& rng, double scale) { return m.home + scale * randomVector6(rng, 0.1); }

Vector24d randomCoordinates(const StageModel& m, Rng& rng) {
  Vector24d X;
  for (int i = 0; i < 6; ++i) {
    X[i] = uniform(rng, m.leg_min, m.leg_max);
    X[6 + i] = uniform(rng, -0.5, 0.5);
    X[12 + i] = uniform(rng, -0.5, 0.5);
  }
  X.tail<6>() = randomPose(m, rng);
  return X;
}

Vector24d randomRates(Rng& rng, double scale) {
  Vector24d v;
  for (int k = 0; k < 24; ++k)
    v[k] = uniform(rng, -scale, scale);
  return v;
}

}  // namespace gsp::test
