#include "pipeline/work_lists.hpp"

#include "softgl/pipeline.hpp"

#if !SOFTGL_PARALLEL_STD_THREAD
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace softgl::pipeline {

namespace {

#if !SOFTGL_PARALLEL_STD_THREAD
// One arena per thread count, made once: creating worker threads per draw would cost more
// than small draws take. Its slots name the threads: the caller 0, the workers 1 and up.
tbb::task_arena& arena_for(int threads) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
  const std::lock_guard lock(mutex);
  auto& arena = arenas[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(threads);
  return *arena;
}
#endif

// What is left of one list: positions [front, back), both in one word so that its owner
// taking the front and another thread taking the back never take the same item. On a line
// of its own: the owner claims from it item after item.
struct alignas(64) ListCursor {
  std::atomic<std::uint64_t> left{0};

  void reset(std::uint32_t front, std::uint32_t back) {
    left.store(std::uint64_t{back} << 32 | front, std::memory_order_relaxed);
  }
  // The front position (or with `back` the last), or false when the list is done.
  bool take(bool back, std::uint32_t& position) {
    std::uint64_t now = left.load(std::memory_order_relaxed);
    for (;;) {
      const auto front = static_cast<std::uint32_t>(now),
                 end = static_cast<std::uint32_t>(now >> 32);
      if (front >= end) return false;
      const std::uint32_t taken = back ? end - 1 : front;
      const std::uint64_t rest =
          back ? std::uint64_t{end - 1} << 32 | front : std::uint64_t{end} << 32 | (front + 1);
      if (left.compare_exchange_weak(now, rest, std::memory_order_relaxed)) {
        position = taken;
        return true;
      }
    }
  }
};

// Runs body(position) for every position of the lists [starts[s], starts[s + 1]) on
// `threads` threads (threads == starts.size() - 1 > 1), thread t taking list t first. The ordering
// between the items and what follows the call comes from the threads' join (TBB's parallel_for,
// std::thread's join), not from the cursors: they only share the items out.
void run_lists(const std::vector<std::uint32_t>& starts, int threads,
               const std::function<void(std::uint32_t)>& body) {
  const auto lists = static_cast<int>(starts.size() - 1);
  // Kept by the calling thread (named through a plain reference in the threads' lambda).
  thread_local std::vector<ListCursor> kept_cursors;
  std::vector<ListCursor>& cursors = kept_cursors;
  if (cursors.size() < static_cast<std::size_t>(lists)) {
    cursors = std::vector<ListCursor>(static_cast<std::size_t>(lists));
  }
  for (int s = 0; s < lists; ++s) cursors[s].reset(starts[s], starts[s + 1]);
  const auto work = [&](int thread) {
    thread = thread < 0 ? 0 : thread % lists;  // TBB: the arena slot
    std::uint32_t position = 0;
    for (;;) {
      bool found = cursors[thread].take(false, position);
      // Done with its own: the back of the next list that has items left.
      for (int k = 1; !found && k < lists; ++k) {
        found = cursors[(thread + k) % lists].take(true, position);
      }
      if (!found) return;
      body(position);
    }
  };
#if SOFTGL_PARALLEL_STD_THREAD
  // The ThreadSanitizer build (make test-tsan): Debian's oneTBB is not instrumented, so TSan
  // cannot see the happens-before edges of its task handoff and reports races inside TBB.
  // std::thread start and join are edges TSan knows, and the work each thread does is the
  // same.
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work, t);
  work(0);
  for (std::thread& worker : workers) worker.join();
#else
  arena_for(threads).execute([&] {
    tbb::parallel_for(0, threads, [&](int) { work(tbb::this_task_arena::current_thread_index()); });
  });
#endif
}

}  // namespace

int pass_threads(int threads) {
  return std::clamp(threads, 1, hardware_thread_count());
}

void parallel_for_lists(const WorkLists& work, int threads,
                        const std::function<void(std::size_t)>& body) {
  const int lists = static_cast<int>(work.lists());
  threads = std::min(pass_threads(threads), std::max(lists, 1));
  if (threads <= 1) {
    for (const std::uint32_t item : work.items) body(item);
    return;
  }
  // One list a thread: the lists beyond the threads' join the last thread's.
  thread_local std::vector<std::uint32_t> kept_starts;
  std::vector<std::uint32_t>& starts = kept_starts;
  starts.assign(work.starts.begin(), work.starts.begin() + threads);
  starts.push_back(work.starts.back());
  run_lists(starts, threads, [&](std::uint32_t position) { body(work.items[position]); });
}

void parallel_for_range(std::size_t count, std::size_t grain, int threads,
                        const std::function<void(std::size_t, std::size_t)>& body) {
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t blocks = (count + grain - 1) / grain;
  const std::size_t runs = range_runs(blocks, threads);
  if (runs <= 1 || blocks > UINT32_MAX) {  // the cursors count blocks in 32 bits
    if (count > 0) body(0, count);
    return;
  }
  // Thread t's blocks: run t (range_run_start).
  thread_local std::vector<std::uint32_t> kept_starts;
  std::vector<std::uint32_t>& starts = kept_starts;
  starts.resize(runs + 1);
  for (std::size_t t = 0; t <= runs; ++t) {
    starts[t] = static_cast<std::uint32_t>(range_run_start(blocks, runs, t));
  }
  threads = static_cast<int>(runs);
  run_lists(starts, threads, [&](std::uint32_t block) {
    const std::size_t first = block * grain;
    body(first, std::min(count, first + grain));
  });
}

}  // namespace softgl::pipeline

namespace softgl {

int hardware_thread_count() {
  // Once: std::thread::hardware_concurrency reads /sys (about 6 us here, measured), and every
  // pass of every draw asks (pass_threads).
  static const int count =
      static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
  return count;
}

}  // namespace softgl
