#pragma once
// The processes one batch command runs as: a single process, or the ranks an MPI launcher
// (mpirun, srun) started. Built with MPI (LPS_WITH_MPI), a process started by a launcher joins
// MPI_COMM_WORLD; rank 0 then gathers what every rank reports. Built without MPI, rank and size
// come from the launcher's environment (OMPI_COMM_WORLD_RANK/SIZE, PMI_RANK/SIZE), so ranks
// still shard the work, but cannot gather.
//
// One ProcessGroup per process, alive for the whole command (MPI is finalised when it ends).
// Every rank must make the same calls to barrier() and gatherOnRoot(), in the same order, even
// after an error, or the job hangs: commands carry errors to rank 0 in the gathered reports.

#include <string>
#include <vector>

namespace lps::cli {

class ProcessGroup {
 public:
  ProcessGroup();
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool isRoot() const { return rank_ == 0; }
  // True when rank 0 receives what the others gather (MPI, or a group of one).
  bool communicates() const { return mpi_ || size_ == 1; }
  bool usesMpi() const { return mpi_; }
  // Whether this build has MPI at all.
  static bool builtWithMpi();

  void barrier();
  // Rank 0 gets every rank's `mine`, in rank order; the other ranks get an empty list. Without
  // communication, every rank gets only its own.
  std::vector<std::string> gatherOnRoot(const std::string& mine);

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

// A rank's report for gathering: an error message (empty when the rank succeeded) and a body.
struct RankReport {
  std::string error;
  std::string body;
};
std::string encodeRankReport(const RankReport& report);
RankReport decodeRankReport(const std::string& bytes);

}  // namespace lps::cli
