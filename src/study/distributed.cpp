// SPDX-License-Identifier: GPL-3.0-or-later
// A campaign's runs over MPI ranks (study/distributed.hpp): the session and the master/worker
// distribution. The target tiltrotor_study_mpi, not the tiltrotor library (src/CMakeLists.txt).
#include "tiltrotor/study/distributed.hpp"

#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#ifdef TILTROTOR_HAVE_MPI
#include <mpi.h>
#endif

namespace tiltrotor {
namespace {

[[noreturn]] void NotDistributed(const char* what) {
  throw std::logic_error(std::string(what) + ": the MPI session has a single rank (not started by mpirun, or "
                                             "tiltrotor was built without MPI)");
}

#ifdef TILTROTOR_HAVE_MPI
constexpr int kTagIndex = 1, kTagRecord = 2;

void MpiStopWorkers(int size) {
  const long stop = -1;
  for (int w = 1; w < size; ++w) MPI_Send(&stop, 1, MPI_LONG, w, kTagIndex, MPI_COMM_WORLD);
}
#endif

}  // namespace

MpiSession::MpiSession() {
#ifdef TILTROTOR_HAVE_MPI
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")) {
    MPI_Init(nullptr, nullptr);
    active_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
#endif
}

MpiSession::~MpiSession() {
#ifdef TILTROTOR_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

void RunMpiWorker(const MpiSession& session, const Campaign& c) {
  if (!session.distributed()) NotDistributed("RunMpiWorker");
#ifdef TILTROTOR_HAVE_MPI
  // Receive a run index (tag 1; < 0: stop), run it, send its record back (tag 2).
  while (true) {
    long index = -1;
    MPI_Recv(&index, 1, MPI_LONG, 0, kTagIndex, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    const std::string record = EncodeRunRecord(RunCampaignIndex(c, index));
    MPI_Send(record.data(), static_cast<int>(record.size()), MPI_BYTE, 0, kTagRecord, MPI_COMM_WORLD);
  }
#else
  (void)c;
#endif
}

MpiMaster::MpiMaster(const MpiSession& session) : size_(session.size()), armed_(session.distributed()) {}

MpiMaster::~MpiMaster() {
#ifdef TILTROTOR_HAVE_MPI
  if (armed_) MpiStopWorkers(size_);
#endif
}

std::vector<RunRecord> MpiMaster::Run(const Campaign& c, const std::vector<long>& todo,
                                      const std::function<void(const RunRecord&)>& on_done) {
  if (!armed_) NotDistributed("MpiMaster::Run (or it ran already)");
  armed_ = false;  // Run stops every worker itself
  std::vector<RunRecord> out;
#ifdef TILTROTOR_HAVE_MPI
  // A finished run's next index is sent before rank 0 decodes its record and calls on_done (which
  // journals it: an fdatasync), so a worker never waits for rank 0.
  std::mutex mutex;  // guards next, local_done and local_error
  std::size_t next = 0;
  std::vector<RunRecord> local_done;
  std::exception_ptr local_error;
  auto take = [&]() -> std::optional<long> {
    const std::lock_guard lock(mutex);
    if (next < todo.size()) return todo[next++];
    return std::nullopt;
  };
  std::thread local([&] {
    try {
      while (const std::optional<long> index = take()) {
        RunRecord r = RunCampaignIndex(c, *index);
        const std::lock_guard lock(mutex);
        local_done.push_back(std::move(r));
      }
    } catch (...) {
      const std::lock_guard lock(mutex);
      local_error = std::current_exception();
    }
  });
  struct Join {  // on any exit (an exception too) the list is closed: the local thread ends after its run
    std::thread& t;
    std::mutex& m;
    std::size_t& next;
    std::size_t end;
    ~Join() {
      {
        const std::lock_guard lock(m);
        next = end;
      }
      t.join();
    }
  } join{local, mutex, next, todo.size()};
  const long stop = -1;
  std::vector<int> outstanding(static_cast<std::size_t>(size_), 0);
  auto feed = [&](int w) {  // one more index for worker w, or its stop once it has none left
    if (const std::optional<long> index = take()) {
      MPI_Send(&*index, 1, MPI_LONG, w, kTagIndex, MPI_COMM_WORLD);
      ++outstanding[static_cast<std::size_t>(w)];
    } else if (outstanding[static_cast<std::size_t>(w)] == 0) {
      MPI_Send(&stop, 1, MPI_LONG, w, kTagIndex, MPI_COMM_WORLD);
      outstanding[static_cast<std::size_t>(w)] = -1;  // stopped
    }
  };
  for (int k = 0; k < kMpiQueueDepth; ++k)
    for (int w = 1; w < size_; ++w)
      if (outstanding[static_cast<std::size_t>(w)] >= 0) feed(w);
  while (out.size() < todo.size()) {
    // MPI_Probe would spin on a core (OpenMPI polls); a run takes milliseconds and every worker has
    // its next indices queued, so a 1-ms poll costs the workers nothing and leaves the core to the
    // local thread.
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRecord, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int n = 0;
      MPI_Get_count(&st, MPI_BYTE, &n);
      std::string record(static_cast<std::size_t>(n), '\0');
      MPI_Recv(record.data(), n, MPI_BYTE, st.MPI_SOURCE, kTagRecord, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      --outstanding[static_cast<std::size_t>(st.MPI_SOURCE)];
      feed(st.MPI_SOURCE);
      out.push_back(DecodeRunRecord(record));
      on_done(out.back());
      continue;
    }
    std::vector<RunRecord> mine;
    {
      const std::lock_guard lock(mutex);
      if (local_error) std::rethrow_exception(local_error);
      mine.swap(local_done);
    }
    for (RunRecord& r : mine) {
      out.push_back(std::move(r));
      on_done(out.back());
    }
    if (mine.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
#else
  (void)c, (void)todo, (void)on_done;
#endif
  return out;
}

}  // namespace tiltrotor
