#include "gsp/recorded_run.h"

#include "csv_fields.h"

#include "gsp/closest_names.h"
#include "gsp/printable_text.h"

#include <cmath>
#include <sstream>

namespace gsp {

namespace {

using csv::fields;
using csv::trimmed;

// Calls f(line_number, line) for each line that is not blank or a comment.
template <class F>
void each_line(std::string_view text, F f) {
  size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view line = trimmed(text.substr(start, end - start));
    start = end + 1;
    if (line.empty() || line.front() == '#') continue;
    if (!f(number, line)) return;
  }
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

}  // namespace

RecordColumns simulateColumns(int stage, const std::vector<std::string>& header) {
  RecordColumns c;
  bool drives = false;
  for (const std::string& name : header)
    drives = drives || name == "drive_force_" + std::to_string(stage) + "_1_N";
  for (int i = 0; i < 6; ++i) {
    const std::string leg = std::to_string(stage) + "_" + std::to_string(i + 1);
    c.lengths[static_cast<size_t>(i)] = "leg_length_" + leg + "_m";
    c.forces[static_cast<size_t>(i)] = (drives ? "drive_force_" : "leg_force_") + leg + "_N";
  }
  return c;
}

std::vector<std::string> recordHeader(std::string_view text, const std::string& source_name) {
  std::vector<std::string> header;
  each_line(text, [&](int, std::string_view line) {
    for (std::string_view f : fields(line))
      header.emplace_back(f);
    return false;
  });
  if (header.empty()) throw RecordFileError(source_name + ": no header line (the file holds no data)");
  return header;
}

StageRecord parseStageRecord(std::string_view text, const std::string& source_name, const RecordColumns& columns,
                             const StageModel& m) {
  const std::vector<std::string> header = recordHeader(text, source_name);
  const auto column_of = [&](const std::string& name, const char* what) {
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    throw RecordFileError(source_name + ": no column \"" + printable(name) + "\" (" + what + ") in the header" +
                          suggestion(name, header));
  };
  const size_t time_column = column_of(columns.time, "the time, s");
  std::array<size_t, 6> length_column{}, force_column{};
  for (size_t i = 0; i < 6; ++i) {
    length_column[i] = column_of(columns.lengths[i], "a leg's length, m");
    force_column[i] = column_of(columns.forces[i], "a leg's force");
  }
  if (!(columns.force_constant > 0) || !std::isfinite(columns.force_constant))
    throw RecordFileError(source_name + ": the force constant must be a positive number");

  StageRecord r;
  bool header_line = true;
  double spacing = 0;
  each_line(text, [&](int line_number, std::string_view line) {
    if (header_line) {
      header_line = false;
      return true;
    }
    const std::string at = source_name + ":" + std::to_string(line_number) + ": ";
    const std::vector<std::string_view> f = fields(line);
    if (f.size() != header.size())
      throw RecordFileError(at + std::to_string(f.size()) + " fields where the header has " +
                            std::to_string(header.size()));
    const auto value = [&](size_t k) {
      const std::optional<double> v = csv::finiteNumber(f[k]);
      if (!v)
        throw RecordFileError(at + header[k] + ": \"" + printable(std::string(f[k])) + "\" is not a finite number");
      return *v;
    };
    const double t = value(time_column);
    if (!r.time.empty()) {
      const double step = t - r.time.back();
      if (!(step > 0))
        throw RecordFileError(at + header[time_column] + ": " + number_text(t) + " s does not follow " +
                              number_text(r.time.back()) + " s (times must increase)");
      if (spacing == 0) spacing = step;
      if (std::abs(step - spacing) > 0.01 * spacing)
        throw RecordFileError(at + header[time_column] + ": a step of " + number_text(step) + " s after " +
                              number_text(r.time.back()) + " s where the record's spacing is " + number_text(spacing) +
                              " s (a gap, or a record not uniformly sampled)");
    }
    Vector6d lengths, forces;
    for (size_t i = 0; i < 6; ++i) {
      lengths[static_cast<Eigen::Index>(i)] = value(length_column[i]);
      forces[static_cast<Eigen::Index>(i)] = value(force_column[i]) * columns.force_constant;
      const double d = lengths[static_cast<Eigen::Index>(i)];
      if (d < m.leg_min || d > m.leg_max)
        throw RecordFileError(at + header[length_column[i]] + ": " + number_text(d) + " m is outside the " +
                              m.robot.name + "'s stroke [" + number_text(m.leg_min) + ", " + number_text(m.leg_max) +
                              "] m");
    }
    r.time.push_back(t);
    r.lengths.push_back(lengths);
    r.forces.push_back(forces);
    return true;
  });
  if (r.time.size() < 3)
    throw RecordFileError(source_name + ": " + std::to_string(r.time.size()) + " data rows: too few");
  return r;
}

}  // namespace gsp
