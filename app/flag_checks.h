// Checks every numeric flag of the command line gets, whatever its
// subcommand: a FLOAT must be a finite number (CLI11 takes "nan" and "inf"
// as numbers), a UINT must not be negative (CLI11 wraps "-1" to 2^64 - 1).
#pragma once

#include <CLI/CLI.hpp>

namespace gsp::app {

// Attaches the checks to every option of `app` and of its subcommands.
void checkNumericFlags(CLI::App& app);

}  // namespace gsp::app
