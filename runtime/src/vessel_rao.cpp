#include "gsp/vessel_rao.h"

#include "vessel_rao_table.h"

#include "gsp/units.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gsp {

namespace {

constexpr double kAngleTolerance = 1e-9;  // rad

// Amplitude and phase each linear in t, the phase the shorter way round.
std::complex<double> lerp_polar(std::complex<double> a, std::complex<double> b, double t) {
  const double amplitude = (1 - t) * std::abs(a) + t * std::abs(b);
  if (amplitude == 0) return 0;
  if (a == 0.0) return std::polar(amplitude, std::arg(b));
  if (b == 0.0) return std::polar(amplitude, std::arg(a));
  return std::polar(amplitude, std::arg(a) + t * std::arg(b * std::conj(a)));
}

VesselResponse lerp(const VesselResponse& a, const VesselResponse& b, double t) {
  VesselResponse r;
  for (int j = 0; j < 6; ++j)
    r[j] = lerp_polar(a[j], b[j], t);
  return r;
}

double wrapped(double beta) {
  double b = std::fmod(beta, 2 * kPi);
  if (b < 0) b += 2 * kPi;
  return b >= 2 * kPi - kAngleTolerance ? 0.0 : b;
}

// The table's two headings around b and the weight of the second; false
// when b is outside what the table covers.
bool heading_bracket(const std::vector<double>& h, double b, std::size_t& lo, std::size_t& hi, double& t) {
  const std::size_t n = h.size();
  if (b >= h.front() - kAngleTolerance && b <= h.back() + kAngleTolerance) {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), b) - h.begin());
    t = 0;
    if (k == 0) {  // within the tolerance below the first
      lo = hi = 0;
      return true;
    }
    if (k == n) {  // at the last (or the only one)
      lo = hi = n - 1;
      return true;
    }
    lo = k - 1;
    hi = k;
    t = (b - h[lo]) / (h[hi] - h[lo]);
    return true;
  }
  if (n < 2) return false;
  // Across 0: only when that gap is no wider than the table's widest step.
  double widest = 0;
  for (std::size_t k = 1; k < n; ++k)
    widest = std::max(widest, h[k] - h[k - 1]);
  const double gap = h.front() + 2 * kPi - h.back();
  if (gap > widest + kAngleTolerance) return false;
  lo = n - 1, hi = 0;
  t = (b >= h.back() ? b - h.back() : b + 2 * kPi - h.back()) / gap;
  return true;
}

}  // namespace

VesselResponse longWaveLimit(double beta) {
  const double c = std::abs(std::cos(beta)) < 1e-15 ? 0.0 : std::cos(beta);
  const double s = std::abs(std::sin(beta)) < 1e-15 ? 0.0 : std::sin(beta);
  return {std::complex<double>(0, -c), std::complex<double>(0, -s), 1.0, 0.0, 0.0, 0.0};
}

VesselResponse vesselResponse(const VesselRaos& v, double w, double beta, VesselRange& range) {
  range = VesselRange::inside;
  double b = wrapped(beta);
  bool mirrored = false;
  if (v.port_starboard_symmetric && b > kPi) b = 2 * kPi - b, mirrored = true;
  std::size_t h0 = 0, h1 = 0;
  double th = 0;
  if (!heading_bracket(v.headings, b, h0, h1, th)) {
    range = VesselRange::outside_headings;
    return {};
  }
  const std::vector<double>& f = v.frequencies;
  if (w > f.back() * (1 + 1e-12)) {
    range = VesselRange::too_short;
    return {};
  }
  VesselResponse at_h0, at_h1;
  if (w <= f.front()) {
    // Towards the long-wave limit at w = 0, each heading's own.
    const double t = w / f.front();
    at_h0 = lerp(longWaveLimit(v.headings[h0]), v.at(0, h0), t);
    at_h1 = lerp(longWaveLimit(v.headings[h1]), v.at(0, h1), t);
  } else {
    const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(std::lower_bound(f.begin(), f.end(), w) - f.begin()), f.size() - 1);
    const double t = (w - f[k - 1]) / (f[k] - f[k - 1]);
    at_h0 = lerp(v.at(k - 1, h0), v.at(k, h0), t);
    at_h1 = lerp(v.at(k - 1, h1), v.at(k, h1), t);
  }
  VesselResponse r = lerp(at_h0, at_h1, th);
  if (mirrored) detail::mirrorPortStarboard(r);
  return r;
}

std::string vesselHeadingCoverText(const VesselRaos& v) {
  const double lo = v.headings.front() * kRadToDeg, hi = v.headings.back() * kRadToDeg;
  if (v.port_starboard_symmetric) return fmt::format("{:g} to {:g} deg, mirrored to 360 deg", lo, hi);
  std::size_t a = 0, b = 0;
  double t = 0;
  if (v.headings.size() > 1 && heading_bracket(v.headings, v.headings.back() + 1e-6, a, b, t) && b == 0)
    return fmt::format("all headings ({:g} to {:g} deg and round through 360)", lo, hi);
  return fmt::format("{:g} to {:g} deg", lo, hi);
}

}  // namespace gsp
