// gsp.operability: the operability sweep of `gsp operability` (the cases of
// a grid of sea states, headings and seeds on local threads, each case's
// outcome and metrics), its options as keywords, its checks in its words,
// the outcomes as NumPy arrays and the workability under a scatter diagram.
#include "arrays.h"
#include "bindings.h"
#include "errors.h"
#include "interrupts.h"
#include "operability_options.h"
#include "warnings.h"

#include "named_model.h"
#include "operability_setup.h"
#include "operability_sweep.h"

#include "gsp/scatter_diagram.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <thread>

namespace gsp::python {

namespace {

// A sea state at a heading works when every seed does (operability_report.cpp).
py::list workabilityByHeading(const studies::OperabilityOptions& o, const ScatterDiagram& scatter,
                              const std::vector<studies::SweepCase>& cases) {
  py::list out;
  size_t k = 0;
  for (double heading : o.headings) {
    std::vector<GridPoint> points;
    for (double tp : o.tp)
      for (double hs : o.hs) {
        bool works = true;
        for (int s = 0; s < o.seeds; ++s)
          works = works && cases[k++].outcome.workable();
        points.push_back({hs, tp, works});
      }
    const Workability w = workability(scatter, points);
    py::dict d;
    d["heading"] = heading;
    d["percent"] = w.percent;
    d["beyond_grid_percent"] = w.beyond_grid_percent;
    out.append(d);
  }
  return out;
}

template <class Field>
py::array_t<double> caseColumn(const std::vector<studies::SweepCase>& cases, Field field) {
  py::array_t<double> a(static_cast<py::ssize_t>(cases.size()));
  std::transform(cases.begin(), cases.end(), a.mutable_data(), field);
  return a;
}

py::dict outcomes(const std::vector<studies::SweepCase>& cases) {
  using C = studies::SweepCase;
  py::dict d;
  d["hs"] = caseColumn(cases, [](const C& c) { return c.sea.hs; });
  d["tp"] = caseColumn(cases, [](const C& c) { return c.sea.tp; });
  d["heading"] = caseColumn(cases, [](const C& c) { return c.sea.heading_deg; });
  d["seed"] = caseColumn(cases, [](const C& c) { return static_cast<double>(c.sea.seed); });
  py::array_t<bool> workable(static_cast<py::ssize_t>(cases.size()));
  std::transform(cases.begin(), cases.end(), workable.mutable_data(), [](const C& c) { return c.outcome.workable(); });
  d["workable"] = workable;
  std::vector<std::string> limit, cause;
  for (const C& c : cases) {
    limit.emplace_back(toString(c.outcome.limit));
    cause.push_back(c.outcome.cause);
  }
  d["limit"] = limit;
  d["cause"] = cause;
  d["time"] = caseColumn(cases, [](const C& c) { return c.outcome.time; });
  d["stage"] = caseColumn(cases, [](const C& c) { return static_cast<double>(c.outcome.stage); });
  d["leg"] = caseColumn(cases, [](const C& c) { return static_cast<double>(c.outcome.leg); });
  d["value"] = caseColumn(cases, [](const C& c) { return c.outcome.value; });
  d["bound"] = caseColumn(cases, [](const C& c) { return c.outcome.bound; });
  d["max_position_error"] = caseColumn(cases, [](const C& c) { return c.outcome.max_position_error; });
  d["max_angle_error"] = caseColumn(cases, [](const C& c) { return c.outcome.max_angle_error; });
  d["rms_position_error"] = caseColumn(cases, [](const C& c) { return c.outcome.rms_position_error; });
  d["rms_angle_error"] = caseColumn(cases, [](const C& c) { return c.outcome.rms_angle_error; });
  d["max_leg_speed"] = caseColumn(cases, [](const C& c) { return c.outcome.max_leg_speed; });
  d["max_leg_force"] = caseColumn(cases, [](const C& c) { return c.outcome.max_leg_force; });
  d["max_stroke_use"] = caseColumn(cases, [](const C& c) { return c.outcome.max_stroke_use; });
  d["simulated"] = caseColumn(cases, [](const C& c) { return c.outcome.simulated; });
  return d;
}

py::dict operability(std::vector<double> hs, std::vector<double> tp, std::vector<double> headings, int seeds,
                     double duration, std::string mounting, std::vector<double> lever_arm, std::string law,
                     py::handle scale, double stroke_margin, double max_leg_speed, double max_leg_force,
                     double max_condition, double max_position_error, double max_angle_error, std::string lower,
                     std::string upper, bool short_crested, int components, py::handle scatter, int jobs) {
  studies::OperabilityOptions o;
  o.hs = std::move(hs);
  o.tp = std::move(tp);
  o.headings = std::move(headings);
  o.seeds = seeds;
  o.duration = duration;
  const std::optional<Mounting> where = studies::mountingOfName(mounting);
  if (!where) throw studies::OptionError("--mounting (case.mounting)", "expected lab or deck, got " + mounting);
  o.mounting = *where;
  o.lever_arm = std::move(lever_arm);
  const std::optional<studies::RunKind> run = studies::runOfKey(law);
  if (!run)
    throw studies::OptionError("--law (case.law)", "expected computed-torque, paper or paper-decoupled, got " + law);
  o.law = *run;
  readScale(scale, o);
  o.limits = {stroke_margin, max_leg_speed, max_leg_force, max_condition, max_position_error, 0};
  o.angle_error_deg = max_angle_error;
  o.lower = std::move(lower);
  o.upper = std::move(upper);
  o.short_crested = short_crested;
  o.components = components;
  o.scatter = scatter.is_none() ? "" : py::str(scatter).cast<std::string>();
  o.jobs = jobs;
  studies::checkOperabilityOptions(o);  // an studies::OptionError is a ValueError, in the CLI's words
  std::vector<std::string> warnings;
  std::vector<studies::SweepCase> cases = studies::sweepCases(o);
  std::optional<ScatterDiagram> diagram;
  {
    py::gil_scoped_release release;
    const DualStageModel m = studies::namedModel(o.mounting, o.lower, o.upper, o.lever_arm, warnings);
    const OperabilitySetup setup = studies::operabilitySetup(o, m);
    if (!o.scatter.empty()) diagram = readScatterDiagram(o.scatter);
    const int threads = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    studies::runSweep(m, setup, cases, threads, [](size_t) { stopOnInterrupt(); });  // after each case
  }
  warnAboutRobot(warnings);
  py::dict out = outcomes(cases);
  if (diagram) out["workability"] = workabilityByHeading(o, *diagram, cases);
  return out;
}

}  // namespace

void bindOperability(py::module_& m) {
  m.def("operability", &operability, py::kw_only(), py::arg("hs") = std::vector<double>{1, 2, 3, 4, 5},
        py::arg("tp") = std::vector<double>{6, 8, 10, 12}, py::arg("headings") = std::vector<double>{180, 150, 120, 90},
        py::arg("seeds") = 1, py::arg("duration") = 60.0, py::arg("mounting") = "lab",
        py::arg("lever_arm") = std::vector<double>{0, 0, 0}, py::arg("law") = "computed-torque", py::arg("scale") = 1.0,
        py::arg("stroke_margin") = 0.05, py::arg("max_leg_speed") = 0.5, py::arg("max_leg_force") = 1e4,
        py::arg("max_condition") = 1e3, py::arg("max_position_error") = 0.01, py::arg("max_angle_error") = 0.5,
        py::arg("lower") = "E1500", py::arg("upper") = "M600", py::arg("short_crested") = false,
        py::arg("components") = 200, py::arg("scatter") = py::none(), py::arg("jobs") = 0,
        R"(Operability of the dual stage at sea (gsp/operability.h): `gsp operability` without its files.

Each case of the grid (hs x tp x headings x seeds) runs `duration` s: the E1500 reproduces the ship's
motion at the set `scale` (a number, or (translations, rotations)), the M600 holds plate 2 at its world
goal under `law` ("computed-torque", "paper" or "paper-decoupled"), and every control tick is checked
against the limits. A case is workable when it reaches none; otherwise its outcome is the first reached.
mounting="deck" puts the upper stage alone on the ship at lever_arm (m, ship frame).

hs (m), tp (s), headings (deg, 180 = head seas): the grid; seeds: seeds 1..seeds per sea state.
Limits: stroke_margin (fraction of each stroke kept free at both ends), max_leg_speed (m/s),
max_leg_force (N), max_condition (cond(J_d)), max_position_error (m) and max_angle_error (deg) of plate 2.
lower, upper: robot names or files; short_crested, components: the sea; scatter: a wave scatter diagram
(CSV, e.g. scatter/north_atlantic_iacs34.csv); jobs: threads (0: every core).

Returns a dict of arrays, one entry per case in the CLI's order (heading, then tp, then hs, then seed):
hs, tp, heading, seed, workable (bool), limit and cause (lists of str: "workable", "reference", "stroke",
"leg_speed", "leg_force", "condition", "plate2_position", "plate2_angle", "fault"; the limit in words),
time (s), stage and leg (1-based, 0: none), value and bound, max_position_error and rms_position_error (m),
max_angle_error and rms_angle_error (rad), max_leg_speed (m/s), max_leg_force (N), max_stroke_use
(fraction of half a stroke), simulated (s); with a scatter diagram, workability: per heading a dict of
heading, percent (of the time it works) and beyond_grid_percent. Bad options are ValueError in the CLI's
words (naming its flag). Runs on `jobs` threads without the GIL.)");
}

}  // namespace gsp::python
