#pragma once
// The textbook path for triangles: the course text's scanline fill with its edge table and
// active edge table (slides 22-28, textbook/scanline_fill.hpp) finds the covered pixels of a
// set-up triangle instead of the half-space edge tests. Both sample the same pixel centres of
// the same snapped vertices under the same tie rule, so both give the same pixels; the values
// handed on per pixel are the exact edge functions either way, so colour and depth agree too.
#include "raster/triangle_raster.hpp"
#include "textbook/scanline_fill.hpp"

namespace softgl::raster {

template <class Visit>
void for_each_covered_pixel_scanline(const TriangleSetup& t, const PixelRect& region,
                                     textbook::ScanlineFiller& filler, Visit&& visit) {
  const PixelRect r = intersect(t.bounds, region);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  const textbook::FixedPoint contour[3] = {{t.x[0], t.y[0]}, {t.x[1], t.y[1]}, {t.x[2], t.y[2]}};
  filler.fill(
      contour, kHalfPixel, textbook::ScanRect{r.x0, r.y0, r.x1, r.y1},
      [&](int y, int x_begin, int x_end) {
        const std::int64_t py = pixel_center_fixed(y);
        for (int x = x_begin; x < x_end; ++x) {
          const std::int64_t px = pixel_center_fixed(x);
          visit(x, y,
                EdgeValues{{t.edge[1].at(px, py), t.edge[2].at(px, py), t.edge[0].at(px, py)}});
        }
      });
}

// The runs themselves, span(y, x_begin, x_end), as the fill finds them.
template <class Span>
void for_each_covered_span_scanline(const TriangleSetup& t, const PixelRect& region,
                                    textbook::ScanlineFiller& filler, Span&& span) {
  const PixelRect r = intersect(t.bounds, region);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  const textbook::FixedPoint contour[3] = {{t.x[0], t.y[0]}, {t.x[1], t.y[1]}, {t.x[2], t.y[2]}};
  filler.fill(contour, kHalfPixel, textbook::ScanRect{r.x0, r.y0, r.x1, r.y1}, span);
}

}  // namespace softgl::raster
