#pragma once
/// A study over MPI ranks (`mpirun -n N wearlab study SPEC --out DIR`): rank 0 owns every file
/// in DIR and hands runs out, longest first, to free threads on every rank (itself included);
/// the other ranks run them with a scratch journal of their own and send each new journal line
/// to rank 0, which appends it to DIR's journal. Nothing on the worker ranks needs DIR, so no
/// shared filesystem is needed. On resume rank 0 sends a run's journal along with the run.

#include <iosfwd>
#include <string>

#include "study/study.h"
#include "study/study_spec.h"

namespace wearlab::study {

/// The environment variable by which an MPI launcher (mpirun, srun) announced itself, as
/// "NAME=value" (OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE), or "" when none is set.
std::string mpi_launcher_variable();

/// Whether this binary was built with MPI (CMake's WEARLAB_MPI).
bool built_with_mpi();

/// MPI for the life of the object (MPI_Init_thread with MPI_THREAD_SERIALIZED, MPI_Finalize).
/// One per process. Throws std::invalid_argument when the binary was built without MPI, and
/// std::runtime_error when MPI cannot give the thread support the runner needs.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// Runs the study over every rank of `session`, each with `options.jobs` threads. Every rank
/// calls it with the same spec and options. On rank 0 it returns what run_study returns (the
/// CSVs are byte-identical to `--jobs 1` on one machine; meta.json adds `mpi_ranks` and
/// `threads_per_rank`), and progress goes to `log`; on the other ranks it returns once rank 0
/// is done, with an empty outcome, and writes nothing. `options.runs` (a shard) is kept; empty,
/// every run is handed out longest first. A run that fails on any rank stops the job: rank 0
/// throws std::runtime_error naming the rank, the run and the reason.
StudyOutcome run_study_mpi(const MpiSession& session, const StudySpec& spec,
                           const StudyOptions& options, std::ostream& log);

}  // namespace wearlab::study
