// Ship motion at sea for the lower plate (docs/model.md section 8): a Bretschneider
// sea, long- or short-crested, turned into the ship's six linear responses by
// closed-form response amplitude operators (RAOs), or by a named vessel's
// RAO table (ShipMotionOptions::vessel, gsp/vessel_rao.h). The result is a
// deterministic sum of sinusoids, so it has exact derivatives of any order.
//
// Ship frame: origin midships on the centreline at the calm waterline, moving
// with the ship's mean speed and heading; x forward, y to port, z up (right
// handed, z up like the world of docs/model.md). Components: x surge, y sway, z
// heave (m); roll about x (port up > 0), pitch about y (bow down > 0), yaw
// about z (bow to port > 0) (rad).
//
// Wave heading beta (rad): the direction the waves travel in, measured in the
// ship frame from x towards y. beta = pi is head seas (waves from the bow),
// 0 following seas, pi/2 beam seas from starboard.
//
// Frequency domain, per wave component of amplitude a, frequency w, wave
// number k = w^2/g (deep water) and heading beta; the ship's response is
// Re{H a e^{i(w_e t + phase)}} with the encounter frequency
// w_e = w - k U cos(beta) = alpha w, alpha = 1 - Fn sqrt(kL) cos(beta),
// Fn = U/sqrt(gL). Heave and pitch: Jensen, Mansour & Olsen (2004),
// "Estimation of ship motions using closed-form expressions", Ocean Eng. 31,
// 61-85, for a homogeneous box barge of length L, breadth C_B B and draft T
// (B below is that box's breadth, C_B times the beam, in every mode):
//   A   = 2 sin(k B alpha^2 / 2) exp(-k T alpha^2)    (radiated wave ratio)
//   f   = (1 - kT) + i A^2 / (k B alpha^3)              (excitation)
//   eta = 1 / ((1 - 2 k T alpha^2) + i A^2 / (k B alpha^2))   (dynamics)
//   heave: H3 = exp(-kT) f eta sin(x)/x,          x = k |cos beta| L / 2
//   pitch: H5 = i k cos(beta) exp(-kT) f eta P(x), P(x) = 3 (sin x - x cos x) / x^3
// Their moduli are the paper's |F| eta and |G| eta; the phases come from the
// same complex expressions (the paper gives moduli only). Long waves: H3 -> 1
// and H5 -> the wave slope i k cos(beta) (pitch bow down when the water is
// higher aft).
// Roll: one degree of freedom, phi'' + 2 zeta w_n phi' + w_n^2 phi = w_n^2
// times the effective wave slope (Froude-Krylov moment Delta GM slope):
//   H4 = -i k sin(beta) exp(-kT) P(k_y B/2) sinc(k_x L/2) w_n^2 / (w_n^2 - w_e^2 + 2 i zeta w_n w_e)
// with k_x = k cos(beta), k_y = k sin(beta): the slope fitted across the
// beam (P, as for pitch along the length), averaged along the length (sinc)
// and reduced with depth (exp(-kT)). Long waves: H4 -> -i k sin(beta).
// Surge, sway, yaw: Froude-Krylov pressure on the box of size L x C_B B x T,
// no added mass, damping or restoring (the ship's propulsion and autopilot
// hold the mean); Omega = g k / w_e^2, D = (1 - exp(-kT)) / (kT):
//   H1 = -i cos(beta) Omega D sinc(k_x L/2) sinc(k_y B/2)
//   H2 = -i sin(beta) Omega D sinc(k_x L/2) sinc(k_y B/2)
//   H6 = -k sin(beta) cos(beta) Omega D sinc(k_y B/2) P(k_x L/2) L^2/(L^2 + B^2)
// Long waves at zero speed: the hull follows the water particles' orbit
// (H1, H2 -> -i cos, -i sin) and the turn of the water along its length
// (H6 -> -k sin cos L^2/(L^2 + B^2)). Omega is capped at 25 (alpha >= 0.2)
// where a following sea almost keeps pace with the ship, because these modes
// have no restoring.
// Long-crested head or following seas: sin(beta) = 0, so roll, sway and yaw
// vanish exactly (|sin|, |cos| < 1e-15 are taken as 0, since pi is not exact
// in rad). Surge does not: the sinc over the 137 m length filters the short
// waves, but the long ones move the hull fore and aft with their orbit
// (0.46 m rms against 0.52 m of heave in the default sea state 6).
#pragma once

