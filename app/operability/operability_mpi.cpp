#include "operability_mpi.h"

#include "operability_case.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef GSP_WITH_MPI
#include <mpi.h>
#endif

namespace gsp::app {

using namespace gsp::studies;  // the studies this file renders

bool launchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_SIZE");
}

#ifdef GSP_WITH_MPI

namespace {

enum Tag : int { kReady = 1, kResult = 2, kWork = 3, kStop = 4 };

std::string receive_text(int source, int tag, MPI_Status& status) {
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

void coordinate(const MpiWorld& world, size_t count, const std::function<bool(size_t)>& done,
                const std::function<void(size_t, const std::string&)>& take) {
  size_t next = 0;
  int working = world.size() - 1;
  while (working > 0) {
    MPI_Status status;
    const std::string text = receive_text(MPI_ANY_SOURCE, MPI_ANY_TAG, status);
    if (status.MPI_TAG == kResult) {
      const size_t comma = text.find(',');
      take(std::stoul(text.substr(0, comma)), text.substr(comma + 1));
    }
    while (next < count && done(next))
      ++next;
    if (next < count) {
      long k = static_cast<long>(next++);
      MPI_Send(&k, 1, MPI_LONG, status.MPI_SOURCE, kWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_LONG, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      --working;
    }
  }
}

void work(const MpiWorld& world, const std::function<std::string(size_t)>& run, const char* what) {
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
  while (true) {
    MPI_Status status;
    long k = 0;
    MPI_Recv(&k, 1, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) return;
    std::string row;
    try {
      row = std::to_string(k) + "," + run(static_cast<size_t>(k));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gsp %s: rank %d, case %ld: %s\n", what, world.rank(), k, e.what());
      world.abort(3);
    }
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
  }
}

}  // namespace

MpiWorld::MpiWorld() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

void MpiWorld::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

void handOutOverRanks(const MpiWorld& world, size_t count, const std::function<bool(size_t)>& done,
                      const std::function<std::string(size_t)>& run,
                      const std::function<void(size_t, const std::string&)>& take, const char* what) {
  if (world.size() < 2) throw std::invalid_argument("an MPI run needs at least two ranks (mpirun -n 2 or more)");
  if (world.rank() == 0)
    coordinate(world, count, done, take);
  else
    work(world, run, what);
}

#else

MpiWorld::MpiWorld() {
  throw std::runtime_error("this gsp was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiWorld::~MpiWorld() = default;
void MpiWorld::abort(int code) const { std::_Exit(code); }
void handOutOverRanks(const MpiWorld&, size_t, const std::function<bool(size_t)>&,
                      const std::function<std::string(size_t)>&, const std::function<void(size_t, const std::string&)>&,
                      const char*) {
  throw std::runtime_error("this gsp was built without MPI");
}

#endif

// The sweep's cases travel as the journal's rows, so the numbers round-trip exactly.
void runSweepOverRanks(const MpiWorld& world, const OperabilityOptions& o, std::vector<SweepCase>& cases,
                       const std::function<void(size_t)>& finished) {
  handOutOverRanks(
      world, cases.size(), [&](size_t k) { return cases[k].done; },
      [&](size_t k) {
        SweepCase& c = cases.at(k);
        c.outcome = runOperabilityCase(o, c.sea);
        return caseRow(k, c);
      },
      [&](size_t k, const std::string& row) {
        size_t index = 0;
        readCaseRow(row, index, cases.at(k));
        finished(k);
      },
      "operability");
}

}  // namespace gsp::app
