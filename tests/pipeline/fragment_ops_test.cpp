// The per-fragment operations beyond the depth test: alpha test, blending, polygon offset,
// wide lines (GL 2.1 sections 3.4.2, 3.5.5, 4.1.4, 4.1.8).
#include <gtest/gtest.h>

#include "draw_helpers.hpp"
#include "output/blend.hpp"

namespace softgl {
namespace {

using test::draw_vertices;
using test::ndc_state;
using test::Vertices;

Vertices full_quad(const glm::vec4& color, float z = 0.0f) {
  Vertices v;
  v.positions = {{-1, -1, z, 1}, {1, -1, z, 1}, {1, 1, z, 1}, {-1, 1, z, 1}};
  v.colors.assign(4, color);
  return v;
}

glm::vec4 blend(BlendFactor src_factor, BlendFactor dst_factor, const glm::vec4& src,
                const glm::vec4& dst) {
  return output::blend({src_factor, dst_factor}, src, dst);
}

TEST(FragmentOps, BlendFactorsFollowTable42) {
  const glm::vec4 src(0.8f, 0.4f, 0.2f, 0.25f), dst(0.2f, 0.6f, 1.0f, 0.5f);
  const glm::vec4 over = blend(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, src, dst);
  for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(over[c], src[c] * 0.25f + dst[c] * 0.75f);
  const glm::vec4 add = blend(BlendFactor::One, BlendFactor::One, src, dst);
  EXPECT_FLOAT_EQ(add.b, 1.0f);  // clamped
  const glm::vec4 mul = blend(BlendFactor::DstColor, BlendFactor::Zero, src, dst);
  EXPECT_FLOAT_EQ(mul.g, 0.4f * 0.6f);
  const glm::vec4 sat = blend(BlendFactor::SrcAlphaSaturate, BlendFactor::Zero, src, dst);
  EXPECT_FLOAT_EQ(sat.r, 0.8f * 0.25f);  // min(As, 1 - Ad) = min(0.25, 0.5)
  EXPECT_FLOAT_EQ(sat.a, 0.25f);         // alpha factor 1
  const glm::vec4 inv =
      blend(BlendFactor::OneMinusDstAlpha, BlendFactor::OneMinusSrcColor, src, dst);
  EXPECT_FLOAT_EQ(inv.r, 0.8f * 0.5f + 0.2f * 0.2f);
}

TEST(FragmentOps, ConstantFactorsAndEquations) {
  const glm::vec4 src(0.8f, 0.4f, 0.2f, 0.25f), dst(0.2f, 0.6f, 1.0f, 0.5f);
  const glm::vec4 constant(0.5f, 0.25f, 1.0f, 0.75f);
  using output::BlendState;
  const glm::vec4 cc =
      output::blend(BlendState{BlendFactor::ConstantColor, BlendFactor::OneMinusConstantAlpha,
                               BlendEquation::Add, constant},
                    src, dst);
  for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(cc[c], src[c] * constant[c] + dst[c] * 0.25f);
  const glm::vec4 sub = output::blend(
      BlendState{BlendFactor::One, BlendFactor::ConstantAlpha, BlendEquation::Subtract, constant},
      src, dst);
  EXPECT_FLOAT_EQ(sub.r, 0.8f - 0.2f * 0.75f);
  EXPECT_FLOAT_EQ(sub.b, 0.0f);  // 0.2 - 0.75 clamps to 0
  const glm::vec4 rev = output::blend(
      BlendState{BlendFactor::One, BlendFactor::One, BlendEquation::ReverseSubtract}, src, dst);
  EXPECT_FLOAT_EQ(rev.g, 0.6f - 0.4f);
  EXPECT_FLOAT_EQ(rev.r, 0.0f);
  // Min and Max ignore the factors (GL 2.1 section 4.1.8).
  const glm::vec4 lo =
      output::blend(BlendState{BlendFactor::Zero, BlendFactor::Zero, BlendEquation::Min}, src, dst);
  const glm::vec4 hi =
      output::blend(BlendState{BlendFactor::Zero, BlendFactor::Zero, BlendEquation::Max}, src, dst);
  for (int c = 0; c < 4; ++c) {
    EXPECT_FLOAT_EQ(lo[c], std::min(src[c], dst[c]));
    EXPECT_FLOAT_EQ(hi[c], std::max(src[c], dst[c]));
  }
}

TEST(FragmentOps, BlendingThroughThePipeline) {
  Framebuffer fb(4, 4);
  fb.clear_color({0.0f, 0.0f, 1.0f, 1.0f});
  DrawState s = ndc_state(fb);
  s.blend = true;
  s.blend_src = BlendFactor::SrcAlpha;
  s.blend_dst = BlendFactor::OneMinusSrcAlpha;
  draw_vertices(fb, s, PrimitiveType::Quads, full_quad({1.0f, 0.0f, 0.0f, 0.5f}));
  EXPECT_EQ(fb.rgba(1, 1), glm::u8vec4(128, 0, 128, 191));  // a: 0.5*0.5 + 1*0.5 = 0.75
}

TEST(FragmentOps, AlphaTestDiscardsBeforeTheDepthTestWrites) {
  Framebuffer fb(8, 4);
  fb.clear_color({0, 0, 0, 1});
  fb.clear_depth();
  DrawState s = ndc_state(fb);
  s.depth_test = true;
  s.alpha_test = true;
  s.alpha_func = DepthFunc::Greater;
  s.alpha_ref = 0.5f;
  // Alpha runs 0 at the left to 1 at the right: only the right half passes.
  Vertices v = full_quad({1, 1, 1, 1}, -0.5f);
  v.colors = {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}};
  draw_vertices(fb, s, PrimitiveType::Quads, v);
  EXPECT_EQ(fb.rgba(1, 2).r, 0);
  EXPECT_EQ(fb.depth(1, 2), 1.0f);  // discarded fragments write no depth
  EXPECT_EQ(fb.rgba(6, 2).r, 255);
  EXPECT_LT(fb.depth(6, 2), 1.0f);
}

TEST(FragmentOps, PolygonOffsetPushesCoplanarGeometryBehind) {
  // Two coplanar quads: without offset the second (LESS) loses everywhere; offset by -1 unit
  // it wins everywhere, by +1 it stays behind.
  for (const float units : {0.0f, -1.0f, 1.0f}) {
    Framebuffer fb(8, 8);
    fb.clear_depth();
    DrawState s = ndc_state(fb);
    s.depth_test = true;
    draw_vertices(fb, s, PrimitiveType::Quads, full_quad({1, 0, 0, 1}, 0.3f));
    s.polygon_offset_fill = units != 0.0f;
    s.polygon_offset_units = units;
    draw_vertices(fb, s, PrimitiveType::Quads, full_quad({0, 1, 0, 1}, 0.3f));
    EXPECT_EQ(fb.rgba(4, 4).g == 255, units < 0.0f) << units;
  }
  // The slope term: a tilted quad moves by factor * max|dz/dx|, |dz/dy|.
  Framebuffer fb(16, 16);
  fb.clear_depth();
  DrawState s = ndc_state(fb);
  s.depth_test = true;
  s.depth_func = DepthFunc::Always;
  s.polygon_offset_fill = true;
  s.polygon_offset_factor = 2.0f;
  Vertices tilted;
  tilted.positions = {{-1, -1, -1, 1}, {1, -1, 1, 1}, {1, 1, 1, 1}, {-1, 1, -1, 1}};
  draw_vertices(fb, s, PrimitiveType::Quads, tilted);
  // Window z runs 0..1 over 16 pixels: dz/dx = 1/16; at pixel 8 z = 8.5/16, offset 2/16.
  EXPECT_NEAR(fb.depth(8, 8), 8.5f / 16.0f + 2.0f / 16.0f, 1e-5f);
}

TEST(FragmentOps, WideLinesCoverColumnsOfWidthFragments) {
  Framebuffer fb(16, 16);
  fb.clear_color({0, 0, 0, 1});
  DrawState s = ndc_state(fb);
  s.line_width = 3.0f;
  Vertices v;
  v.positions = {{-1 + 1.0f / 16, 1.0f / 16, 0, 1}, {1 - 1.0f / 16, 1.0f / 16, 0, 1}};  // row 8
  v.colors.assign(2, {1, 1, 1, 1});
  draw_vertices(fb, s, PrimitiveType::Lines, v);
  for (int x = 0; x < 15; ++x) {
    for (int y = 6; y <= 10; ++y)
      EXPECT_EQ(fb.rgba(x, y).r == 255, y >= 7 && y <= 9) << x << "," << y;
  }
  EXPECT_EQ(fb.rgba(15, 8).r, 0);  // still half-open
}

}  // namespace
}  // namespace softgl
