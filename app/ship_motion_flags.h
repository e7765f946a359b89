// gsp ship-motion's command-line flags, from the study's table
// (studies/ship_motion_options.h), and their check: the record they ask
// for, refused with the flag to change. Apart from the run so that the
// fuzzer sees the real flags.
#pragma once

#include "option_flags.h"
#include "ship_motion_options.h"

#include <memory>

namespace CLI {
class App;
}  // namespace CLI

namespace gsp::app {

using studies::kMaxShipMotionSamples;
using studies::ShipMotionRecordOptions;

// What the flags parse into; it must outlive the parse.
struct ShipMotionFlags {
  std::unique_ptr<OptionFlags<ShipMotionRecordOptions>> options;
};

// Adds every flag of gsp ship-motion to `command`, parsing into `flags`.
void addShipMotionFlags(CLI::App& command, ShipMotionFlags& flags);

// The record the flags ask for, with the options it came from.
struct ShipMotionRequest : studies::ShipMotionRecord {
  ShipMotionRecordOptions options;
};

// The flags checked: throws CLI::ValidationError naming the flag whose value
// is out of range.
ShipMotionRequest checkedShipMotionRequest(const ShipMotionFlags& flags);

}  // namespace gsp::app
