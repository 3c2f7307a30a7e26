#include "montecarlo/run_pool.hpp"

namespace gnomon::montecarlo {

RunPool::RunPool(const DispersionSpec& spec, const BatchLayout& layout,
                 const ScenarioFactory& factory, const BatchSettings& settings,
                 const std::vector<std::uint64_t>& todo, unsigned threads)
    : spec_(spec), layout_(layout), factory_(factory), settings_(settings), todo_(todo) {
  for (unsigned t = 0; t < threads; ++t) threads_.emplace_back([this] { work(); });
}

RunPool::~RunPool() {
  stop();
  join();
}

std::optional<std::uint64_t> RunPool::take() {
  const std::size_t i = next_.fetch_add(1);
  if (i >= todo_.size()) return std::nullopt;
  return todo_[i];
}

void RunPool::add(RunRecord&& r) {
  {
    const std::lock_guard lock(m_);
    done_.push_back(std::move(r));
  }
  cv_.notify_one();
}

std::vector<RunRecord> RunPool::wait() {
  std::vector<RunRecord> out;
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return !done_.empty() || worker_error_; });
  out.swap(done_);
  return out;
}

std::vector<RunRecord> RunPool::collect(std::chrono::microseconds max_wait) {
  std::vector<RunRecord> out;
  std::unique_lock lock(m_);
  if (done_.empty() && max_wait.count() > 0) cv_.wait_for(lock, max_wait);
  out.swap(done_);
  return out;
}

void RunPool::finish() {
  join();
  if (worker_error_) std::rethrow_exception(worker_error_);
}

void RunPool::work() {
  try {
    while (!stop_.load()) {
      const auto k = take();
      if (!k) return;
      add(run_one(spec_, layout_, factory_, settings_, *k));
    }
  } catch (...) {
    const std::lock_guard lock(m_);
    if (!worker_error_) worker_error_ = std::current_exception();
    stop_ = true;
    cv_.notify_one();
  }
}

void RunPool::join() {
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

}  // namespace gnomon::montecarlo