#include "gsp/motion_source.h"
#include "gsp/vessel_rao.h"

#include <array>
#include <complex>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gsp {

constexpr double kShipGravity = 9.81;  // m/s^2, as the world of docs/model.md

// The WMO sea state code (Fossen, Handbook of Marine Craft Hydrodynamics and
// Motion Control, 2011, chapter 8; after Price & Bishop 1974): the middle of
// each code's significant wave height range, m. Sea state 0 (calm) is 0 m;
// 1: 0-0.1, 2: 0.1-0.5, 3: 0.5-1.25, 4: 1.25-2.5, 5: 2.5-4, 6: 4-6, 7: 6-9,
// 8: 9-14 m. Throws std::invalid_argument outside 0..8.
double seaStateSignificantHeight(int sea_state);

// Peak period (s) of a fully developed sea of significant height hs (m):
// w_p = 0.88 g / U and hs = 0.21 U^2 / g (Pierson & Moskowitz 1964) give
// w_p = 0.40 sqrt(g / hs) (Fossen 2011, chapter 8), Tp = 2 pi / w_p. For
// sea states 1..8: 1.12, 2.75, 4.69, 6.87, 9.04, 11.21, 13.73, 17.01 s.
// 0 for hs = 0.
double fullyDevelopedPeakPeriod(double hs);

// Bretschneider (two-parameter ITTC/ISSC) spectrum, m^2 s/rad:
// S(w) = 5/16 hs^2 w_p^4 / w^5 exp(-5/4 (w_p / w)^4), w_p = 2 pi / tp.
// Its integral (m0) is hs^2 / 16. 0 for w <= 0 or hs = 0.
double bretschneiderSpectrum(double w, double hs, double tp);

// The fraction of m0 below w: exp(-5/4 (w_p / w)^4), and its inverse, which
// places equal-energy components.
double bretschneiderEnergyFraction(double w, double tp);
double bretschneiderFrequencyAt(double fraction, double tp);

enum class Crests { long_crested, short_crested };

// A ShipMotionOptions value out of its range. `option` names it as the
// options do ("significant_height", "ship.length"), so a front end can point
// at its own flag without reading the message.
struct InvalidShipOption : std::invalid_argument {
  InvalidShipOption(std::string option_name, const std::string& message)
      : std::invalid_argument(message), option(std::move(option_name)) {}
  std::string option;
};

// The ranges validateShipMotionOptions accepts: beyond them the closed-form
// responses leave their model (or double's range), so a value outside is an
// error, not a NaN in the output. Hs up to 20 m covers the highest seas
// recorded (sea state 9 starts at 14 m); Tp 0.5 to 40 s spans the spectra of
// every sea state; the ship from a workboat to the largest hulls.
struct ShipOptionRanges {
  static constexpr double kMaxHs = 20;                              // m
  static constexpr double kMinTp = 0.5, kMaxTp = 40;                // s
  static constexpr double kMinLength = 5, kMaxLength = 500;         // m
  static constexpr double kMinBeam = 1, kMaxBeam = 100;             // m
  static constexpr double kMinDepth = 0.5, kMaxDepth = 60;          // m
  static constexpr double kMaxSpeed = 30;                           // m/s
  static constexpr double kMinRollPeriod = 1, kMaxRollPeriod = 60;  // s
  static constexpr double kMaxRollDamping = 1;                      // fraction of critical
  // The spreading exponent s: rejection sampling of cos^(2s) needs about
  // sqrt(pi s) draws per direction.
  static constexpr double kMaxSpreading = 100;
};

