// What `gsp operability` is told, from its flags or a grid file (TOML), the
// flags given overriding the file:
//
//   [grid]                      # every key optional; the defaults shown
//   hs = [1, 2, 3, 4, 5]        # m                                   --hs
//   tp = [6, 8, 10, 12]         # s                                   --tp
//   headings = [180, 150, 120, 90]  # deg, 180 = head seas             --headings
//   seeds = 1                   # per sea state                       --seeds
//   duration = 60               # s per case                          --duration
//   [case]
//   mounting = "lab"            # or "deck": the upper stage alone on the ship   --mounting
//   lever_arm = [0, 0, 0]       # m, deck only: its base in the ship frame       --lever-arm
//   law = "computed-torque"     # or "paper", "paper-decoupled" (lab)  --law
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

#include "simulate_options.h"

#include "gsp/operability.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::studies {

struct OperabilityOptions {
  std::vector<double> hs{1, 2, 3, 4, 5}, tp{6, 8, 10, 12}, headings{180, 150, 120, 90};
  int seeds = 1;
  double duration = 60;
  Mounting mounting = Mounting::lab;
  // Deck: stage 2's base in the ship frame (m; x forward, y to port, z up
  // from the motion reference point, midships at the waterline).
  std::vector<double> lever_arm{0, 0, 0};
  RunKind law = RunKind::computed_torque;  // the law on its plant
  std::string scale = "1";
  OperabilityLimits limits;
  double angle_error_deg = 0.5;
  std::string lower = "E1500", upper = "M600";
  bool short_crested = false;
  int components = 200;
  std::string scatter;
  // Command line only:
  std::string grid;  // the grid file, empty when none
  std::string out = "gsp-operability";
  int jobs = 0;
  bool resume = false, no_plots = false;
};

// "file:line:column: key: problem".
class GridFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The grid file at `path` read on top of `base`; throws GridFileError.
OperabilityOptions readGridFile(const std::string& path, const OperabilityOptions& base);

}  // namespace gsp::studies
