// gsp operability over MPI ranks (`mpirun -n 64 gsp operability ...`):
// rank 0 hands the cases out one at a time to the other ranks (a case
// that reaches a limit early frees its rank early), takes back each
// finished case's row (the journal's, so the numbers round-trip exactly),
// journals it and writes the outputs; the results are those of one process
// byte for byte. Rank 0 runs no case itself; each other rank runs one case
// at a time. Built when Debian's OpenMPI is found (GSP_WITH_MPI).
#pragma once

#include "operability_sweep.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gsp::app {

// Whether this process was started by an MPI launcher (mpirun sets
// OMPI_COMM_WORLD_SIZE, PMIx launchers PMIX_RANK).
bool launchedByMpi();

// MPI for the life of the object; only one per process.
class MpiWorld {
 public:
  MpiWorld();  // throws std::runtime_error when gsp was built without MPI
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank with `code` (a rank's error would otherwise leave the
  // others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Any study's independent cases over the ranks: on rank 0 hands each case
// k not `done(k)` out to the other ranks, one at a time, and gives back
// each finished case's text to take(k, text); on the others runs
// run(k) (its result as text) for each case rank 0 sends, until it says
// stop. `what` names the study in a rank's error. Needs at least two ranks.
void handOutOverRanks(const MpiWorld& world, size_t count, const std::function<bool(size_t)>& done,
                      const std::function<std::string(size_t)>& run,
                      const std::function<void(size_t, const std::string&)>& take, const char* what);

// On rank 0: runs the cases not done on the other ranks, calling
// finished(index) as each comes back. On the others: runs what rank 0 sends
// until it says stop. Needs at least two ranks.
// `o` holds the robots loaded and the vessel loaded (studies::loadSweepInputs).
void runSweepOverRanks(const MpiWorld& world, const studies::OperabilityOptions& o,
                       std::vector<studies::SweepCase>& cases, const std::function<void(size_t)>& finished);

}  // namespace gsp::app
