// What gsp excite and gsp identify share: the stage they work on (one on a
// still base) and its nominal robot, as option rows.
#pragma once

#include "option_rows.h"
#include "study_rows.h"

#include <string>
#include <vector>

namespace gsp::studies {

enum class RecordedStage { lower = 1, upper = 2 };

// `robot`, or the stage's shipped robot when empty (E1500 below, M600 above).
inline std::string stageRobotName(RecordedStage stage, const std::string& robot) {
  if (!robot.empty()) return robot;
  return stage == RecordedStage::lower ? "E1500" : "M600";
}

// --stage: lower or upper.
template <class O>
OptionRow<O> recordedStageRow(RecordedStage O::*field, std::string help) {
  return choiceRow<O, RecordedStage>(
      "", "--stage", field, {{"lower", RecordedStage::lower}, {"upper", RecordedStage::upper}}, std::move(help));
}

// --robot: the nominal robot; empty (not written): the stage's shipped one.
template <class O>
OptionRow<O> stageRobotRow(std::string O::*field, std::string help) {
  OptionRow<O> row = robotRow<O>("", "--robot", field, std::move(help));
  row.default_words = "E1500 for the lower stage, M600 for the upper";
  const auto written = row.format;
  row.format = [field, written](const O& o) { return (o.*field).empty() ? std::vector<std::string>{} : written(o); };
  return row;
}

}  // namespace gsp::studies
