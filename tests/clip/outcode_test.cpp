// Outcodes (course text slides 7-8) extended to the 27 regions around the view volume
// -w <= x, y, z <= w.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "clip/clip.hpp"

namespace softgl::clip {
namespace {

// The bit expected for a coordinate of region index -1 (below), 0 (inside) or +1 (above).
Outcode bit_for(int region, Outcode below, Outcode above) {
  return region < 0 ? below : region > 0 ? above : Outcode{0};
}

TEST(Outcode, EachOfThe27RegionsHasItsCode) {
  const float w = 2.0f;
  int inside = 0;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        // 1.5 w away from the centre in each direction that is outside, 0.5 w inside.
        const glm::vec4 p(i != 0 ? 1.5f * w * static_cast<float>(i) : 0.5f * w,
                          j != 0 ? 1.5f * w * static_cast<float>(j) : -0.5f * w,
                          k != 0 ? 1.5f * w * static_cast<float>(k) : 0.25f * w, w);
        const Outcode expected =
            bit_for(i, kLeft, kRight) | bit_for(j, kBottom, kTop) | bit_for(k, kNear, kFar);
        EXPECT_EQ(compute_outcode(p), expected) << "region " << i << " " << j << " " << k;
        inside += expected == 0;
      }
    }
  }
  EXPECT_EQ(inside, 1);  // only the view volume itself has outcode 0
}

TEST(Outcode, TheBoundaryIsInside) {
  EXPECT_EQ(compute_outcode({2.0f, -2.0f, 2.0f, 2.0f}), 0);
  EXPECT_EQ(compute_outcode({-2.0f, 2.0f, -2.0f, 2.0f}), 0);
  EXPECT_EQ(compute_outcode({std::nextafter(2.0f, 3.0f), 0.0f, 0.0f, 2.0f}), kRight);
}

TEST(Outcode, PointsBehindTheEyeAreNeverInside) {
  // With w < 0 no x satisfies -w <= x <= w: the point is outside left or right (here both,
  // and likewise for y and z).
  EXPECT_EQ(compute_outcode({0.0f, 0.0f, 0.0f, -1.0f}),
            kLeft | kRight | kBottom | kTop | kNear | kFar);
  EXPECT_NE(compute_outcode({5.0f, -3.0f, 1.0f, -0.5f}), 0);
}

TEST(Outcode, GuardBandWidensOnlyXAndY) {
  const ClipPlanes guard{{2.0f, 3.0f}};
  const glm::vec4 p(1.5f, -2.5f, 0.0f, 1.0f);  // outside right and bottom of the view volume
  EXPECT_EQ(compute_outcode(p), kRight | kBottom);
  EXPECT_EQ(compute_outcode(p, guard), 0);
  EXPECT_EQ(compute_outcode({2.5f, 3.5f, 0.0f, 1.0f}, guard), kRight | kTop);
  EXPECT_EQ(compute_outcode({0.0f, 0.0f, 1.5f, 1.0f}, guard), kFar);  // z keeps the real planes
  EXPECT_EQ(compute_outcode(p, ClipPlanes{}), compute_outcode(p));
}

// The SIMD loops write and read a vertex's codes as one 32-bit word (clip.hpp): the bytes
// in field order, then valid at bit 24 and windowed at bit 25.
TEST(Outcode, VertexCodesAreOneWordWithTheFlagsInTheFourthByte) {
  const auto word_of = [](const VertexCodes& c) {
    std::uint32_t word = 0;
    std::memcpy(&word, &c, sizeof word);
    return word;
  };
  VertexCodes c;
  c.view_volume = 0x12;
  c.guard_band = 0x34;
  c.user = 0x56;
  EXPECT_EQ(word_of(c), 0x00563412u | kCodesValidBit);  // valid by default, not windowed
  c.windowed = true;
  EXPECT_EQ(word_of(c), 0x00563412u | kCodesValidBit | kCodesWindowedBit);
  c.valid = false;
  EXPECT_EQ(word_of(c), 0x00563412u | kCodesWindowedBit);
  VertexCodes from_word;
  const std::uint32_t word = 0x00ABCDEFu | kCodesValidBit;
  std::memcpy(static_cast<void*>(&from_word), &word, sizeof word);
  EXPECT_EQ(from_word.view_volume, 0xEF);
  EXPECT_EQ(from_word.guard_band, 0xCD);
  EXPECT_EQ(from_word.user, 0xAB);
  EXPECT_TRUE(from_word.valid);
  EXPECT_FALSE(from_word.windowed);
}

}  // namespace
}  // namespace softgl::clip
