#pragma once
// Half-space rasterization (gl-rules "Which pixels a triangle covers"): a pixel is covered
// when its centre is inside all three edges, ties broken by the left/bottom ownership rule so
// that triangles sharing an edge cover each pixel of it exactly once.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "raster/triangle_setup.hpp"

namespace softgl::raster {

// Always inline, as EdgeWalk's constructor: GCC kept both out of line in the larger callers
// (a tiny triangle's preparation called each once per triangle).
[[gnu::always_inline]] inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The three edge functions at the first pixel centre of `r` (biased by the tie rule: covered
// is >= 0) and their steps per pixel in x and y, for walking `r` row by row.
struct EdgeWalk {
  std::int64_t row[3];
  std::int64_t step_x[3];
  std::int64_t step_y[3];

  [[gnu::always_inline]] EdgeWalk(const TriangleSetup& t, const PixelRect& r) {
    const std::int64_t px0 = pixel_center_fixed(r.x0), py0 = pixel_center_fixed(r.y0);
    for (int i = 0; i < 3; ++i) {
      row[i] = t.edge[i].at(px0, py0) + t.edge[i].bias;
      step_x[i] = t.edge[i].a * kSubpixelScale;
      step_y[i] = t.edge[i].b * kSubpixelScale;
    }
  }
  void next_row() {
    for (int i = 0; i < 3; ++i) row[i] += step_y[i];
  }
};

// Calls visit(x, y, EdgeValues) for every covered pixel of `t` inside `region`, row by row from
// the bottom. The edge values are exact, so what a pixel receives does not depend on the
// region it is visited from (tiles may split a triangle freely).
template <class Visit>
void for_each_covered_pixel(const TriangleSetup& t, const PixelRect& region, Visit&& visit) {
  const PixelRect r = intersect(t.bounds, region);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  EdgeWalk walk(t, r);
  const std::int64_t* step_x = walk.step_x;
  for (int y = r.y0; y < r.y1; ++y, walk.next_row()) {
    std::int64_t e0 = walk.row[0], e1 = walk.row[1], e2 = walk.row[2];
    for (int x = r.x0; x < r.x1; ++x) {
      if ((e0 | e1 | e2) >= 0) {  // all three non-negative: the sign bits are all clear
        // Remove the bias again: the weights are the true edge values. Vertex k's weight is
        // the edge opposite it: vertex 0 <-> edge 1, vertex 1 <-> edge 2, vertex 2 <-> edge 0.
        visit(x, y, EdgeValues{{e1 - t.edge[1].bias, e2 - t.edge[2].bias, e0 - t.edge[0].bias}});
      }
      e0 += step_x[0];
      e1 += step_x[1];
      e2 += step_x[2];
    }
  }
}

// floor(E / s) of one edge's biased value E on the current row, for s = |step_x| > 0, with
// its remainder E - s floor(E / s) in [0, s), carried from row to row in exact integers: E
// grows by step_y = s D + M (0 <= M < s) a row, so the quotient grows by D, and by one more
// where the remainder passes s (the error term of the text's incremental line and edge
// walks, here on the column where an edge crosses the row). Two divisions a triangle and
// tile instead of a quotient estimated and corrected on every row.
struct RowQuotient {
  std::int64_t quotient = 0, remainder = 0, divisor = 1, step_quotient = 0, step_remainder = 0;

  RowQuotient() = default;
  RowQuotient(std::int64_t row, std::int64_t step_x, std::int64_t step_y)
      : divisor(step_x > 0 ? step_x : -step_x) {
    if (step_x == 0) return;  // bounds no column (for_each_covered_span tests the row)
    quotient = floor_div(row, divisor);
    remainder = row - quotient * divisor;
    step_quotient = floor_div(step_y, divisor);
    step_remainder = step_y - step_quotient * divisor;
  }
  void next_row() {
    // The carry without a branch (compilers make one of `if (remainder >= divisor)`, and
    // the carries of an edge follow its slope, which no predictor learns): `keep` is -1 where
    // the remainder stays below the divisor, 0 where it passes it.
    const std::int64_t over = remainder + step_remainder - divisor;
    const std::int64_t keep = over >> 63;
    remainder = over + (divisor & keep);
    quotient += step_quotient + 1 + keep;
  }
};

// Calls span(y, x_begin, x_end) for every row of `t` inside `region` with covered pixels,
// bottom to top: exactly the pixels for_each_covered_pixel visits (tested), found per row in
// integer arithmetic instead of per pixel. A triangle is convex, so the centres of a row that
// pass all three edge tests form one run: each edge E(k) = E(0) + step k (k columns from the
// region's first) bounds it on one side or not at all. With q = floor(E(0) / |step|):
// step > 0 admits k >= ceil(-E(0) / step) = -q, step < 0 admits k <= q, step = 0 every k
// or none.
template <class Span>
void for_each_covered_span(const TriangleSetup& t, const PixelRect& region, Span&& span) {
  const PixelRect r = intersect(t.bounds, region);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  EdgeWalk walk(t, r);
  // The edges sorted once by the side they bound: no branch on it per row. A triangle has at
  // most two of either kind; a missing one bounds nothing (a quotient of 2^62 that stays).
  RowQuotient left[2], right[2];
  for (RowQuotient* q : {&left[0], &left[1], &right[0], &right[1]}) q->quotient = 1ll << 62;
  int lefts = 0, rights = 0, along = -1;  // `along`: an edge with step_x 0, if any
  for (int i = 0; i < 3; ++i) {
    const RowQuotient crossing(walk.row[i], walk.step_x[i], walk.step_y[i]);
    if (walk.step_x[i] > 0) left[lefts++] = crossing;
    if (walk.step_x[i] < 0) right[rights++] = crossing;
    if (walk.step_x[i] == 0) along = i;
  }
  const std::int64_t last = r.x1 - 1 - r.x0;  // the last column, counted from r.x0
  // An edge along the rows leaves every row or none: its value on the row (0 if there is
  // none: never outside).
  const std::int64_t along_row = along >= 0 ? walk.row[along] : 0;
  const std::int64_t along_step = along >= 0 ? walk.step_y[along] : 0;
  // The row loop with as many edges on each side as the triangle has (two on one side at
  // most), in variables of their own: the arrays above, indexed at run time, stay in memory,
  // and the missing edges' updates were a quarter of the loop's work.
  const auto rows = [&](auto two_lefts, auto two_rights) {
    RowQuotient left0 = left[0], left1 = left[1], right0 = right[0], right1 = right[1];
    std::int64_t along_value = along_row;
    for (int y = r.y0; y < r.y1; ++y) {
      // The run [first, final], from r.x0.
      std::int64_t first = std::max(std::int64_t{0}, -left0.quotient);
      if constexpr (decltype(two_lefts)::value) first = std::max(first, -left1.quotient);
      std::int64_t final = std::min(last, right0.quotient);
      if constexpr (decltype(two_rights)::value) final = std::min(final, right1.quotient);
      if (along_value < 0) final = -1;  // an edge along the row, the row outside it
      if (first <= final) {
        span(y, r.x0 + static_cast<int>(first), r.x0 + static_cast<int>(final) + 1);
      }
      along_value += along_step;
      left0.next_row(), right0.next_row();
      if constexpr (decltype(two_lefts)::value) left1.next_row();
      if constexpr (decltype(two_rights)::value) right1.next_row();
    }
  };
  if (lefts == 2) {
    rows(std::true_type{}, std::false_type{});
  } else if (rights == 2) {
    rows(std::false_type{}, std::true_type{});
  } else {
    rows(std::false_type{}, std::false_type{});
  }
}

}  // namespace softgl::raster
