// The motion plate 1 reproduces in `gsp simulate`: a generated sea or a
// recorded motion file.
#pragma once

#include "simulate_options.h"

#include "gsp/motion_source.h"

#include <memory>
#include <string>

namespace gsp::studies {

// The motion the options name, and a line that describes it for the report.
// Throws MotionFileError for a bad recorded motion.
std::unique_ptr<MotionSource> makeMotion(const SimulateOptions& o, std::string& description);

}  // namespace gsp::studies
