#include "montecarlo/mpi_batch.hpp"

// The C API only: Open MPI's deprecated C++ bindings need a library we do not link.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "montecarlo/journal.hpp"
#include "montecarlo/run_pool.hpp"

namespace gnomon::montecarlo {
namespace {

constexpr int kTagRequest = 1;  // worker -> root: the last run's record (empty at first)
constexpr int kTagWork = 2;     // root -> worker: a run index, or kStop
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

int launcher_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"}) {
    if (const char* s = std::getenv(v); s && *s) return std::atoi(s);
  }
  return 1;
}

// Answers one rank's request, if one is waiting: its last record (none the first time) is
// queued and it gets the next run, or kStop (remote counts the ranks not yet stopped).
// Returns whether there was a request.
bool serve_one_rank(RunPool& pool, std::string& buf, int& remote) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return false;
  int bytes = 0;
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  buf.resize(static_cast<std::size_t>(bytes));
  MPI_Recv(buf.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  if (!buf.empty()) {
    RunRecord r;
    if (!decode_record(buf, r)) throw std::runtime_error("MPI: a damaged record from a rank");
    pool.add(std::move(r));
  }
  const std::uint64_t k = pool.take().value_or(kStop);
  if (k == kStop) --remote;
  MPI_Send(&k, 1, MPI_UINT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
  return true;
}

}  // namespace

MpiSession::MpiSession() {
  if (launcher_size() <= 1) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ <= 1) {
    MPI_Finalize();
    size_ = 1;
    rank_ = 0;
  }
}

MpiSession::~MpiSession() {
  if (active()) MPI_Finalize();
}

int MpiSession::broadcast(int value) const {
  if (!active()) return value;
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

void MpiSession::abort(int status) const {
  if (active()) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

void run_batch_root(const MpiSession& mpi, const DispersionSpec& spec, const BatchLayout& layout,
                    const ScenarioFactory& factory, const BatchSettings& settings,
                    const std::vector<std::uint64_t>& todo, unsigned threads,
                    const std::function<void(std::vector<RunRecord>&&)>& consume) {
  RunPool pool(spec, layout, factory, settings, todo, threads);
  int remote = mpi.size() - 1;  // ranks not yet told to stop
  std::size_t consumed = 0;
  std::string buf;
  while ((consumed < todo.size() || remote > 0) && !pool.stopped()) {
    const bool busy = serve_one_rank(pool, buf, remote);
    std::vector<RunRecord> batch =
        pool.collect(busy ? std::chrono::microseconds(0) : std::chrono::microseconds(200));
    if (!batch.empty()) {
      consumed += batch.size();
      consume(std::move(batch));  // on an exception the pool stops and joins its threads
    }
  }
  pool.finish();
}

void run_batch_worker(const MpiSession& mpi, const DispersionSpec& spec, const BatchLayout& layout,
                      const ScenarioFactory& factory, const BatchSettings& settings) {
  (void)mpi;
  std::string last;
  for (;;) {
    MPI_Send(last.data(), static_cast<int>(last.size()), MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD);
    std::uint64_t k = kStop;
    MPI_Recv(&k, 1, MPI_UINT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k == kStop) return;
    last = encode_record(run_one(spec, layout, factory, settings, k));
  }
}

}  // namespace gnomon::montecarlo
