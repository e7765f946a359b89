// A named vessel's motion RAOs from a diffraction code (docs/model.md
// section 8, "Vessel RAOs from files"): read from WAMIT's numeric output (.4) or a plain CSV table,
// held in this project's conventions and interpolated in frequency and
// heading for each wave component of a generated sea (ship_motion.h).
//
// This project's conventions (those of shipResponse in ship_motion.h):
// - axes: the ship frame, x forward, y to port, z up; origin midships on
//   the centreline at the calm waterline;
// - the response to a wave of amplitude a whose crest passes the origin at
//   t = 0 is x(t) = Re{H a e^{+i w t}}: WAMIT's own convention, a phase that
//   leads the crest ("lead"); codes writing x = |H| a cos(w t - phase) give
//   the conjugate ("lag") and are converted;
// - heading beta: the direction the waves travel in, from x towards y
//   (180 deg = head seas), WAMIT's beta; "coming-from" tables (0 = head
//   seas) are turned by 180 deg;
// - translations in m per m of wave amplitude, rotations in rad per m
//   (WAMIT's .4 rotations are per (a / L), L its length scale ULEN: they
//   are divided by L).
// RAOs given about another point R of the ship frame are moved to the
// origin as linear theory does, x_O = x_R - theta x r_R (theta the small
// rotations); the lever arm from the origin is then applied exactly
// (rigid body) by the deck mount.
//
// Interpolation: linear in frequency (rad/s) and then in heading, on the
// amplitude and on the phase (the shorter way round), so a response whose
// phase turns fast between two periods keeps its amplitude instead of
// dipping as interpolated real and imaginary parts would. Headings: a
// port-starboard symmetric hull may give 0..180 deg only, mirrored for the
// other side (sway, roll and yaw change sign); otherwise the table wraps
// round 360 deg when its gap across 0 is no wider than its widest step,
// and refuses headings outside it when not. Frequencies: below the table's
// lowest, towards the long-wave limits at w = 0 (surge -i cos beta, sway
// -i sin beta, heave 1, rotations 0: the hull rides the water's orbit);
// above its highest (shorter waves) refused, or with short_waves = zero,
// given no response and the energy so dropped reported (ShipMotion).
// Zero forward speed only: a diffraction code's RAOs are for one speed.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gsp {

// "file:line: field: problem" (or "file: problem").
class VesselFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using VesselResponse = std::array<std::complex<double>, 6>;

// What a component shorter than the table's shortest period gets.
enum class ShortWaves { refuse, zero };

struct VesselRaos {
  std::string name;                       // for the reports
  std::string source;                     // the RAO file read
  std::string content_sha256;             // of the vessel file and the RAO file as read (content_hash.h)
  double length = 0;                      // m, for the reports and the hull outline; 0: not given
  double beam = 0;                        // m; 0: not given
  bool port_starboard_symmetric = false;  // headings 0..pi stand for their mirror images too
  ShortWaves short_waves = ShortWaves::refuse;
  std::vector<double> frequencies;  // w (rad/s), increasing, > 0
  std::vector<double> headings;     // beta (rad), increasing, in [0, 2 pi)
  // At the ship frame's origin, this project's conventions; frequency-major:
  // raos[f * headings.size() + h].
  std::vector<VesselResponse> raos;

  const VesselResponse& at(std::size_t f, std::size_t h) const { return raos[f * headings.size() + h]; }
};

// Why vesselResponse could not answer.
enum class VesselRange { inside, too_short, outside_headings };

// The RAOs at wave frequency w > 0 (rad/s) and heading beta (rad, any
// angle); `range` says why nothing could be given (too_short with
// ShortWaves::refuse, or a heading the table does not cover), the
// response then being zero. With ShortWaves::zero a too-short wave gives
// zero and range too_short, so a caller can count the energy dropped.
VesselResponse vesselResponse(const VesselRaos& v, double w, double beta, VesselRange& range);

// The heading interval the table covers, for messages ("0 to 360 deg").
std::string vesselHeadingCoverText(const VesselRaos& v);

// How a table's columns are to be read: declared by the vessel file or
// the CSV's header, never guessed.
enum class PhaseConvention { lead, lag };          // x = |H| cos(w t + phase), or (w t - phase)
enum class HeadingConvention { towards, from };    // travel direction, or the direction they come from
enum class RotationUnit { rad_per_m, deg_per_m };  // CSV tables

// What a table says beyond its numbers, and what to do past its short end.
struct RaoTableDescription {
  PhaseConvention phase = PhaseConvention::lead;
  HeadingConvention heading = HeadingConvention::towards;
  std::array<double, 3> reference_point{0, 0, 0};  // m, in the ship frame
  bool port_starboard_symmetric = false;
  ShortWaves short_waves = ShortWaves::refuse;
};

// WAMIT's .4 (motion RAOs): rows "period heading mode |X| phase Re Im",
// period in s (w = 2 pi / period; a negative period column, WAMIT's
// infinite-frequency flag, is refused), heading in deg, phase in deg
// (lead; description.phase and .heading are WAMIT's own and not read),
// rotations divided by `length_scale` (m, WAMIT's ULEN). Every
// period must carry every heading and every heading all six modes, in
// WAMIT's order; Re and Im must agree with |X| and the phase.
VesselRaos parseWamit4(std::string_view text, const std::string& source_name, double length_scale,
                       const RaoTableDescription& description);

// The CSV RAO table (format by example in vessels/README.md):
//   # name: a vessel             '#' lines with "key: value" (and comments)
//   # phase_convention: lead     lead or lag (required)
//   # heading_convention: towards    towards or from (required)
//   # rotation_unit: deg/m       rad/m or deg/m (required)
//   # reference_point: 0, 0, 0   m, in the ship frame (required)
//   # symmetry: port-starboard   or none (default none)
//   # short_waves: refuse        or zero
//   # length: 115  beam: 80      m, optional
//   period_s,heading_deg,surge_amp,surge_phase_deg,...,yaw_amp,yaw_phase_deg
// The first column is period_s or frequency_rad_s; translations' amplitude
// in m/m. Rows period-major (or frequency-major), headings in each block
// in the same increasing order.
VesselRaos parseRaoCsv(std::string_view text, const std::string& source_name);

// A vessel file: a TOML description (`[vessel]` name, length, beam;
// `[raos]` file, format "wamit-4" or "csv", and for WAMIT length_scale,
// reference_point, symmetry, short_waves), or a CSV table read directly.
// Regular files only, bounded (input_file.h). Throws VesselFileError.
VesselRaos readVessel(const std::string& path);

// The long-wave limit at w -> 0 (surge -i cos beta, sway -i sin beta,
// heave 1, rotations 0) in this project's conventions.
VesselResponse longWaveLimit(double beta);

}  // namespace gsp
