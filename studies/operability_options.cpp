#include "operability_options.h"

#include "option_rows.h"
#include "study_rows.h"

#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <fmt/format.h>

namespace gsp::studies {

namespace {

using O = OperabilityOptions;
using B = OperabilityBounds;

// workability.scatter, --scatter: a scatter diagram, relative to the grid file.
OptionRow<O> scatter_row() {
  OptionRow<O> row = textRow<O>(
      "workability.scatter", "--scatter", &O::scatter,
      "wave scatter diagram (CSV: hs_m/tz_s or hs_m/tp_s header, a row per Hs bin; e.g. "
      "scatter/north_atlantic_iacs34.csv)",
      [](const std::string& directory, const std::string& text) { return pathFromInputFile(directory, text, false); });
  row.format = [](const O& o) {
    return o.scatter.empty() ? std::vector<std::string>{} : std::vector<std::string>{absolutePath(o.scatter)};
  };
  return row;
}

}  // namespace

const std::vector<std::pair<std::string, SweepMethod>>& sweepMethodWords() {
  static const std::vector<std::pair<std::string, SweepMethod>> words{
      {"time", SweepMethod::time}, {"screen", SweepMethod::screen}, {"auto", SweepMethod::automatic}};
  return words;
}

namespace {

OptionTable<O> make_table() {
  using S = ShipOptionRanges;
  OptionTable<O> t{
      numberListRow<O>("grid.hs", "--hs", &O::hs, B::kMaxListValues, openLow(0, S::kMaxHs), "m",
                       "significant wave heights"),
      numberListRow<O>("grid.tp", "--tp", &O::tp, B::kMaxListValues, closed(S::kMinTp, S::kMaxTp), "s", "peak periods"),
      numberListRow<O>("grid.headings", "--headings", &O::headings, B::kMaxListValues, closed(-360, 360), "deg",
                       "wave headings in the ship frame; 180 = head seas"),
      integerRow<O, int>("grid.seeds", "--seeds", &O::seeds, 1, B::kMaxSeeds,
                         "seeds per sea state (1..N); a sea state works only if every seed does"),
      numberRow<O>("grid.duration", "--duration", &O::duration, closed(B::kMinDuration, B::kMaxDuration), "s",
                   "simulated time per case"),
      choiceRow<O, SweepMethod>(
          "grid.method", "--method", &O::method, sweepMethodWords(),
          "how a case is decided: time (its time-domain run), screen (the frequency-domain screening of the strokes "
          "and leg speeds alone over --sea-duration; plate 2's tracking is not checked), auto (screened where the "
          "screening is beyond those limits by more than --band, else its run)"),
      numberRow<O>("grid.band", "--band", &O::band, openLow(0, 1), "",
                   "auto: a case is screened out when its screened stroke or speed use exceeds 1 + band"),
      numberRow<O>("grid.sea_duration", "--sea-duration", &O::sea_duration, closed(60, B::kMaxSeaDuration), "s",
                   "the sea state's duration over which the screening takes the most probable largest excursion and "
                   "speed (3 h: offshore practice's short-term reference)"),
      integerRow<O, int>("grid.windows", "--windows", &O::windows, 0, B::kMaxWindows,
                         "0: a case ends at its first limit; 2 or more (windows of about 2 minutes, 20 wave peaks, fit "
                         "best): it runs its whole duration in this many "
                         "windows and each limit's outcome is the Gumbel estimate (over the windows' largest) of its "
                         "most probable largest over --sea-duration"),
      flagRow<O>("grid.bins", "--bins", &O::bins,
                 "the cases are the scatter diagram's bins (its Hs and peak-period centres) instead of --hs and --tp"),
      mountingRow<O>("case.mounting", &O::mounting,
                     "lab: the lower stage reproduces the ship's motion; deck: the upper stage alone on the ship"),
      leverArmRow<O>("case.lever_arm", &O::lever_arm),
      choiceRow<O, RunKind>("case.law", "--law", &O::law, runWords(),
                            "the law on its plant: computed-torque, paper (coupled plant) or paper-decoupled"),
      stateRow<O>("case.state", &O::state,
                  "what the controllers are fed: estimated (the leg encoders through the estimator; on the deck also "
                  "the motion reference unit; gsp simulate's default sensors) or exact (the simulator's state, for "
                  "comparison)"),
      setScaleRow<O>("case.scale", &O::translation_scale, &O::rotation_scale,
                     "lab: the ship's motion in plate 1's reference times this: a number, or "
                     "TRANSLATIONS,ROTATIONS"),
      robotRow<O>("case.lower", "--lower", &O::lower, "lower stage: E1500, M600 or a robot file"),
      robotRow<O>("case.upper", "--upper", &O::upper, "upper stage"),
      strictInertiaRow<O>("case.strict_inertia", &O::strict_inertia),
      actuatorsRow<O>("case.actuators", &O::actuators),
      crestsRow<O>("case.crests", &O::crests,
                   "short-crested waves (cos^2s spreading, s: --spreading); the file's crests = \"long\" or "
                   "\"short\""),
      spreadingRow<O>("case.spreading", &O::spreading),
      vesselRow<O>("case.vessel", &O::vessel),
      integerRow<O, int>("case.components", "--components", &O::components, 1, 100000, "wave components per sea"),
      numberRow<O>("limits.stroke_margin", "--stroke-margin", &O::stroke_margin, closed(0, 0.49), "",
                   "fraction of each stroke kept free at both ends"),
      numberRow<O>("limits.leg_speed", "--max-leg-speed", &O::max_leg_speed, openLow(0, 1e3), "m/s",
                   "largest |leg rate| of either stage"),
      numberRow<O>("limits.leg_force", "--max-leg-force", &O::max_leg_force, openLow(0, 1e8), "N",
                   "largest |leg force| of either stage"),
      numberRow<O>("limits.condition", "--max-condition", &O::max_condition, closed(1, SimulateLimits::kMaxCondition),
                   "", "largest cond(J_d) of either stage"),
      numberRow<O>("limits.position_error", "--max-position-error", &O::max_position_error, openLow(0, 100), "m",
                   "plate 2's largest distance from its goal"),
      numberRow<O>("limits.angle_error", "--max-angle-error", &O::max_angle_error_deg, openLow(0, 180), "deg",
                   "plate 2's largest rotation from its goal"),
      scatter_row(),
      flagRow<O>("workability.size", "--size", &O::size,
                 "from the screening of every bin of --scatter: the workability over the upper stage's stroke (and, "
                 "on the deck, along the ship), and the smallest stroke reaching --target"),
      numberRow<O>("workability.target", "--target", &O::target, openLow(0, 100), "%",
                   "the share of the time the stroke --size gives must be workable"),
      integerRow<O, int>("", "--jobs", &O::jobs, 0, 4096, "threads; 0: every core"),
      outDirectoryRow<O>(&O::out),
      flagRow<O>("", "--no-plots", &O::no_plots, "skip the figures (PNG)"),
      flagRow<O>("", "--resume", &O::resume, "go on with the interrupted sweep in --out (its cases.journal.csv)"),
      integerRow<O, int>(
          "", "--replay", &O::replay, -1, 100000000,
          "instead of the sweep: case CASE (cases.csv's case column) run as gsp simulate runs it, with "
          "its time series, figures and replay page (replay.html) under --out/case-CASE (-1: the sweep); the sweep's "
          "own limits (leg speed, force, plate 2's error) do not end it"),
  };
  return t;
}

}  // namespace

const OptionTable<OperabilityOptions>& operabilityOptionTable() {
  static const OptionTable<OperabilityOptions> table = make_table();
  return table;
}

std::optional<OptionProblem> findOperabilityProblem(const OperabilityOptions& o) {
  const auto problem = [](std::vector<std::string> keys, std::string text) {
    return std::optional<OptionProblem>(OptionProblem{std::move(keys), std::move(text)});
  };
  if (auto p = findRowProblem(operabilityOptionTable(), o)) return problem({p->first}, p->second);
  // The cases are made before any runs: their count is bounded first.
  const double cases = static_cast<double>(o.hs.size()) * static_cast<double>(o.tp.size()) *
                       static_cast<double>(o.headings.size()) * o.seeds;
  if (cases > static_cast<double>(B::kMaxCases))
    return problem({"grid.hs", "grid.tp", "grid.headings", "grid.seeds"},
                   fmt::format("the grid is {} Hs x {} Tp x {} headings x {} seeds = {:.0f} cases, more than the "
                               "limit of {}",
                               o.hs.size(), o.tp.size(), o.headings.size(), o.seeds, cases, B::kMaxCases));
  if (o.windows == 1) return problem({"grid.windows"}, "a Gumbel fit needs two windows or more (0: no estimate)");
  if (o.size && o.scatter.empty())
    return problem({"workability.size", "workability.scatter"},
                   "the stroke's workability is over a scatter diagram's bins: name it (--scatter)");
  if (o.bins && o.scatter.empty())
    return problem({"grid.bins", "workability.scatter"}, "the cases are a scatter diagram's bins: name it (--scatter)");
  if (o.mounting != Mounting::deck) return std::nullopt;
  // What only the lab has: said, not silently ignored.
  if (o.law == RunKind::paper_decoupled)
    return problem({"case.law", "case.mounting"},
                   "paper-decoupled puts stage 2 on a still base: on the deck the plant is the moving ship; use "
                   "paper or computed-torque");
  if (o.translation_scale != 1 || o.rotation_scale != 1)
    return problem({"case.scale", "case.mounting"}, "on the deck the ship's own motion moves the base: no scale");
  if (o.lower != OperabilityOptions{}.lower)
    return problem({"case.lower", "case.mounting"}, "on the deck there is no lower stage");
  return std::nullopt;
}

OperabilityLimits operabilityLimits(const OperabilityOptions& o) {
  return {o.stroke_margin, o.max_leg_speed,      o.max_leg_force,
          o.max_condition, o.max_position_error, o.max_angle_error_deg * kDegToRad};
}

std::string operabilityOptionsText(const OperabilityOptions& o) {
  std::string text;
  for (const OptionRow<O>& r : operabilityOptionTable()) {
    if (r.key.empty()) continue;
    text += fmt::format("{}{}={}", text.empty() ? "" : " | ", r.key, fmt::join(r.format(o), ","));
  }
  return text;
}

}  // namespace gsp::studies
