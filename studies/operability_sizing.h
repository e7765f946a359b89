// The stroke a site needs (gsp operability --size): from the frequency-
// domain screening of every bin of a scatter diagram at each heading, the
// workability as a function of the upper stage's stroke, the smallest
// stroke that reaches a target share of the time, and, on the deck, the
// workability along the ship (the lever arm's x) at today's stroke.
//
// A longer stroke is today's scaled about each leg's mid-stroke (the home
// pose and the joints unchanged): a leg of half-stroke h, home offset d
// from mid-stroke and margin m has room f h (1 - 2 m) - |d| at a stroke f
// times today's. A bin works at f when every leg's MPM excursion fits its
// room and every leg's MPM speed its limit (which no stroke helps), and in
// the lab when the lower stage's legs fit theirs; so each bin has a
// smallest f, and the workability at f is the occurrence of the bins whose
// smallest f is at most f: exact, no search. Plate 2's tracking is not
// screened (operability_screening.h).
#pragma once

#include "operability_options.h"

#include "gsp/scatter_diagram.h"

#include <vector>

namespace gsp::studies {

struct StrokeSizing {
  double stroke = 0;                          // m: the upper stage's stroke today (its leg_max - leg_min)
  double target = 90;                         // percent of the time
  std::vector<double> factors;                // strokes as multiples of today's, increasing
  std::vector<std::vector<double>> workable;  // [heading][factor] percent of the time
  std::vector<double> needed_factor;          // [heading]: the smallest multiple reaching the target (inf: none)
  // [heading]: the workability with any stroke, which the leg speed limit
  // (and in the lab the lower stage) caps.
  std::vector<double> any_stroke;
  std::vector<double> today;  // [heading]: the workability at today's stroke
  // On the deck: the lever arm's x along the ship at today's stroke (y, z as the sweep's).
  std::vector<double> lever_x;                      // m
  std::vector<std::vector<double>> workable_along;  // [heading][x] percent
};

// Needs the sweep's inputs loaded (loadSweepInputs; the method need not
// screen: the legs are linearised here). Throws InvalidShipOption where a
// vessel's table cannot answer a bin's sea.
StrokeSizing sizeUpperStroke(const OperabilityOptions& o, const ScatterDiagram& d);

}  // namespace gsp::studies
