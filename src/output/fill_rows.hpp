#pragma once
// Rows of words written with the widest stores the machine has: a clear of the colour and
// depth buffers over a rectangle (Framebuffer::apply_clear).
#include <cstddef>
#include <cstdint>

namespace softgl::output {

// A buffer's rows to fill: row r's first word at first + r * row_words.
struct RowFill {
  std::uint32_t* first = nullptr;
  std::size_t row_words = 0;
  std::uint32_t value = 0;
};

// For each row r < rows, each of fills[0 .. fill_count - 1]'s row r (columns words) = its
// value, row by row, with the lines of the row kRowsAhead further on asked for first
// (ask_lines_for_writing): a tile's rows (1 KB each, a frame's row apart) start a page each,
// where the hardware's prefetchers have yet to find the stream. Through Highway's widest
// vectors for the machine, picked at run time once per call: std::fill_n, compiled for the
// baseline x86-64, stores 16 bytes at a time.
void fill_rows(const RowFill* fills, std::size_t fill_count, std::size_t rows, std::size_t columns);

}  // namespace softgl::output
