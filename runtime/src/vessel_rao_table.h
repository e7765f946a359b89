// The common ground of the RAO readers (vessel_files.cpp): a table's blocks
// as read, checked for their order and turned into VesselRaos in this
// project's conventions (vessel_rao.h).
#pragma once

#include "gsp/vessel_rao.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gsp::detail {

// One (period, heading) block of a table: its six modes as the file gives
// them, except that the rotations are already in rad per m.
struct RaoBlock {
  double frequency = 0;    // rad/s
  double period = 0;       // s, as written (0 when the file gives frequencies)
  double heading_deg = 0;  // as written
  std::size_t line = 0;    // of the block's first row
  VesselResponse rao{};
};

// The mirror image y -> -y of a response: sway, roll and yaw change sign.
inline void mirrorPortStarboard(VesselResponse& r) {
  r[1] = -r[1];
  r[3] = -r[3];
  r[5] = -r[5];
}

struct RaoTableSource {
  std::string file;
  RaoTableDescription description;
};

// Checks the blocks' grid (every period with the first period's headings,
// in the same increasing order; periods strictly monotone, neither
// repeated nor out of order), converts the conventions, moves the RAOs to
// the ship frame's origin, and checks the long-wave end where the table
// reaches it (a phase or unit of another convention than declared).
// Throws VesselFileError "file:line: field: problem".
VesselRaos assembleVesselRaos(const std::vector<RaoBlock>& blocks, const RaoTableSource& source);

}  // namespace gsp::detail
