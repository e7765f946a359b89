// A sweep of operability cases (gsp/operability.h) over local threads, in
// any order, its results kept by case index so the outputs are the same
// byte for byte whatever the number of threads; each finished case is
// appended to a journal, from which an interrupted sweep resumes.
#pragma once

#include "gsp/operability.h"

#include <functional>
#include <string>
#include <vector>

namespace gsp::studies {

struct SweepCase {
  OperabilityCase sea;
  CaseOutcome outcome;
  bool done = false;
};

// One result row as the journal and cases.csv write it (no newline), and
// back; the numbers round-trip exactly.
std::string caseRow(size_t index, const SweepCase& c);
std::string caseHeader();
// Throws std::invalid_argument when the row does not parse or its case
// differs from `c.sea`.
void readCaseRow(const std::string& row, size_t& index, SweepCase& c);

// Runs every case not yet done on `jobs` threads (runOperabilityCase, the
// robots loaded once: loadSweepInputs); `finished(index)` is called (under
// a lock) as each ends, in whatever order they end.
struct OperabilityOptions;
void runSweep(const OperabilityOptions& o, std::vector<SweepCase>& cases, int jobs,
              const std::function<void(size_t)>& finished);

}  // namespace gsp::studies
