// A small fixed pool of worker threads for loops whose iterations are independent (the per-body
// force models of a substep, issue 13): forEach(n, f) calls f(i) once for every i in [0, n),
// spread over the workers and the calling thread, and returns when all are done. Which thread
// runs which i is not fixed; results are deterministic as long as f(i) writes only what belongs
// to i.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bhydro {

class ThreadPool {
 public:
  // threads: the number of threads that run the loop, the caller included (threads - 1 workers
  // are started); 0 = std::thread::hardware_concurrency(); 1 = no worker, the loop runs inline.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threadCount() const { return static_cast<int>(workers_.size()) + 1; }

  // f(i) for i in [0, n); the first exception thrown by any f is rethrown here once all are done.
  // Not reentrant: f must not call forEach of the same pool.
  void forEach(std::size_t n, const std::function<void(std::size_t)>& f);

  // 0 -> hardware_concurrency() (at least 1); other values as given.
  static int resolveThreadCount(int threads);

 private:
  void workerLoop();
  void runShare();  // takes indices until none are left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0;
  std::size_t next_ = 0;       // next index to hand out (under mutex_)
  std::size_t finished_ = 0;   // indices done (under mutex_)
  long generation_ = 0;        // bumped per forEach, wakes the workers
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace bhydro
