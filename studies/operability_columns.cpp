#include "operability_columns.h"

#include "gsp/units.h"

#include <fmt/format.h>

namespace gsp::studies {

namespace {

using C = SweepCase;

CaseColumn number(std::string name, const std::function<double(const C&)>& f) {
  return {std::move(name), CaseColumn::Kind::number, [f](std::size_t, const C& c) { return f(c); }, {}};
}

CaseColumn text(std::string name, CaseColumn::Kind kind, std::function<std::string(const C&)> f) {
  return {std::move(name), kind, {}, std::move(f)};
}

// A limit's value and bound in the limit's unit: the angle in degrees.
double in_limits_unit(const C& c, double v) {
  return c.outcome.limit == OperabilityLimit::plate2_angle ? v * kRadToDeg : v;
}

// A CSV field: quoted, doubled quotes inside.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s)
    q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

}  // namespace

const std::vector<CaseColumn>& caseColumns() {
  static const std::vector<CaseColumn> columns{
      {"case", CaseColumn::Kind::number, [](std::size_t index, const C&) { return static_cast<double>(index); }, {}},
      number("hs_m", [](const C& c) { return c.sea.hs; }),
      number("tp_s", [](const C& c) { return c.sea.tp; }),
      number("heading_deg", [](const C& c) { return c.sea.heading_deg; }),
      number("seed", [](const C& c) { return static_cast<double>(c.sea.seed); }),
      text("outcome", CaseColumn::Kind::word,
           [](const C& c) { return c.outcome.workable() ? "workable" : "not workable"; }),
      number("time_s", [](const C& c) { return c.outcome.time; }),
      number("stage", [](const C& c) { return c.outcome.stage; }),
      number("leg", [](const C& c) { return c.outcome.leg; }),
      number("value", [](const C& c) { return in_limits_unit(c, c.outcome.value); }),
      number("bound", [](const C& c) { return in_limits_unit(c, c.outcome.bound); }),
      number("max_position_error_m", [](const C& c) { return c.outcome.max_position_error; }),
      number("max_angle_error_deg", [](const C& c) { return c.outcome.max_angle_error * kRadToDeg; }),
      number("rms_position_error_m", [](const C& c) { return c.outcome.rms_position_error; }),
      number("rms_angle_error_deg", [](const C& c) { return c.outcome.rms_angle_error * kRadToDeg; }),
      number("max_leg_speed_m_s", [](const C& c) { return c.outcome.max_leg_speed; }),
      number("max_leg_force_N", [](const C& c) { return c.outcome.max_leg_force; }),
      number("max_stroke_use", [](const C& c) { return c.outcome.max_stroke_use; }),
      number("simulated_s", [](const C& c) { return c.outcome.simulated; }),
      text("method", CaseColumn::Kind::word, [](const C& c) { return std::string(toString(c.outcome.method)); }),
      number("screened_use", [](const C& c) { return c.outcome.screened_use; }),
      number("windows", [](const C& c) { return c.outcome.windows; }),
      number("largest_stroke_use", [](const C& c) { return c.outcome.largest[kStrokeUse]; }),
      number("estimated_stroke_use", [](const C& c) { return c.outcome.estimate[kStrokeUse]; }),
      number("estimated_leg_speed_m_s", [](const C& c) { return c.outcome.estimate[kLegSpeed]; }),
      number("estimated_leg_force_N", [](const C& c) { return c.outcome.estimate[kLegForce]; }),
      number("estimated_position_error_m", [](const C& c) { return c.outcome.estimate[kPositionError]; }),
      number("estimated_angle_error_deg", [](const C& c) { return c.outcome.estimate[kAngleError] * kRadToDeg; }),
      text("limit", CaseColumn::Kind::word, [](const C& c) { return std::string(toString(c.outcome.limit)); }),
      text("cause", CaseColumn::Kind::free_text, [](const C& c) { return c.outcome.cause; }),
  };
  return columns;
}

std::string casesCsv(const std::vector<SweepCase>& cases) {
  std::string csv;
  for (const CaseColumn& col : caseColumns())
    csv += (csv.empty() ? "" : ",") + col.name;
  csv += "\n";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    std::string row;
    for (const CaseColumn& col : caseColumns()) {
      if (!row.empty()) row += ",";
      switch (col.kind) {
        case CaseColumn::Kind::number: row += fmt::format("{}", col.number(k, cases[k])); break;
        case CaseColumn::Kind::word: row += col.text(cases[k]); break;
        case CaseColumn::Kind::free_text: row += quoted(col.text(cases[k])); break;
      }
    }
    csv += row + "\n";
  }
  return csv;
}

}  // namespace gsp::studies
