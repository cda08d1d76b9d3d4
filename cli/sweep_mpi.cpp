#include "cli/sweep_mpi.h"

#include <cstdlib>
#include <string>

#ifdef LTLC_HAVE_MPI
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "cli/mpi_transport.h"
#include "pipeline/sweep_output.h"
#endif

namespace ltlc::cli {

bool launched_as_mpi_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    if (const char* s = std::getenv(v); s && std::atoi(s) > 1) return true;
  }
  return false;
}

#ifndef LTLC_HAVE_MPI

bool mpi_available() { return false; }
MpiSession::MpiSession() { std::abort(); }
MpiSession::~MpiSession() = default;
bool MpiSession::all_ready(bool) { std::abort(); }
std::vector<pipeline::SampleResult> run_sweep_mpi(const pipeline::Sweep&,
                                                  const pipeline::SweepRunOptions&, MpiSession&) {
  std::abort();
}

#else

namespace {

constexpr int kTagRequest = 1;  // worker → 0: runs.jsonl lines of its last chunk (may be empty)
constexpr int kTagWork = 2;     // 0 → worker: two uint64 (first position, count); count 0: stop

void check(int rc, const char* what) {
  if (rc != 0) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// The module next to the executable (the build tree) or where `cmake --install` puts
// it relative to the executable (LTLC_MPI_MODULE_RELPATH, from bin/ to lib/ltlc/).
const LtlcMpiTransport* load_transport() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string tried;
  for (const std::filesystem::path& p :
       {exe.parent_path() / "ltlc_mpi.so", exe.parent_path() / LTLC_MPI_MODULE_RELPATH}) {
    if (ec || !std::filesystem::exists(p)) {
      tried += (tried.empty() ? "" : ", ") + p.string();
      continue;
    }
    // RTLD_GLOBAL: Open MPI loads its own components, which resolve libmpi's symbols
    // in the global scope.
    void* h = ::dlopen(p.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!h)
      throw std::runtime_error(std::string("MPI: cannot load ") + p.string() + ": " + ::dlerror());
    using Entry = const LtlcMpiTransport* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(h, "ltlc_mpi_transport"));
    const LtlcMpiTransport* t = entry ? entry() : nullptr;
    if (!t || t->version != LTLC_MPI_TRANSPORT_VERSION) {
      throw std::runtime_error("MPI: " + p.string() + " is not this ltlc's MPI module");
    }
    return t;
  }
  throw std::runtime_error("MPI: the module ltlc_mpi.so was not found (looked for " + tried + ")");
}

std::string serialize(const pipeline::Sweep& sweep,
                      const std::vector<pipeline::SampleResult>& results) {
  std::string s;
  for (const pipeline::SampleResult& r : results) {
    s += pipeline::sample_json_line(*sweep.spec, r);
    s += '\n';
  }
  return s;
}

std::vector<pipeline::SampleResult> deserialize(const std::string& text) {
  std::vector<pipeline::SampleResult> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::string err;
    std::optional<pipeline::SampleResult> r = pipeline::parse_sample_json_line(line, err);
    if (!r) throw std::runtime_error("MPI: a rank sent a line that is not a result: " + err);
    out.push_back(std::move(*r));
  }
  return out;
}

}  // namespace

bool mpi_available() { return true; }

MpiSession::MpiSession() {
  mpi_ = load_transport();
  const int rc = mpi_->init(&rank_, &size_);
  if (rc == 2) throw std::runtime_error("MPI: the library does not provide MPI_THREAD_SERIALIZED");
  check(rc, "MPI_Init_thread");
  if (rank_ != 0) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
}

MpiSession::~MpiSession() {
  // A rank that leaves before agreeing (an early error return) still takes part in
  // the one collective the others wait in.
  if (!agreed_) all_ready(false);
  mpi_->finalize();
}

bool MpiSession::all_ready(bool ready) {
  agreed_ = true;
  int mine = ready ? 1 : 0, all = 0;
  check(mpi_->allreduce_min(mine, &all), "MPI_Allreduce");
  return all == 1;
}

