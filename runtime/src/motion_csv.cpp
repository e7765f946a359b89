#include "gsp/motion_csv.h"

#include "csv_fields.h"

#include "gsp/content_hash.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"

#include "gsp/units.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>
#include <system_error>

namespace gsp {

namespace {

constexpr int kColumns = 7;
constexpr const char* kExpectedHeader = "time_s,x_m,y_m,z_m,roll_rad|roll_deg,pitch_rad|pitch_deg,yaw_rad|yaw_deg";
constexpr std::array<const char*, kColumns> kFixedNames = {"time_s", "x_m", "y_m", "z_m", "roll", "pitch", "yaw"};

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& problem) {
  throw MotionFileError(source + ":" + std::to_string(line) + ": " + problem);
}

// `text` for a message, quoted, each control byte as \xNN: a NUL would end
// the message there (what() is a C string) and an escape would reach the terminal.
std::string quoted(std::string_view text) { return "\"" + printable(text) + "\""; }

using csv::trimmed;

// The column names of a header, and which angles are in degrees.
struct Header {
  std::array<std::string, kColumns> names;
  std::array<bool, kColumns> degrees{};
};

Header parse_header(const std::vector<std::string_view>& fields, const std::string& source, std::size_t line) {
  if (fields.size() != kColumns)
    fail(source, line, "the header has " + std::to_string(fields.size()) + " columns, expected 7: " + kExpectedHeader);
  Header h;
  for (int c = 0; c < kColumns; ++c) {
    const std::string name(fields[c]);
    h.names[c] = name;
    const std::string fixed = kFixedNames[c];
    const bool ok = c < 4 ? name == fixed : (name == fixed + "_rad" || name == fixed + "_deg");
    if (!ok)
      fail(source, line,
           "header column " + std::to_string(c + 1) + " is " + quoted(name) + ", expected " +
               (c < 4 ? fixed : fixed + "_rad or " + fixed + "_deg") + " (the header is " + kExpectedHeader + ")");
    h.degrees[c] = c >= 4 && name == fixed + "_deg";
  }
  return h;
}

// Where a field sits, for messages: "column 3 (y_m)".
struct FieldPlace {
  const std::string& source;
  std::size_t line;
  int column;
  const Header& header;

  [[noreturn]] void fail(std::string_view field, const char* problem) const {
    const std::string where = "column " + std::to_string(column + 1) + " (" + header.names[column] + ")";
    if (field.empty()) gsp::fail(source, line, where + " is empty");
    gsp::fail(source, line, where + ": " + quoted(field) + " " + problem);
  }

  // "1e+308 is outside -1000..1000 m".
  [[noreturn]] void failBound(double value, const char* bound) const {
    char number[32];
    const auto [end, ec] = std::to_chars(number, number + sizeof number, value);
    gsp::fail(source, line,
              "column " + std::to_string(column + 1) + " (" + header.names[column] + "): " + std::string(number, end) +
                  " is outside " + bound);
  }
};

// Each column's bound in the file's own unit, far beyond any ship's motion
// yet refusing a corrupt value (1e308) that would otherwise pass the reader
// and fail later in someone else's name.
struct Bound {
  double max_abs;
  const char* text;
};
constexpr Bound kTimeBound{1e10, "-1e+10..1e+10 s"};        // 317 years: Unix-time stamps (1.7e9 s today) pass
constexpr Bound kTranslationBound{1000, "-1000..1000 m"};   // ships heave metres and surge tens of metres, not a km
constexpr Bound kDegreesBound{360, "-360..360 deg"};        // an angle past a full turn is no roll, pitch or yaw
constexpr Bound kRadiansBound{2 * kPi, "-2 pi..2 pi rad"};  // the same full turn in rad

const Bound& bound_of(int column, const Header& header) {
  if (column == 0) return kTimeBound;
  if (column < 4) return kTranslationBound;
  return header.degrees[column] ? kDegreesBound : kRadiansBound;
}

// A whole field as a finite double (std::from_chars: C locale, no leading
// whitespace; a leading '+' is allowed here).
double parse_number(std::string_view field, const FieldPlace& place) {
  if (field.empty()) place.fail(field, "");
  std::string_view digits = field;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) place.fail(field, "is out of range");
  if (ec != std::errc() || end != digits.data() + digits.size()) place.fail(field, "is not a number");
  if (!std::isfinite(v)) place.fail(field, "is not finite");
  return v;
}

void write_number(std::ostream& out, double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, end - buf);
}

// Natural cubic spline: the second derivatives M at the knots from
// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1}),
// s_i the slope of interval i, M_0 = M_n = 0 (Thomas algorithm; the matrix
// is strictly diagonally dominant, so no pivoting is needed).
std::vector<Vector6d> natural_spline(const std::vector<double>& t, const std::vector<Vector6d>& y) {
  const std::size_t n = t.size() - 1;
  std::vector<Vector6d> M(n + 1, Vector6d::Zero());
  if (n < 2) return M;
  std::vector<double> c(n + 1, 0.0);  // the eliminated super-diagonal
  std::vector<Vector6d> d(n + 1, Vector6d::Zero());
  for (std::size_t i = 1; i < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const Vector6d rhs = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    const double diag = 2 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    d[i] = (rhs - h0 * d[i - 1]) / diag;
  }
  for (std::size_t i = n - 1; i >= 1; --i)
    M[i] = d[i] - c[i] * M[i + 1];
  return M;
}

}  // namespace

