#pragma once
// Triangle setup for half-space rasterization: snapped vertices, the three edge functions in
// exact 64-bit integers, the tie-break rule, and the bounding box of candidate pixels.
#include <cstdint>

#include "core/vertex.hpp"
#include "raster/fixed_point.hpp"
#include "softgl/draw.hpp"

namespace softgl::raster {

// E_i(p) = a_i * (px - x_i) + b_i * (py - y_i) for the directed edge v_i -> v_{i+1} of the
// counter-clockwise triangle: positive on the interior side. Evaluated at pixel centres.
struct EdgeFunction {
  std::int64_t a = 0;  // y_i - y_{i+1}: the change of E per 1/256 pixel step in x
  std::int64_t b = 0;  // x_{i+1} - x_i: the change of E per 1/256 pixel step in y
  std::int64_t c = 0;  // E at the origin of the fixed-point plane
  // Tie-break (gl-rules; llvmpipe's top-left rule, which is "bottom-left" in GL's y-up
  // window): a centre exactly on a left edge (a counter-clockwise edge going down, a > 0) or a
  // bottom edge (horizontal, interior above: a == 0, b > 0) is inside; on a right or top edge
  // it is outside. Owned edges test E >= 0, the others E > 0, which for integers is
  // E + bias >= 0 with bias 0 or -1. It is as if the sample sat at (x + e, y + e^2).
  std::int64_t bias = 0;

  std::int64_t at(std::int64_t px, std::int64_t py) const { return a * px + b * py + c; }
};

// The screen-space barycentric weights as planes in float (gl-rules "Interpolation"): weight
// k — the edge function opposite vertex k over twice the area, 1 at vertex k and 0 on the
// opposite edge — at the centre of pixel (x, y) is
//   s_k = (base[k] + dy[k] * (y - y0)) + dx[k] * (x - x0),
// evaluated in that order by every path (the per-fragment one, the SIMD span loop), so that
// a pixel gets the same weights whichever path, tile or thread draws it. (x0, y0) is the
// first pixel of the bounding box: offsets from it stay small, and so do the rounding errors.
struct WeightPlanes {
  int x0 = 0, y0 = 0;
  float base[3] = {}, dx[3] = {}, dy[3] = {};

  float row_part(int k, int y) const { return base[k] + dy[k] * static_cast<float>(y - y0); }
  float at(int k, int x, int y) const {
    return row_part(k, y) + dx[k] * static_cast<float>(x - x0);
  }
};

struct TriangleSetup {
  // In counter-clockwise order; they point at the caller's window vertices, which must
  // outlive the setup (no copy of their varyings per triangle).
  const WindowVertex* vertex[3] = {};
  std::int64_t x[3], y[3];      // snapped window coordinates, 1/256 pixel
  EdgeFunction edge[3];         // edge[i] runs from vertex i to vertex i+1
  std::int64_t twice_area = 0;  // E_0 + E_1 + E_2 at any point, > 0
  PixelRect bounds;             // candidate pixels, already intersected with the clip rect
  WeightPlanes weights;
};

// Snaps the triangle, orders it counter-clockwise and builds its edge functions. Returns false
// when it covers no pixel centre for certain: zero area after snapping, or a bounding box
// outside `clip_rect`. `out` points at v0, v1 and v2 (TriangleSetup::vertex).
bool setup_triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
                    const PixelRect& clip_rect, TriangleSetup& out);
bool setup_triangle(WindowVertex&&, WindowVertex&&, WindowVertex&&, const PixelRect&,
                    TriangleSetup&) = delete;  // `out` would point at temporaries

// Screen-space barycentric weights of a covered pixel: the edge functions opposite each
// vertex (vertex 0 is opposite edge 1, ...), exact integers that sum to twice_area.
struct EdgeValues {
  std::int64_t w[3];
};

}  // namespace softgl::raster
