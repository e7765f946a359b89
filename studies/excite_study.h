// gsp excite as a library call (docs/model.md section 13): an excitation
// for one stage on a still base designed on its nominal robot
// (gsp/excitation_design.h), and the motion file that plays it: the
// plate's pose about its home in its base frame, as gsp simulate's
// --motion (the lower stage, at --scale 1) and --upper-motion (the upper
// stage on a still plate 1) read it, and as a machine's motion file.
#pragma once

#include "option_table.h"
#include "stage_rows.h"

#include "gsp/excitation_design.h"
#include "gsp/robot_description.h"

#include <optional>
#include <string>

namespace gsp::studies {

struct ExciteOptions {
  RecordedStage stage = RecordedStage::lower;
  std::string robot;   // empty: the stage's shipped one
  double period = 10;  // s
  int harmonics = 5;
  int periods = 6;      // in the motion file
  double rate = 1000;   // Hz, the motion file's samples
  double margin = 0.1;  // of the stroke at each end
  double speed = 0;     // m/s; 0: the drives'
  double force = 0;     // N; 0: the drives'
  int evaluations = 4000;
  std::uint64_t seed = 1;
  bool strict_inertia = false;
  std::string out = "gsp-excite";
};

const OptionTable<ExciteOptions>& exciteOptionTable();
std::optional<OptionProblem> findExciteProblem(const ExciteOptions& o);

struct ExciteResult {
  RobotDescription robot;
  ExcitationDesign design;
  std::string motion_csv;        // the file's text
  std::string coefficients_csv;  // the series: coordinate, harmonic, a, b
};

// The design's options of these (--period, --harmonics, --evaluations, --seed, the limits).
ExcitationDesignOptions designOptions(const ExciteOptions& o);

ExciteResult runExcite(const ExciteOptions& o);

}  // namespace gsp::studies
