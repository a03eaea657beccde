// The fast fragment loop (span_shading.hpp), once per SIMD target through Highway's
// foreach_target, with the best one picked at run time (HWY_DYNAMIC_DISPATCH). Each step
// mirrors a line of the per-fragment path, which the comments name:
//   weights_at (triangle_stage.cpp)  -> screen and perspective weights
//   fill_triangle                    -> the depth z0 + s1 dz1 + s2 dz2 (+ polygon offset)
//   depth_passes (draw_context.hpp)  -> clamp, quantise to the buffer's steps, test, write
//   interpolate + pack_rgba8         -> the Gouraud colour, packed to RGBA8
//   write_color                      -> glColorMask
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/span_shading.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "pipeline/span_shading.hpp"

HWY_BEFORE_NAMESPACE();
namespace softgl::pipeline::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Doubles set the lane count (the weights are computed in double, as in weights_at); the
// floats, integers and pixels of a step are vectors of as many lanes.
using DoubleTag = hn::ScalableTag<double>;
using FloatTag = hn::Rebind<float, DoubleTag>;
using Int64Tag = hn::Rebind<std::int64_t, DoubleTag>;
using Int32Tag = hn::Rebind<std::int32_t, DoubleTag>;
using PixelTag = hn::Rebind<std::uint32_t, DoubleTag>;
using FloatVec = hn::Vec<FloatTag>;
using FloatMask = hn::Mask<FloatTag>;

FloatMask depth_test_mask(DepthFunc func, FloatVec incoming, FloatVec stored) {
  const FloatTag df;
  switch (func) {  // depth::depth_test_passes
    case DepthFunc::Never:
      return hn::FirstN(df, 0);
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
      break;
  }
  return hn::FirstN(df, hn::Lanes(df));
}

// pack_rgba8 of one channel: NaN -> 0, clamped to [0, 1], v * 255 + 0.5 truncated.
hn::Vec<PixelTag> channel_bits(FloatVec v) {
  const FloatTag df;
  const FloatVec clamped = hn::Min(hn::Max(v, hn::Zero(df)), hn::Set(df, 1.0f));
  const FloatVec finite = hn::IfThenElse(hn::IsNaN(v), hn::Zero(df), clamped);
  const FloatVec scaled = hn::Add(hn::Mul(finite, hn::Set(df, 255.0f)), hn::Set(df, 0.5f));
  return hn::BitCast(PixelTag(), hn::ConvertTo(Int32Tag(), scaled));
}

