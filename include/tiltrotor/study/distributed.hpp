// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A campaign's runs over MPI ranks (`mpirun -np N tiltrotor sweep`, docs/sweep.md "MPI"): the MPI
/// session, and the dynamic master/worker distribution of run indices. Rank 0 (MpiMaster) hands run
/// indices to whichever rank is free — each worker keeps up to kMpiQueueDepth of them queued, so
/// that it never waits for rank 0 — and computes runs too, on one thread of its own that takes
/// indices from the same list (only rank 0's calling thread calls MPI). A worker (RunMpiWorker) runs
/// one index at a time and sends back its RunRecord in the record's exact encoding
/// (EncodeRunRecord), so rank 0 holds bit for bit the records a run without MPI computes.
///
/// The static split over independent jobs is study/shard.hpp's: a shard's runs can in turn be
/// distributed over ranks.
///
/// This header is the library target `tiltrotor_study_mpi` (src/CMakeLists.txt), which only the
/// CLI links: the `tiltrotor` library, and the Python module built from it, do not link MPI. MPI is
/// optional: built without it (CMake found none), a session is always rank 0 of 1. Not installed.
#include <functional>
#include <vector>

#include "tiltrotor/study/campaign.hpp"

namespace tiltrotor {

/// MPI for the lifetime of the object: MPI_Init when this process was started by mpirun
/// (OMPI_COMM_WORLD_SIZE or PMI_SIZE set) and MPI is built in, MPI_Finalize on destruction;
/// otherwise a single rank 0 of 1, and MPI is never touched. One per process.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// More than one rank: rank 0 runs an MpiMaster, every other rank RunMpiWorker.
  bool distributed() const { return size_ > 1; }

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

/// How many run indices rank 0 keeps queued at each worker.
inline constexpr int kMpiQueueDepth = 4;

/// A worker rank (rank > 0 of a distributed session): receive a run index from rank 0, run it
/// (RunCampaignIndex), send its record back, until rank 0 sends the stop. Every rank must have
/// loaded the same campaign. Throws std::logic_error on a session that is not distributed.
void RunMpiWorker(const MpiSession& session, const Campaign& campaign);

/// Rank 0 of a distributed session. From its construction until Run, the workers wait in
/// RunMpiWorker; if Run is never called (rank 0 fails first: a refused journal, an unwritable
/// directory), the destructor sends every worker its stop, so that every rank ends. On a session
/// that is not distributed it does nothing.
class MpiMaster {
 public:
  explicit MpiMaster(const MpiSession& session);
  ~MpiMaster();
  MpiMaster(const MpiMaster&) = delete;
  MpiMaster& operator=(const MpiMaster&) = delete;
  /// Run `todo` over all ranks (rank 0's own runs on one extra thread) and stop every worker once
  /// the list is exhausted. Returns the records in the order they finished; `on_done` is called
  /// once per record as it arrives, on the calling thread. An exception of rank 0's own runs or of
  /// `on_done` ends the distribution (the workers are not stopped). Once only; throws
  /// std::logic_error on a session that is not distributed.
  std::vector<RunRecord> Run(const Campaign& campaign, const std::vector<long>& todo,
                             const std::function<void(const RunRecord&)>& on_done);

 private:
  int size_;
  bool armed_;  ///< the destructor stops the workers (Run not called)
};

}  // namespace tiltrotor