std::vector<pipeline::SampleResult> run_sweep_mpi(const pipeline::Sweep& sweep,
                                                  const pipeline::SweepRunOptions& options,
                                                  MpiSession& session) {
  const LtlcMpiTransport& mpi = session.transport();
  const std::uint64_t n = sweep.inputs.size();
  pipeline::SweepRunOptions local = options;
  local.done.clear();
  local.checkpoint = nullptr;
  local.progress = nullptr;

  if (session.rank() != 0) {
    // A worker rank: ask for work (sending the previous chunk's results), run it, repeat.
    std::string results;
    for (;;) {
      check(
          mpi.send(results.data(), static_cast<int>(results.size()), kLtlcMpiChar, 0, kTagRequest),
          "MPI_Send");
      std::uint64_t work[2] = {0, 0};
      check(mpi.recv(work, 2, kLtlcMpiUint64, 0, kTagWork), "MPI_Recv");
      if (work[1] == 0) return {};
      std::vector<std::uint64_t> indices;
      std::uint64_t count = 0;
      check(mpi.recv(&count, 1, kLtlcMpiUint64, 0, kTagWork), "MPI_Recv");
      indices.resize(count);
      check(mpi.recv(indices.data(), static_cast<int>(count), kLtlcMpiUint64, 0, kTagWork),
            "MPI_Recv");
      results = serialize(sweep, pipeline::run_samples(sweep, indices, local));
    }
  }

  // Rank 0: a coordinator thread answers the other ranks (the only thread that calls
  // MPI while the campaign runs: MPI_THREAD_SERIALIZED), the main thread runs chunks
  // itself; both take chunks from one list, so a rank that is faster gets more.
  std::vector<std::optional<pipeline::SampleResult> > results(n);
  for (const pipeline::SampleResult& r : options.done) {
    if (r.inputs.index < n) results[r.inputs.index] = r;
  }
  std::vector<std::uint64_t> todo;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!results[i]) todo.push_back(i);
  }
  const std::uint64_t ranks = static_cast<std::uint64_t>(session.size());
  const std::uint64_t jobs = std::max(1u, options.jobs);
  // Chunks of a few samples per worker of a rank, small enough that the last ones
  // balance the ranks' finishing times.
  const std::uint64_t chunk = std::clamp<std::uint64_t>(todo.size() / (8 * ranks), 1, 4 * jobs);
  std::mutex lock;
  std::size_t next = 0;
  std::uint64_t finished = n - todo.size(), since_checkpoint = 0;
  auto take = [&](std::vector<std::uint64_t>& out) {
    std::lock_guard<std::mutex> g(lock);
    const std::size_t last = std::min<std::size_t>(todo.size(), next + chunk);
    out.assign(todo.begin() + static_cast<std::ptrdiff_t>(next),
               todo.begin() + static_cast<std::ptrdiff_t>(last));
    next = last;
  };
  auto store = [&](std::vector<pipeline::SampleResult>&& rs) {
    std::lock_guard<std::mutex> g(lock);
    for (pipeline::SampleResult& r : rs) {
      if (r.inputs.index >= n || results[r.inputs.index]) {
        throw std::runtime_error("MPI: a rank sent a result for an unassigned sample");
      }
      results[r.inputs.index] = std::move(r);
      ++finished;
      ++since_checkpoint;
    }
    if (options.progress) options.progress(finished, n);
  };
  std::exception_ptr coordinator_error;
  std::thread coordinator([&] {
    try {
      std::uint64_t stopped = 0;
      while (stopped + 1 < ranks) {
        int flag = 0, source = 0, len = 0;
        check(mpi.iprobe_any(kTagRequest, kLtlcMpiChar, &flag, &source, &len), "MPI_Iprobe");
        if (!flag) {
          // Polling with a short sleep instead of a blocking receive, which would spin
          // a core that this rank's own samples need.
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        std::string text(static_cast<std::size_t>(len), '\0');
        check(mpi.recv(text.data(), len, kLtlcMpiChar, source, kTagRequest), "MPI_Recv");
        store(deserialize(text));
        std::vector<std::uint64_t> indices;
        take(indices);
        std::uint64_t work[2] = {0, indices.empty() ? 0u : 1u};
        check(mpi.send(work, 2, kLtlcMpiUint64, source, kTagWork), "MPI_Send");
        if (indices.empty()) {
          ++stopped;
          continue;
        }
        std::uint64_t count = indices.size();
        check(mpi.send(&count, 1, kLtlcMpiUint64, source, kTagWork), "MPI_Send");
        check(mpi.send(indices.data(), static_cast<int>(count), kLtlcMpiUint64, source, kTagWork),
              "MPI_Send");
      }
    } catch (...) {
      coordinator_error = std::current_exception();
    }
  });
  auto checkpoint = [&](bool force) {
    if (!options.checkpoint) return;
    std::vector<const pipeline::SampleResult*> sofar;
    {
      std::lock_guard<std::mutex> g(lock);
      if (!force && since_checkpoint < options.batch) return;
      since_checkpoint = 0;
      for (const auto& r : results) {
        if (r) sofar.push_back(&*r);
      }
    }
    // The pointed-to results are never moved again: written once, then only read.
    options.checkpoint(sofar);
  };
  try {
    for (;;) {
      std::vector<std::uint64_t> indices;
      take(indices);
      if (indices.empty()) break;
      store(pipeline::run_samples(sweep, indices, local));
      checkpoint(false);
    }
  } catch (...) {
    coordinator.join();
    throw;
  }
  coordinator.join();
  if (coordinator_error) std::rethrow_exception(coordinator_error);
  checkpoint(true);
  std::vector<pipeline::SampleResult> out;
  out.reserve(n);
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

#endif

}  // namespace ltlc::cli
