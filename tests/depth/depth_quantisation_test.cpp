// The depth stage stores depths quantised to the buffer's steps, z = float(k / (2^bits - 1)).
// The pipeline computes it as float(k * (1 / (2^bits - 1))), a multiply in place of a
// division (draw_context.hpp, span_shading.cpp); this proves, for every k of every depth size
// softgl takes (1..24 bits), that both round to the same float.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "depth/depth_test.hpp"

namespace softgl {
namespace {

TEST(DepthQuantisation, MultiplyingByTheReciprocalRoundsLikeDividingForEveryStep) {
  for (int bits = 1; bits <= 24; ++bits) {
    const double steps = std::ldexp(1.0, bits) - 1.0;
    const double step = 1.0 / steps;
    std::uint64_t different = 0;
    for (std::uint32_t k = 0; k <= static_cast<std::uint32_t>(steps); ++k) {
      const double v = static_cast<double>(k);
      different += static_cast<float>(v / steps) != static_cast<float>(v * step);
    }
    EXPECT_EQ(different, 0u) << bits << " bits";
  }
}

// depth_passes' quantisation of a clamped depth (pipeline/draw_context.hpp).
float quantised(float z, double steps) {
  constexpr double kRound = 4503599627370496.0;  // 2^52
  const double k = (static_cast<double>(z) * steps + kRound) - kRound;
  return static_cast<float>(k * (1.0 / steps));
}

// The span loop returns depths above depth_quantisation_identity_above unquantised: every
// float above it must quantise to itself, for every depth size.
TEST(DepthQuantisation, DepthsAboveTheIdentityBoundQuantiseToThemselves) {
  for (int bits = 1; bits <= 24; ++bits) {
    const double steps = std::ldexp(1.0, bits) - 1.0;
    const float bound = depth::depth_quantisation_identity_above(bits);
    std::uint64_t changed = 0, checked = 0;
    for (float z = 1.0f; z > bound; z = std::nextafter(z, 0.0f), ++checked) {
      changed += quantised(z, steps) != z;
    }
    EXPECT_EQ(changed, 0u) << bits << " bits";
    if (bits == 24) {
      EXPECT_EQ(checked, std::uint64_t{1} << 23);  // all of (0.5, 1]
    }
  }
  // The bound is the lowest there is: 0.5 itself moves to the step above it.
  EXPECT_NE(quantised(0.5f, std::ldexp(1.0, 24) - 1.0), 0.5f);
}

// The span loop's lanes quantise 24-bit depths of [0.25, 0.5) in float arithmetic alone
// (depth::quantise_24_bit_quarter_to_half): every one of those floats, against the double
// computation.
TEST(DepthQuantisation, QuarterToHalfInFloatsIsTheDoubleQuantisationForEvery24BitDepth) {
  const double steps = std::ldexp(1.0, 24) - 1.0;
  std::uint64_t different = 0, checked = 0;
  for (float z = depth::kQuarterDepth; z < depth::kHalfDepth;
       z = std::nextafter(z, 1.0f), ++checked) {
    different += depth::quantise_24_bit_quarter_to_half(z) != quantised(z, steps);
  }
  EXPECT_EQ(different, 0u);
  EXPECT_EQ(checked, std::uint64_t{1} << 23);  // all of [0.25, 0.5)
  // Below and at the ends it is not the quantisation: the lanes keep to the range.
  EXPECT_NE(depth::quantise_24_bit_quarter_to_half(0.5f), quantised(0.5f, steps));
  const float below = std::nextafter(0.25f, 0.0f);
  EXPECT_NE(depth::quantise_24_bit_quarter_to_half(below), quantised(below, steps));
}

}  // namespace
}  // namespace softgl
