#pragma once
// The z-buffer algorithm (course text slides 31-32) with OpenGL's eight depth functions
// (GL 2.1 section 4.1.6): a fragment passes when func(incoming, stored) holds.
#include <cmath>

#include "softgl/draw.hpp"

namespace softgl::depth {

// The depth above which quantising to the buffer's 2^bits - 1 steps (depth_passes in
// pipeline/draw_context.hpp) gives back the very float it was given. For 24 bits the floats of
// (0.5, 1] lie 2^-24 apart, a hair closer than the steps k / (2^24 - 1), and each rounds to a
// step that rounds back to it (DepthQuantisation checks every one; 0.5 itself does not);
// floats are finer than the steps everywhere else, and for fewer bits everywhere: 1, none.
constexpr float depth_quantisation_identity_above(int depth_bits) {
  return depth_bits == 24 ? 0.5f : 1.0f;
}

// For 24 bits, the quantisation of a depth z in [0.25, 0.5) in float arithmetic alone:
// floor(z 2^24) 2^-24 + 2^-25. There the floats are multiples of 2^-25, so u = z 2^24 is a
// multiple of 1/2 and z (2^24 - 1) = u - z lies in (u - 1/2, u - 1/4]: it rounds to
// k = floor(u). The step k / (2^24 - 1) = k 2^-24 (1 + 2^-24 + 2^-48 + ...) lies above the
// float k 2^-24 by k 2^-48, in [2^-26, 2^-25): over half the floats' spacing there (2^-25)
// and under all of it, so it rounds to the float above, k 2^-24 + 2^-25. Every product and
// sum is exact. DepthQuantisation checks every such float against the double computation.
// The span loop's lanes take the same constants (quantised_depth_lanes).
inline constexpr float kQuarterDepth = 0.25f, kHalfDepth = 0.5f;
inline constexpr double k24BitDepthSteps = 16777215.0;       // 2^24 - 1
inline constexpr float k24BitScale = 16777216.0f;            // 2^24
inline constexpr float k24BitHalfStep = 1.0f / 33554432.0f;  // 2^-25
inline float quantise_24_bit_quarter_to_half(float z) {
  return std::floor(z * k24BitScale) * (1.0f / k24BitScale) + k24BitHalfStep;
}

inline bool depth_test_passes(DepthFunc func, float incoming, float stored) {
  switch (func) {
    case DepthFunc::Never:
      return false;
    case DepthFunc::Less:
      return incoming < stored;
    case DepthFunc::Equal:
      return incoming == stored;
    case DepthFunc::LessEqual:
      return incoming <= stored;
    case DepthFunc::Greater:
      return incoming > stored;
    case DepthFunc::NotEqual:
      return incoming != stored;
    case DepthFunc::GreaterEqual:
      return incoming >= stored;
    case DepthFunc::Always:
      return true;
  }
  return false;
}

// One fragment through the depth stage: with the test disabled every fragment passes and the
// buffer is left alone (GL: no depth writes without the depth test); with it enabled a
// passing fragment's depth is written when writes are on (glDepthMask).
inline bool depth_stage(const DrawState& state, float incoming, float& stored) {
  if (!state.depth_test) return true;
  if (!depth_test_passes(state.depth_func, incoming, stored)) return false;
  if (state.depth_write) stored = incoming;
  return true;
}

}  // namespace softgl::depth
