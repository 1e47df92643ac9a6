// The ordered-parallel runner: input order for take and emit whatever the
// thread count, and the first failure in input order decides.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "htkio/base/ordered_parallel.h"

namespace ghtk {
namespace {

struct Item {
  size_t index = 0;
  int square = 0;
  std::string log;
};

// Later items finish first, so emission order is the runner's doing.
void slow_for_early(size_t i, size_t n) {
  std::this_thread::sleep_for(std::chrono::microseconds(50 * (n - i)));
}

TEST(OrderedParallel, WorkerCountIsBetweenOneAndItems) {
  EXPECT_EQ(worker_count(0, 4), 1);
  EXPECT_EQ(worker_count(3, 8), 3);
  EXPECT_EQ(worker_count(10, 4), 4);
  EXPECT_EQ(worker_count(10, 0), 1);
}

TEST(OrderedParallel, TakesAndEmitsInInputOrderForAnyThreadCount) {
  const size_t n = 40;
  for (int threads : {1, 2, 3, 8}) {
    std::vector<size_t> taken, emitted;
    std::vector<int> worker_used(worker_count(n, threads), 0);
    run_in_order<Item>(
        n, threads, [&](size_t i, Item& it) { it.index = i, taken.push_back(i); },
        [&](int w, Item& it) {
          slow_for_early(it.index, n);
          it.square = static_cast<int>(it.index * it.index);
          ++worker_used[w];
        },
        [&](Item& it) {
          EXPECT_EQ(it.square, static_cast<int>(it.index * it.index));
          emitted.push_back(it.index);
        },
        [](Item&) { ADD_FAILURE() << "no item fails"; });
    ASSERT_EQ(emitted.size(), n) << threads;
    for (size_t i = 0; i < n; ++i) {
      EXPECT_EQ(taken[i], i);
      EXPECT_EQ(emitted[i], i);
    }
    int total = 0;
    for (int u : worker_used) total += u;
    EXPECT_EQ(total, static_cast<int>(n));
  }
}

TEST(OrderedParallel, FirstFailureInInputOrderDecides) {
  const size_t n = 30, bad = 7, later_bad = 20;
  for (int threads : {1, 2, 4}) {
    std::vector<size_t> emitted;
    std::string failed_log;
    try {
      run_in_order<Item>(
          n, threads, [&](size_t i, Item& it) { it.index = i; },
          [&](int, Item& it) {
            slow_for_early(it.index, n);
            it.log = "log of " + std::to_string(it.index);
            if (it.index == bad || it.index == later_bad)
              throw std::runtime_error("item " + std::to_string(it.index));
          },
          [&](Item& it) { emitted.push_back(it.index); },
          [&](Item& it) { failed_log = it.log; });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 7") << threads;
    }
    ASSERT_EQ(emitted.size(), bad) << threads;
    for (size_t i = 0; i < bad; ++i) EXPECT_EQ(emitted[i], i);
    EXPECT_EQ(failed_log, "log of 7");
  }
}

TEST(OrderedParallel, FailureInTakeIsTheItemsFailure) {
  for (int threads : {1, 3}) {
    std::vector<size_t> emitted;
    int fails = 0;
    EXPECT_THROW(run_in_order<Item>(
                     10, threads,
                     [&](size_t i, Item& it) {
                       it.index = i;
                       if (i == 4) throw std::runtime_error("take");
                     },
                     [&](int, Item&) {}, [&](Item& it) { emitted.push_back(it.index); },
                     [&](Item&) { ++fails; }),
                 std::runtime_error);
    EXPECT_EQ(emitted.size(), 4u);
    EXPECT_EQ(fails, 1);
  }
}

TEST(OrderedParallel, FailureInEmitJoinsThreadsAndRethrows) {
  for (int threads : {1, 2, 4}) {
    std::atomic<int> worked{0};
    std::vector<size_t> emitted;
    EXPECT_THROW(run_in_order<Item>(
                     50, threads, [&](size_t i, Item& it) { it.index = i; },
                     [&](int, Item&) { ++worked; },
                     [&](Item& it) {
                       if (it.index == 3) throw std::runtime_error("cannot write");
                       emitted.push_back(it.index);
                     },
                     [](Item&) { ADD_FAILURE() << "emit failures are not item failures"; }),
                 std::runtime_error);
    EXPECT_EQ(emitted.size(), 3u);
    EXPECT_GE(worked.load(), 4);
  }
}

TEST(OrderedParallel, NoItemsIsNothingToDo) {
  int calls = 0;
  run_in_order<Item>(
      0, 4, [&](size_t, Item&) { ++calls; }, [&](int, Item&) { ++calls; },
      [&](Item&) { ++calls; }, [&](Item&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace ghtk
