// What the runtime API returns for what a caller can get wrong: the core's
// Status (gsp/core/types.h) in double, the one status type from the kernels'
// callers to the app; describe() words it.
#pragma once

#include "gsp/core/types.h"

#include <string>

namespace gsp {

using StatusCode = core::StatusCode;
using Status = core::Status<double>;

// e.g. "stage 1 leg 3 is 2.301 m, above its stroke (max 2.256 m)"
std::string describe(const Status& s);

const char* toString(StatusCode c);

}  // namespace gsp
