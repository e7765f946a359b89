#include "gsp/ship_motion.h"

#include "gsp/core/simd_pack.h"
#include "gsp/units.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gsp {

namespace {

constexpr int kSeaStates = 9;
constexpr double kSeaStateHeight[kSeaStates] = {0.0, 0.05, 0.3, 0.875, 1.875, 3.25, 5.0, 7.5, 11.5};
constexpr int kMaxComponents = 100000;
constexpr double kMinAlphaSquared = 0.04;  // caps Omega = 1/alpha^2 of the unrestrained modes at 25

[[noreturn]] void reject(const std::string& option, const std::string& requirement, double value) {
  std::ostringstream os;
  os << option << " must be " << requirement << ", got " << value;
  throw InvalidShipOption(option, os.str());
}

void require_positive(const std::string& option, double v, const char* unit) {
  if (!(std::isfinite(v) && v > 0)) reject(option, std::string("a finite number > 0 (") + unit + ")", v);
}

// lo <= v <= hi; NaN is refused.
void require_within(const std::string& option, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream req;
    req << "in [" << lo << ", " << hi << "] (" << unit << ")";
    reject(option, req.str(), v);
  }
}

// sin(x)/x, even, 1 at 0.
double sinc(double x) { return x == 0 ? 1.0 : std::sin(x) / x; }

// 3 (sin x - x cos x) / x^3: the least-squares slope of cos(k xi) over
// |xi| < l (x = k l) relative to k; even, 1 at 0. The series avoids the
// cancellation of the closed form at small x (its next term, x^8/1330560,
// is below 1e-16 at x = 0.05).
double slope_fit(double x) {
  const double x2 = x * x;
  if (std::abs(x) < 0.05) return 1 - x2 / 10 + x2 * x2 / 280 - x2 * x2 * x2 / 15120;
  return 3 * (std::sin(x) - x * std::cos(x)) / (x2 * x);
}

// cos and sin of a heading, with rounding-size values (|v| < 1e-15) taken as
// 0: pi and pi/2 are not exact in rad, and head, following and beam seas
// should give exactly no sway, roll and yaw (or surge, pitch), not 1e-16 noise.
double axis_exact(double v) { return std::abs(v) < 1e-15 ? 0.0 : v; }

// (1 - exp(-kT)) / (kT): the pressure exp(kz) averaged over the draft.
double depth_average(double kT) { return kT == 0 ? 1.0 : -std::expm1(-kT) / kT; }

// A uniform number in (0, 1) from the generator's raw 53 bits: unlike
// std::uniform_real_distribution, the same on every standard library.
double uniform_open(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

// psi in (-pi/2, pi/2) with density ~ cos^(2s)(psi), by rejection.
double spreading_angle(std::mt19937_64& rng, double s) {
  for (;;) {
    const double psi = kPi * (uniform_open(rng) - 0.5);
    if (uniform_open(rng) <= std::pow(std::cos(psi), 2 * s)) return psi;
  }
}

// Adds one component with phasor z = e^{i w_e t} to the sums. Real
// arithmetic: std::complex's operator* goes through __muldc3 for its
// NaN rules, several times slower.
inline void accumulate(const WaveComponent& c, double zr, double zi, MotionSample& out) {
  const double w = c.encounter_frequency, w2 = w * w;
  for (int j = 0; j < 6; ++j) {
    const double cr = c.response[j].real(), ci = c.response[j].imag();
    const double re = cr * zr - ci * zi, im = cr * zi + ci * zr;
    out.pose[j] += re;
    out.rate[j] -= w * im;
    out.accel[j] -= w2 * re;
  }
}

void clear(MotionSample& out) {
  out.pose.setZero();
  out.rate.setZero();
  out.accel.setZero();
}

}  // namespace

double seaStateSignificantHeight(int sea_state) {
  if (sea_state < 0 || sea_state >= kSeaStates) reject("sea_state", "an integer 0..8", sea_state);
  return kSeaStateHeight[sea_state];
}

