#pragma once
// The threads of one machine working through a batch: each takes the next run from a shared
// counter, runs it (run_one) and queues its record for the one consumer thread. run_batch
// (threads only) and run_batch_root (threads and MPI ranks) both drive one.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "montecarlo/batch.hpp"

namespace gnomon::montecarlo {

class RunPool {
 public:
  // Starts `threads` threads (none is allowed: the caller then takes every run itself).
  RunPool(const DispersionSpec& spec, const BatchLayout& layout, const ScenarioFactory& factory,
          const BatchSettings& settings, const std::vector<std::uint64_t>& todo, unsigned threads);
  // Stops and joins the threads still running (after an exception on the consumer's side).
  ~RunPool();
  RunPool(const RunPool&) = delete;
  RunPool& operator=(const RunPool&) = delete;

  // The next run not yet handed out, or nothing when all have been.
  std::optional<std::uint64_t> take();
  // A record finished elsewhere (another rank), queued with the threads' own.
  void add(RunRecord&& r);
  // Every queued record, after waiting until there is one or a thread has failed (then the
  // result may be empty).
  std::vector<RunRecord> wait();
  // Every queued record, after waiting up to max_wait when there is none.
  std::vector<RunRecord> collect(std::chrono::microseconds max_wait);
  // Whether a thread has failed or stop() was called: no more runs are taken.
  bool stopped() const { return stop_.load(); }
  void stop() { stop_ = true; }
  // Joins the threads, then rethrows the first thread's exception, if any.
  void finish();

 private:
  void work();
  void join();

  const DispersionSpec& spec_;
  const BatchLayout& layout_;
  const ScenarioFactory& factory_;
  const BatchSettings& settings_;
  const std::vector<std::uint64_t>& todo_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<RunRecord> done_;
  std::exception_ptr worker_error_;
  std::vector<std::thread> threads_;
};

}  // namespace gnomon::montecarlo
