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
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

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

// Runs body(first, last) over [0, count) in blocks of `grain` on up to `threads` threads,
// thread t's list the t-th of pass_threads(threads) runs of consecutive blocks, so that a
// thread takes the same part of the range draw after draw. One thread, or a range of one
// block: body(0, count) once.
void parallel_for_range(std::size_t count, std::size_t grain, int threads,
                        const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace softgl::pipeline
