// gsp.simulate: `gsp simulate`'s options as keywords, its runs' time series
// as NumPy arrays and their metrics as the CLI's metrics.json holds them.
#include "arrays.h"
#include "bindings.h"
#include "option_keywords.h"
#include "robot_objects.h"
#include "simulate_runs.h"
#include "warnings.h"

#include "replay_scene.h"
#include "run_metrics.h"
#include "scenario_file.h"
#include "simulate_description.h"

#include <functional>

namespace gsp::python {

namespace {

const std::vector<std::string> kRefused{"out", "no_plots", "no_replay"};  // the CLI's files: the arrays are returned

// One column of the time series: (N,) or (N, width) from each row.
py::array_t<double> column(const std::vector<SimulationSample>& rows, int width,
                           const std::function<const double*(const SimulationSample&)>& field) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::array_t<double> a = width == 1 ? py::array_t<double>(n) : py::array_t<double>({n, py::ssize_t{width}});
  double* o = a.mutable_data();
  for (const SimulationSample& r : rows) {
    const double* v = field(r);
    o = std::copy(v, v + width, o);
  }
  return a;
}

py::dict series(const std::vector<SimulationSample>& rows) {
  using S = SimulationSample;
  py::dict d;
  d["t"] = column(rows, 1, [](const S& r) { return &r.t; });
  d["p1"] = column(rows, 6, [](const S& r) { return r.p1.data(); });
  d["p1_ref"] = column(rows, 6, [](const S& r) { return r.p1_ref.data(); });
  d["p2_world"] = column(rows, 6, [](const S& r) { return r.p2_world.data(); });
  d["error1_position"] = column(rows, 1, [](const S& r) { return &r.error1_position; });
  d["error1_angle"] = column(rows, 1, [](const S& r) { return &r.error1_angle; });
  d["error2_position"] = column(rows, 1, [](const S& r) { return &r.error2_position; });
  d["error2_angle"] = column(rows, 1, [](const S& r) { return &r.error2_angle; });
  d["legs"] = column(rows, 12, [](const S& r) { return r.legs.data(); });
  d["leg_rates"] = column(rows, 12, [](const S& r) { return r.leg_rates.data(); });
  d["leg_accelerations"] = column(rows, 12, [](const S& r) { return r.leg_accelerations.data(); });
  d["U"] = column(rows, 12, [](const S& r) { return r.U.data(); });
  d["drive_force"] = column(rows, 12, [](const S& r) { return r.drive_force.data(); });
  d["friction"] = column(rows, 12, [](const S& r) { return r.friction.data(); });
  d["estimation_error"] = column(rows, 12, [](const S& r) { return r.estimation_error.data(); });
  d["estimation_sigma"] = column(rows, 12, [](const S& r) { return r.estimation_sigma.data(); });
  d["estimation_nees"] = column(rows, 1, [](const S& r) { return &r.estimation_nees; });
  return d;
}

// metrics.json's object, as the CLI writes it, parsed by Python's json.
py::object metrics(const SimulationResult& r, bool on_deck) {
  return py::module_::import("json").attr("loads")(studies::metricsJson(r, on_deck).dump());
}

py::dict reference(const studies::ScenarioPlan& p) {
  const PlateReference& r = p.reference;
  py::dict d;
  d["translation_scale"] = r.translation_scale;
  d["rotation_scale"] = r.rotation_scale;
  d["home1"] = vectorArray(r.home1.data(), 6);
  d["motion_peak"] = vectorArray(r.motion_peak.data(), 6);
  d["full_scale_limit"] = r.full_scale_limit.ok() ? py::object(py::none()) : py::str(describe(r.full_scale_limit));
  d["full_scale_limit_time"] = r.full_scale_limit_time;
  d["description"] = studies::describeReference(p.options, p.plan, r);
  d["scale_cap"] = p.plan.scale_cap ? py::object(py::float_(*p.plan.scale_cap)) : py::object(py::none());
  return d;
}

py::dict simulateRuns(const py::kwargs& kwargs) {
  py::kwargs options_given = kwargs;
  const std::string scenario = popPathKeyword(options_given, "scenario");  // as --scenario under the flags
  const studies::GivenRobots robots = takeRobotObjects(options_given);
  const studies::GivenRobots plant_robots = takeRobotObjects(options_given, "plant_lower", "plant_upper");
  studies::SimulateOptions given;
  std::vector<studies::GivenOption> rows;
  readKeywords("simulate", studies::simulateOptionTable(), options_given, kRefused, given, rows);
  studies::SimulateOptions options;
  try {
    options = studies::mergedOptions(scenario, given, rows);
    options.robots = robots;
    options.plant_robots = plant_robots;
  } catch (const studies::OptionError& e) {
    throw studies::OptionError("simulate(): " + e.source(), e.problem());
  }
  KeptSimulation k;
  {
    py::gil_scoped_release release;
    k = runSimulation(options);
  }
  warnAboutRobot(k.robot_warnings);
  warnAll(k.warnings);
  const studies::ScenarioPlan& p = k.outcome.plan;
  const bool on_deck = p.model.mounting == Mounting::deck;
  py::dict runs;
  for (size_t i = 0; i < k.outcome.runs.size(); ++i) {
    const studies::ScenarioRun& r = k.outcome.runs[i];
    py::dict run;
    run["label"] = r.label;
    run["outcome"] = studies::runOutcome(r.result);
    run["metrics"] = metrics(r.result, on_deck);
    run["series"] = series(k.rows[i]);
    run["_replay"] = replay::sceneOfPlan(p, r.label, run["outcome"].cast<std::string>());  // for gsp.replay
    runs[py::str(studies::runKey(r.run))] = run;
  }
  py::dict out;
  out["motion"] = p.motion_description;
  out["goal"] = vectorArray(p.options.goal.data(), 6);
  out["reference"] = reference(p);
  out["runs"] = runs;
  return out;
}

}  // namespace

