#include "operability_report.h"

#include "operability_columns.h"
#include "operability_workability.h"

#include "atomic_file.h"
#include "gnuplot_figures.h"
#include "gsp/printable_text.h"
#include "version.h"

#include "gsp/units.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

namespace {

// Four letters a cell of the table holds.
const char* short_name(OperabilityLimit l) {
  switch (l) {
    case OperabilityLimit::none: return "ok";
    case OperabilityLimit::reference: return "ref";
    case OperabilityLimit::stroke: return "strk";
    case OperabilityLimit::leg_speed: return "spd";
    case OperabilityLimit::leg_force: return "frc";
    case OperabilityLimit::condition: return "cond";
    case OperabilityLimit::plate2_position: return "pos";
    case OperabilityLimit::plate2_angle: return "ang";
    case OperabilityLimit::fault: return "flt";
  }
  return "?";
}

// The cell's method: screened when the case that decides it was (the
// limiting seed's, or the first's when all are workable).
bool screened(const OperabilityReport& r, const SweepCase* limiting, std::size_t h, std::size_t t, std::size_t i) {
  if (limiting) return limiting->outcome.method == CaseMethod::screened;
  return r.cases[firstSeedIndex(r.options, h, t, i)].outcome.method == CaseMethod::screened;
}

// A cell of the table: the limit's short name, "*" where screened.
std::string cell_text(const OperabilityReport& r, std::size_t h, std::size_t t, std::size_t i) {
  const SweepCase* c = limitingSeed(r.options, r.cases, h, t, i);
  return std::string(c ? short_name(c->outcome.limit) : "ok") + (screened(r, c, h, t, i) ? "*" : "");
}

// The colour of a sea state's cell in the figures (0xRRGGBB).
int colour(const SweepCase* limiting) {
  if (!limiting) return 0x2ca02c;  // workable: green
  switch (limiting->outcome.limit) {
    case OperabilityLimit::reference: return 0x7f7f7f;  // the motion alone is too much: grey
    case OperabilityLimit::stroke: return 0xd62728;
    case OperabilityLimit::leg_speed: return 0xff7f0e;
    case OperabilityLimit::leg_force: return 0x9467bd;
    case OperabilityLimit::condition: return 0x8c564b;
    case OperabilityLimit::plate2_position: return 0x1f77b4;
    case OperabilityLimit::plate2_angle: return 0x17becf;
    default: return 0x000000;
  }
}

// sea_states.csv: one row per sea state and heading, the table's cells.
std::string sea_states_csv(const OperabilityReport& r) {
  std::string csv = "heading_index,heading_deg,hs_m,tp_s,outcome,colour,method\n";
  for (size_t h = 0; h < r.options.headings.size(); ++h)
    for (size_t t = 0; t < r.options.tp.size(); ++t)
      for (size_t i = 0; i < r.options.hs.size(); ++i) {
        const SweepCase* c = limitingSeed(r.options, r.cases, h, t, i);
        csv += fmt::format("{},{},{},{},{},{},{}\n", h, r.options.headings[h], r.options.hs[i], r.options.tp[t],
                           c ? short_name(c->outcome.limit) : "ok", colour(c),
                           toString(screened(r, c, h, t, i) ? CaseMethod::screened : CaseMethod::simulated));
      }
  return csv;
}

// The workability per heading, empty without a scatter diagram.
std::vector<Workability> workability_of(const OperabilityReport& r) {
  if (!r.scatter) return {};
  return workabilityByHeading(r.options, *r.scatter, r.cases);
}

// "needs 0.52 m (1.7 x today's)", or "is out of reach at any stroke".
std::string stroke_text(const StrokeSizing& s, double factor) {
  if (std::isinf(factor)) return "is out of reach at any stroke";
  return fmt::format("needs {:.3f} m ({:.2f} x today's)", factor * s.stroke, factor);
}

void print_sizing(const OperabilityReport& r) {
  const StrokeSizing& s = *r.sizing;
  fmt::print(
      "\nthe upper stage's stroke, from the screening of every bin over {:g} h (today {:.3f} m; a longer "
      "stroke scaled\nabout each leg's mid-stroke; leg speeds and the lower stage as today; plate 2's "
      "tracking not screened):\n",
      r.options.sea_duration / 3600, s.stroke);
  for (std::size_t h = 0; h < r.options.headings.size(); ++h)
    fmt::print(
        "  heading {:>5g} deg: {:.1f} % workable today, {:.1f} % with any stroke (the leg speed limit{}); {:g} "
        "% {}\n",
        r.options.headings[h], s.today[h], s.any_stroke[h],
        r.options.mounting == Mounting::lab ? " and the lower stage" : "", s.target,
        stroke_text(s, s.needed_factor[h]));
  if (!s.lever_x.empty()) {
    fmt::print("  along the ship at today's stroke (lever arm x, m; workable %):\n  {:>8}", "heading");
    for (double x : s.lever_x)
      fmt::print(" {:>6.1f}", x);
    fmt::print("\n");
    for (std::size_t h = 0; h < r.options.headings.size(); ++h) {
      fmt::print("  {:>8g}", r.options.headings[h]);
      for (double w : s.workable_along[h])
        fmt::print(" {:>6.1f}", w);
      fmt::print("\n");
    }
  }
}

// stroke.csv: the workability per heading over the stroke; along.csv over x.
std::vector<std::pair<std::string, std::string>> sizing_files(const OperabilityReport& r) {
  const StrokeSizing& s = *r.sizing;
  std::string stroke = "stroke_m,stroke_factor";
  for (double h : r.options.headings)
    stroke += fmt::format(",workable_percent_heading_{:g}", h);
  stroke += "\n";
  for (std::size_t k = 0; k < s.factors.size(); ++k) {
    stroke += fmt::format("{},{}", s.factors[k] * s.stroke, s.factors[k]);
    for (const auto& row : s.workable)
      stroke += fmt::format(",{}", row[k]);
    stroke += "\n";
  }
  std::string needed = "heading_deg,target_percent,needed_stroke_m,needed_factor,any_stroke_percent\n";
  for (std::size_t h = 0; h < r.options.headings.size(); ++h)
    needed += fmt::format("{},{},{},{},{}\n", r.options.headings[h], s.target, s.needed_factor[h] * s.stroke,
                          s.needed_factor[h], s.any_stroke[h]);
  std::vector<std::pair<std::string, std::string>> files{{"stroke.csv", stroke}, {"stroke_needed.csv", needed}};
  if (!s.lever_x.empty()) {
    std::string along = "lever_arm_x_m";
    for (double h : r.options.headings)
      along += fmt::format(",workable_percent_heading_{:g}", h);
    along += "\n";
    for (std::size_t k = 0; k < s.lever_x.size(); ++k) {
      along += fmt::format("{}", s.lever_x[k]);
      for (const auto& row : s.workable_along)
        along += fmt::format(",{}", row[k]);
      along += "\n";
    }
    files.emplace_back("along.csv", along);
  }
  return files;
}

}  // namespace

