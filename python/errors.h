// What the module raises. Bad input is ValueError with the CLI's message;
// a state outside the workspace, or one the model cannot be evaluated at, is
// gsp.WorkspaceError (a ValueError) naming the stage and the leg, as the
// CLI's exit 3 does, with the status's fields as attributes.
#pragma once

#include "gsp/status.h"

#include <stdexcept>
#include <string>

namespace gsp::python {

// Bad input: ValueError.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// gsp.WorkspaceError: `status` gives its code, stage, leg, value and limit;
// `row` the batch row it happened at (-1: one state).
class WorkspaceFailure : public std::runtime_error {
 public:
  WorkspaceFailure(const std::string& message, const Status& status, long row = -1)
      : std::runtime_error(message), status_(status), row_(row) {}
  const Status& status() const { return status_; }
  long row() const { return row_; }

 private:
  Status status_;
  long row_;
};

// Throws WorkspaceFailure("<what>: <describe(s)>"); in a batch (`row` >= 0)
// the message starts with "row <row>: ". `stage` (1 or 2) is the stage the
// attributes name where the status names none (the CLI's message names the
// robot instead).
[[noreturn]] void fail(const Status& s, const std::string& what, long row = -1, int stage = 0);

// gsp dynamics' words for a result that is not finite from inputs within
// their ranges (an extreme robot file): `result` "p''" or "U", `given` the
// key it came from ("U" or "pdd").
[[noreturn]] void throwNotFinite(const char* result, const char* given, long row = -1);

// "row 3: " in a batch, "" for one state.
std::string rowPrefix(long row);

}  // namespace gsp::python