double fullyDevelopedPeakPeriod(double hs) {
  if (!(std::isfinite(hs) && hs >= 0)) reject("significant_height", "a finite number >= 0 (m)", hs);
  if (hs == 0) return 0;
  return 2 * kPi / (0.40 * std::sqrt(kShipGravity / hs));
}

double bretschneiderSpectrum(double w, double hs, double tp) {
  if (!(w > 0) || hs == 0) return 0;
  const double wp = 2 * kPi / tp, r4 = std::pow(wp / w, 4);
  return 5.0 / 16.0 * hs * hs * r4 / w * std::exp(-1.25 * r4);
}

double bretschneiderEnergyFraction(double w, double tp) {
  if (!(w > 0)) return 0;
  return std::exp(-1.25 * std::pow(2 * kPi / tp / w, 4));
}

double bretschneiderFrequencyAt(double fraction, double tp) {
  // Inverts exp(-5/4 (w_p/w)^4) = fraction; 0 at 0, infinity at 1.
  return 2 * kPi / tp * std::pow(1.25 / -std::log(fraction), 0.25);
}

void validateShipMotionOptions(const ShipMotionOptions& o) {
  using R = ShipOptionRanges;
  seaStateSignificantHeight(o.sea_state);
  if (o.significant_height) require_within("significant_height", *o.significant_height, 0, R::kMaxHs, "m");
  if (o.peak_period) require_within("peak_period", *o.peak_period, R::kMinTp, R::kMaxTp, "s");
  // A fully developed sea of a tiny Hs has a Tp of microseconds, whose
  // responses are NaN: the derived Tp is held to the same range.
  const double hs = o.significant_height.value_or(seaStateSignificantHeight(o.sea_state));
  if (hs > 0 && !o.peak_period && fullyDevelopedPeakPeriod(hs) < R::kMinTp)
    reject("significant_height",
           "at least " + std::to_string(R::kMinTp * R::kMinTp * 0.16 * kShipGravity / (4 * kPi * kPi)) +
               " m for a fully developed sea (Tp >= 0.5 s), or give the peak period",
           hs);
  require_within("heading", o.heading, -2 * kPi, 2 * kPi, "rad");
  if (!(std::isfinite(o.spreading_exponent) && o.spreading_exponent > 0 &&
        o.spreading_exponent <= ShipOptionRanges::kMaxSpreading))
    reject("spreading_exponent", "a number in (0, 100]", o.spreading_exponent);
  if (o.components < 1 || o.components > kMaxComponents) reject("components", "an integer 1..100000", o.components);
  const ShipParticulars& s = o.ship;
  if (o.vessel && s.speed != 0)
    reject("ship.speed", "0 with a vessel's RAO table (its RAOs are for zero speed)", s.speed);
  require_within("ship.length", s.length, R::kMinLength, R::kMaxLength, "m");
  require_within("ship.beam", s.beam, R::kMinBeam, R::kMaxBeam, "m");
  require_within("ship.depth", s.depth, R::kMinDepth, R::kMaxDepth, "m");
  require_positive("ship.draft", s.draft, "m");
  if (!(s.draft < s.depth)) {
    std::ostringstream req;
    req << "below ship.depth (" << s.depth << " m)";
    reject("ship.draft", req.str(), s.draft);
  }
  if (!(std::isfinite(s.block_coefficient) && s.block_coefficient > 0 && s.block_coefficient <= 1))
    reject("ship.block_coefficient", "a number in (0, 1]", s.block_coefficient);
  require_within("ship.speed", s.speed, 0, R::kMaxSpeed, "m/s");
  require_within("ship.roll_period", s.roll_period, R::kMinRollPeriod, R::kMaxRollPeriod, "s");
  if (!(s.roll_damping_ratio > 0 && s.roll_damping_ratio <= R::kMaxRollDamping))
    reject("ship.roll_damping_ratio", "a number in (0, 1] (fraction of critical)", s.roll_damping_ratio);
}