// Default: the paper's HMS Norfolk, "137 x 15 x 16 m", read as length x beam
// x depth; the rest are assumptions (the paper publishes none).
struct ShipParticulars {
  double length = 137.0;  // L (m): length between perpendiculars, the paper's 137 m
  double beam = 15.0;     // B (m): moulded beam, the paper's 15 m
  // D (m): moulded depth, keel to upper deck, the paper's 16 m. The RAOs do
  // not use it; the draft must lie below it.
  double depth = 16.0;
  // T (m): mean draft, assumed (the paper gives none): a frigate hull's mean
  // draft, below the 7.3 m maximum draught listed for Type 23 frigates.
  double draft = 5.5;
  // C_B (-): block coefficient, assumed so that the displacement
  // 1.025 t/m^3 L B T C_B = 4870 t is close to a Type 23 frigate's listed
  // full-load 4900 t. The RAOs' box has breadth C_B B (Jensen et al. 2004).
  double block_coefficient = 0.42;
  double speed = 0.0;  // U (m/s): the paper states none; 0 makes w_e = w
  // T_n (s): natural roll period, 2 pi k_xx / sqrt(g GM) with an assumed
  // GM = 1.2 m and roll radius of gyration k_xx = 0.4 B = 6 m (with added inertia).
  double roll_period = 11.0;
  // zeta (-): roll damping as a fraction of critical, assumed (radiation,
  // viscous and bilge keels; 0.05-0.15 is usual for frigates).
  double roll_damping_ratio = 0.1;
};

// Defaults: the paper's scenario, sea state 6, long-crested, head seas.
struct ShipMotionOptions {
  int sea_state = 6;                         // WMO code 0..8
  std::optional<double> significant_height;  // Hs (m) >= 0; default: the sea state's
  std::optional<double> peak_period;         // Tp (s) > 0; default: fully developed sea for Hs
  double heading = 3.14159265358979323846;   // beta (rad), pi = head seas
  Crests crests = Crests::long_crested;
  // s (-) of the spreading D(psi) ~ cos^(2s)(psi), |psi| < pi/2 around the
  // heading (Fossen 2011, chapter 8); short-crested only; 0 < s <= 100.
  double spreading_exponent = 2.0;
  // Equal-energy wave components (1..100000). Component j has the energy of
  // the spectrum between fractions j/N and (j+1)/N of m0 and a frequency at a
  // random fraction inside that band (the last band, whose frequencies run
  // to infinity, in its lower half), so frequencies are incommensurate and
  // the record does not repeat.
  int components = 200;
  // Phases, frequencies within their bands and directions come from a
  // std::mt19937_64 with this seed, with uniform numbers made from its raw
  // 64-bit output (not std::uniform_real_distribution, whose algorithm each
  // standard library chooses): the same seed gives the same motion bit for
  // bit with the same maths library.
  std::uint64_t seed = 1;
  ShipParticulars ship;
  // A vessel's RAO table (vessel_rao.h) in place of the closed-form ship:
  // each component through its own heading's interpolated RAOs. Zero speed
  // only (ship.speed must be 0); the other particulars are not read.
  std::shared_ptr<const VesselRaos> vessel;
};

// Throws std::invalid_argument naming the option and the value, e.g.
// "ship.length must be a finite number > 0 (m), got -1".
void validateShipMotionOptions(const ShipMotionOptions& o);

// Complex RAOs per metre of wave amplitude at the origin of the ship frame
// (surge, sway, heave in m/m; roll, pitch, yaw in rad/m) for the time
// convention e^{i w_e t}; w_e may be negative (a following sea outrunning the
// ship), where H(w_e) = conj(H(|w_e|)) as for any real system.
struct ShipResponse {
  double encounter_frequency = 0;  // w_e (rad/s)
  std::array<std::complex<double>, 6> rao{};
};

// w: wave frequency (rad/s) > 0; beta: wave heading (rad).
ShipResponse shipResponse(const ShipParticulars& ship, double w, double beta);

