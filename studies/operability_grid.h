// What `gsp operability` is told, from its flags, keywords or a grid file
// (TOML), the flags given overriding the file. Every key is a row of
// operabilityOptionTable (operability_options.cpp); the defaults shown:
//
//   [grid]                      # every key optional
//   hs = [1, 2, 3, 4, 5]        # m                                   --hs
//   tp = [6, 8, 10, 12]         # s                                   --tp
//   headings = [180, 150, 120, 90]  # deg, 180 = head seas             --headings
//   seeds = 1                   # per sea state                       --seeds
//   duration = 60               # s per case                          --duration
//   [case]
//   mounting = "lab"            # or "deck": the upper stage alone on the ship   --mounting
//   lever_arm = [0, 0, 0]       # m, deck only: its base in the ship frame       --lever-arm
//   law = "computed-torque"     # or "paper", "paper-decoupled" (lab)  --law
//   state = "estimated"         # or "exact": what the controllers are fed   --state
//   scale = 1                   # or [translations, rotations] (lab)  --scale
//   lower = "E1500"             # a robot or a robot file (relative to the grid file; lab)   --lower
//   upper = "M600"              #                                     --upper
//   crests = "long"             # or "short"                          --short-crested
//   components = 200            #                                     --components
//   [limits]
//   stroke_margin = 0.05        # fraction of each stroke             --stroke-margin
//   leg_speed = 0.5             # m/s                                 --max-leg-speed
//   leg_force = 10000           # N                                   --max-leg-force
//   condition = 1000            # cond(J_d)                           --max-condition
//   position_error = 0.01       # m, plate 2 from its goal            --max-position-error
//   angle_error = 0.5           # deg                                 --max-angle-error
//   [workability]
//   scatter = "north_atlantic_iacs34.csv"   # relative to the grid file   --scatter
#pragma once

#include "operability_options.h"
#include "option_merge.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::studies {

// "file:line:column: key: problem".
class GridFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using GivenOperabilityOption = GivenRow<OperabilityOptions>;

// The defaults, then the grid file (when `grid_path` is not empty), then the
// given options (each row's field from `given`); checked once merged.
// Throws GridFileError naming the file's line, or OptionError naming the
// flag or keyword, that set the offending value.
OperabilityOptions mergedOperabilityOptions(const std::string& grid_path, const OperabilityOptions& given,
                                            const std::vector<GivenOperabilityOption>& given_rows);

}  // namespace gsp::studies
