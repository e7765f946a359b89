#include "run_plots.h"

#include <fmt/format.h>

#include <cmath>

namespace gsp::app {

namespace {

// 1-based CSV columns, matching the header run_files.cpp writes.
constexpr int kColP1 = 2, kColRef = 8, kColP2 = 14, kColErr = 20, kColLegs = 24, kColRates = 36, kColAcc = 48,
              kColU = 60;

// The script names files relative to the run directory, gnuplot's working
// directory: the user's --out never appears in it.
constexpr const char* kCsv = "time_series.csv";

// One colour per axis (x / alpha, y / beta, z / gamma): a signal and its
// reference share it, the reference dashed.
constexpr const char* kAxisColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};
constexpr const char* kAxis[6] = {"x", "y", "z", "alpha", "beta", "gamma"};

std::string first_source(bool first) { return first ? gnuplotString(kCsv) : std::string("''"); }

// Six legs of one stage as gnuplot curves from `first` (1-based).
std::string leg_curves(int first) {
  std::string s;
  for (int i = 0; i < 6; ++i)
    s +=
        fmt::format("{}{} using 1:{} with lines title 'leg {}'", i ? ", " : "", first_source(i == 0), first + i, i + 1);
  return s;
}

// Horizontal lines at the limits, for a leg panel.
std::string limit_lines(double lo, double hi, const char* what) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "";
  return fmt::format(
      ", {:.9g} with lines lc rgb 'black' dt 3 lw 1.5 title '{}', {:.9g} with lines lc rgb 'black' dt "
      "3 lw 1.5 notitle",
      lo, what, hi);
}

// Three axes (translations, or rotations in deg) of columns `first`..: the
// expression `value` of a column c gives each curve ("$c", "($c - 1.2)").
template <class Value>
std::string axis_curves(bool angles, const Value& value, const char* suffix, const char* dash, bool first) {
  std::string s;
  for (int i = 0; i < 3; ++i)
    s +=
        fmt::format("{}{} using 1:({}) with lines lw 1.5 lc rgb '{}' {} title '{}{}'", (first && i == 0) ? "" : ", ",
                    first_source(first && i == 0), value(i), kAxisColour[i], dash, kAxis[(angles ? 3 : 0) + i], suffix);
  return s;
}

std::string panel(const std::string& ylabel, const std::string& curves) {
  return fmt::format("set ylabel {}\nplot {}\n", gnuplotString(ylabel), curves);
}

}  // namespace

