#pragma once
/// \file
/// `mpirun -np K ltlc sweep --mpi ...` (docs/sweep.md, "MPI"): the samples of one
/// campaign spread over K ranks with dynamic load balancing, the results gathered on
/// rank 0, which alone writes the outputs.  Every rank compiles the spec and prepares
/// the same Sweep (sample i is a pure function of (S, i)), so only sample indices and
/// runs.jsonl lines travel; the files are byte-identical to a single-process run for
/// any K and -j.  Built only with -DLTLC_MPI=ON (LTLC_HAVE_MPI); without it
/// mpi_available() is false and the other calls are not to be made.

#include <cstdint>
#include <functional>
#include <vector>

#include "pipeline/sweep.h"

struct LtlcMpiTransport;

namespace ltlc::cli {

/// Whether this executable was built with MPI.
bool mpi_available();

/// Whether the environment says this process is one of several ranks started by
/// mpirun/srun (Open MPI's OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX's size above 1).
bool launched_as_mpi_ranks();

/// MPI for the lifetime of the object (MPI_Init_thread with MPI_THREAD_SERIALIZED, and
/// MPI_Finalize), through the module ltlc_mpi (cli/mpi_transport.h), which the
/// constructor loads; it throws std::runtime_error when the module or MPI fails.  On ranks other
/// than 0, standard output and standard error are redirected to /dev/null: rank 0 reports for the
/// campaign.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Every rank calls this exactly once with whether it is ready to run the campaign;
  /// true when all are (a rank that found bad input makes all stop).
  bool all_ready(bool ready);
  const LtlcMpiTransport& transport() const { return *mpi_; }

 private:
  const LtlcMpiTransport* mpi_ = nullptr;
  int rank_ = 0, size_ = 1;
  bool agreed_ = false;
};

/// Runs the samples of `sweep` not in `options.done` over all ranks.  Rank 0 returns
/// every result in index order, calling `options.checkpoint` (with all results so far)
/// after every `options.batch` new results and `options.progress` as results arrive;
/// the other ranks return nothing.  Each rank runs its samples with its own pool
/// (options.jobs, isolation, sample_timeout).
std::vector<pipeline::SampleResult> run_sweep_mpi(const pipeline::Sweep& sweep,
                                                  const pipeline::SweepRunOptions& options,
                                                  MpiSession& session);

}  // namespace ltlc::cli
