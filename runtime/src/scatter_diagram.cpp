#include "gsp/scatter_diagram.h"

#include "csv_fields.h"

#include "gsp/input_file.h"
#include "gsp/printable_text.h"

#include <cmath>
#include <limits>
#include <optional>

namespace gsp {

namespace {

constexpr double kPi = 3.14159265358979323846;

using csv::trimmed;

}  // namespace

double tpPerTz() { return std::pow(5 * kPi / 4, 0.25); }

double ScatterDiagram::total() const {
  double sum = 0;
  for (const auto& row : occurrence)
    for (double v : row)
      sum += v;
  return sum;
}

double ScatterDiagram::peakPeriod(size_t period_bin) const {
  return zero_crossing ? period[period_bin] * tpPerTz() : period[period_bin];
}

ScatterDiagram parseScatterDiagram(std::string_view text, const std::string& source_name) {
  ScatterDiagram d;
  size_t line_no = 0;
  bool header = false;
  const auto fail = [&](const std::string& problem) -> void {
    throw ScatterFileError(source_name + ":" + std::to_string(line_no) + ": " + problem);
  };
  while (!text.empty()) {
    const size_t nl = text.find('\n');
    const std::string_view line = trimmed(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    if (line.empty()) continue;
    if (line.front() == '#') {
      d.source += (d.source.empty() ? "" : "\n") + std::string(trimmed(line.substr(1)));
      continue;
    }
    const std::vector<std::string_view> c = csv::fields(line);
    if (!header) {
      if (c[0] != "hs_m/tz_s" && c[0] != "hs_m/tp_s")
        fail("the header must start with hs_m/tz_s or hs_m/tp_s (the period's kind), got \"" + std::string(c[0]) +
             "\"");
      d.zero_crossing = c[0] == "hs_m/tz_s";
      for (size_t k = 1; k < c.size(); ++k) {
        const auto v = csv::finiteNumber(c[k]);
        if (!v || *v <= 0) fail("column " + std::to_string(k + 1) + ": a period must be a number > 0 (s)");
        if (!d.period.empty() && *v <= d.period.back()) fail("the periods must increase");
        d.period.push_back(*v);
      }
      if (d.period.empty()) fail("the header names no period");
      header = true;
      continue;
    }
    if (c.size() != d.period.size() + 1)
      fail("expected " + std::to_string(d.period.size() + 1) + " cells (Hs and one per period), got " +
           std::to_string(c.size()));
    const auto hs = csv::finiteNumber(c[0]);
    if (!hs || *hs <= 0) fail("column 1: Hs must be a number > 0 (m)");
    if (!d.hs.empty() && *hs <= d.hs.back()) fail("the Hs bins must increase");
    d.hs.push_back(*hs);
    std::vector<double> row;
    for (size_t k = 1; k < c.size(); ++k) {
      const auto v = csv::finiteNumber(c[k]);
      if (!v || *v < 0) fail("column " + std::to_string(k + 1) + ": an occurrence must be a number >= 0");
      row.push_back(*v);
    }
    d.occurrence.push_back(std::move(row));
  }
  if (!header || d.hs.empty()) {
    line_no = 0;
    fail("no scatter diagram (a header hs_m/tz_s,... and a row per Hs bin)");
  }
  if (!(d.total() > 0)) {
    line_no = 0;
    fail("every occurrence is zero");
  }
  return d;
}

ScatterDiagram readScatterDiagram(const std::string& path) {
  std::string problem;
  const std::optional<std::string> text = readInputFile(path, kMaxTextFileBytes, problem);
  // The path as messages show it: a NUL or a control byte in it visible, not the end of what().
  if (!text) throw ScatterFileError(printable(path) + ": cannot read the scatter diagram: " + problem);
  return parseScatterDiagram(*text, printable(path));
}

Workability workability(const ScatterDiagram& d, const std::vector<GridPoint>& points) {
  if (points.empty()) throw std::invalid_argument("workability: no cases");
  double works = 0, beyond = 0;
  for (size_t j = 0; j < d.period.size(); ++j) {
    const double tp = d.peakPeriod(j);
    double nearest = std::numeric_limits<double>::infinity();
    for (const GridPoint& p : points)
      if (std::abs(p.tp - tp) < std::abs(nearest - tp) ||
          (std::abs(p.tp - tp) == std::abs(nearest - tp) && p.tp < nearest))
        nearest = p.tp;
    for (size_t i = 0; i < d.hs.size(); ++i) {
      const double occ = d.occurrence[i][j];
      if (occ == 0) continue;
      const GridPoint* bound = nullptr;
      for (const GridPoint& p : points)
        if (p.tp == nearest && p.hs >= d.hs[i] && (!bound || p.hs < bound->hs)) bound = &p;
      if (!bound)
        beyond += occ;
      else if (bound->workable)
        works += occ;
    }
  }
  const double total = d.total();
  return {100 * works / total, 100 * beyond / total};
}

}  // namespace gsp