void printOperabilityTable(const OperabilityReport& r) {
  const std::vector<Workability> w = workability_of(r);
  fmt::print(
      "\noutcome per sea state (ok = workable; else the first limit: ref = the commanded motion leaves a\n"
      "stroke, strk = a leg's stroke, spd = leg speed, frc = leg force, cond = cond(J_d), pos / ang = plate\n"
      "2's position / angle from its goal, flt = a fault; * = decided by the frequency-domain screening over\n"
      "the sea state's duration, the others by their time-domain run)\n");
  for (size_t h = 0; h < r.options.headings.size(); ++h) {
    fmt::print("\nheading {:g} deg{}\n", r.options.headings[h],
               w.empty() ? std::string()
                         : fmt::format(": workable {:.1f} % of the time ({:.1f} % of it beyond the grid's Hs)",
                                       w[h].percent, w[h].beyond_grid_percent));
    fmt::print("  {:>8}", "Hs \\ Tp");
    for (double tp : r.options.tp)
      fmt::print(" {:>6.4g}", tp);
    fmt::print("\n");
    for (size_t i = 0; i < r.options.hs.size(); ++i) {
      fmt::print("  {:>8g}", r.options.hs[i]);
      for (size_t t = 0; t < r.options.tp.size(); ++t) {
        fmt::print(" {:>6}", cell_text(r, h, t, i));
      }
      fmt::print("\n");
    }
  }
  if (r.scatter) fmt::print("\nscatter diagram: {}\n", printable(r.options.scatter));
  if (r.sizing) print_sizing(r);
}

