// runInOrder: jobs on several threads, results handed over in index order, errors rethrown at
// their turn.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "Apps/Common/OrderedParallel.h"

namespace cuefusion::app {
namespace {

/// Runs `count` jobs returning i * i, the early ones slowest (so that later ones finish
/// first), and returns the indices and results in the order consume saw them.
std::vector<std::pair<int, long>> consumed(int count, int jobs) {
  std::vector<std::pair<int, long>> seen;
  runInOrder<long>(
      count, jobs,
      [count](int i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(count - i));
        return static_cast<long>(i) * i;
      },
      [&](int i, long&& result) { seen.emplace_back(i, result); });
  return seen;
}

TEST(OrderedParallel, HandsOverEveryResultOnceInIndexOrderWhateverTheThreads) {
  for (const int jobs : {1, 2, 3, 8}) {
    const auto seen = consumed(12, jobs);
    ASSERT_EQ(seen.size(), 12U) << jobs << " jobs";
    for (int i = 0; i < 12; ++i) {
      EXPECT_EQ(seen[static_cast<std::size_t>(i)].first, i) << jobs << " jobs";
      EXPECT_EQ(seen[static_cast<std::size_t>(i)].second, static_cast<long>(i) * i);
    }
  }
}

TEST(OrderedParallel, MoreThreadsThanJobsAndNoJobsAreFine) {
  EXPECT_EQ(consumed(2, 8).size(), 2U);
  EXPECT_TRUE(consumed(0, 4).empty());
}

TEST(OrderedParallel, RunsJobsAtOnce) {
  std::atomic<int> running{0};
  std::atomic<int> most{0};
  runInOrder<int>(
      6, 3,
      [&](int i) {
        const int now = ++running;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        --running;
        return i;
      },
      [](int, int&&) {});
  EXPECT_GE(most.load(), 2);
  EXPECT_LE(most.load(), 3);
}

TEST(OrderedParallel, AJobsErrorIsRethrownAtItsTurnAfterTheResultsBeforeIt) {
  for (const int jobs : {1, 3}) {
    std::vector<int> seen;
    EXPECT_THROW(runInOrder<int>(
                     10, jobs,
                     [](int i) {
                       if (i == 4) throw std::runtime_error("trial 4 failed");
                       return i;
                     },
                     [&](int i, int&&) { seen.push_back(i); }),
                 std::runtime_error);
    EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3})) << jobs << " jobs";
  }
}

}  // namespace
}  // namespace cuefusion::app
