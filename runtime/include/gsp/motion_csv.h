// Recorded ship motion: CSV files of time and the six motion components, and
// their interpolation by a natural cubic spline per component.
//
// The format (what `gsp ship-motion` writes):
//   # comment lines and blank lines are ignored anywhere
//   time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad
//   0,0.01,-0.2,0.53,0.001,-0.012,0
//   ...
// The header is exactly these seven names in this order, except that each
// angle may be given in degrees instead: roll_deg, pitch_deg, yaw_deg. Fields
// are separated by commas, may carry spaces around them, and are decimal
// numbers (C locale: 1.5, -2e-3, +4; no thousands separators). Lines end in
// LF or CRLF. Times strictly increase; at least two data rows. Each value
// lies within a physical bound in its column's unit: time +-1e10 s,
// translations +-1000 m, angles +-360 deg (+-2 pi rad). The axes and signs
// are the ship frame of ship_motion.h.
#pragma once

#include "gsp/motion_source.h"

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gsp {

// "file:line: problem".
class MotionFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class AngleUnit { rad, deg };

struct MotionRecord {
  std::vector<double> time;    // s, strictly increasing
  std::vector<Vector6d> pose;  // x, y, z (m), roll, pitch, yaw (rad); one per time
  std::string text_sha256;     // of the text parsed (content_hash.h); empty when not from text
};

// Throws MotionFileError.
MotionRecord readMotionCsv(const std::string& path);
// `source_name` is used in messages.
MotionRecord parseMotionCsv(std::string_view text, const std::string& source_name);

// Shortest round-trip numbers: a file written in rad reads back bit for bit.
void writeMotionCsvHeader(std::ostream& out, AngleUnit angles = AngleUnit::rad);
void writeMotionCsvRow(std::ostream& out, double t, const Vector6d& pose, AngleUnit angles = AngleUnit::rad);
void writeMotionCsv(std::ostream& out, const MotionRecord& record, AngleUnit angles = AngleUnit::rad);

// A record as a motion source: a natural cubic spline through each component
// (zero second derivative at both ends), so pose, rate and accel are
// continuous and the pose passes exactly through the samples; the rate and
// accel are the spline's, which near the ends (within a few samples) carry
// the natural end condition's error. Sampling allocates nothing (a binary
// search for the interval).
class RecordedMotion final : public MotionSource {
 public:
  // Throws std::invalid_argument unless the record has >= 2 samples, one pose
  // per time, finite values and strictly increasing times. `name` is used in
  // messages (e.g. the file).
  explicit RecordedMotion(MotionRecord record, std::string name = "the motion record");

  const MotionRecord& record() const { return record_; }
  double startTime() const override { return record_.time.front(); }
  double endTime() const override { return record_.time.back(); }
  // Throws std::out_of_range for t outside [startTime(), endTime()] (or NaN).
  void sample(double t, MotionSample& out) const override;

 private:
  MotionRecord record_;
  std::vector<Vector6d> second_;  // the spline's second derivatives at the samples
  std::string name_;
};

// readMotionCsv, then RecordedMotion named after the file.
RecordedMotion readRecordedMotion(const std::string& path);

}  // namespace gsp
