#include "excite_command.h"

#include "excite_study.h"
#include "simulate_flags.h"
#include "study_command.h"

#include "gsp/printable_text.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace gsp::app {

using namespace gsp::studies;  // the study this file renders

namespace {

void run(const ExciteOptions& o) {
  prepareOutputDirectory(o.out);
  OutputManifest manifest(o.out, "excite", {"excitation.csv", "coefficients.csv"});
  const ExciteResult r = runExcite(o);
  const ExcitationDesign& d = r.design;
  fmt::print("{} ({} stage): a Fourier series of {} harmonics over {:g} s per plate coordinate\n",
             printable(r.robot.name), o.stage == RecordedStage::lower ? "lower" : "upper", o.harmonics, o.period);
  fmt::print(
      "condition number of the identification's column-scaled rows: {:.4g} (the seeded start: {:.4g}), {} "
      "evaluations\n",
      d.condition, d.start_condition, d.evaluations);
  fmt::print(
      "limits on the nominal robot: stroke {:.1f} % of what the {:g} % margins leave, leg speed {:.3f} of "
      "{:.3f} m/s, drive force {:.0f} of {:.0f} N{}\n",
      100 * d.stroke_use, 100 * o.margin, d.max_speed, d.speed_limit, d.max_force, d.force_limit,
      d.within_limits ? "" : " (NOT within them)");
  fmt::print("play it: {}\n",
             o.stage == RecordedStage::lower
                 ? "as the plate's motion on the machine; gsp simulate --motion excitation.csv --scale 1 plays it "
                   "under the M600, whose reactions gsp identify's still-base equations do not hold"
                 : "gsp simulate --upper-motion excitation.csv --mounting deck --sea-state 0 (the M600 on a still "
                   "foundation), or in the lab with --sea-state 0 (on a still plate 1)");
  manifest.removeEarlierFiles();
  writeTextFiles(manifest, o.out, {{"excitation.csv", r.motion_csv}, {"coefficients.csv", r.coefficients_csv}});
}

}  // namespace

void addExciteCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "excite",
      "An excitation for identifying one stage on a still base (docs/model.md section 13): per plate\n"
      "coordinate a finite Fourier series, at rest at the home at each period's start, whose\n"
      "coefficients minimise the condition number of the rows gsp identify fits, inside the strokes\n"
      "(with --margin at both ends), a leg speed and a drive force on the nominal robot. Writes\n"
      "excitation.csv (the plate's pose about its home, the motion file format) and\n"
      "coefficients.csv under --out. Exit codes: 0 done, 2 bad input, 3 an output cannot be written.");
  addStudyFlags(*cmd, exciteOptionTable(), findExciteProblem, "excite", run);
}

}  // namespace gsp::app
