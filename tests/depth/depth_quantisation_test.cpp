// The depth stage stores depths quantised to the buffer's steps, z = float(k / (2^bits - 1)).
// The pipeline computes it as float(k * (1 / (2^bits - 1))), a multiply in place of a
// division (draw_context.hpp, span_shading.cpp); this proves, for every k of every depth size
// softgl takes (1..24 bits), that both round to the same float.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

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

}  // namespace
}  // namespace softgl
