#include "frequency_parallel.h"

#include <algorithm>
#include <exception>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bhydro::bem::detail {

std::size_t concurrentFrequencies(std::size_t frequencies, std::size_t panels, double memory_budget_bytes) {
#ifdef _OPENMP
  const std::size_t threads = std::size_t(std::max(1, omp_get_max_threads()));
#else
  const std::size_t threads = 1;
#endif
  const double per_frequency = 48.0 * double(panels) * double(panels);
  const std::size_t by_memory = std::size_t(std::max(1.0, memory_budget_bytes / std::max(per_frequency, 1.0)));
  return std::max<std::size_t>(1, std::min({threads, frequencies, by_memory}));
}

void forEachFrequency(std::size_t count, std::size_t threads, const std::function<void(std::size_t)>& body) {
  if (threads <= 1 || count <= 1) {
    for (std::size_t w = 0; w < count; ++w) body(w);
    return;
  }
  std::vector<std::exception_ptr> errors(count);
#pragma omp parallel for schedule(dynamic, 1) num_threads(int(threads))
  for (long w = 0; w < long(count); ++w) {
    try {
      body(std::size_t(w));
    } catch (...) {
      errors[std::size_t(w)] = std::current_exception();
    }
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace bhydro::bem::detail
