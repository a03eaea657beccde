// The fast fragment loop (span_shading.hpp), once per SIMD target through Highway's
// foreach_target, with the best one picked at run time (HWY_DYNAMIC_DISPATCH). Each step
// mirrors a line of the per-fragment path, which the comments name:
//   weights_at (triangle_stage.cpp)  -> screen weights from the setup's planes, perspective
//                                       weights
//   fill_triangle                    -> the depth z0 + s1 dz1 + s2 dz2 (+ polygon offset)
//   depth_passes (draw_context.hpp)  -> clamp, quantise to the buffer's steps, test, write
//   interpolate + pack_rgba8         -> the Gouraud colour, packed to RGBA8
//   write_color                      -> glColorMask
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/span_shading.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>

#include "pipeline/span_shading.hpp"
#include "shade/lighting_lanes-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace softgl::pipeline::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace lanes = softgl::shade::HWY_NAMESPACE;
using lanes::Vec3Lanes;

// Floats set the lane count (16 with AVX-512); the depth's quantisation runs in double on
// each half; pixels are uint32 vectors of as many lanes.
using FloatTag = hn::ScalableTag<float>;
using HalfTag = hn::Half<FloatTag>;
using Int32Tag = hn::Rebind<std::int32_t, FloatTag>;
using PixelTag = hn::Rebind<std::uint32_t, FloatTag>;
using FloatVec = hn::Vec<FloatTag>;
using FloatMask = hn::Mask<FloatTag>;

// depth_passes' quantisation of clamped depths, in double: round(z * steps) * (1 / steps),
// on a vector of floats whose doubles fill one vector (half a float vector, or one lane).
template <class D>
HWY_INLINE hn::Vec<D> quantise_depth(D d, hn::Vec<D> z, const SpanState& state) {
  const hn::Rebind<double, D> dd;
  const auto round_shift = hn::Set(dd, 4503599627370496.0);  // 2^52: adding it rounds
  const auto steps =
      hn::Sub(hn::Add(hn::Mul(hn::PromoteTo(dd, z), hn::Set(dd, state.depth_steps)), round_shift),
              round_shift);
  return hn::DemoteTo(d, hn::Mul(steps, hn::Set(dd, state.depth_step)));
}

