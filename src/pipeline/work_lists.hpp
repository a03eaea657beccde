#pragma once
// How the passes of a draw share their work between threads so that each thread keeps
// finding the data it wrote: a cache line that one core wrote and the other then reads or
// writes costs a transfer between the cores (about 200 ns each way on the 2-core machine
// the benchmarks run on, docs/PERFORMANCE.md), while the same line written and read by one
// core stays in its caches. So the work of a pass is cut into one list per thread, each
// thread takes its own list from the front, and only a thread whose list is done takes
// items from the back of another's (the load stays balanced when the lists are not). Which
// thread does an item never changes what the item writes: the pictures and the counts do
// not depend on it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/cache_lines.hpp"

namespace softgl::pipeline {

// Work items in per-thread lists: list s holds items[starts[s]] .. items[starts[s + 1] - 1].
struct WorkLists {
  std::vector<std::uint32_t> items;
  std::vector<std::uint32_t> starts;  // lists + 1 entries

  std::size_t lists() const { return starts.empty() ? 0 : starts.size() - 1; }
};

// The threads a pass of `threads` threads runs on: `threads`, at most the machine's.
int pass_threads(int threads);

// Runs body(item) for every item of `work` once, on up to `threads` threads: thread t (the
// calling thread 0) takes list t from the front, then items from the back of the others.
// More lists than threads: the lists beyond the threads' are the last thread's.
void parallel_for_lists(const WorkLists& work, int threads,
                        const std::function<void(std::size_t)>& body);

// How parallel_for_range shares `blocks` blocks between `threads` threads: in
// range_runs(blocks, threads) runs of consecutive blocks (one a thread, at most one thread a
// block), run t starting at block range_run_start(blocks, runs, t) (t = runs: the end).
inline std::size_t range_runs(std::size_t blocks, int threads) {
  return std::min(static_cast<std::size_t>(pass_threads(threads)), blocks);
}
inline std::size_t range_run_start(std::size_t blocks, std::size_t runs, std::size_t t) {
  return blocks * t / runs;
}

// Runs body(first, last) over [0, count) in blocks of `grain` on up to `threads` threads,
// thread t's list run t of consecutive blocks (range_runs), so that a thread takes the same
// part of the range draw after draw. One thread, or a range of one block: body(0, count)
// once.
void parallel_for_range(std::size_t count, std::size_t grain, int threads,
                        const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace softgl::pipeline