std::uint64_t ShadeSpans(const SpanState& state, const SpanTriangle& t, const Span* spans,
                         std::size_t count, const SpanTarget& target) {
  const DoubleTag dd;
  const FloatTag df;
  const Int64Tag di;
  const PixelTag du;
  const std::size_t lanes = hn::Lanes(dd);
  constexpr std::size_t kMaxLanes = 32;  // AVX-512 has 8 doubles; room for wider targets
  if (lanes > kMaxLanes) return 0;       // unreachable on x86; keeps the arrays below safe

  // Edge k at pixel (x, y): a (256 x + 128) + b (256 y + 128) + c, exact in int64. Lane i of a
  // row's first step holds pixel x_begin + i (lane_offset: a * 256 * i), and each step adds
  // a * 256 * lanes.
  hn::Vec<Int64Tag> lane_offset[3], edge_step[3];
  for (int k = 0; k < 3; ++k) {
    HWY_ALIGN std::int64_t offsets[kMaxLanes];
    const std::int64_t per_pixel = t.edge_a[k] * 256;
    for (std::size_t i = 0; i < lanes; ++i) {
      offsets[i] = per_pixel * static_cast<std::int64_t>(i);
    }
    lane_offset[k] = hn::Load(di, offsets);
    edge_step[k] = hn::Set(di, per_pixel * static_cast<std::int64_t>(lanes));
  }
  const hn::Vec<DoubleTag> inv_twice_area = hn::Set(dd, t.inv_twice_area);
  const hn::Vec<DoubleTag> depth_steps = hn::Set(dd, state.depth_steps);
  const hn::Vec<DoubleTag> depth_step = hn::Set(dd, state.depth_step);
  const hn::Vec<DoubleTag> round_shift = hn::Set(dd, 4503599627370496.0);  // 2^52
  const FloatVec inv_w[3] = {hn::Set(df, t.inv_w[0]), hn::Set(df, t.inv_w[1]),
                             hn::Set(df, t.inv_w[2])};
  const FloatVec z0 = hn::Set(df, t.z0), dz1 = hn::Set(df, t.dz1), dz2 = hn::Set(df, t.dz2);
  const FloatVec depth_offset = hn::Set(df, t.depth_offset);
  const FloatVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  FloatVec color[3][4];
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 4; ++c) color[k][c] = hn::Set(df, t.color[k][c]);
  }
  const hn::Vec<PixelTag> write_mask = hn::Set(du, state.write_mask);
  const hn::Vec<PixelTag> flat_color = hn::Set(du, t.flat_color);
  std::uint64_t passed = 0;

  for (std::size_t n = 0; n < count; ++n) {
    const Span& span = spans[n];
    const std::int64_t py = static_cast<std::int64_t>(span.y) * 256 + 128;
    const std::int64_t px = static_cast<std::int64_t>(span.x_begin) * 256 + 128;
    hn::Vec<Int64Tag> edge[3];
    for (int k = 0; k < 3; ++k) {
      const std::int64_t start = t.edge_a[k] * px + t.edge_b[k] * py + t.edge_c[k];
      edge[k] = hn::Add(hn::Set(di, start), lane_offset[k]);
    }
    std::uint32_t* color_row =
        target.color + static_cast<std::size_t>(span.y) * target.color_row_length;
    float* depth_row = target.depth + static_cast<std::size_t>(span.y) * target.depth_row_length;

    for (int x = span.x_begin; x < span.x_end; x += static_cast<int>(lanes)) {
      const FloatMask covered = hn::FirstN(df, static_cast<std::size_t>(span.x_end - x));
      // weights_at: screen weights in double, rounded to float; perspective weights.
      FloatVec screen[3], perspective[3];
      for (int k = 0; k < 3; ++k) {
        screen[k] = hn::DemoteTo(df, hn::Mul(hn::ConvertTo(dd, edge[k]), inv_twice_area));
        perspective[k] = hn::Mul(screen[k], inv_w[k]);
      }
      FloatVec sum = zero;
      for (int k = 0; k < 3; ++k) sum = hn::Add(sum, perspective[k]);
      for (int k = 0; k < 3; ++k) perspective[k] = hn::Div(perspective[k], sum);

      FloatMask pass = covered;
      if (state.depth_test) {
        // fill_triangle's depth, then depth_passes.
        FloatVec z = hn::Add(z0, hn::Mul(screen[1], dz1));
        z = hn::Add(hn::Add(z, hn::Mul(screen[2], dz2)), depth_offset);
        const FloatVec clamped = hn::IfThenElse(hn::IsNaN(z), zero, hn::Min(hn::Max(z, zero), one));
        const hn::Vec<DoubleTag> steps = hn::Sub(
            hn::Add(hn::Mul(hn::PromoteTo(dd, clamped), depth_steps), round_shift), round_shift);
        const FloatVec quantised = hn::DemoteTo(df, hn::Mul(steps, depth_step));
        const FloatVec stored = hn::MaskedLoad(covered, df, depth_row + x);
        pass = hn::And(covered, depth_test_mask(state.depth_func, quantised, stored));
        if (state.depth_write) hn::BlendedStore(quantised, pass, df, depth_row + x);
      }

      hn::Vec<PixelTag> packed = flat_color;
      if (t.gouraud) {
        packed = hn::Zero(du);
        for (int c = 0; c < 4; ++c) {
          // interpolate: (p0 c0 + p1 c1) + p2 c2
          const FloatVec value = hn::Add(
              hn::Add(hn::Mul(perspective[0], color[0][c]), hn::Mul(perspective[1], color[1][c])),
              hn::Mul(perspective[2], color[2][c]));
          packed = hn::Or(packed, hn::ShiftLeftSame(channel_bits(value), 8 * c));
        }
      }
      const hn::Mask<PixelTag> write = hn::RebindMask(du, pass);
      if (state.write_mask != 0xFFFFFFFFu) {
        const hn::Vec<PixelTag> old = hn::MaskedLoad(write, du, color_row + x);
        packed = hn::Or(hn::AndNot(write_mask, old), hn::And(packed, write_mask));
      }
      hn::BlendedStore(packed, write, du, color_row + x);
      passed += hn::CountTrue(df, pass);
      for (int k = 0; k < 3; ++k) edge[k] = hn::Add(edge[k], edge_step[k]);
    }
  }
  return passed;
}

}  // namespace softgl::pipeline::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace softgl::pipeline {

HWY_EXPORT(ShadeSpans);

std::uint64_t shade_spans(const SpanState& state, const SpanTriangle& triangle, const Span* spans,
                          std::size_t count, const SpanTarget& target) {
  return HWY_DYNAMIC_DISPATCH(ShadeSpans)(state, triangle, spans, count, target);
}

}  // namespace softgl::pipeline
#endif
