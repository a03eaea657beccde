// fill_rows (fill_rows.hpp), once per SIMD target through Highway's foreach_target, the best
// one picked at run time (HWY_DYNAMIC_DISPATCH).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "output/fill_rows.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <cstring>

#include "core/cache_lines.hpp"
#include "output/fill_rows.hpp"

#ifndef SOFTGL_OUTPUT_FILL_ROWS_AHEAD
#define SOFTGL_OUTPUT_FILL_ROWS_AHEAD  // once, not once per target
namespace softgl::output {
// How far ahead fill_rows asks for a row's lines. Bunny Gouraud, 1920x1080, interleaved runs,
// fastest frames: two threads 1.93-1.96 ms against 1.95-2.03 without, one thread 3.76
// against 3.83 (4 and 8 rows ahead alike; read prefetches, prefetcht0, alike).
inline constexpr std::size_t kRowsAhead = 4;
}  // namespace softgl::output
#endif

HWY_BEFORE_NAMESPACE();
namespace softgl::output::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void FillRows(const RowFill* fills, std::size_t fill_count, std::size_t rows, std::size_t columns) {
  const hn::ScalableTag<std::uint32_t> d;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t row = 0; row < rows; ++row) {
    for (std::size_t f = 0; f < fill_count; ++f) {
      const RowFill& fill = fills[f];
      if (row + kRowsAhead < rows) {
        ask_lines_for_writing(fill.first + (row + kRowsAhead) * fill.row_words,
                              columns * sizeof(std::uint32_t));
      }
      std::uint32_t* to = fill.first + row * fill.row_words;
      const auto words = hn::Set(d, fill.value);
      std::size_t i = 0;
      for (; i + lanes <= columns; i += lanes) hn::StoreU(words, d, to + i);
      // The rest a word at a time (memcpy: `to` may be a depth buffer's floats), no wider:
      // the words past the row's may be another thread's.
      for (; i < columns; ++i) std::memcpy(to + i, &fill.value, sizeof(fill.value));
    }
  }
}

}  // namespace softgl::output::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace softgl::output {

HWY_EXPORT(FillRows);

void fill_rows(const RowFill* fills, std::size_t fill_count, std::size_t rows,
               std::size_t columns) {
  HWY_DYNAMIC_DISPATCH(FillRows)(fills, fill_count, rows, columns);
}

}  // namespace softgl::output
#endif