void bindSimulate(py::module_& m) {
  std::vector<std::string> names;
  std::vector<py::object> defaults;
  std::string keywords;
  names.emplace_back("scenario");
  defaults.push_back(py::none());
  keywords = "  scenario: a scenario file (TOML, see scenarios/paper.toml); the other keywords override it\n";
  keywordsOf(studies::simulateOptionTable(), kRefused, names, defaults, keywords);
  const std::string doc = R"(The closed-loop dual stage at sea: `gsp simulate` without its files.

The paper's scenario by default (docs/model.md sections 6-8): 60 s of sea state 6 in head seas, plate 1
(the E1500) reproducing the ship's motion about its home at the largest feasible scale, plate 2 (the M600)
held at (0, 0, 2.403 m, 0, 0, 0) in the world; three runs (paper-decoupled, paper, computed-torque), RK4 at
1 ms, control at 1 kHz, the controllers fed the leg encoders through the estimator. Every option of the
CLI is a keyword of the same name (--control-rate: control_rate=1000); the same options give the same
runs, bit for bit. A run that reaches a limit is a result ("not workable", its limit in its metrics).

    >>> r = gsp.simulate(duration=10, runs=["computed-torque"])
    >>> run = r["runs"]["computed-torque"]
    >>> run["metrics"]["stage2"]["max_position_error_m"], run["series"]["p2_world"].shape

Returns a dict:
  motion       the sea (or the recorded motion) in words
  goal         (6,) plate 2's world goal, x y z (m), alpha beta gamma (deg) as the options give it
  reference    plate 1's reference: translation_scale, rotation_scale, home1 (6,), motion_peak (6,)
               (m, rad), full_scale_limit (what stops full scale, or None) and its time (s), description
  runs         per run key a dict: label, outcome ("workable" or "not workable: ..."), metrics (the keys
               and values of the CLI's metrics.json: status, limit, stage1, stage2, compensation rates,
               saturated_commands, controller_faults) and series, the time series as arrays of N rows
               (one per output period): t (s); p1, p1_ref, p2_world (N, 6) (world poses, m and rad);
               error1_position, error2_position (m), error1_angle, error2_angle (rad) (N,); legs (m),
               leg_rates (m/s), leg_accelerations (m/s^2), U (N, the command), drive_force (N, what the
               legs' drives gave of it) and friction (N, what friction took) (N, 12), stage 1's six first;
               estimation_error, estimation_sigma (N, 12) and estimation_nees (N,) (estimated state);
               and _replay, what gsp.replay(result, path) draws besides the series (opaque).
A value of the wrong type is TypeError, a bad one ValueError, each naming the keyword; a reference at a set scale that leaves
the workspace is gsp.WorkspaceError. Warnings are UserWarning (the robots' gsp.RobotWarning). Runs without the GIL.

Keywords (the CLI's flags, in their units; a value of None keeps the default; lower and upper also take
a gsp.Robot, such as gsp.Robot("M600").replace(payload=...)):
)" + keywords;
  m.attr("simulate") = withSignature(py::cpp_function(&simulateRuns), "simulate", names, defaults, doc);
}

}  // namespace gsp::python
