#pragma once
// Blending (GL 2.1 section 4.1.8, table 4.2): the incoming colour and the colour already in
// the framebuffer, each scaled by its factor and combined by the blend equation, clamped to
// [0, 1].
#include <algorithm>
#include <glm/glm.hpp>

#include "softgl/draw.hpp"

namespace softgl::output {

inline glm::vec4 blend_factor(BlendFactor f, const glm::vec4& src, const glm::vec4& dst,
                              const glm::vec4& constant) {
  switch (f) {
    case BlendFactor::Zero:
      return glm::vec4(0.0f);
    case BlendFactor::One:
      return glm::vec4(1.0f);
    case BlendFactor::SrcColor:
      return src;
    case BlendFactor::OneMinusSrcColor:
      return glm::vec4(1.0f) - src;
    case BlendFactor::DstColor:
      return dst;
    case BlendFactor::OneMinusDstColor:
      return glm::vec4(1.0f) - dst;
    case BlendFactor::SrcAlpha:
      return glm::vec4(src.a);
    case BlendFactor::OneMinusSrcAlpha:
      return glm::vec4(1.0f - src.a);
    case BlendFactor::DstAlpha:
      return glm::vec4(dst.a);
    case BlendFactor::OneMinusDstAlpha:
      return glm::vec4(1.0f - dst.a);
    case BlendFactor::SrcAlphaSaturate: {
      const float f_rgb = std::min(src.a, 1.0f - dst.a);
      return glm::vec4(f_rgb, f_rgb, f_rgb, 1.0f);
    }
    case BlendFactor::ConstantColor:
      return constant;
    case BlendFactor::OneMinusConstantColor:
      return glm::vec4(1.0f) - constant;
    case BlendFactor::ConstantAlpha:
      return glm::vec4(constant.a);
    case BlendFactor::OneMinusConstantAlpha:
      return glm::vec4(1.0f - constant.a);
  }
  return glm::vec4(1.0f);
}

// The blending state of one draw (DrawState's blend_* fields).
struct BlendState {
  BlendFactor src_factor = BlendFactor::One;
  BlendFactor dst_factor = BlendFactor::Zero;
  BlendEquation equation = BlendEquation::Add;
  glm::vec4 constant{0.0f};
};

// src: the fragment's colour, already clamped to [0, 1]; dst: the framebuffer's, in [0, 1].
inline glm::vec4 blend(const BlendState& b, const glm::vec4& src, const glm::vec4& dst) {
  glm::vec4 result;
  switch (b.equation) {
    case BlendEquation::Min:
      result = glm::min(src, dst);
      break;
    case BlendEquation::Max:
      result = glm::max(src, dst);
      break;
    default: {
      const glm::vec4 s = src * blend_factor(b.src_factor, src, dst, b.constant);
      const glm::vec4 d = dst * blend_factor(b.dst_factor, src, dst, b.constant);
      result = b.equation == BlendEquation::Add        ? s + d
               : b.equation == BlendEquation::Subtract ? s - d
                                                       : d - s;
    }
  }
  return glm::clamp(result, glm::vec4(0.0f), glm::vec4(1.0f));
}

}  // namespace softgl::output
