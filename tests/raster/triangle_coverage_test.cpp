// Coverage of the half-space rasterizer: exact pixel sets, the tie-break rule, and the
// watertightness property (every pixel of a fan's disc hit exactly once).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>

#include "raster/triangle_raster.hpp"

namespace softgl::raster {
namespace {

using PixelSet = std::set<std::pair<int, int>>;
const PixelRect kEverywhere{-4096, -4096, 4096, 4096};

WindowVertex at(float x, float y) {
  WindowVertex v;
  v.xy = {x, y};
  return v;
}

PixelSet cover(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
               const PixelRect& region = kEverywhere) {
  PixelSet pixels;
  TriangleSetup t;
  if (!setup_triangle(a, b, c, region, t)) return pixels;
  for_each_covered_pixel(t, region, [&](int x, int y, const EdgeValues&) {
    pixels.insert({x, y});
  });
  return pixels;
}

TEST(TriangleCoverage, SquareWithCornersOnPixelCentresOwnsLeftAndBottomEdgesOnly) {
  // Two triangles of the square with corners at the centres of pixels (0,0) and (4,4). Centres
  // on the left (x = 0.5) and bottom (y = 0.5) edges belong to it, those on the right and top
  // edges do not (gl-rules: llvmpipe's rule in GL's y-up window): exactly pixels 0..3 x 0..3.
  PixelSet both = cover(at(0.5f, 0.5f), at(4.5f, 0.5f), at(4.5f, 4.5f));
  PixelSet upper = cover(at(0.5f, 0.5f), at(4.5f, 4.5f), at(0.5f, 4.5f));
  for (const auto& p : upper) EXPECT_TRUE(both.insert(p).second) << "pixel hit twice";
  PixelSet expected;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) expected.insert({x, y});
  EXPECT_EQ(both, expected);
}

TEST(TriangleCoverage, WindingDoesNotChangeCoverage) {
  const WindowVertex a = at(1.3f, 0.7f), b = at(9.1f, 3.2f), c = at(4.4f, 8.8f);
  EXPECT_EQ(cover(a, b, c), cover(a, c, b));
  EXPECT_EQ(cover(a, b, c), cover(c, a, b));
  EXPECT_FALSE(cover(a, b, c).empty());
}

TEST(TriangleCoverage, CentresStrictlyInsideAreCoveredAndOutsideAreNot) {
  // Compare against an independent double-precision inside test away from the edges.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(0.0f, 40.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const WindowVertex v[3] = {at(coord(rng), coord(rng)), at(coord(rng), coord(rng)),
                               at(coord(rng), coord(rng))};
    const PixelSet pixels = cover(v[0], v[1], v[2]);
    for (int y = -1; y < 42; ++y) {
      for (int x = -1; x < 42; ++x) {
        double e[3];
        for (int i = 0; i < 3; ++i) {
          const auto& p = v[i].xy;
          const auto& q = v[(i + 1) % 3].xy;
          e[i] = (double(q.x) - p.x) * (y + 0.5 - p.y) - (double(q.y) - p.y) * (x + 0.5 - p.x);
        }
        const double margin = 0.05 * 40.0;  // well clear of snapping (1/256 px) effects
        const bool inside = (e[0] > margin && e[1] > margin && e[2] > margin) ||
                            (e[0] < -margin && e[1] < -margin && e[2] < -margin);
        const bool outside =
            (std::min({e[0], e[1], e[2]}) < -margin && std::max({e[0], e[1], e[2]}) > margin);
        if (inside) {
          EXPECT_TRUE(pixels.count({x, y})) << "missed " << x << "," << y;
        }
        if (outside) {
          EXPECT_FALSE(pixels.count({x, y})) << "extra " << x << "," << y;
        }
      }
    }
  }
}

