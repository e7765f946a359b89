// The columns of an operability sweep's results, in the user's units (m, s,
// deg, m/s, N; the unit in each name): cases.csv's header and rows, and the
// arrays gsp.operability returns under the same names. The journal and the
// MPI ranks exchange the exact record instead (operability_sweep.h caseRow,
// radians, read back bit for bit).
#pragma once

#include "operability_sweep.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gsp::studies {

struct CaseColumn {
  enum class Kind { number, word, free_text };  // free text is quoted in the CSV (a cause may hold a comma)
  std::string name;                             // "max_angle_error_deg"
  Kind kind = Kind::number;
  // The value of case `index`: a number, or the text.
  std::function<double(std::size_t index, const SweepCase& c)> number;
  std::function<std::string(const SweepCase& c)> text;
};

// Every column, in cases.csv's order.
const std::vector<CaseColumn>& caseColumns();

// cases.csv: the header, then a row per case (numbers in fmt's shortest
// round trip).
std::string casesCsv(const std::vector<SweepCase>& cases);

}  // namespace gsp::studies
