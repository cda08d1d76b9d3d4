#pragma once
/// \file
/// The few MPI calls `ltlc sweep --mpi` makes, behind a C interface that the module
/// ltlc_mpi (cli/mpi_module.cpp, the only code linked with the MPI library) exports.
/// The `ltlc` executable loads the module with dlopen when a sweep runs under MPI:
/// linking libmpi and its dependencies (Open RTE, Open PAL, hwloc, libevent, udev) into
/// the executable itself cost every `ltlc` process ~4 ms of dynamic loading, more
/// than translating a small formula (docs/benchmarks.md, "Start-up").

#include <cstdint>

extern "C" {

/// Element types of a message.
enum LtlcMpiType : int { kLtlcMpiChar = 0, kLtlcMpiUint64 = 1 };

/// Every function returns 0 on success and nonzero when the MPI call failed.
struct LtlcMpiTransport {
  /// LTLC_MPI_TRANSPORT_VERSION of the module: a module of another build is refused.
  int version;
  /// MPI_Init_thread with MPI_THREAD_SERIALIZED (2 when the library provides less),
  /// then this process's rank and the number of ranks of MPI_COMM_WORLD.
  int (*init)(int* rank, int* size);
  void (*finalize)();
  /// MPI_Allreduce of one int with MPI_MIN.
  int (*allreduce_min)(int mine, int* all);
  int (*send)(const void* data, int count, int type, int dest, int tag);
  int (*recv)(void* data, int count, int type, int source, int tag);
  /// MPI_Iprobe from any source: *flag, and when set the source and the element count.
  int (*iprobe_any)(int tag, int type, int* flag, int* source, int* count);
};

/// The module's one exported symbol.
const LtlcMpiTransport* ltlc_mpi_transport();
}

inline constexpr int LTLC_MPI_TRANSPORT_VERSION = 1;
