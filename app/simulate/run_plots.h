// The paper's figures for one run (PNG, drawn by gnuplot from the run's
// time_series.csv), each titled with the run, the sea and the scale: the
// ship's motion at full scale beside plate 1's scaled reference (Fig. 6),
// plate 1 against its reference and its error per axis, plate 2's deviation
// from its goal per axis and its error, and each stage's leg lengths (with
// the strokes), velocities, accelerations and forces (with the limits). On
// the deck, only the ship's motion and stage 2's figures.
#pragma once

#include "gnuplot_figures.h"

#include "gsp/types.h"

#include <string>
#include <vector>

namespace gsp::app {

// What the figures need besides the time series.
struct RunPlotContext {
  std::string title;    // the run's label
  std::string setting;  // the sea, the heading and the scale, for every title
  std::string lower_name, upper_name;
  bool on_deck = false;  // no stage 1: its figures are not drawn
  Vector6d home1 = Vector6d::Zero(), goal2 = Vector6d::Zero();
  double translation_scale = 1, rotation_scale = 1;
  double leg_min[2] = {0, 0}, leg_max[2] = {0, 0};
  double force_limit[2] = {0, 0};  // infinite: none
};

// Writes `directory`/plots.gp (atomically) and runs gnuplot on it in
// `directory` (its output in plots.log), so no path reaches the script. The
// PNGs are drawn under temporary names and renamed once gnuplot succeeded.
// Appends every file written to `written` (plots.gp, plots.log, the PNGs),
// also when a later one throws OutputFileError; when gnuplot is missing or
// fails, no PNG and a message in `problem`.
void plotRun(const std::string& directory, const RunPlotContext& c, std::vector<std::string>& written,
             std::string& problem);

}  // namespace gsp::app
