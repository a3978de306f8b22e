#include "study/mpi_session.hpp"

#include <cstdlib>
#include <iostream>
#include <string>

#include "core/error.hpp"
#include "study/case_pool.hpp"

#ifdef SPREADSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace spreadsim::study {
namespace {

// Launchers name the job's size (Open MPI, MPICH/Slurm PMI) or at least a rank (PMIx under srun).
bool launcher_environment() {
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(size)) return std::atoi(value) > 1;
  return std::getenv("PMIX_RANK") != nullptr;
}

}  // namespace

#ifdef SPREADSIM_HAVE_MPI
namespace {

enum Tag : int { ready = 1, assign = 2, stop = 3, finished = 4 };

class OtherRanks : public RemoteWorkers {
 public:
  explicit OtherRanks(int size) : size_(size) {}
  int count() const override { return size_ - 1; }

  std::optional<Message> poll() override {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return std::nullopt;
    long long payload[2] = {0, 0};
    MPI_Recv(payload, 2, MPI_LONG_LONG, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == finished)
      return Message{Message::Kind::finished, status.MPI_SOURCE,
                     static_cast<std::size_t>(payload[0]), payload[1] != 0};
    return Message{Message::Kind::ready, status.MPI_SOURCE};
  }

  void assign(int worker, std::size_t position, bool resume) override {
    const long long payload[2] = {static_cast<long long>(position), resume ? 1 : 0};
    MPI_Send(payload, 2, MPI_LONG_LONG, worker, Tag::assign, MPI_COMM_WORLD);
  }

  void stop(int worker) override {
    const long long payload[2] = {0, 0};
    MPI_Send(payload, 2, MPI_LONG_LONG, worker, Tag::stop, MPI_COMM_WORLD);
  }

 private:
  int size_;
};

void send_to_dispatcher(Tag tag, long long first = 0, long long second = 0) {
  const long long payload[2] = {first, second};
  MPI_Send(payload, 2, MPI_LONG_LONG, 0, tag, MPI_COMM_WORLD);
}

}  // namespace

bool MpiSession::launched() {
  return launcher_environment();
}

MpiSession::MpiSession() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

void MpiSession::abort(const std::string& why) const {
  std::cerr << "spreadsim study, MPI rank " << rank_ << ": " << why << "\n" << std::flush;
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

std::unique_ptr<RemoteWorkers> MpiSession::other_ranks() const {
  return std::make_unique<OtherRanks>(size_);
}

void MpiSession::serve(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                       const CaseStore& store, const RunnerSettings& settings) const {
  CasePool pool(plan, cases, store, settings);
  bool stopped = false;
  for (;;) {
    while (!stopped && !pool.full()) {
      send_to_dispatcher(Tag::ready);
      long long payload[2] = {0, 0};
      MPI_Status status;
      MPI_Recv(payload, 2, MPI_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      if (status.MPI_TAG == Tag::stop)
        stopped = true;
      else
        pool.start(static_cast<std::size_t>(payload[0]), payload[1] != 0);
    }
    if (pool.empty()) return;
    if (const auto done = pool.reap(true))
      send_to_dispatcher(Tag::finished, static_cast<long long>(done->position), done->ok);
  }
}

#else  // built without MPI: never launched as an MPI run

bool MpiSession::launched() {
  if (launcher_environment())
    throw Error(
        "spreadsim study was started by an MPI launcher, but this spreadsim was built without MPI "
        "(install libopenmpi-dev and rebuild)");
  return false;
}
MpiSession::MpiSession() {
  throw Error("this spreadsim was built without MPI");
}
MpiSession::~MpiSession() = default;
void MpiSession::abort(const std::string&) const {
  std::abort();
}
std::unique_ptr<RemoteWorkers> MpiSession::other_ranks() const {
  return nullptr;
}
void MpiSession::serve(const StudyPlan&, const std::vector<StudyCase>&, const CaseStore&,
                       const RunnerSettings&) const {}

#endif

}  // namespace spreadsim::study
