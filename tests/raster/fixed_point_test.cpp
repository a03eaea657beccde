// The snapping of window coordinates to the 1/256-pixel grid: the same integers as
// std::llround(x * 256) (one coordinate, or a position's two at once), on every float of a
// wide range around the grid's ties; the shifts that take subpixels to whole pixels, against
// the division.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "raster/fixed_point.hpp"

namespace softgl::raster {
namespace {

std::int64_t reference_snap(float x) {
  return std::llround(static_cast<double>(x) * static_cast<double>(kSubpixelScale));
}

// The pair form (a window position's x and y at once) of both coordinates.
void expect_pair_snaps_as_llround(float x, float y) {
  std::int64_t sx = 0, sy = 0;
  snap_to_subpixel(glm::vec2(x, y), sx, sy);
  ASSERT_EQ(sx, reference_snap(x)) << x;
  ASSERT_EQ(sy, reference_snap(y)) << y;
}

TEST(SnapToSubpixel, TiesAndTheirNeighboursRoundAsLlround) {
  // Every tie k/256 + 1/512 for |k| up to 2^16 at a few magnitudes, and the floats either
  // side of it: a floor(x + 1/2) that rounded ties towards +inf or lost the sign would fail.
  for (const std::int64_t scale : {std::int64_t{1}, std::int64_t{1} << 10, std::int64_t{1} << 13}) {
    for (std::int64_t k = -65536; k <= 65536; ++k) {
      const float tie = static_cast<float>((static_cast<double>(k * scale) + 0.5) / 256.0);
      for (const float x : {tie, std::nextafter(tie, -INFINITY), std::nextafter(tie, INFINITY)}) {
        ASSERT_EQ(snap_to_subpixel(x), reference_snap(x)) << x;
        expect_pair_snaps_as_llround(x, -x);
        expect_pair_snaps_as_llround(-x, x);
      }
    }
  }
}

TEST(SnapToSubpixel, RandomCoordinatesUpToTheSetupLimitRoundAsLlround) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> wide(-kMaxWindowCoordinate, kMaxWindowCoordinate);
  std::uniform_real_distribution<float> narrow(-4.0f, 4.0f);
  for (int i = 0; i < 2000000; ++i) {
    const float x = i % 2 == 0 ? wide(rng) : narrow(rng);
    ASSERT_EQ(snap_to_subpixel(x), reference_snap(x)) << x;
    expect_pair_snaps_as_llround(x, i % 3 == 0 ? -x : narrow(rng));
  }
  for (const float x : {0.0f, -0.0f, 1e-30f, -1e-30f, kMaxWindowCoordinate, -kMaxWindowCoordinate,
                        0.5f / 256.0f, -0.5f / 256.0f}) {
    EXPECT_EQ(snap_to_subpixel(x), reference_snap(x)) << x;
    expect_pair_snaps_as_llround(x, x);
  }
}

TEST(SubpixelsToPixels, ShiftsAreTheFloorAndCeilingOfTheDivision) {
  // Around zero and multiples of 256 on both sides, and up to the setup's range (2^30): a
  // logical shift, or a truncating division, would fail on the negative ones.
  std::vector<std::int64_t> values;
  for (std::int64_t a = -1000; a <= 1000; ++a) values.push_back(a);
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<std::int64_t> wide(-(std::int64_t{1} << 30), std::int64_t{1} << 30);
  for (int i = 0; i < 100000; ++i) values.push_back(wide(rng));
  for (const std::int64_t a : values) {
    ASSERT_EQ(floor_subpixels_to_pixels(a), floor_div(a, kSubpixelScale)) << a;
    ASSERT_EQ(ceil_subpixels_to_pixels(a), -floor_div(-a, kSubpixelScale)) << a;
    ASSERT_LE(ceil_subpixels_to_pixels(a) * kSubpixelScale - a, kSubpixelScale - 1) << a;
    ASSERT_GE(ceil_subpixels_to_pixels(a) * kSubpixelScale, a) << a;
  }
}

}  // namespace
}  // namespace softgl::raster
