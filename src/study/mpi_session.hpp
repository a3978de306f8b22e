#pragma once
// The study command under `mpirun -n K` (or `srun`): rank 0 dispatches the cases (and runs
// `--workers` of them itself), every other rank asks rank 0 for a case whenever it has a free
// slot, runs it as a child process and reports its end. The study folder must be visible to all
// ranks (a shared file system). Without MPI at build time, `launched()` is always false.
#include <memory>
#include <string>

#include "study/runner.hpp"

namespace spreadsim::study {

class MpiSession {
 public:
  // Whether this process was started by an MPI launcher with more than one rank.
  static bool launched();

  MpiSession();   // MPI_Init
  ~MpiSession();  // MPI_Finalize
  // An error on one rank ends the whole job (the other ranks would wait for it forever).
  [[noreturn]] void abort(const std::string& why) const;
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0: the other ranks, as the dispatcher's remote workers.
  std::unique_ptr<RemoteWorkers> other_ranks() const;
  // Ranks above 0: run the cases rank 0 hands out until it says stop.
  void serve(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store,
             const RunnerSettings& settings) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace spreadsim::study