ShipResponse shipResponse(const ShipParticulars& ship, double w, double beta) {
  using C = std::complex<double>;
  const C i(0, 1);
  const double g = kShipGravity, L = ship.length, B = ship.block_coefficient * ship.beam, T = ship.draft;
  const double k = w * w / g, kT = k * T;
  const double cb = axis_exact(std::cos(beta)), sb = axis_exact(std::sin(beta)), kx = k * cb, ky = k * sb;
  const double alpha = 1 - ship.speed / std::sqrt(g * L) * std::sqrt(k * L) * cb;
  const double a2 = alpha * alpha, sign = alpha > 0 ? 1.0 : alpha < 0 ? -1.0 : 0.0;
  ShipResponse r;
  r.encounter_frequency = alpha * w;
  const double we = r.encounter_frequency;

  // Jensen et al.'s A^2/(k B alpha^2) and A^2/(k B |alpha|^3), written
  // without dividing by alpha (q = k B alpha^2 / 2, A = 2 q sinc(q) e^{-kT alpha^2}).
  const double q = 0.5 * k * B * a2, sq = sinc(q), decay = std::exp(-2 * kT * a2);
  const double damping2 = 2 * q * sq * sq * decay;
  const double damping3 = k * B * std::abs(alpha) * sq * sq * decay;
  // The sign of alpha conjugates for w_e < 0.
  const C f(1 - kT, sign * damping3);
  const C eta = 1.0 / C(1 - 2 * kT * a2, sign * damping2);
  const double smith = std::exp(-kT);
  const C vertical = smith * f * eta;
  const double xl = 0.5 * kx * L, yb = 0.5 * ky * B;
  r.rao[2] = vertical * sinc(xl);
  r.rao[4] = i * kx * vertical * slope_fit(xl);

  const double wn = 2 * kPi / ship.roll_period, zeta = ship.roll_damping_ratio;
  const C roll_dynamics = wn * wn / C(wn * wn - we * we, 2 * zeta * wn * we);
  r.rao[3] = -i * ky * smith * slope_fit(yb) * sinc(xl) * roll_dynamics;

  const double omega = 1 / std::max(a2, kMinAlphaSquared);  // g k / w_e^2
  const double horizontal = omega * depth_average(kT) * sinc(xl) * sinc(yb);
  r.rao[0] = -i * cb * horizontal;
  r.rao[1] = -i * sb * horizontal;
  r.rao[5] = -k * sb * cb * omega * depth_average(kT) * sinc(yb) * slope_fit(xl) * (L * L / (L * L + B * B));
  return r;
}

ShipMotion::ShipMotion(const ShipMotionOptions& options) : options_(options) {
  validateShipMotionOptions(options_);
  hs_ = options_.significant_height.value_or(seaStateSignificantHeight(options_.sea_state));
  tp_ = options_.peak_period.value_or(fullyDevelopedPeakPeriod(hs_));
  if (hs_ == 0) return;  // calm: no components, no motion

  const int n = options_.components;
  const double m0 = hs_ * hs_ / 16, amplitude = std::sqrt(2 * m0 / n);
  const bool short_crested = options_.crests == Crests::short_crested;
  int beyond = 0;  // components above the vessel's RAO table
  if (options_.vessel && options_.vessel->short_waves == ShortWaves::refuse) {
    // Every sea reaches past a table's short end (its last band runs to
    // infinity): said with the share of the energy there, not per component.
    const VesselRaos& v = *options_.vessel;
    const double w_max = v.frequencies.back();
    std::ostringstream os;
    os << "the sea (Tp " << tp_ << " s) has " << 100 * (1 - bretschneiderEnergyFraction(w_max, tp_))
       << " % of its energy in waves shorter than the " << 2 * kPi / w_max << " s that " << v.name << "'s RAO table ("
       << v.source
       << ") reaches: give the table shorter periods, or short_waves = \"zero\" in the vessel file to give those "
          "waves no response";
    throw InvalidShipOption("vessel", os.str());
  }
  std::mt19937_64 rng(options_.seed);
  components_.reserve(n);
  for (int j = 0; j < n; ++j) {
    const double r = j == n - 1 ? 0.5 * uniform_open(rng) : uniform_open(rng);
    WaveComponent c;
    c.amplitude = amplitude;
    c.frequency = bretschneiderFrequencyAt((j + r) / n, tp_);
    c.phase = 2 * kPi * uniform_open(rng);
    c.heading = options_.heading + (short_crested ? spreading_angle(rng, options_.spreading_exponent) : 0.0);
    bool past_table = false;
    const ShipResponse h = shipMotionResponse(options_, c.frequency, c.heading, past_table);
    beyond += past_table ? 1 : 0;
    c.encounter_frequency = h.encounter_frequency;
    c.elevation = std::polar(amplitude, c.phase);
    for (int d = 0; d < 6; ++d)
      c.response[d] = h.rao[d] * c.elevation;
    for (int d = 0; d < 6; ++d)
      if (!std::isfinite(c.response[d].real()) || !std::isfinite(c.response[d].imag()) ||
          !std::isfinite(c.encounter_frequency))
        throw std::domain_error("the ship's response to the wave component at " + std::to_string(c.frequency) +
                                " rad/s came out non-finite");
    components_.push_back(c);
  }
  energy_beyond_raos_ = static_cast<double>(beyond) / n;
}