std::vector<std::string> writeOperabilityFiles(const OperabilityReport& r, const std::string& out) {
  namespace fs = std::filesystem;
  const std::string csv_path = (fs::path(out) / "cases.csv").string();
  writeFileAtomically(csv_path, casesCsv(r.cases));

  nlohmann::ordered_json j;
  j["produced_by"] = {{"gsp", gspVersion()}, {"kernels", kernelsInputsHash()}, {"sweep", r.sweep_key}};
  j["grid"] = {
      {"hs_m", r.options.hs}, {"tp_s", r.options.tp}, {"headings_deg", r.options.headings}, {"seeds", r.options.seeds}};
  if (r.scatter) {
    const std::vector<Workability> w = workability_of(r);
    nlohmann::ordered_json per_heading = nlohmann::ordered_json::array();
    for (size_t h = 0; h < r.options.headings.size(); ++h)
      per_heading.push_back({{"heading_deg", r.options.headings[h]},
                             {"workable_percent", w[h].percent},
                             {"beyond_grid_percent", w[h].beyond_grid_percent}});
    j["workability"] = {{"scatter_diagram", r.options.scatter},
                        {"period", r.scatter->zero_crossing ? "Tz, converted to Tp = 1.4077 Tz" : "Tp"},
                        {"source", r.scatter->source},
                        {"per_heading", per_heading}};
  }
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const SweepCase& c : r.cases) {
    const CaseOutcome& o = c.outcome;
    nlohmann::ordered_json e = {{"hs_m", c.sea.hs},
                                {"tp_s", c.sea.tp},
                                {"heading_deg", c.sea.heading_deg},
                                {"seed", c.sea.seed},
                                {"outcome", o.workable() ? "workable" : "not workable"}};
    if (!o.workable()) {
      // The value and bound in the limit's unit, as cases.csv has them (the angle in degrees).
      const double unit = o.limit == OperabilityLimit::plate2_angle ? kRadToDeg : 1;
      e["limit"] = {{"kind", toString(o.limit)},
                    {"cause", o.cause},
                    {"time_s", o.time},
                    {"value", o.value * unit},
                    {"bound", o.bound * unit}};
      if (o.stage) e["limit"]["stage"] = o.stage;
      if (o.leg) e["limit"]["leg"] = o.leg;
    }
    e["metrics"] = {
        {"max_position_error_m", o.max_position_error}, {"max_angle_error_deg", o.max_angle_error * kRadToDeg},
        {"rms_position_error_m", o.rms_position_error}, {"rms_angle_error_deg", o.rms_angle_error * kRadToDeg},
        {"max_leg_speed_m_s", o.max_leg_speed},         {"max_leg_force_N", o.max_leg_force},
        {"max_stroke_use", o.max_stroke_use},           {"simulated_s", o.simulated}};
    cases.push_back(e);
  }
  j["cases"] = cases;
  const std::string json_path = (fs::path(out) / "cases.json").string();
  writeFileAtomically(json_path, j.dump(2) + "\n");
  const std::string states_path = (fs::path(out) / "sea_states.csv").string();
  writeFileAtomically(states_path, sea_states_csv(r));
  std::vector<std::string> files{csv_path, json_path, states_path};
  if (r.scatter) {
    const std::vector<Workability> w = workability_of(r);
    std::string text = "heading_deg,workable_percent,beyond_grid_percent\n";
    for (size_t h = 0; h < r.options.headings.size(); ++h)
      text += fmt::format("{},{},{}\n", r.options.headings[h], w[h].percent, w[h].beyond_grid_percent);
    files.push_back((fs::path(out) / "workability.csv").string());
    writeFileAtomically(files.back(), text);
  }
  if (r.sizing)
    for (const auto& [name, text] : sizing_files(r)) {
      files.push_back((fs::path(out) / name).string());
      writeFileAtomically(files.back(), text);
    }
  return files;
}

