#include "bhydro/thread_pool.h"

#include <algorithm>

#include "bhydro/error.h"

namespace bhydro {

int ThreadPool::resolveThreadCount(int threads) {
  if (threads < 0) throw Error("threads must be >= 0 (0: one per hardware thread), got " + std::to_string(threads));
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads) {
  const int n = resolveThreadCount(threads);
  workers_.reserve(static_cast<std::size_t>(n - 1));
  for (int i = 1; i < n; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::runShare() {
  // One index at a time under the lock: the bodies' costs differ (dry, wet, cut), and the
  // force models of one body cost tens of microseconds, far more than taking the lock.
  std::unique_lock<std::mutex> lock(mutex_);
  while (job_ && next_ < count_) {
    const std::size_t i = next_++;
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      (*job)(i);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure && !error_) error_ = failure;
    if (++finished_ == count_) done_.notify_all();
  }
}

void ThreadPool::workerLoop() {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    runShare();
  }
}

void ThreadPool::forEach(std::size_t n, const std::function<void(std::size_t)>& f) {
  if (n == 0) return;
  if (workers_.empty() || n == 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    count_ = n;
    next_ = 0;
    finished_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  start_.notify_all();
  runShare();
  std::exception_ptr failure;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == count_; });
    job_ = nullptr;
    failure = error_;
    error_ = nullptr;
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace bhydro
