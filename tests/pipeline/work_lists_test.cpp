// The per-thread work lists of the tiled draw's passes (pipeline/work_lists.hpp): whatever the
// thread count and however uneven the lists, every item runs exactly once.
#include "pipeline/work_lists.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <numeric>
#include <thread>
#include <vector>

namespace softgl::pipeline {
namespace {

// Lists of the given sizes over the items 0 .. total - 1, handed out in reverse so that the
// items are not their positions.
WorkLists lists_of(const std::vector<std::uint32_t>& sizes) {
  WorkLists work;
  work.starts.push_back(0);
  for (const std::uint32_t size : sizes) work.starts.push_back(work.starts.back() + size);
  work.items.resize(work.starts.back());
  for (std::size_t k = 0; k < work.items.size(); ++k) {
    work.items[k] = static_cast<std::uint32_t>(work.items.size() - 1 - k);
  }
  return work;
}

void expect_each_once(const std::vector<std::atomic<int>>& runs) {
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "item " << i;
}

TEST(WorkLists, EveryItemOfUnevenListsRunsOnce) {
  for (const std::vector<std::uint32_t>& sizes :
       std::vector<std::vector<std::uint32_t>>{{0, 0},
                                               {7, 0},
                                               {0, 300},
                                               {1, 1, 1},
                                               {250, 3, 0, 40},
                                               {5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5}}) {
    const WorkLists work = lists_of(sizes);
    for (const int threads : {1, 2, 3, 8}) {
      SCOPED_TRACE(testing::Message() << work.lists() << " lists, " << threads << " threads");
      std::vector<std::atomic<int>> runs(work.items.size());
      parallel_for_lists(work, threads, [&](std::size_t item) {
        // Uneven item costs, so that a thread runs out of its own list and takes others'.
        if (item % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
        runs.at(item).fetch_add(1);
      });
      expect_each_once(runs);
    }
  }
}

TEST(WorkLists, OneThreadRunsTheListsInOrder) {
  const WorkLists work = lists_of({3, 0, 4});
  std::vector<std::size_t> order;
  parallel_for_lists(work, 1, [&](std::size_t item) { order.push_back(item); });
  EXPECT_EQ(order, std::vector<std::size_t>(work.items.begin(), work.items.end()));
}

TEST(WorkLists, RangesCoverEveryIndexOnce) {
  for (const std::size_t count : {0u, 1u, 99u, 100u, 101u, 4097u}) {
    for (const int threads : {1, 2, 3, 8}) {
      SCOPED_TRACE(testing::Message() << count << " indices, " << threads << " threads");
      std::vector<std::atomic<int>> runs(count);
      // One thread (or one block) takes the whole range at once, more take blocks.
      const bool whole = pass_threads(threads) == 1 || count <= 100;
      std::atomic<bool> bad_block{false};
      parallel_for_range(count, 100, threads, [&](std::size_t first, std::size_t last) {
        if (whole ? first != 0 || last != count
                  : first >= last || last - first > 100 || first % 100 != 0) {
          bad_block = true;
        }
        for (std::size_t i = first; i < last; ++i) runs.at(i).fetch_add(1);
      });
      EXPECT_FALSE(bad_block.load());
      expect_each_once(runs);
    }
  }
}

TEST(WorkLists, PassThreadsStayWithinTheMachine) {
  EXPECT_EQ(pass_threads(0), 1);
  EXPECT_EQ(pass_threads(1), 1);
  EXPECT_GE(pass_threads(1000), 1);
  EXPECT_LE(pass_threads(1000),
            static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

}  // namespace
}  // namespace softgl::pipeline
