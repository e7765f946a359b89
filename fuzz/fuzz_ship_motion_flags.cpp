// gsp ship-motion's command line (the real flags of addShipMotionFlags, from
// the study's option table): the input is the argument
// vector, one argument per line. Every argument vector is either refused (a
// CLI11 parse or validation error naming a flag) or checked into a record
// that the run can make: valid options, at most 1e8 samples, and a motion
// whose first samples are finite. Nothing else may escape, and nothing is
// written.
#include "argument_lines.h"
#include "ship_motion_flags.h"

#include "gsp/ship_motion.h"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = gsp::fuzz::argumentLines(data, size, "ship-motion");
  if (args.empty()) return 0;

  CLI::App app;
  gsp::app::ShipMotionFlags flags;
  CLI::App* command = app.add_subcommand("ship-motion");
  gsp::app::addShipMotionFlags(*command, flags);
  gsp::app::ShipMotionRequest request;
  try {
    gsp::fuzz::parseArguments(app, args);
    request = gsp::app::checkedShipMotionRequest(flags);
  } catch (const CLI::ParseError&) {
    return 0;
  }
  if (!(request.samples >= 1 && request.samples <= gsp::app::kMaxShipMotionSamples)) std::abort();
  // Building the motion must not refuse what the check let through (a
  // thousand components at most are cheap enough to build here).
  if (request.motion.components > 1000) return 0;
  const gsp::ShipMotion motion(request.motion);
  gsp::ShipMotionSampler sampler(motion, 0.0, request.step);
  gsp::MotionSample s;
  for (int n = 0; n < 4 && n < request.samples; ++n) {
    sampler.next(s);
    if (!s.pose.allFinite() || !s.rate.allFinite() || !s.accel.allFinite()) std::abort();
  }
  return 0;
}