// The responses the options give: the closed-form ship's, or o.vessel's
// table (zero speed). `beyond` is set for a wave shorter than the table
// reaches (zero response); throws InvalidShipOption ("heading") for a
// heading the table does not cover and, when the table refuses short
// waves, ("vessel") for a wave beyond it.
ShipResponse shipMotionResponse(const ShipMotionOptions& o, double w, double beta, bool& beyond);

// One wave component and the ship's response to it: motion_j(t) =
// Re{response[j] e^{i w_e t}}, elevation(t) = Re{elevation e^{i w_e t}} at
// the ship frame's origin.
struct WaveComponent {
  double amplitude = 0;                            // a (m)
  double frequency = 0;                            // w (rad/s)
  double heading = 0;                              // beta of this component (rad)
  double phase = 0;                                // (rad)
  double encounter_frequency = 0;                  // w_e (rad/s)
  std::complex<double> elevation;                  // a e^{i phase} (m)
  std::array<std::complex<double>, 6> response{};  // H a e^{i phase} (m, rad)
};

// The generator. Construction draws the sea and throws std::invalid_argument
// on bad options; sampling allocates nothing and is valid at any time.
class ShipMotion final : public MotionSource {
 public:
  explicit ShipMotion(const ShipMotionOptions& options = {});

  const ShipMotionOptions& options() const { return options_; }
  double significantHeight() const { return hs_; }  // m
  double peakPeriod() const { return tp_; }         // s
  const std::vector<WaveComponent>& components() const { return components_; }
  // With a vessel whose short_waves is zero: the fraction of the sea's
  // energy (m0) in components above the RAO table's highest frequency,
  // which were given no response. 0 otherwise.
  double energyBeyondRaos() const { return energy_beyond_raos_; }

  double startTime() const override;  // -infinity
  double endTime() const override;    // +infinity
  // One sin/cos pair per wave component.
  void sample(double t, MotionSample& out) const override;
  // Wave elevation (m) at the ship frame's origin (encountered, as the ship moves).
  double waveElevation(double t) const;

 private:
  ShipMotionOptions options_;
  double hs_ = 0, tp_ = 0, energy_beyond_raos_ = 0;
  std::vector<WaveComponent> components_;
};

// Fast fixed-step sampling, t_n = start + n step: each component's phasor
// e^{i w_e t} advances by one complex multiplication per step instead of a
// sin/cos, the components in the target's SIMD lanes (simd::NativePack;
// about 25x faster than ShipMotion::sample at 200 components with AVX-512);
// every `resync_interval` steps it is recomputed from t_n, so rounding
// cannot accumulate. Against ShipMotion::sample the error is below 1e-12 of
// each motion component's peak with the default 1000 steps (~5e-14 measured
// over 60 s at 1 kHz, tested); without resyncs it grew to ~5e-11 m in 600 s.
// The ShipMotion must outlive the sampler. Throws std::invalid_argument for
// a non-finite start, a step that is not > 0 or a resync_interval below 1.
class ShipMotionSampler {
 public:
  ShipMotionSampler(const ShipMotion& motion, double start, double step, int resync_interval = 1000);

  double time() const;  // of the next sample (s)
  // The sample at time(), then one step on; allocates nothing.
  void next(MotionSample& out);

 private:
  void resync();

  const ShipMotion* motion_;
  double start_, step_;
  long long n_ = 0;
  int resync_interval_;
  // The components in blocks of the build's SIMD lanes (ship_motion.cpp),
  // held as plain doubles so this class's layout does not depend on the
  // compiler's target.
  std::vector<double> blocks_;
  std::array<int, 6> active_{};  // the degrees of freedom with a response
  int active_count_ = 0;
};

// count samples from start, step apart (convenience over ShipMotionSampler).
std::vector<MotionSample> sampleShipMotion(const ShipMotion& motion, double start, double step, std::size_t count);

}  // namespace gsp
