// The design of an excitation for identification (gsp excite, docs/model.md
// section 13): the Fourier coefficients of gsp/excitation.h that minimise
// the condition number of the stacked, column-scaled rows the estimator
// fits (gsp/identification.h, identificationRows: the base parameters
// through J_d^-T and each leg's dry friction shapes) over one period, while the legs keep inside their
// strokes with a margin at both ends, below a leg speed and below a drive
// force, and J_d stays conditioned, on the nominal robot. A derivative-free
// search (NLopt's subplex) on log(cond) plus a penalty on every limit's
// excess, from a seeded start inside the limits.
#pragma once

#include "gsp/excitation.h"
#include "gsp/stage_model.h"

#include <cstdint>

namespace gsp {

struct ExcitationLimits {
  double margin = 0.1;  // of the stroke kept free at each end
  double speed = 0;     // m/s, each leg's rate; 0: 90 % of the drives' knee speed (0.4 m/s without drives)
  double force = 0;     // N, each drive; 0: 90 % of the drives' peak force (the legs' force limit, else none)
};

struct ExcitationDesignOptions {
  double period = 10;  // s
  int harmonics = 5;
  int samples = 120;       // over one period, for the condition and the limits
  int evaluations = 4000;  // of the search
  std::uint64_t seed = 1;  // of the start
  ExcitationLimits limits;
};

struct ExcitationDesign {
  FourierExcitation excitation;
  double condition = 0;                     // of the column-scaled rows over the samples
  double start_condition = 0;               // the search's start
  double stroke_use = 0;                    // the largest fraction of the usable stroke (inside the margins) used
  double max_speed = 0;                     // m/s
  double max_force = 0;                     // N, the nominal robot's
  double speed_limit = 0, force_limit = 0;  // the limits applied
  int evaluations = 0;
  bool within_limits = false;
};

// Throws std::invalid_argument for options out of range.
ExcitationDesign designExcitation(const StageModel& m, const ExcitationDesignOptions& o);

// The same figures for a given excitation (condition, stroke use, speed, force).
ExcitationDesign assessExcitation(const StageModel& m, const FourierExcitation& x, const ExcitationDesignOptions& o);

}  // namespace gsp