// A fan of triangles around a centre covers every pixel of its polygon exactly once: the
// shared edges are neither cracked nor doubled, whatever the sub-pixel positions.
void expect_fan_is_watertight(glm::vec2 center, float radius, int segments, float phase,
                              bool snap_to_centres) {
  std::map<std::pair<int, int>, int> hits;
  std::vector<glm::vec2> rim;
  for (int i = 0; i < segments; ++i) {
    const float angle = phase + 6.2831853f * static_cast<float>(i) / static_cast<float>(segments);
    glm::vec2 p = center + radius * glm::vec2(std::cos(angle), std::sin(angle));
    if (snap_to_centres) p = glm::floor(p) + 0.5f;  // vertices exactly on pixel centres: ties
    rim.push_back(p);
  }
  for (int i = 0; i < segments; ++i) {
    for (const auto& px : cover(at(center.x, center.y), at(rim[i].x, rim[i].y),
                                at(rim[(i + 1) % segments].x, rim[(i + 1) % segments].y))) {
      ++hits[px];
    }
  }
  for (const auto& [pixel, count] : hits) {
    EXPECT_EQ(count, 1) << "pixel " << pixel.first << "," << pixel.second;
  }
  // Every pixel whose centre is well inside the polygon is hit.
  const int r = static_cast<int>(radius);
  for (int y = -r; y <= r; ++y) {
    for (int x = -r; x <= r; ++x) {
      const glm::vec2 c(std::floor(center.x) + x + 0.5f, std::floor(center.y) + y + 0.5f);
      if (glm::length(c - center) < radius * std::cos(3.14159265f / segments) - 1.5f) {
        EXPECT_EQ(
            hits.count({static_cast<int>(std::floor(c.x)), static_cast<int>(std::floor(c.y))}), 1u);
      }
    }
  }
}

TEST(TriangleCoverage, FanAroundPixelCentreIsWatertight) {
  expect_fan_is_watertight({50.5f, 50.5f}, 30.0f, 16, 0.0f, false);
  expect_fan_is_watertight({50.5f, 50.5f}, 30.0f, 16, 0.0f, true);
  expect_fan_is_watertight({50.5f, 50.5f}, 25.0f, 8, 0.0f, true);  // axis-aligned edges
}

TEST(TriangleCoverage, FanAroundArbitraryPointIsWatertight) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 50; ++trial) {
    const glm::vec2 center(60.0f + 10.0f * unit(rng), 60.0f + 10.0f * unit(rng));
    expect_fan_is_watertight(center, 5.0f + 40.0f * unit(rng), 3 + trial % 29, unit(rng) * 6.28f,
                             trial % 2 == 0);
  }
}

TEST(TriangleCoverage, WholePixelTranslationTranslatesCoverage) {
  const PixelSet base = cover(at(2.25f, 1.5f), at(17.5f, 6.0f), at(7.0f, 13.5f));
  for (const auto& [dx, dy] :
       {std::pair{1, 0}, std::pair{0, 1}, std::pair{-7, 13}, std::pair{100, -50}}) {
    PixelSet moved;
    for (const auto& [x, y] : base) moved.insert({x + dx, y + dy});
    EXPECT_EQ(moved, cover(at(2.25f + dx, 1.5f + dy), at(17.5f + dx, 6.0f + dy),
                           at(7.0f + dx, 13.5f + dy)));
  }
}

TEST(TriangleCoverage, RegionsPartitionTheCoverage) {
  // Tiles may split a triangle anywhere: the union of four quadrants is the whole coverage.
  const WindowVertex a = at(3.3f, 2.1f), b = at(60.2f, 20.7f), c = at(20.5f, 55.5f);
  const PixelSet whole = cover(a, b, c);
  PixelSet parts;
  for (const PixelRect& r : {PixelRect{0, 0, 32, 32}, PixelRect{32, 0, 64, 32},
                             PixelRect{0, 32, 32, 64}, PixelRect{32, 32, 64, 64}}) {
    for (const auto& p : cover(a, b, c, r)) EXPECT_TRUE(parts.insert(p).second);
  }
  EXPECT_EQ(parts, whole);
}

