// gsp.operability's options: the sweep's grid, case and limits as
// `gsp operability` takes them, checked with its checks and in its words
// (app/operability_command.cpp), naming its flags.
#pragma once

#include "gsp/operability.h"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace gsp::python {

struct SweepOptions {
  std::vector<double> hs, tp, headings;  // m, s, deg
  int seeds = 1;
  double duration = 60;  // s per case
  std::string mounting, law, lower, upper, scatter;
  std::vector<double> lever_arm;  // m, ship frame (deck)
  double translation_scale = 1, rotation_scale = 1;
  OperabilityLimits limits;
  double angle_error_deg = 0.5;
  bool short_crested = false;
  int components = 200;
  int jobs = 0;
};

// A number, or (translations, rotations); never "auto". Throws InputError.
void readScale(pybind11::handle scale, SweepOptions& o);

// Throws InputError naming the flag of the first option out of its range.
void checkOptions(const SweepOptions& o);

}  // namespace gsp::python
