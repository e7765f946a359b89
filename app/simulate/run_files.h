// Files a `gsp simulate` run writes: the time series (CSV, the columns'
// units in their names), streamed as the run goes, the metrics (JSON, with
// the run's status) and the paper's figures (run_plots.h). Each is written
// atomically (atomic_file.h): a file listed as written is whole.
#pragma once

#include "atomic_file.h"
#include "run_plots.h"

#include "gsp/simulation.h"

#include <string>
#include <vector>

namespace gsp::app {

class RunFiles {
 public:
  // Creates `directory` and starts its time_series.csv under a temporary
  // name; throws OutputFileError.
  // With `drives`, each row also holds what the legs' drives gave and what
  // friction took (drive_force_*, friction_*).
  RunFiles(const std::string& directory, bool drives);

  // One row of the time series; throws OutputFileError.
  void add(const SimulationSample& row);

  // Commits the CSV, writes metrics.json (status "ok" or "failed", with the
  // failure's time and cause) and, with `plots` and rows, the figures (a
  // gnuplot problem is a warning on stderr). Throws OutputFileError, and
  // then nothing more is written.
  void finish(const SimulationResult& r, const RunPlotContext& figures, bool plots);

  // The files written so far, in order; after an OutputFileError, those
  // written before it.
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string directory_, csv_path_;
  std::vector<std::string> written_;
  AtomicFile csv_;
  bool drives_ = false;
  long rows_ = 0;
  std::string row_;
};

}  // namespace gsp::app