ShipResponse shipMotionResponse(const ShipMotionOptions& o, double w, double beta, bool& beyond) {
  beyond = false;
  if (!o.vessel) return shipResponse(o.ship, w, beta);
  const VesselRaos& v = *o.vessel;
  VesselRange range = VesselRange::inside;
  ShipResponse r;
  r.encounter_frequency = w;  // zero speed
  r.rao = vesselResponse(v, w, beta, range);
  if (range == VesselRange::outside_headings) {
    std::ostringstream os;
    os << "waves at " << beta * kRadToDeg << " deg are outside the headings of " << v.name << "'s RAO table ("
       << vesselHeadingCoverText(v) << ")";
    throw InvalidShipOption("heading", os.str());
  }
  if (range == VesselRange::too_short) {
    beyond = true;
    if (v.short_waves == ShortWaves::refuse) {
      std::ostringstream os;
      os << "the sea has waves shorter than the " << 2 * kPi / v.frequencies.back() << " s that " << v.name
         << "'s RAO table (" << v.source
         << ") reaches: give the table shorter periods, or short_waves = \"zero\" in the vessel file to give those "
            "waves no response";
      throw InvalidShipOption("vessel", os.str());
    }
  }
  return r;
}

double ShipMotion::startTime() const { return -std::numeric_limits<double>::infinity(); }
double ShipMotion::endTime() const { return std::numeric_limits<double>::infinity(); }

void ShipMotion::sample(double t, MotionSample& out) const {
  clear(out);
  for (const WaveComponent& c : components_) {
    const double phi = c.encounter_frequency * t;
    accumulate(c, std::cos(phi), std::sin(phi), out);
  }
}

double ShipMotion::waveElevation(double t) const {
  double e = 0;
  for (const WaveComponent& c : components_) {
    const double phi = c.encounter_frequency * t;
    e += c.elevation.real() * std::cos(phi) - c.elevation.imag() * std::sin(phi);
  }
  return e;
}

namespace {

// ShipMotionSampler's blocks: component j in lane j % lanes of block
// j / lanes, the last block padded with components of no response. Per
// block, lanes doubles each: the phasor (re, im), its step's rotation (re,
// im), w_e, w_e^2, then each degree of freedom's response (re, im).
using Lanes = simd::NativePack;
constexpr int kLanes = Lanes::lanes;
enum BlockRow {
  kPhasorRe,
  kPhasorIm,
  kRotationRe,
  kRotationIm,
  kOmega,
  kOmega2,
  kResponse,
  kBlockRows = kResponse + 12
};
constexpr std::size_t kBlockSize = std::size_t{kBlockRows} * kLanes;

Lanes load(const double* p) {
  Lanes x;
  std::memcpy(&x.v, p, sizeof x.v);
  return x;
}

void store(double* p, Lanes x) { std::memcpy(p, &x.v, sizeof x.v); }

double sum_lanes(Lanes x) {
  double sum = 0;
  for (int lane = 0; lane < kLanes; ++lane)
    sum += x.lane(lane);
  return sum;
}

double& at(std::vector<double>& blocks, std::size_t component, int row) {
  return blocks[component / kLanes * kBlockSize + std::size_t(row) * kLanes + component % kLanes];
}

}  // namespace

