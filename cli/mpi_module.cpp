// The module ltlc_mpi: the MPI calls of `ltlc sweep --mpi` (cli/mpi_transport.h),
// loaded by the executable only when a sweep runs under MPI.
#include <mpi.h>

#include "cli/mpi_transport.h"

namespace {

MPI_Datatype datatype(int type) { return type == kLtlcMpiUint64 ? MPI_UINT64_T : MPI_CHAR; }

int ok(int rc) { return rc == MPI_SUCCESS ? 0 : 1; }

int init(int* rank, int* size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) return 1;
  if (provided < MPI_THREAD_SERIALIZED) return 2;
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return 0;
}

void finalize() { MPI_Finalize(); }

int allreduce_min(int mine, int* all) {
  return ok(MPI_Allreduce(&mine, all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD));
}

int send(const void* data, int count, int type, int dest, int tag) {
  return ok(MPI_Send(data, count, datatype(type), dest, tag, MPI_COMM_WORLD));
}

int recv(void* data, int count, int type, int source, int tag) {
  return ok(MPI_Recv(data, count, datatype(type), source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE));
}

int iprobe_any(int tag, int type, int* flag, int* source, int* count) {
  MPI_Status st;
  if (MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, flag, &st) != MPI_SUCCESS) return 1;
  if (*flag) {
    *source = st.MPI_SOURCE;
    MPI_Get_count(&st, datatype(type), count);
  }
  return 0;
}

const LtlcMpiTransport kTransport = {
    LTLC_MPI_TRANSPORT_VERSION, init, finalize, allreduce_min, send, recv, iprobe_any};

}  // namespace

extern "C" __attribute__((visibility("default"))) const LtlcMpiTransport* ltlc_mpi_transport() {
  return &kTransport;
}
