// gsp.operability: the operability sweep of `gsp operability` (the cases of
// a grid of sea states, headings and seeds on local threads, each case's
// outcome and metrics), its options as the table's keywords, the outcomes
// as NumPy arrays under cases.csv's column names and units, and the
// workability under a scatter diagram.
#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "interrupts.h"
#include "option_keywords.h"
#include "robot_objects.h"
#include "warnings.h"

#include "operability_columns.h"
#include "operability_grid.h"
#include "operability_sizing.h"
#include "operability_case.h"
#include "operability_sweep.h"
#include "operability_workability.h"

#include "gsp/scatter_diagram.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <thread>

namespace gsp::python {

namespace {

const std::vector<std::string> kRefused{"out", "no_plots", "resume",
                                        "replay"};  // the CLI's files: the arrays are returned

// Per heading: heading_deg, workable_percent, beyond_grid_percent (workability.csv's columns).
py::list workability_list(const studies::OperabilityOptions& o, const ScatterDiagram& scatter,
                          const std::vector<studies::SweepCase>& cases) {
  const std::vector<Workability> w = studies::workabilityByHeading(o, scatter, cases);
  py::list out;
  for (size_t h = 0; h < w.size(); ++h) {
    py::dict d;
    d["heading_deg"] = o.headings[h];
    d["workable_percent"] = w[h].percent;
    d["beyond_grid_percent"] = w[h].beyond_grid_percent;
    out.append(d);
  }
  return out;
}

// cases.csv's columns: numbers as arrays, texts as lists; and workable (bool).
py::dict outcomes(const std::vector<studies::SweepCase>& cases) {
  py::dict d;
  const auto n = static_cast<py::ssize_t>(cases.size());
  for (const studies::CaseColumn& col : studies::caseColumns()) {
    if (col.kind == studies::CaseColumn::Kind::number) {
      py::array_t<double> a(n);
      double* v = a.mutable_data();
      for (size_t k = 0; k < cases.size(); ++k)
        v[k] = col.number(k, cases[k]);
      d[col.name.c_str()] = a;
    } else {
      std::vector<std::string> texts;
      texts.reserve(cases.size());
      for (const studies::SweepCase& c : cases)
        texts.push_back(col.text(c));
      d[col.name.c_str()] = texts;
    }
  }
  py::array_t<bool> workable(n);
  std::transform(cases.begin(), cases.end(), workable.mutable_data(),
                 [](const studies::SweepCase& c) { return c.outcome.workable(); });
  d["workable"] = workable;
  return d;
}

py::dict operability(const py::kwargs& kwargs) {
  py::kwargs options_given = kwargs;
  const std::string grid = popPathKeyword(options_given, "grid");  // a grid file under the keywords, as --grid
  const studies::GivenRobots robots = takeRobotObjects(options_given);
  studies::OperabilityOptions given;
  std::vector<studies::GivenOperabilityOption> rows;
  readKeywords("operability", studies::operabilityOptionTable(), options_given, kRefused, given, rows);
  studies::OperabilityOptions o;
  try {
    o = studies::mergedOperabilityOptions(grid, given, rows);
    o.robots = robots;
  } catch (const studies::OptionError& e) {
    throw studies::OptionError("operability(): " + e.source(), e.problem());
  }
  std::vector<std::string> warnings;
  std::vector<studies::SweepCase> cases;
  std::optional<ScatterDiagram> diagram;
  std::optional<studies::StrokeSizing> sizing;
  {
    py::gil_scoped_release release;
    studies::loadSweepInputs(o, warnings);  // once: no case reads a file (with bins, the grid is the diagram's)
    cases = studies::sweepCases(o);
    if (!o.scatter.empty()) diagram = readScatterDiagram(o.scatter);
    if (o.size) sizing = studies::sizeUpperStroke(o, *diagram);
    const int threads = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    studies::runSweep(o, cases, threads, [](size_t) { stopOnInterrupt(); });  // after each case
  }
  warnAboutRobot(warnings);
  py::dict out = outcomes(cases);
  if (diagram) out["workability"] = workability_list(o, *diagram, cases);
  if (sizing) {
    py::dict s;
    s["stroke_m"] = sizing->stroke;
    s["target_percent"] = sizing->target;
    s["factors"] = sizing->factors;
    s["workable_percent"] = sizing->workable;  // [heading][factor]
    std::vector<double> needed;
    for (double f : sizing->needed_factor)
      needed.push_back(f * sizing->stroke);
    s["needed_stroke_m"] = needed;  // inf where out of reach
    s["any_stroke_percent"] = sizing->any_stroke;
    s["today_percent"] = sizing->today;
    s["lever_arm_x_m"] = sizing->lever_x;
    s["workable_along_percent"] = sizing->workable_along;
    out["stroke"] = s;
  }
  return out;
}

}  // namespace

void bindOperability(py::module_& m) {
  std::vector<std::string> names{"grid"};
  std::vector<py::object> defaults{py::none()};
  std::string keywords =
      "  grid: a grid file (TOML, see scenarios/operability_north_atlantic.toml); the other keywords override it\n";
  keywordsOf(studies::operabilityOptionTable(), kRefused, names, defaults, keywords);
  std::string columns;
  for (const studies::CaseColumn& col : studies::caseColumns())
    columns += (columns.empty() ? "" : ", ") + col.name;
  const std::string doc =
      R"(Operability of the dual stage at sea (gsp/operability.h): `gsp operability` without its files.

Each case of the grid (hs x tp x headings x seeds) runs `duration` s: the E1500 reproduces the ship's
motion at the set `scale` (a number, or (translations, rotations)), the M600 holds plate 2 at its world
goal under `law` ("computed-torque", "paper" or "paper-decoupled"), and every control tick is checked
against the limits. A case is workable when it reaches none; otherwise its outcome is the first reached.
mounting="deck" puts the upper stage alone on the ship at lever_arm (m, ship frame). The controllers
are fed the sensors (gsp simulate's default encoders and estimator; on the deck its motion reference
unit) unless state="exact". Every option of the CLI is a keyword of the same name
(--max-leg-speed: max_leg_speed=0.5), in the same units; the same options give the same cases, bit
for bit.

Returns a dict of cases.csv's columns, under its names and in its units (angles in degrees), one entry
per case in the CLI's order (heading, then tp, then hs, then seed): )" +
      columns + R"(; the numbers
as arrays, outcome, limit and cause as lists of str (limit: "workable", "reference", "stroke", "leg_speed",
"leg_force", "condition", "plate2_position", "plate2_angle", "fault"); value and bound in the limit's
unit; workable (bool array); with a scatter diagram, workability: per heading a dict of heading_deg,
workable_percent (of the time it works) and beyond_grid_percent; with size=True, stroke: the
upper stage's stroke_m, the factors of it, workable_percent per heading over them, needed_stroke_m
(inf: out of reach) for target_percent, any_stroke_percent, today_percent and, on the deck,
lever_arm_x_m with workable_along_percent per heading. A value of the wrong type is
TypeError, a bad one ValueError, each naming the keyword. Runs on `jobs` threads without the GIL.

Keywords (the CLI's flags, in their units; a value of None keeps the default; lower and upper also take
a gsp.Robot, such as gsp.Robot("M600").replace(payload=...)):
)" + keywords;
  m.attr("operability") = withSignature(py::cpp_function(&operability), "operability", names, defaults, doc);
}

}  // namespace gsp::python
