// The motion plate 1 reproduces in `gsp simulate`: a generated sea or a
// recorded motion file.
#pragma once

#include "simulate_options.h"

#include "gsp/motion_source.h"
#include "gsp/ship_motion.h"
#include "gsp/units.h"

#include <cmath>

#include <memory>
#include <string>

namespace gsp::studies {

// The generated sea of a study's options (its sea_state, hs and tp, NaN
// for the sea state's; heading_deg, crests, spreading, components, seed,
// and vessel_raos, null for the closed-form frigate).
template <class Options>
ShipMotionOptions seaOf(const Options& o) {
  ShipMotionOptions s;
  s.sea_state = o.sea_state;
  if (!std::isnan(o.hs)) s.significant_height = o.hs;
  if (!std::isnan(o.tp)) s.peak_period = o.tp;
  s.heading = o.heading_deg * kDegToRad;
  s.crests = o.crests;
  s.spreading_exponent = o.spreading;
  s.components = o.components;
  s.seed = o.seed;
  s.vessel = o.vessel_raos;
  return s;
}

// The vessel the options name: the one loaded (`loaded`), else read from
// `path` (readVessel throws VesselFileError), null when neither.
std::shared_ptr<const VesselRaos> vesselOf(const std::string& path, const std::shared_ptr<const VesselRaos>& loaded);

// "MSS semisubmersible (115 x 80 m; RAOs .../semisub.4)" or the frigate's
// "ship 137 x 15 m (closed-form RAOs)", with the share of the sea's energy
// given no response where the vessel's table stops short.
std::string shipText(const ShipMotion& motion);

// The motion the options name, and a line that describes it for the report.
// Throws MotionFileError for a bad recorded motion.
std::unique_ptr<MotionSource> makeMotion(const SimulateOptions& o, std::string& description);

}  // namespace gsp::studies
