#include "gsp/sea_screening.h"

#include "gsp/core/fast_kernels.h"
#include "gsp/scenario.h"
#include "gsp/units.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gsp {

namespace {

constexpr double kDifferenceStep = 1e-6;  // m or rad

Vector6d leg_lengths(const StageModel& s, const Vector6d& p) {
  Vector6d lengths;
  RowMatrix6d Jd;
  core::taskJacobian(p.data(), s.param.data(), lengths.data(), Jd.data());
  return lengths;
}

// The mode of the largest of n independent Rayleigh peaks of unit scale:
// the root of 1/u - u + (n - 1) u e^{-u^2/2} / (1 - e^{-u^2/2}) (the
// derivative of the log of n f F^(n-1)), which tends to sqrt(2 ln n).
double rayleigh_max_mode(double n) {
  if (n <= 1) return 1;  // the mode of one peak
  const auto slope = [n](double u) {
    const double e = std::exp(-0.5 * u * u);
    return 1 / u - u + (n - 1) * u * e / -std::expm1(-0.5 * u * u);
  };
  double lo = 1, hi = std::sqrt(2 * std::log(n)) + 2;
  for (int it = 0; it < 100 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

LegVector stackLegLengths(const DualStageModel& m, const Vector6d& home1, const Vector6d& plate2_goal,
                          const Vector6d& xi) {
  const Vector6d p1 = home1 + xi;
  LegVector l = LegVector::Zero();
  if (m.mounting == Mounting::lab) l.head<6>() = leg_lengths(m.lower, p1);
  l.tail<6>() = leg_lengths(m.upper, upperStagePose(m, p1, plate2_goal));
  return l;
}

StrokeUse largestStrokeUse(const LinearLegModel& model, const LegScreening& legs) {
  StrokeUse u;
  for (int i = model.deck ? 6 : 0; i < 12; ++i)
    if (legs.excursion_mpm[i] / model.room[i] > u.use) u = {i, legs.excursion_mpm[i] / model.room[i]};
  return u;
}

LinearLegModel linearLegModel(const DualStageModel& m, const Vector6d& plate2_goal, double stroke_margin) {
  LinearLegModel out;
  out.deck = m.mounting == Mounting::deck;
  out.stroke_margin = stroke_margin;
  const Vector6d home1 = out.deck ? Vector6d::Zero() : Vector6d(dualHome(m, plate2_goal).head<6>());
  out.home = stackLegLengths(m, home1, plate2_goal, Vector6d::Zero());
  for (int j = 0; j < 6; ++j) {
    Vector6d step = Vector6d::Zero();
    step[j] = kDifferenceStep;
    out.per_motion.col(j) =
        (stackLegLengths(m, home1, plate2_goal, step) - stackLegLengths(m, home1, plate2_goal, -step)) /
        (2 * kDifferenceStep);
  }
  if (out.deck) out.per_motion.topRows<6>().setZero();
  for (int i = 0; i < 12; ++i) {
    const bool lower = i < 6;
    if (out.deck && lower) continue;
    const StageModel& s = lower ? m.lower : m.upper;
    const double kept = stroke_margin * (s.leg_max - s.leg_min);
    out.mid[i] = 0.5 * (s.leg_max + s.leg_min);
    out.half[i] = 0.5 * (s.leg_max - s.leg_min);
    out.room[i] = std::min(out.home[i] - (s.leg_min + kept), (s.leg_max - kept) - out.home[i]);
    if (!std::isfinite(out.home[i]) || !out.per_motion.row(i).allFinite())
      throw std::invalid_argument("the home pose's kinematics is not finite");
    if (!(out.room[i] > 0)) {
      std::ostringstream os;
      os << "stage " << (lower ? 1 : 2) << " leg " << (i % 6) + 1 << " is " << out.home[i]
         << " m at the home pose, outside its stroke kept " << 100 * stroke_margin << " % clear at both ends";
      throw std::invalid_argument(os.str());
    }
  }
  return out;
}

LegMoments legMoments(const LinearLegModel& model, const ShipMotionOptions& ship, double tp, double heading,
                      Crests crests, double spreading_exponent) {
  validateShipMotionOptions(ship);
  // The directions and their weights (cos^2s, normalised over the midpoints).
  std::vector<std::pair<double, double>> directions;
  if (crests == Crests::short_crested) {
    double total = 0;
    for (int d = 0; d < kScreeningDirections; ++d) {
      const double psi = kPi * ((d + 0.5) / kScreeningDirections - 0.5);
      const double w = std::pow(std::cos(psi), 2 * spreading_exponent);
      directions.emplace_back(psi, w);
      total += w;
    }
    for (auto& [psi, w] : directions)
      w /= total;
  } else {
    directions.emplace_back(0.0, 1.0);
  }
  LegMoments out;
  const double m0_wave = 1.0 / 16;  // Hs = 1 m
  const double band = m0_wave / kScreeningFrequencies;
  int beyond = 0;
  for (int f = 0; f < kScreeningFrequencies; ++f) {
    const double w = bretschneiderFrequencyAt((f + 0.5) / kScreeningFrequencies, tp);
    for (const auto& [psi, weight] : directions) {
      bool past_table = false;
      const ShipResponse h = shipMotionResponse(ship, w, heading + psi, past_table);
      if (past_table) {
        beyond += 1;
        continue;
      }
      const double we2 = h.encounter_frequency * h.encounter_frequency;
      for (int i = 0; i < 12; ++i) {
        std::complex<double> leg = 0;
        for (int j = 0; j < 6; ++j)
          leg += model.per_motion(i, j) * h.rao[j];
        const double e = std::norm(leg) * band * weight;
        out.m0[i] += e;
        out.m2[i] += e * we2;
        out.m4[i] += e * we2 * we2;
      }
    }
  }
  out.energy_beyond_raos = static_cast<double>(beyond) / (kScreeningFrequencies * directions.size());
  return out;
}

double mostProbableMaximum(double m0, double tz, double duration) {
  if (!(m0 > 0) || !(tz > 0)) return 0;
  return std::sqrt(m0) * rayleigh_max_mode(duration / tz);
}

LegScreening legScreening(const LegMoments& unit, double hs, double duration) {
  LegScreening s;
  const double h2 = hs * hs;
  s.energy_beyond_raos = unit.energy_beyond_raos;
  for (int i = 0; i < 12; ++i) {
    const double m0 = unit.m0[i] * h2, m2 = unit.m2[i] * h2, m4 = unit.m4[i] * h2;
    s.excursion_rms[i] = std::sqrt(m0);
    s.speed_rms[i] = std::sqrt(m2);
    const double tz = m2 > 0 ? 2 * kPi * std::sqrt(m0 / m2) : 0;
    const double tz_speed = m4 > 0 ? 2 * kPi * std::sqrt(m2 / m4) : 0;
    s.crossing_period[i] = tz;
    s.excursion_mpm[i] = mostProbableMaximum(m0, tz, duration);
    s.speed_mpm[i] = mostProbableMaximum(m2, tz_speed, duration);
  }
  return s;
}

}  // namespace gsp