HWY_INLINE FloatMask depth_test_mask(DepthFunc func, FloatVec incoming, FloatVec stored) {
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
HWY_INLINE hn::Vec<PixelTag> channel_bits(FloatVec v) {
  const FloatTag df;
  const FloatVec clamped = hn::Min(hn::Max(v, hn::Zero(df)), hn::Set(df, 1.0f));
  const FloatVec finite = hn::IfThenElse(hn::IsNaN(v), hn::Zero(df), clamped);
  const FloatVec scaled = hn::Add(hn::Mul(finite, hn::Set(df, 255.0f)), hn::Set(df, 0.5f));
  return hn::BitCast(PixelTag(), hn::ConvertTo(Int32Tag(), scaled));
}

HWY_INLINE Vec3Lanes interpolate3(const FloatVec weights[3], const glm::vec3 (&v)[3]) {
  const FloatTag df;
  Vec3Lanes r;
  FloatVec* out[3] = {&r.x, &r.y, &r.z};
  for (int c = 0; c < 3; ++c) {
    *out[c] = hn::Add(hn::Add(hn::Mul(weights[0], hn::Set(df, v[0][c])),
                              hn::Mul(weights[1], hn::Set(df, v[1][c]))),
                      hn::Mul(weights[2], hn::Set(df, v[2][c])));
  }
  return r;
}

// shade_phong + evaluate_lighting for the state LightingConstants covers, packed to RGBA8.
HWY_INLINE hn::Vec<PixelTag> phong_color(const SpanTriangle& t, const FloatVec perspective[3]) {
  const FloatTag df;
  const FloatVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  const shade::LightingConstants& lighting = *t.lighting;
  const shade::ConstantSide& side = lighting.sides[t.side];
  const Vec3Lanes point = interpolate3(perspective, t.eye_position);
  // The interpolated normal renormalised; (0, 0, 1) where it is zero; flipped for the back.
  Vec3Lanes normal = interpolate3(perspective, t.eye_normal);
  const FloatVec length = hn::Sqrt(lanes::dot3(normal, normal));
  const FloatMask has_length = length > zero;
  const FloatVec inv_length = hn::Div(one, length);
  normal.x = hn::IfThenElseZero(has_length, hn::Mul(normal.x, inv_length));
  normal.y = hn::IfThenElseZero(has_length, hn::Mul(normal.y, inv_length));
  normal.z = hn::IfThenElse(has_length, hn::Mul(normal.z, inv_length), one);
  if (t.flip_normal) normal = lanes::scale3(normal, hn::Set(df, -1.0f));
  FloatVec sum[3];
  lanes::light_sum(lighting, side, point, normal, lanes::to_viewer_lanes(lighting, point), sum);
  hn::Vec<PixelTag> packed = hn::ShiftLeftSame(channel_bits(hn::Set(df, side.alpha)), 24);
  for (int c = 0; c < 3; ++c) {
    packed = hn::Or(packed, hn::ShiftLeftSame(channel_bits(sum[c]), 8 * c));
  }
  return packed;
}

// Helpers are forced inline: vectors passed to an out-of-line call go through memory.
std::uint64_t ShadeSpans(const SpanState& state, const SpanTriangle& t, const Span* spans,
                         std::size_t count, const SpanTarget& target) {
  const FloatTag df;
  [[maybe_unused]] const HalfTag dh;  // unused by the one-lane scalar target
  const PixelTag du;
  const std::size_t lanes = hn::Lanes(df);

  const raster::WeightPlanes& w = t.weights;
  const FloatVec lane = hn::Iota(df, 0.0f);  // x - x_begin of each lane
  FloatVec dx[3], inv_w[3];
  for (int k = 0; k < 3; ++k) {
    dx[k] = hn::Set(df, w.dx[k]);
    inv_w[k] = hn::Set(df, t.inv_w[k]);
  }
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
    // WeightPlanes::at: (base + dy (y - y0)) + dx (x - x0), the row's part once.
    FloatVec row[3];
    for (int k = 0; k < 3; ++k) row[k] = hn::Set(df, w.row_part(k, span.y));
    std::uint32_t* color_row =
        target.color + static_cast<std::size_t>(span.y) * target.color_row_length;
    float* depth_row = target.depth + static_cast<std::size_t>(span.y) * target.depth_row_length;

    // Blocks of lanes at multiples of the lane count (SpanTarget): the first starts at or
    // before x_begin, and its lanes before x_begin are not covered.
    const int first_block = span.x_begin - (span.x_begin & (static_cast<int>(lanes) - 1));
    for (int x = first_block; x < span.x_end; x += static_cast<int>(lanes)) {
      const FloatMask covered =
          hn::AndNot(hn::FirstN(df, static_cast<std::size_t>(std::max(span.x_begin - x, 0))),
                     hn::FirstN(df, static_cast<std::size_t>(span.x_end - x)));
      const bool whole_block =
          x >= target.writable_x0 && x + static_cast<int>(lanes) <= target.writable_x1;
      const FloatVec offset = hn::Add(hn::Set(df, static_cast<float>(x - w.x0)), lane);
      // weights_at: screen weights, then q_k = s_k / w_k times 1 / (q_0 + q_1 + q_2).
      FloatVec screen[3], perspective[3];
      for (int k = 0; k < 3; ++k) {
        screen[k] = hn::Add(row[k], hn::Mul(dx[k], offset));
        perspective[k] = hn::Mul(screen[k], inv_w[k]);
      }
      const FloatVec inv_sum =
          hn::Div(one, hn::Add(hn::Add(perspective[0], perspective[1]), perspective[2]));
      for (int k = 0; k < 3; ++k) perspective[k] = hn::Mul(perspective[k], inv_sum);

      FloatMask pass = covered;
      if (state.depth_test) {
        // fill_triangle's depth, then depth_passes (clamp, quantise, test, write).
        FloatVec z = hn::Add(z0, hn::Mul(screen[1], dz1));
        z = hn::Add(hn::Add(z, hn::Mul(screen[2], dz2)), depth_offset);
        const FloatVec clamped = hn::IfThenElse(hn::IsNaN(z), zero, hn::Min(hn::Max(z, zero), one));
#if HWY_TARGET == HWY_SCALAR
        const FloatVec quantised = quantise_depth(df, clamped, state);
#else
        const FloatVec quantised =
            hn::Combine(df, quantise_depth(dh, hn::UpperHalf(dh, clamped), state),
                        quantise_depth(dh, hn::LowerHalf(dh, clamped), state));
#endif
        const FloatVec stored =
            whole_block ? hn::LoadU(df, depth_row + x) : hn::MaskedLoad(covered, df, depth_row + x);
        pass = hn::And(covered, depth_test_mask(state.depth_func, quantised, stored));
        if (state.depth_write && whole_block) {
          hn::StoreU(hn::IfThenElse(pass, quantised, stored), df, depth_row + x);
        } else if (state.depth_write) {
          hn::BlendedStore(quantised, pass, df, depth_row + x);
        }
      }

      if (t.shading == SpanShading::Phong && hn::AllFalse(df, pass)) continue;
      hn::Vec<PixelTag> packed = flat_color;
      if (t.shading == SpanShading::Phong) {
        packed = phong_color(t, perspective);
      } else if (t.shading == SpanShading::Gouraud) {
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
