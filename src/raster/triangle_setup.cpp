// Half-space triangle setup (Pineda's edge functions) in exact integer arithmetic; see
// raster/fixed_point.hpp for why 64 bits always suffice.
#include "raster/triangle_setup.hpp"

#include <algorithm>
#include <utility>

namespace softgl::raster {

bool setup_triangle(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
                    const PixelRect& clip_rect, TriangleSetup& out) {
  out.vertex[0] = &v0;
  out.vertex[1] = &v1;
  out.vertex[2] = &v2;
  for (int i = 0; i < 3; ++i) {
    snap_to_subpixel(out.vertex[i]->xy, out.x[i], out.y[i]);
  }
  std::int64_t area =
      (out.x[1] - out.x[0]) * (out.y[2] - out.y[0]) - (out.y[1] - out.y[0]) * (out.x[2] - out.x[0]);
  if (area == 0) return false;  // degenerate after snapping: no centre is strictly inside
  if (area < 0) {               // make it counter-clockwise; facing was decided before
    std::swap(out.vertex[1], out.vertex[2]);
    std::swap(out.x[1], out.x[2]);
    std::swap(out.y[1], out.y[2]);
    area = -area;
  }
  out.twice_area = area;

  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    EdgeFunction& e = out.edge[i];
    e.a = out.y[i] - out.y[j];
    e.b = out.x[j] - out.x[i];
    e.c = -(e.a * out.x[i] + e.b * out.y[i]);
    const bool owns_centres_on_it = e.a > 0 || (e.a == 0 && e.b > 0);  // left or bottom edge
    e.bias = owns_centres_on_it ? 0 : -1;
  }

  // Candidate pixels: those whose centre (i + 1/2) lies within the snapped bounding box.
  const std::int64_t min_x = std::min({out.x[0], out.x[1], out.x[2]});
  const std::int64_t max_x = std::max({out.x[0], out.x[1], out.x[2]});
  const std::int64_t min_y = std::min({out.y[0], out.y[1], out.y[2]});
  const std::int64_t max_y = std::max({out.y[0], out.y[1], out.y[2]});
  const std::int64_t x0 = ceil_subpixels_to_pixels(min_x - kHalfPixel);
  const std::int64_t x1 = floor_subpixels_to_pixels(max_x - kHalfPixel) + 1;
  const std::int64_t y0 = ceil_subpixels_to_pixels(min_y - kHalfPixel);
  const std::int64_t y1 = floor_subpixels_to_pixels(max_y - kHalfPixel) + 1;
  out.bounds.x0 = static_cast<int>(std::max<std::int64_t>(x0, clip_rect.x0));
  out.bounds.x1 = static_cast<int>(std::min<std::int64_t>(x1, clip_rect.x1));
  out.bounds.y0 = static_cast<int>(std::max<std::int64_t>(y0, clip_rect.y0));
  out.bounds.y1 = static_cast<int>(std::min<std::int64_t>(y1, clip_rect.y1));
  if (out.bounds.x0 >= out.bounds.x1 || out.bounds.y0 >= out.bounds.y1) return false;

  // The weight planes: the exact edge functions at the first pixel and their steps per pixel,
  // over twice the area in double, rounded once to float.
  WeightPlanes& w = out.weights;
  w.x0 = out.bounds.x0;
  w.y0 = out.bounds.y0;
  const double inv_twice_area = 1.0 / static_cast<double>(area);
  const std::int64_t px = pixel_center_fixed(w.x0), py = pixel_center_fixed(w.y0);
  for (int k = 0; k < 3; ++k) {
    const EdgeFunction& e = out.edge[(k + 1) % 3];  // the edge opposite vertex k
    w.base[k] = static_cast<float>(static_cast<double>(e.at(px, py)) * inv_twice_area);
    w.dx[k] = static_cast<float>(static_cast<double>(e.a * kSubpixelScale) * inv_twice_area);
    w.dy[k] = static_cast<float>(static_cast<double>(e.b * kSubpixelScale) * inv_twice_area);
  }
  return true;
}

}  // namespace softgl::raster
