#pragma once
// Cache lines that another core may hold, made this core's before a pass writes them over: a
// draw's buffers are written again draw after draw, and a line that another core read or
// wrote since (the last draw's later pass, on another thread) must be taken from it first
// (about 200 ns each way on the 2-core machine the benchmarks run on, docs/PERFORMANCE.md).
#include <cstddef>

namespace softgl {

// Claims the cache lines of [first, first + bytes) for this core's writes by storing a byte
// to each. The records' own stores, spread through the work of preparing them, wait for a
// few such lines at a time; stores one after another, as here, wait for many at once (bunny
// Gouraud, two threads: see the commit that made it). Whatever the bytes held is lost: for
// buffers about to be written over.
inline void claim_lines(void* first, std::size_t bytes) {
  auto* const line = static_cast<volatile unsigned char*>(first);
  for (std::size_t offset = 0; offset < bytes; offset += 64) line[offset] = 0;
  if (bytes > 0) line[bytes - 1] = 0;  // the last line, where `first` is not on a line's start
}

// Asks for the cache lines of [first, first + bytes) in this core's caches, to be written:
// x86's PREFETCHW, which takes a line from another core's cache without waiting for it (a
// no-op on cores without it). Asked for a little ahead of the stores that write them, the
// lines another core holds come over while the work between goes on. (Bunny Gouraud, two
// threads: asking for all of a chunk's compact records at its start measured 1% slower than
// claim_lines' stores, asking for them 16 records ahead of the lanes 3% faster: see the
// commit that made it.)
inline void ask_lines_for_writing(const void* first, std::size_t bytes) {
  const auto* const bytes_at = static_cast<const unsigned char*>(first);
  const auto ask = [](const unsigned char* line) {
#if defined(__x86_64__) || defined(__i386__)
    __asm__ volatile("prefetchw %0" : : "m"(*line));
#else
    __builtin_prefetch(line, 1);
#endif
  };
  for (std::size_t offset = 0; offset < bytes; offset += 64) ask(bytes_at + offset);
  if (bytes > 0)
    ask(bytes_at + bytes - 1);  // the last line, where `first` is not on a line's start
}

}  // namespace softgl
