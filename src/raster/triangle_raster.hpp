#pragma once
// Half-space rasterization (gl-rules "Which pixels a triangle covers"): a pixel is covered
// when its centre is inside all three edges, ties broken by the left/bottom ownership rule so
// that triangles sharing an edge cover each pixel of it exactly once.
#include <algorithm>
#include <cmath>

#include "raster/triangle_setup.hpp"

namespace softgl::raster {

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The three edge functions at the first pixel centre of `r` (biased by the tie rule: covered
// is >= 0) and their steps per pixel in x and y, for walking `r` row by row.
struct EdgeWalk {
  std::int64_t row[3];
  std::int64_t step_x[3];
  std::int64_t step_y[3];

  EdgeWalk(const TriangleSetup& t, const PixelRect& r) {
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

// The first k in [0, last + 1] with row + step k >= 0, for step > 0 (last + 1: none). The
// quotient is estimated in double (a multiply; an integer division per edge and row cost more
// than the rest of a small triangle's setup) and corrected exactly: once clamped to the row,
// the estimate is off by at most one.
inline std::int64_t first_inside(std::int64_t row, std::int64_t step, double inv_step,
                                 std::int64_t last) {
  const double estimate = std::ceil(-static_cast<double>(row) * inv_step);
  std::int64_t k =
      static_cast<std::int64_t>(std::clamp(estimate, 0.0, static_cast<double>(last + 1)));
  while (k > 0 && row + step * (k - 1) >= 0) --k;
  while (k <= last && row + step * k < 0) ++k;
  return k;
}

// The last k in [-1, last] with row + step k >= 0, for step < 0 (-1: none).
inline std::int64_t last_inside(std::int64_t row, std::int64_t step, double inv_step,
                                std::int64_t last) {
  const double estimate = std::floor(-static_cast<double>(row) * inv_step);
  std::int64_t k = static_cast<std::int64_t>(std::clamp(estimate, -1.0, static_cast<double>(last)));
  while (k < last && row + step * (k + 1) >= 0) ++k;
  while (k >= 0 && row + step * k < 0) --k;
  return k;
}

// Calls span(y, x_begin, x_end) for every row of `t` inside `region` with covered pixels,
// bottom to top: exactly the pixels for_each_covered_pixel visits (tested), found per row in
// integer arithmetic instead of per pixel. A triangle is convex, so the centres of a row that
// pass all three edge tests form one run: each edge E(x) = E(x0) + step (x - x0) bounds it
// on one side (step > 0: from the left, step < 0: from the right) or not at all (step = 0).
template <class Span>
void for_each_covered_span(const TriangleSetup& t, const PixelRect& region, Span&& span) {
  const PixelRect r = intersect(t.bounds, region);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  EdgeWalk walk(t, r);
  const std::int64_t* row = walk.row;
  const std::int64_t* step_x = walk.step_x;
  double inv_step_x[3];
  for (int i = 0; i < 3; ++i) {
    inv_step_x[i] = step_x[i] != 0 ? 1.0 / static_cast<double>(step_x[i]) : 0.0;
  }
  const std::int64_t last = r.x1 - 1 - r.x0;  // the last column, counted from r.x0
  for (int y = r.y0; y < r.y1; ++y) {
    std::int64_t first = 0, final = last;  // the run [first, final], from r.x0
    for (int i = 0; i < 3 && first <= final; ++i) {
      if (step_x[i] > 0) {
        first = std::max(first, first_inside(row[i], step_x[i], inv_step_x[i], last));
      } else if (step_x[i] < 0) {
        final = std::min(final, last_inside(row[i], step_x[i], inv_step_x[i], last));
      } else if (row[i] < 0) {
        final = -1;  // an edge along the row with the row outside it
      }
    }
    if (first <= final) {
      span(y, r.x0 + static_cast<int>(first), r.x0 + static_cast<int>(final) + 1);
    }
    walk.next_row();
  }
}

}  // namespace softgl::raster
