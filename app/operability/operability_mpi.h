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

// On rank 0: runs the cases not done on the other ranks, calling
// finished(index) as each comes back. On the others: runs what rank 0 sends
// until it says stop. Needs at least two ranks.
// `o` holds the robots loaded (studies::loadSweepRobots).
void runSweepOverRanks(const MpiWorld& world, const studies::OperabilityOptions& o,
                       std::vector<studies::SweepCase>& cases, const std::function<void(size_t)>& finished);

}  // namespace gsp::app