ShipMotionSampler::ShipMotionSampler(const ShipMotion& motion, double start, double step, int resync_interval)
    : motion_(&motion), start_(start), step_(step), resync_interval_(resync_interval) {
  if (!std::isfinite(start)) reject("start", "finite (s)", start);
  require_positive("step", step, "s");
  if (resync_interval < 1) reject("resync_interval", "an integer >= 1", resync_interval);
  const std::vector<WaveComponent>& cs = motion.components();
  blocks_.assign((cs.size() + kLanes - 1) / kLanes * kBlockSize, 0.0);
  for (std::size_t j = 0; j < cs.size(); ++j) {
    const double w = cs[j].encounter_frequency;
    const std::complex<double> rotation = std::polar(1.0, w * step);
    at(blocks_, j, kRotationRe) = rotation.real();
    at(blocks_, j, kRotationIm) = rotation.imag();
    at(blocks_, j, kOmega) = w;
    at(blocks_, j, kOmega2) = w * w;
    for (int d = 0; d < 6; ++d) {
      at(blocks_, j, kResponse + 2 * d) = cs[j].response[d].real();
      at(blocks_, j, kResponse + 2 * d + 1) = cs[j].response[d].imag();
    }
  }
  // The degrees of freedom with a response (head seas move no sway, roll or
  // yaw): the others stay exactly 0 without their sums.
  for (int d = 0; d < 6; ++d)
    if (std::any_of(cs.begin(), cs.end(), [d](const WaveComponent& c) { return c.response[d] != 0.0; }))
      active_[active_count_++] = d;
}

double ShipMotionSampler::time() const { return start_ + static_cast<double>(n_) * step_; }

void ShipMotionSampler::resync() {
  const double t = time();
  const std::vector<WaveComponent>& cs = motion_->components();
  for (std::size_t j = 0; j < cs.size(); ++j) {
    const double phi = cs[j].encounter_frequency * t;
    at(blocks_, j, kPhasorRe) = std::cos(phi);
    at(blocks_, j, kPhasorIm) = std::sin(phi);
  }
}

// accumulate()'s sums, lane by lane over the blocks (a degree of freedom at
// a time, so that its three sums stay in registers), then across the lanes.
void ShipMotionSampler::next(MotionSample& out) {
  if (n_ % resync_interval_ == 0) resync();
  clear(out);
  const double* end = blocks_.data() + blocks_.size();
  for (int i = 0; i < active_count_; ++i) {
    const int d = active_[i];
    Lanes pose(0.0), rate(0.0), accel(0.0);
    for (const double* block = blocks_.data(); block != end; block += kBlockSize) {
      const Lanes zr = load(block + kPhasorRe * kLanes), zi = load(block + kPhasorIm * kLanes);
      const Lanes hr = load(block + (kResponse + 2 * d) * kLanes), hi = load(block + (kResponse + 2 * d + 1) * kLanes);
      const Lanes re = hr * zr - hi * zi, im = hr * zi + hi * zr;
      pose += re;
      rate += load(block + kOmega * kLanes) * im;
      accel += load(block + kOmega2 * kLanes) * re;
    }
    out.pose[d] = sum_lanes(pose);
    out.rate[d] = -sum_lanes(rate);
    out.accel[d] = -sum_lanes(accel);
  }
  for (double* block = blocks_.data(); block != end; block += kBlockSize) {
    const Lanes zr = load(block + kPhasorRe * kLanes), zi = load(block + kPhasorIm * kLanes);
    const Lanes rr = load(block + kRotationRe * kLanes), ri = load(block + kRotationIm * kLanes);
    store(block + kPhasorRe * kLanes, zr * rr - zi * ri);
    store(block + kPhasorIm * kLanes, zr * ri + zi * rr);
  }
  ++n_;
}

std::vector<MotionSample> sampleShipMotion(const ShipMotion& motion, double start, double step, std::size_t count) {
  ShipMotionSampler sampler(motion, start, step);
  std::vector<MotionSample> out(count);
  for (MotionSample& s : out)
    sampler.next(s);
  return out;
}

}  // namespace gsp
