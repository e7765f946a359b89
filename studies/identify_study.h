// gsp identify as a library call (docs/model.md section 13): a recorded run
// of one stage read (gsp/recorded_run.h), its base parameters and each
// leg's Coulomb force identified against a nominal robot
// (gsp/identification.h), and a robot with physically consistent bodies
// that reproduces them (gsp/physical_consistency.h), as a robot file's text.
// The front ends render the result and write the files.
#pragma once

#include "option_table.h"
#include "stage_rows.h"

#include "gsp/identification.h"
#include "gsp/physical_consistency.h"
#include "gsp/recorded_run.h"
#include "gsp/robot_description.h"

#include <optional>
#include <string>
#include <vector>

namespace gsp::studies {

struct IdentifyOptions {
  std::string record;  // the CSV
  RecordedStage stage = RecordedStage::lower;
  std::string robot;  // the nominal robot; empty: the stage's shipped one (E1500, M600)
  double corner = 4;  // Hz
  double validation = 0.25;
  double max_condition = 1e6;
  bool coulomb = true;
  // The record's columns; empty: gsp simulate's for the stage.
  std::string time_column = "t_s";
  std::vector<std::string> length_columns, force_columns;
  double force_constant = 1;  // N per the force columns' unit
  bool strict_inertia = false;
  // The command line's own:
  std::string out = "gsp-identify";
};

const OptionTable<IdentifyOptions>& identifyOptionTable();
std::optional<OptionProblem> findIdentifyProblem(const IdentifyOptions& o);

struct IdentifyResult {
  RobotDescription nominal;
  RecordColumns columns;  // as read
  std::string record_sha256;
  double record_seconds = 0, record_rate = 0;  // s, Hz
  IdentifiedStage fit;
  ConsistentParameters written;  // theta: the robot file's standard parameters
  RobotDescription identified;
  std::string robot_file_text;
  Eigen::VectorXd written_base;  // the written robot's base parameters and Coulomb forces, as fit.estimate
};

// The estimator's options of these (--corner, --validation, --max-condition, --coulomb).
IdentificationOptions identificationOptions(const IdentifyOptions& o);

// Throws RecordFileError, IdentificationError, RobotFileError; an empty
// `record` is an OptionError (--record is required).
IdentifyResult runIdentify(const IdentifyOptions& o);

// The same from a record in memory (Python's gsp.identify): the fit, the
// physical robot and its file's text, `source` named in the file's
// comment. Throws IdentificationError.
void identifyRecord(const RobotDescription& nominal, const StageRecord& record, const IdentificationOptions& io,
                    const std::string& source, IdentifyResult& out);

}  // namespace gsp::studies
