// A recorded run of one stage read for identification (gsp identify): a
// CSV whose header names its columns, as `gsp simulate` writes
// time_series.csv, or a rig's log mapped column by column.
//   # comment lines and blank lines are ignored anywhere
//   t_s,...,leg_length_1_1_m,...,drive_force_1_1_N,...
// Fields are separated by commas (spaces around them allowed) and are
// decimal numbers in the C locale; the times increase by one spacing
// throughout (a step 1 % off the first one is a gap), each row has the
// header's number of fields, every value is finite, every length lies
// within the stage's stroke. Anything else is refused with the file, the
// line and the column.
#pragma once

#include "gsp/identification.h"
#include "gsp/stage_model.h"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gsp {

// "file:line: problem" (line 0: the file as a whole).
class RecordFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordColumns {
  std::string time = "t_s";
  std::array<std::string, 6> lengths;  // m
  std::array<std::string, 6> forces;   // in the unit force_constant turns into N
  double force_constant = 1;           // N per the force columns' unit (a drive's N/A for motor currents)
};

// gsp simulate's columns of stage 1 or 2: its legs' lengths and the drives'
// forces (drive_force_, written with --actuators robot) where `header`
// holds them, the controller's commands (leg_force_, the drives' forces on
// ideal legs) otherwise.
RecordColumns simulateColumns(int stage, const std::vector<std::string>& header);

// The header's column names (the first line that is not a comment or blank).
std::vector<std::string> recordHeader(std::string_view text, const std::string& source_name);

// Throws RecordFileError.
StageRecord parseStageRecord(std::string_view text, const std::string& source_name, const RecordColumns& columns,
                             const StageModel& m);

}  // namespace gsp
