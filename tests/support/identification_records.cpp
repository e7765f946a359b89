#include "identification_records.h"

#include "gsp/kinematics.h"

#include <cstdio>
#include <random>

namespace gsp::test {

RobotDescription changedPlant(const RobotDescription& nominal) {
  RobotDescription r = nominal;
  for (LegBodies& leg : r.legs)
    leg.piston.mass *= 1.3;
  r.plate.inertia(0, 0) *= 1.15;
  r.plate.inertia(2, 2) *= 0.9;
  r.payload.mass = 180;
  r.payload.com = Eigen::Vector3d(0.06, -0.04, 0.35);
  r.payload.inertia = Eigen::Vector3d(14, 11, 9).asDiagonal();
  for (int i = 0; i < kLegs; ++i) {
    r.actuators[i].viscous = 500 + 40 * i;
    r.actuators[i].coulomb = r.actuators[i].breakaway = 180 + 10 * i;
  }
  return r;
}

FourierExcitation testExcitation(const StageModel& m) {
  FourierExcitation x;
  x.centre = m.home;
  Rng rng(11);
  for (int k = 0; k < 6; ++k)
    for (int l = 2; l <= x.harmonics; ++l) {
      const double size = 0.08 / (l * 1.2);  // m and rad
      x.a[k][l - 2] = uniform(rng, -size, size);
      x.b[k][l - 2] = uniform(rng, -size, size) / l;
    }
  return x;
}

StageRecord recordOf(const StageModel& plant, const FourierExcitation& x, double seconds, double rate,
                     double encoder_noise, double force_noise, std::uint64_t seed) {
  Rng rng(seed);
  std::normal_distribution<double> normal(0, 1);
  StageRecord r;
  const long n = std::lround(seconds * rate) + 1;
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate;
    Vector6d p, pd, pdd, U;
    x.sample(t, p, pd, pdd);
    StageKinematics kin;
    EXPECT_TRUE(inverseKinematics(plant, p, pd, kin).ok());
    predictedForces(plant, p, pd, pdd, U);
    Vector6d lengths = kin.lengths;
    for (int i = 0; i < 6; ++i) {
      lengths[i] += encoder_noise * normal(rng);
      U[i] += force_noise * normal(rng);
    }
    r.time.push_back(t);
    r.lengths.push_back(lengths);
    r.forces.push_back(U);
  }
  return r;
}

std::string recordCsv(const StageRecord& r, int stage) {
  std::string text = "t_s";
  for (const char* what : {"leg_length_", "drive_force_"})
    for (int i = 1; i <= 6; ++i)
      text +=
          "," + std::string(what) + std::to_string(stage) + "_" + std::to_string(i) + (what[4] == 'l' ? "_m" : "_N");
  text += "\n";
  char buf[64];
  for (size_t k = 0; k < r.time.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6f", r.time[k]);
    text += buf;
    for (const Vector6d* v : {&r.lengths[k], &r.forces[k]})
      for (int i = 0; i < 6; ++i) {
        std::snprintf(buf, sizeof buf, ",%.9g", (*v)[i]);
        text += buf;
      }
    text += "\n";
  }
  return text;
}

}  // namespace gsp::test