void plotOperability(const OperabilityReport& r, const std::string& out, const std::string& title,
                     std::vector<std::string>& written, std::string& problem) {
  GnuplotScript gp(
      "set datafile separator ','\nset terminal pngcairo size 1000,760 font ',10' noenhanced\nset grid\n"
      "set key off\nset bmargin 5\n" +
      fmt::format("set label 1 {} at screen 0.5, 0.02 center\n", gnuplotString(title)));
  const std::vector<Workability> w = workability_of(r);
  for (size_t h = 0; h < r.options.headings.size(); ++h) {
    const std::string heading = fmt::format("heading {:g} deg", r.options.headings[h]);
    const std::string share = w.empty() ? "" : fmt::format(": workable {:.1f} % of the time", w[h].percent);
    gp.figure(fmt::format("outcome_heading_{}", fileNamePart(fmt::format("{:g}", r.options.headings[h]))),
              fmt::format("set title {0}\nset xlabel 'Tp (s)'\nset ylabel 'Hs (m)'\nset offsets 1, 1, 0.5, 0.5\n"
                          "plot 'sea_states.csv' using ($1 == {1} && strcol(7) eq 'simulated' ? $4 : 1/0):3:6 with "
                          "points pt 5 ps 7 lc rgb variable, '' using ($1 == {1} && strcol(7) eq 'screened' ? $4 : "
                          "1/0):3:6 with points pt 4 ps 7 lw 3 lc rgb variable, '' using ($1 == {1} ? $4 : 1/0):3:5 "
                          "with labels font ',9'\n",
                          gnuplotString(heading + share +
                                        " (ok = workable; else the first limit reached; filled = simulated, open = "
                                        "screened)"),
                          h));
  }
  // One line per heading of a CSV whose first heading is column `first`.
  const auto per_heading = [&](const char* file, std::size_t first, const char* style) {
    std::string lines;
    for (std::size_t h = 0; h < r.options.headings.size(); ++h)
      lines += fmt::format("{}'{}' using 1:{} with {} lw 2 title '{:g} deg'", h ? ", " : "", file, h + first, style,
                           r.options.headings[h]);
    return lines;
  };
  if (r.sizing) {
    const std::string lines = per_heading("stroke.csv", 3, "lines");
    gp.figure("stroke_workability",
              fmt::format("set title {}\nset offsets 0, 0, 0, 0\nset xlabel \"the upper stage's stroke (m)\"\nset "
                          "ylabel 'workable (% of "
                          "the time)'\nset key on bottom right\nset yrange [0:100]\nset arrow from graph 0, first "
                          "{:g} to graph 1, first {:g} nohead dt 2\nset arrow from first {:g}, graph 0 to first {:g}, "
                          "graph 1 nohead dt 3\nplot {}\n",
                          gnuplotString(fmt::format("workability over the upper stage's stroke (screened, {:g} h; "
                                                    "dashed: the {:g} % target, dotted: today's stroke)",
                                                    r.options.sea_duration / 3600, r.sizing->target)),
                          r.sizing->target, r.sizing->target, r.sizing->stroke, r.sizing->stroke, lines));
    if (!r.sizing->lever_x.empty()) {
      const std::string along = per_heading("along.csv", 2, "linespoints");
      gp.figure("along_workability",
                fmt::format("unset arrow\nset title {}\nset offsets 0, 0, 0, 0\nset xlabel 'lever arm x along the ship "
                            "(m, bow > 0)'\nset ylabel "
                            "'workable (% of the time)'\nset key on outside right\nset yrange [0:100]\nplot {}\n",
                            gnuplotString("workability along the ship at today's stroke (screened)"), along));
    }
  }
  // Last: the polar settings would carry over into a figure after it.
  if (r.scatter) {
    // The radius fitted to the values (a tenth of the range per ring, in
    // whole percent), the headings where the waves come from as seen from
    // above the ship: head seas (180) at the bow, on top; 90 (waves from
    // starboard, gsp ship-motion --help) on the right.
    double largest = 0;
    for (const Workability& x : w)
      largest = std::max(largest, x.percent);
    const double top = largest <= 0 ? 1 : std::min(100.0, std::ceil(largest * 1.1));
    gp.figure("workability_polar",
              fmt::format("set title {}\nunset xlabel\nunset ylabel\nset offsets 0, 0, 0, 0\nset polar\n"
                          "set angles degrees\nset theta bottom counterclockwise\nset size square\n"
                          "unset border\nunset xtics\nunset ytics\nset rrange [0:{:g}]\nset rtics {:g}\n"
                          "set ttics 0, 30\nset grid polar 30\n"
                          "plot 'workability.csv' using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c'\n",
                          gnuplotString("workable (% of the time) by the heading the waves come from: 180 = head "
                                        "seas at the bow (top), 90 from starboard (right)"),
                          top, std::max(0.1, top / 5)));
  }
  gp.draw(out, "operability.gp", written, problem);
}

}  // namespace gsp::app
