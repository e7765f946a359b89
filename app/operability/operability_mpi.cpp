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

void coordinate(const MpiWorld& world, std::vector<SweepCase>& cases, const std::function<void(size_t)>& finished) {
  size_t next = 0;
  int working = world.size() - 1;
  while (working > 0) {
    MPI_Status status;
    const std::string text = receive_text(MPI_ANY_SOURCE, MPI_ANY_TAG, status);
    if (status.MPI_TAG == kResult) {
      size_t index = 0;
      const size_t comma = text.find(',');
      const size_t k = std::stoul(text.substr(0, comma));
      readCaseRow(text, index, cases.at(k));
      finished(k);
    }
    while (next < cases.size() && cases[next].done)
      ++next;
    if (next < cases.size()) {
      long k = static_cast<long>(next++);
      MPI_Send(&k, 1, MPI_LONG, status.MPI_SOURCE, kWork, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_LONG, status.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      --working;
    }
  }
}

void work(const MpiWorld& world, const OperabilityOptions& o, std::vector<SweepCase>& cases) {
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kReady, MPI_COMM_WORLD);
  while (true) {
    MPI_Status status;
    long k = 0;
    MPI_Recv(&k, 1, MPI_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) return;
    SweepCase& c = cases.at(static_cast<size_t>(k));
    try {
      c.outcome = runOperabilityCase(o, c.sea);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gsp operability: rank %d, case %ld: %s\n", world.rank(), k, e.what());
      world.abort(3);
    }
    const std::string row = caseRow(static_cast<size_t>(k), c);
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

void runSweepOverRanks(const MpiWorld& world, const OperabilityOptions& o, std::vector<SweepCase>& cases,
                       const std::function<void(size_t)>& finished) {
  if (world.size() < 2) throw std::invalid_argument("an MPI sweep needs at least two ranks (mpirun -n 2 or more)");
  if (world.rank() == 0)
    coordinate(world, cases, finished);
  else
    work(world, o, cases);
}

#else

MpiWorld::MpiWorld() {
  throw std::runtime_error("this gsp was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiWorld::~MpiWorld() = default;
void MpiWorld::abort(int code) const { std::_Exit(code); }
void runSweepOverRanks(const MpiWorld&, const OperabilityOptions&, std::vector<SweepCase>&,
                       const std::function<void(size_t)>&) {
  throw std::runtime_error("this gsp was built without MPI");
}

#endif

}  // namespace gsp::app
