#pragma once
// A batch spread over MPI ranks (`mpirun -np R gnomon mc ...`, or srun): rank 0 hands out run
// indices one at a time from the same counter its own worker threads pull from, so ranks that
// get cheap runs simply ask again (dynamic balancing). Every finished run comes back to rank 0
// as a journal record, and rank 0 alone writes the journal and the result files. Only rank 0's
// main thread calls MPI (MPI_THREAD_FUNNELED). Built when CMake finds MPI (GNOMON_HAVE_MPI).
#include <cstdint>
#include <functional>
#include <vector>

#include "montecarlo/batch.hpp"

namespace gnomon::montecarlo {

// MPI for the life of this object when the process was started by mpirun or srun with more
// than one rank (seen from the launcher's environment); otherwise inactive and free.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank 0 tells every rank an integer (go on: 0, or an exit status); returns it on every rank.
  int broadcast(int value) const;
  [[noreturn]] void abort(int status) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

// Rank 0: run_batch, also serving the other ranks. `consume` gets every rank's records.
void run_batch_root(const MpiSession& mpi, const DispersionSpec& spec, const BatchLayout& layout,
                    const ScenarioFactory& factory, const BatchSettings& settings,
                    const std::vector<std::uint64_t>& todo, unsigned threads,
                    const std::function<void(std::vector<RunRecord>&&)>& consume);

// Ranks above 0: run what rank 0 hands out, one run at a time, until it says stop.
void run_batch_worker(const MpiSession& mpi, const DispersionSpec& spec, const BatchLayout& layout,
                      const ScenarioFactory& factory, const BatchSettings& settings);

}  // namespace gnomon::montecarlo
