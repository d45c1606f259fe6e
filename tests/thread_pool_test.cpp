// The force models' thread pool (bhydro/thread_pool.h): every index once, on any thread count,
// errors carried back to the caller, bad counts refused.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "bhydro/error.h"
#include "bhydro/thread_pool.h"

namespace bhydro {
namespace {

TEST(ThreadPoolTest, EveryIndexRunsOnceForAnyThreadCount) {
  for (const int threads : {1, 2, 4, 7}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threadCount(), threads);
    // Several loops on one pool, of sizes around the thread count.
    for (const std::size_t n : {0u, 1u, 3u, 100u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      for (auto& h : hits) h = 0;
      pool.forEach(n, [&](std::size_t i) { hits[i].fetch_add(1); });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "index " << i << ", " << threads << " threads";
    }
  }
}

TEST(ThreadPoolTest, AnErrorReachesTheCallerAfterTheOtherIndicesFinish) {
  ThreadPool pool(3);
  std::atomic<int> done{0};
  try {
    pool.forEach(50, [&](std::size_t i) {
      if (i == 17) throw std::runtime_error("body 17 failed");
      done.fetch_add(1);
    });
    FAIL() << "expected the error of index 17";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "body 17 failed");
  }
  EXPECT_EQ(done.load(), 49);
  // The pool is still usable.
  std::atomic<int> again{0};
  pool.forEach(10, [&](std::size_t) { again.fetch_add(1); });
  EXPECT_EQ(again.load(), 10);
}

TEST(ThreadPoolTest, CountsAreResolvedOrRefused) {
  EXPECT_GE(ThreadPool::resolveThreadCount(0), 1);
  EXPECT_EQ(ThreadPool::resolveThreadCount(3), 3);
  try {
    ThreadPool::resolveThreadCount(-2);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhydro
