// Frequencies of a panel-solver sweep solved concurrently (internal header of the panel solver;
// docs/performance-bem.md). Each frequency is independent: its assembly, factorisation and
// post-processing run on one thread, several frequencies at once, so that both cores are busy in
// every phase (the LU and the drift included) without any synchronisation inside a frequency.
// The results do not depend on the number of threads: each frequency's work is the same
// sequence of operations whichever thread runs it, and writes only its own slots.
#pragma once

#include <cstddef>
#include <functional>

namespace bhydro::bem::detail {

// How many frequencies may be in flight at once: the OpenMP thread count, at most `frequencies`,
// and as many as the dense matrices of `panels` panels (about 48 N^2 bytes each) fit in
// `memory_budget_bytes`; at least 1.
std::size_t concurrentFrequencies(std::size_t frequencies, std::size_t panels,
                                  double memory_budget_bytes = 4e9);

// Calls body(w) for w = 0..count-1, `threads` of them at a time (1: in order, on this thread).
// Parallel regions inside body run on one thread (OpenMP's nested parallelism is off by
// default). An exception thrown by body is rethrown after all calls end (the one of the lowest w).
void forEachFrequency(std::size_t count, std::size_t threads, const std::function<void(std::size_t)>& body);

}  // namespace bhydro::bem::detail