MotionRecord parseMotionCsv(std::string_view text, const std::string& source_name) {
  MotionRecord r;
  r.text_sha256 = sha256Text(text);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  bool have_header = false;
  Header header;
  std::size_t line_no = 0, header_line = 1, last_line = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view raw = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++line_no;
    const std::string_view line = trimmed(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = csv::fields(line);
    if (!have_header) {
      header = parse_header(fields, source_name, line_no);
      have_header = true;
      header_line = line_no;
      continue;
    }
    if (fields.size() != kColumns)
      fail(source_name, line_no, "expected 7 columns, got " + std::to_string(fields.size()));
    double v[kColumns];
    for (int c = 0; c < kColumns; ++c) {
      const FieldPlace place{source_name, line_no, c, header};
      v[c] = parse_number(fields[c], place);
      const Bound& bound = bound_of(c, header);
      if (!(std::abs(v[c]) <= bound.max_abs)) place.failBound(v[c], bound.text);
      if (header.degrees[c]) v[c] *= kDegToRad;
    }
    if (!r.time.empty() && !(v[0] > r.time.back())) {
      std::ostringstream os;
      os << "time " << v[0] << " s is not after the previous row's " << r.time.back() << " s (line " << last_line
         << "); times must strictly increase";
      fail(source_name, line_no, os.str());
    }
    r.time.push_back(v[0]);
    r.pose.emplace_back(v[1], v[2], v[3], v[4], v[5], v[6]);
    last_line = line_no;
  }
  if (!have_header)
    fail(source_name, std::max<std::size_t>(line_no, 1), std::string("no header; expected ") + kExpectedHeader);
  if (r.time.empty()) fail(source_name, header_line, "no data rows after the header; a record needs at least 2");
  if (r.time.size() == 1) fail(source_name, last_line, "only one data row; a record needs at least 2");
  return r;
}

MotionRecord readMotionCsv(const std::string& path) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxMotionFileBytes, problem);
  if (!text) throw MotionFileError(printable(path) + ": cannot read the motion file: " + problem);
  return parseMotionCsv(*text, path);
}

void writeMotionCsvHeader(std::ostream& out, AngleUnit angles) {
  const char* u = angles == AngleUnit::deg ? "deg" : "rad";
  out << "time_s,x_m,y_m,z_m,roll_" << u << ",pitch_" << u << ",yaw_" << u << "\n";
}

void writeMotionCsvRow(std::ostream& out, double t, const Vector6d& pose, AngleUnit angles) {
  write_number(out, t);
  for (int c = 0; c < 6; ++c) {
    out << ',';
    write_number(out, c >= 3 && angles == AngleUnit::deg ? pose[c] / kDegToRad : pose[c]);
  }
  out << '\n';
}

void writeMotionCsv(std::ostream& out, const MotionRecord& record, AngleUnit angles) {
  writeMotionCsvHeader(out, angles);
  for (std::size_t i = 0; i < record.time.size(); ++i)
    writeMotionCsvRow(out, record.time[i], record.pose[i], angles);
}

RecordedMotion::RecordedMotion(MotionRecord record, std::string name)
    : record_(std::move(record)), name_(std::move(name)) {
  const std::vector<double>& t = record_.time;
  if (t.size() < 2) throw std::invalid_argument(name_ + ": a motion record needs at least 2 samples");
  if (record_.pose.size() != t.size())
    throw std::invalid_argument(name_ + ": " + std::to_string(t.size()) + " times but " +
                                std::to_string(record_.pose.size()) + " poses");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !record_.pose[i].allFinite())
      throw std::invalid_argument(name_ + ": sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument(name_ + ": times must strictly increase (sample " + std::to_string(i) + ")");
  }
  second_ = natural_spline(t, record_.pose);
}

void RecordedMotion::sample(double t, MotionSample& out) const {
  const std::vector<double>& ts = record_.time;
  if (!(t >= ts.front() && t <= ts.back())) {
    std::ostringstream os;
    os << "time " << t << " s is outside " << name_ << ", which spans [" << ts.front() << ", " << ts.back() << "] s";
    throw std::out_of_range(os.str());
  }
  // The interval [t_i, t_i+1] holding t; the last one for t at the end.
  const std::size_t i =
      std::min<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin(), ts.size() - 1) - 1;
  const double h = ts[i + 1] - ts[i];
  const double a = (ts[i + 1] - t) / h, b = (t - ts[i]) / h;
  const Vector6d& y0 = record_.pose[i];
  const Vector6d& y1 = record_.pose[i + 1];
  const Vector6d& m0 = second_[i];
  const Vector6d& m1 = second_[i + 1];
  out.pose = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6);
  out.rate = (y1 - y0) / h + ((1 - 3 * a * a) * m0 + (3 * b * b - 1) * m1) * (h / 6);
  out.accel = a * m0 + b * m1;
}

RecordedMotion readRecordedMotion(const std::string& path) { return RecordedMotion(readMotionCsv(path), path); }

}  // namespace gsp
