// The scanline fill as the pipeline will use it (s = 128, GL's pixel centres) gives exactly
// the pixels of the half-space rasterizer (raster/triangle_setup.cpp) for every triangle, and
// a mesh filled triangle by triangle covers each pixel exactly once.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "raster/triangle_raster.hpp"
#include "textbook/fill_test_reference.hpp"
#include "textbook/scanline_fill.hpp"

namespace softgl::textbook {
namespace {

using test::PixelSet;

// A window vertex at exactly the fixed-point position (k / 256 is exact in float here), so
// setup_triangle's snapping returns the same integers.
WindowVertex window_vertex(const FixedPoint& p) {
  WindowVertex v;
  v.xy = {static_cast<float>(p.x) / 256.0f, static_cast<float>(p.y) / 256.0f};
  return v;
}

PixelSet half_space(const FixedPoint (&t)[3], const PixelRect& clip) {
  PixelSet pixels;
  raster::TriangleSetup setup;
  const WindowVertex v0 = window_vertex(t[0]), v1 = window_vertex(t[1]), v2 = window_vertex(t[2]);
  if (!raster::setup_triangle(v0, v1, v2, clip, setup)) {
    return pixels;
  }
  raster::for_each_covered_pixel(setup, clip, [&](int x, int y, const raster::EdgeValues&) {
    pixels.insert({x, y});
  });
  return pixels;
}

PixelSet scanline(ScanlineFiller& filler, const FixedPoint (&t)[3], const PixelRect& clip) {
  PixelSet pixels;
  filler.fill(t, raster::kHalfPixel, ScanRect{clip.x0, clip.y0, clip.x1, clip.y1},
              [&](int y, int x_begin, int x_end) {
                for (int x = x_begin; x < x_end; ++x) pixels.insert({x, y});
              });
  return pixels;
}

TEST(ScanlineVsHalfSpace, SamePixelsForRandomTriangles) {
  const test::Snap snaps[] = {test::Snap::Subpixel, test::Snap::SamplePoints, test::Snap::Scanlines,
                              test::Snap::HalfPixels};
  test::PolygonGenerator gen{std::mt19937(5), raster::kHalfPixel};
  ScanlineFiller filler;  // reused, as the pipeline will
  int nonempty = 0, total = 0;
  for (test::Snap snap : snaps) {
    gen.snap = snap;
    for (int i = 0; i < 2500; ++i) {
      // Small triangles (a few pixels, many ties and degenerate ones) and large ones, some
      // reaching beyond the clip rectangle.
      const double size = i % 2 ? 4.0 : 40.0;
      const FixedPoint base = gen.point(-5, 30);
      const FixedPoint t[3] = {
          base,
          {base.x + gen.coordinate(-size, size, false), base.y + gen.coordinate(-size, size, true)},
          {base.x + gen.coordinate(-size, size, false),
           base.y + gen.coordinate(-size, size, true)}};
      const PixelRect clip = i % 3 ? PixelRect{-64, -64, 96, 96} : PixelRect{2, 1, 23, 19};
      const PixelSet expected = half_space(t, clip);
      ASSERT_EQ(scanline(filler, t, clip), expected)
          << "triangle (" << t[0].x << "," << t[0].y << ") (" << t[1].x << "," << t[1].y << ") ("
          << t[2].x << "," << t[2].y << ") /256";
      nonempty += !expected.empty();
      ++total;
    }
  }
  EXPECT_GT(nonempty, total / 2);
}

TEST(ScanlineVsHalfSpace, ATriangulatedGridCoversEveryPixelOnce) {
  // A 12 x 12 grid of cells over [0, 48)^2 pixels, inner vertices jittered by up to 1.5 px
  // (some onto pixel centres), each cell split into two triangles along alternating
  // diagonals: every pixel of the square is filled exactly once.
  constexpr int kCells = 12, kCell = 4 * 256;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> jitter(-384, 384);
  FixedPoint grid[kCells + 1][kCells + 1];
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      const bool border = i == 0 || j == 0 || i == kCells || j == kCells;
      FixedPoint p{i * kCell, j * kCell};
      if (!border) {
        p.x += jitter(rng), p.y += jitter(rng);
        if ((i + j) % 5 == 0) p = {(p.x >> 8) * 256 + 128, (p.y >> 8) * 256 + 128};
      }
      grid[j][i] = p;
    }
  }
  std::map<std::pair<int, int>, int> hits;
  ScanlineFiller filler;
  const auto draw = [&](const FixedPoint& a, const FixedPoint& b, const FixedPoint& c) {
    const FixedPoint t[3] = {a, b, c};
    filler.fill(t, 128, ScanRect{}, [&](int y, int x_begin, int x_end) {
      for (int x = x_begin; x < x_end; ++x) ++hits[{x, y}];
    });
  };
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const FixedPoint &p00 = grid[j][i], &p10 = grid[j][i + 1], &p01 = grid[j + 1][i],
                       &p11 = grid[j + 1][i + 1];
      if ((i + j) % 2) {
        draw(p00, p10, p11), draw(p00, p11, p01);
      } else {
        draw(p00, p10, p01), draw(p10, p11, p01);
      }
    }
  }
  EXPECT_EQ(hits.size(), 48u * 48u);
  for (const auto& [pixel, n] : hits) {
    EXPECT_EQ(n, 1) << pixel.first << "," << pixel.second;
    EXPECT_TRUE(pixel.first >= 0 && pixel.first < 48 && pixel.second >= 0 && pixel.second < 48);
  }
}

}  // namespace
}  // namespace softgl::textbook
