#include "app/lps/ProcessGroup.h"

#include <cstdlib>
#include <string>

#ifdef LPS_WITH_MPI
// The C API only: the deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace lps::cli {
namespace {

// The first of `names` set in the environment, as an int, or -1.
int environmentInt(std::initializer_list<const char*> names) {
  for (const char* name : names) {
    const char* value = std::getenv(name);
    if (value && *value) {
      char* end = nullptr;
      const long v = std::strtol(value, &end, 10);
      if (end != value && *end == '\0' && v >= 0) return static_cast<int>(v);
    }
  }
  return -1;
}

int launcherRank() { return environmentInt({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}); }
int launcherSize() { return environmentInt({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}); }

}  // namespace

bool ProcessGroup::builtWithMpi() {
#ifdef LPS_WITH_MPI
  return true;
#else
  return false;
#endif
}

ProcessGroup::ProcessGroup() {
  const int rank = launcherRank();
  const int size = launcherSize();
  // Only a launcher's process joins MPI: a plain `lps predict` stays a process of its own and
  // never pays for (or depends on) MPI start-up.
  if (rank < 0) return;
#ifdef LPS_WITH_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
  (void)size;
#else
  if (size > 0 && rank < size) {
    rank_ = rank;
    size_ = size;
  }
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef LPS_WITH_MPI
  if (mpi_) {
    int finalised = 0;
    MPI_Finalized(&finalised);
    // Nobody leaves before rank 0 has printed: mpirun aborts the job when a rank exits with an
    // error, which could cut rank 0's report short.
    if (!finalised) {
      MPI_Barrier(MPI_COMM_WORLD);
      MPI_Finalize();
    }
  }
#endif
}

void ProcessGroup::barrier() {
#ifdef LPS_WITH_MPI
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

std::vector<std::string> ProcessGroup::gatherOnRoot(const std::string& mine) {
#ifdef LPS_WITH_MPI
  if (mpi_ && size_ > 1) {
    // Sizes first, then the bytes (MPI counts are int: a report is far below 2 GB).
    int length = static_cast<int>(mine.size());
    std::vector<int> lengths(isRoot() ? size_ : 0);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      offsets[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(lengths[r]);
    }
    std::string all(total, '\0');
    MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                0, MPI_COMM_WORLD);
    std::vector<std::string> reports;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      reports.push_back(
          all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
    }
    return reports;
  }
#endif
  return {mine};
}

std::string encodeRankReport(const RankReport& report) {
  return std::to_string(report.error.size()) + "\n" + report.error + report.body;
}

RankReport decodeRankReport(const std::string& bytes) {
  const std::size_t newline = bytes.find('\n');
  if (newline == std::string::npos) return {"malformed report from a rank", ""};
  const std::size_t length = std::strtoull(bytes.substr(0, newline).c_str(), nullptr, 10);
  if (newline + 1 + length > bytes.size()) return {"truncated report from a rank", ""};
  return {bytes.substr(newline + 1, length), bytes.substr(newline + 1 + length)};
}

}  // namespace lps::cli