void plotRun(const std::string& directory, const RunPlotContext& c, std::vector<std::string>& written,
             std::string& problem) {
  GnuplotScript gp(
      "set datafile separator ','\nset terminal pngcairo size 1200,800 font ',10' noenhanced\nset grid\n"
      "set key outside right\nset xlabel 't (s)'\n");
  const auto figure = [&](const std::string& name, const std::string& what, int rows, int columns,
                          const std::string& panels) {
    gp.figure(name, fmt::format("set multiplot layout {},{} title {}\n{}unset multiplot\n", rows, columns,
                                gnuplotString(c.title + ": " + what + "; " + c.setting), panels));
  };
  const auto deg = [](bool angles) { return angles ? "*180/pi" : ""; };

  // Fig. 6: the ship's motion at full scale, recovered from the reference
  // ((ref - home) / scale), and the reference about home, dashed.
  if (c.translation_scale > 0 && c.rotation_scale > 0) {
    std::string panels;
    for (const bool angles : {false, true}) {
      const double scale = angles ? c.rotation_scale : c.translation_scale;
      const auto ship = [&](int i) {
        const int k = (angles ? 3 : 0) + i;
        return fmt::format("(${} - {:.17g}) / {:.17g}{}", kColRef + k, c.home1[k], scale, deg(angles));
      };
      const auto reference = [&](int i) {
        const int k = (angles ? 3 : 0) + i;
        return fmt::format("(${} - {:.17g}){}", kColRef + k, c.home1[k], deg(angles));
      };
      panels += panel(angles ? "ship rotation (deg)" : "ship translation (m)",
                      axis_curves(angles, ship, " ship", "", true) +
                          axis_curves(angles, reference, " plate 1 reference", "dt 2", false));
    }
    figure("ship_motion",
           c.on_deck ? "the ship's motion, the deck's at full scale (the reference dashed)"
                     : "the ship's motion (solid), plate 1's reference about home (dashed)",
           2, 1, panels);
  }

  const std::string lower = fileNamePart(c.lower_name), upper = fileNamePart(c.upper_name);
  // Plate 1 against its reference, and its error per axis.
  {
    std::string pose, error;
    for (const bool angles : {false, true}) {
      const auto actual = [&](int i) { return fmt::format("${}{}", kColP1 + (angles ? 3 : 0) + i, deg(angles)); };
      const auto ref = [&](int i) { return fmt::format("${}{}", kColRef + (angles ? 3 : 0) + i, deg(angles)); };
      const auto diff = [&](int i) {
        const int k = (angles ? 3 : 0) + i;
        return fmt::format("(${} - ${}){}", kColP1 + k, kColRef + k, angles ? "*180/pi" : "*1000");
      };
      pose += panel(angles ? "angle (deg)" : "position (m)",
                    axis_curves(angles, actual, "", "", true) + axis_curves(angles, ref, " ref", "dt 2", false));
      error += panel(angles ? "angle error (deg)" : "position error (mm)", axis_curves(angles, diff, "", "", true));
    }
    if (!c.on_deck) {
      figure("stage1_" + lower + "_plate", c.lower_name + " plate 1 and its reference (dashed)", 2, 1, pose);
      figure("stage1_" + lower + "_errors", c.lower_name + " plate 1 - reference", 2, 1, error);
    }
  }
  // Plate 2's deviation from its goal per axis, and its error.
  {
    std::string deviation;
    for (const bool angles : {false, true}) {
      const auto dev = [&](int i) {
        const int k = (angles ? 3 : 0) + i;
        return fmt::format("(${} - {:.17g}){}", kColP2 + k, c.goal2[k], angles ? "*180/pi" : "*1000");
      };
      deviation += panel(angles ? "deviation (deg)" : "deviation (mm)", axis_curves(angles, dev, "", "", true));
    }
    figure("stage2_" + upper + "_plate", c.upper_name + " plate 2 - its goal (world)", 2, 1, deviation);
    const int err = kColErr + 2;
    figure("stage2_" + upper + "_errors", c.upper_name + " plate 2's error", 2, 1,
           panel("position error (mm)",
                 fmt::format("{} using 1:(${}*1000) with lines title '|e_p|'", gnuplotString(kCsv), err)) +
               panel("orientation error (deg)",
                     fmt::format("'' using 1:(${}*180/pi) with lines title 'angle of R_d^T R'", err + 1)));
  }
  for (int stage = c.on_deck ? 1 : 0; stage < 2; ++stage) {
    const int offset = 6 * stage;
    const std::string& name = stage == 0 ? c.lower_name : c.upper_name;
    figure(
        fmt::format("stage{}_{}_legs", stage + 1, stage == 0 ? lower : upper), name + " legs", 2, 2,
        panel("length (m)", leg_curves(kColLegs + offset) + limit_lines(c.leg_min[stage], c.leg_max[stage], "stroke")) +
            panel("velocity (m/s)", leg_curves(kColRates + offset)) +
            panel("acceleration (m/s^2)", leg_curves(kColAcc + offset)) +
            panel("force (N)", leg_curves(kColU + offset) +
                                   limit_lines(-c.force_limit[stage], c.force_limit[stage], "force limit")));
  }
  gp.draw(directory, "plots.gp", written, problem);
}

}  // namespace gsp::app