TEST(TriangleCoverage, DegenerateAndTinyTriangles) {
  EXPECT_TRUE(cover(at(1, 1), at(5, 5), at(9, 9)).empty());                     // collinear
  EXPECT_TRUE(cover(at(1, 1), at(1, 1), at(1, 1)).empty());                     // a point
  EXPECT_TRUE(cover(at(1.6f, 1.6f), at(1.9f, 1.6f), at(1.6f, 1.9f)).empty());   // misses the centre
  EXPECT_EQ(cover(at(1.4f, 1.4f), at(1.7f, 1.4f), at(1.4f, 1.7f)).size(), 1u);  // holds it
}

TEST(TriangleCoverage, EdgeValuesAreBarycentricWeights) {
  TriangleSetup t;
  const WindowVertex a = at(0, 0), b = at(64, 0), c = at(0, 64);
  ASSERT_TRUE(setup_triangle(a, b, c, kEverywhere, t));
  for_each_covered_pixel(t, kEverywhere, [&](int x, int y, const EdgeValues& e) {
    EXPECT_EQ(e.w[0] + e.w[1] + e.w[2], t.twice_area);
    const double px = x + 0.5, py = y + 0.5;
    // For this triangle the weights of vertices 1 and 2 are x/64 and y/64.
    EXPECT_NEAR(double(e.w[1]) / double(t.twice_area), px / 64.0, 1e-12);
    EXPECT_NEAR(double(e.w[2]) / double(t.twice_area), py / 64.0, 1e-12);
  });
}

}  // namespace
}  // namespace softgl::raster

namespace softgl::raster {
namespace {

// The row runs of for_each_covered_span are exactly the pixels of for_each_covered_pixel:
// random triangles of every size (slivers, huge ones reaching far beyond the region, ones on
// pixel centres where the tie rule decides, ones reaching the setup's coordinate limit), inside
// random regions (tiles) that cut them.
TEST(TriangleCoverage, SpansAreExactlyThePixelsTheEdgeTestsCover) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> small(0.0f, 24.0f), huge(-3000.0f, 3000.0f);
  // Up to half of kMaxWindowCoordinate: edge values near 2^60, steps near 2^37, where the
  // row-to-row quotients of the runs must stay exact.
  std::uniform_real_distribution<float> extreme(-1048576.0f, 1048576.0f);
  std::uniform_int_distribution<int> corner(-8, 30), on_centre(0, 20);
  int compared = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    WindowVertex v[3];
    for (auto& p : v) {
      const int kind = trial % 4;
      if (kind == 0) p = at(small(rng), small(rng));
      if (kind == 1) p = at(huge(rng), huge(rng));
      if (kind == 2) p = at(on_centre(rng) + 0.5f, on_centre(rng) + 0.5f);
      if (kind == 3) p = at(extreme(rng), extreme(rng));
    }
    const int x0 = corner(rng), y0 = corner(rng);
    const PixelRect region{x0, y0, x0 + 1 + on_centre(rng), y0 + 1 + on_centre(rng)};
    TriangleSetup t;
    if (!setup_triangle(v[0], v[1], v[2], region, t)) continue;
    PixelSet by_pixel, by_span;
    for_each_covered_pixel(t, region, [&](int x, int y, const EdgeValues&) {
      by_pixel.insert({x, y});
    });
    int last_row = -1 << 30;
    for_each_covered_span(t, region, [&](int y, int x_begin, int x_end) {
      EXPECT_GT(y, last_row) << "one run per row, bottom to top";
      last_row = y;
      EXPECT_LT(x_begin, x_end);
      for (int x = x_begin; x < x_end; ++x) by_span.insert({x, y});
    });
    ASSERT_EQ(by_span, by_pixel) << "trial " << trial;
    compared += !by_pixel.empty();
  }
  EXPECT_GT(compared, 500);  // a fifth or more of the trials cover pixels of their region
}

}  // namespace
}  // namespace softgl::raster
