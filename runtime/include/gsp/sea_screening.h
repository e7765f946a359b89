// Frequency-domain screening of sea states (docs/model.md section 8,
// "Frequency-domain screening"): the legs' lengths linearised about the home pose, driven by the ship's six
// motions through its RAOs (closed-form or a vessel's table), give each
// leg's excursion and speed spectrum in a sea state and, from their moments,
// the most probable maximum (MPM) over the sea state's duration, in
// microseconds per case instead of a time-domain run.
//
// Linearisation: each leg's length per unit of each ship motion component,
// dl/dxi, by central differences (h = 1e-6 m or rad) of the exact inverse
// kinematics the reference plan checks (the lower stage on plate 1's
// reference, home1 + xi; the upper stage holding plate 2's goal over it;
// on the deck plate 1 is the ship's frame and only the upper stage moves).
// The difference's error is of order h^2 times the third derivative,
// below 1e-10 m per unit of motion.
//
// Spectra: the leg's RAO H_l(w, beta) = sum_j dl/dxi_j H_j(w, beta); its
// moments m_k = int_0^inf w_e^k S(w) E_psi|H_l(w, beta + psi)|^2 dw, with S
// the Bretschneider spectrum and, short-crested, psi spread as cos^(2s) on
// |psi| < pi/2. The integral in w is the midpoint rule in the spectrum's
// energy fraction F(w) (kScreeningFrequencies equal-energy bands, as the
// time domain draws its components), the spreading a midpoint rule over
// kScreeningDirections directions weighted by cos^(2s).
// Extremes: the peaks of a narrow-band Gaussian process are Rayleigh; over
// a duration T with N = T / T_z up-crossings (T_z = 2 pi sqrt(m0 / m2)) the
// most probable maximum (MPM) is the mode of the largest of N Rayleigh
// peaks, sqrt(m0) u with u the root of 1/u - u + (N - 1) u e^{-u^2/2} /
// (1 - e^{-u^2/2}) = 0, which tends to sqrt(2 m0 ln N) (Ochi, Ocean Waves,
// 1998, chapter 9); for the excursion (m0, m2) and for the speed (m2, m4).
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/ship_motion.h"
#include "gsp/types.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace gsp {

constexpr int kScreeningFrequencies = 400;
constexpr int kScreeningDirections = 36;

// Twelve legs: the lower stage's 0..5, the upper stage's 6..11.
using LegVector = Eigen::Matrix<double, 12, 1>;

// The stack linearised at its home.
struct LinearLegModel {
  bool deck = false;                        // on the deck the lower legs are not used (zero rows)
  Eigen::Matrix<double, 12, 6> per_motion;  // dl_i / dxi_j (m per m or per rad of the ship's motion)
  LegVector home = LegVector::Zero();       // lengths at the home pose (m)
  LegVector room = LegVector::Zero();       // to the nearer margin-reduced stroke end from home (m)
  LegVector mid = LegVector::Zero(), half = LegVector::Zero();  // mid-stroke and half the stroke (m)
  double stroke_margin = 0;                                     // fraction of each stroke kept free at both ends
};

// Both stages' legs, exactly, with the ship's motion at xi: plate 1 at
// home1 + xi (on the deck home1 is zero: plate 1 is the ship's frame), the
// upper stage holding plate 2's goal over it; on the deck the lower six
// are zero. What the linear model differentiates.
LegVector stackLegLengths(const DualStageModel& m, const Vector6d& home1, const Vector6d& plate2_goal,
                          const Vector6d& xi);

// Throws std::invalid_argument when the home pose is outside a stroke (no
// room) or its kinematics is not finite.
LinearLegModel linearLegModel(const DualStageModel& m, const Vector6d& plate2_goal, double stroke_margin);

// One sea state for screening.
struct ScreenedSea {
  double hs = 0, tp = 0;  // m, s
  double heading = 0;     // rad, as ShipMotionOptions
  Crests crests = Crests::long_crested;
  double spreading_exponent = 2;
  double duration = 10800;  // s: the sea state's, over which the MPM is taken
};

// A sea state's legs at unit scale of the ship's motion (lab: plate 1's
// reference at scale 1; the legs' excursions scale with it).
struct LegScreening {
  LegVector excursion_rms = LegVector::Zero();    // m
  LegVector speed_rms = LegVector::Zero();        // m/s
  LegVector excursion_mpm = LegVector::Zero();    // m over the duration
  LegVector speed_mpm = LegVector::Zero();        // m/s
  LegVector crossing_period = LegVector::Zero();  // T_z of the excursion (s)
  // The share of the sea's energy whose waves a vessel's table does not
  // reach (given no response); 0 for the closed-form ship.
  double energy_beyond_raos = 0;
};

// Per unit Hs^2 the moments scale, so a caller screening many heights at
// one (Tp, heading) screens once and scales (LegMoments::scaled).
struct LegMoments {
  LegVector m0 = LegVector::Zero(), m2 = LegVector::Zero(), m4 = LegVector::Zero();
  double energy_beyond_raos = 0;
};

// The moments at Hs = 1 m.
// The ship's responses are shipMotionResponse's (the closed-form ship or
// ship.vessel's table; validated first: std::invalid_argument).
LegMoments legMoments(const LinearLegModel& model, const ShipMotionOptions& ship, double tp, double heading,
                      Crests crests, double spreading_exponent);

// The statistics of moments at Hs (m) over `duration` (s).
LegScreening legScreening(const LegMoments& unit, double hs, double duration);

// The leg (0..11; the upper stage's only on the deck) whose MPM excursion
// over its room is largest, and that use; leg -1 when no leg moves.
struct StrokeUse {
  int leg = -1;
  double use = 0;
};
StrokeUse largestStrokeUse(const LinearLegModel& model, const LegScreening& legs);

// The most probable largest of a Rayleigh-peaked process of variance m0
// and mean up-crossing period tz over a duration (0 for N < 1 crossing).
double mostProbableMaximum(double m0, double tz, double duration);

}  // namespace gsp
