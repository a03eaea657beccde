#pragma once
// The z-buffer algorithm (course text slides 31-32) with OpenGL's eight depth functions
// (GL 2.1 section 4.1.6): a fragment passes when func(incoming, stored) holds.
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
