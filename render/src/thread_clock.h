// Wall and CPU time of the calling thread, for the frame loop's own accounting
// (SceneRenderer::callerTimes, ClipReport's loop phases): a few clock reads a frame.
#pragma once

#include <time.h>

#include <chrono>

namespace bhydro::render {

// CPU seconds the calling thread has used (CLOCK_THREAD_CPUTIME_ID, POSIX).
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// CPU seconds of this process's live threads whose name starts with `prefix` (all with an empty
// prefix), from /proc/self/task/*/stat (utime + stime, in clock ticks: 10 ms steps). Threads
// that have ended are not counted (CLOCK_PROCESS_CPUTIME_ID counts them); 0 where /proc is missing.
double liveThreadsCpuSeconds(const char* prefix);

// Measures consecutive stretches of the calling thread: lap() adds the wall and CPU time since
// the last lap (or the construction) to the two sums and starts the next stretch.
class ThreadStopwatch {
 public:
  ThreadStopwatch() : wall0_(std::chrono::steady_clock::now()), cpu0_(threadCpuSeconds()) {}
  void lap(double& wall_s, double& cpu_s) {
    const auto wall = std::chrono::steady_clock::now();
    const double cpu = threadCpuSeconds();
    wall_s += std::chrono::duration<double>(wall - wall0_).count();
    cpu_s += cpu - cpu0_;
    wall0_ = wall;
    cpu0_ = cpu;
  }

 private:
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_;
};

}  // namespace bhydro::render
