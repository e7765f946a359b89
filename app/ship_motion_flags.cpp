#include "ship_motion_flags.h"

#include "option_merge.h"

#include "gsp/printable_text.h"
#include "gsp/vessel_rao.h"

#include <CLI/CLI.hpp>

namespace gsp::app {

void addShipMotionFlags(CLI::App& command, ShipMotionFlags& flags) {
  flags.options = std::make_unique<OptionFlags<ShipMotionRecordOptions>>(command, studies::shipMotionOptionTable());
}

ShipMotionRequest checkedShipMotionRequest(const ShipMotionFlags& flags) {
  const ShipMotionRecordOptions& o = flags.options->values();
  try {
    studies::checkGivenOptions(studies::shipMotionOptionTable(), o,
                               flags.options->given<studies::GivenRow<ShipMotionRecordOptions>>(),
                               studies::findShipMotionProblem);
  } catch (const studies::OptionError& e) {
    throw CLI::ValidationError(e.source(), e.problem());
  }
  ShipMotionRequest request;
  try {
    static_cast<studies::ShipMotionRecord&>(request) = studies::shipMotionRecord(o);
  } catch (const VesselFileError& e) {
    throw CLI::ValidationError("--vessel", printable(e.what()));
  }
  request.options = o;
  return request;
}

}  // namespace gsp::app
