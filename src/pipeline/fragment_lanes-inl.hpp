// The per-fragment path's depth quantisation and colour packing on SIMD lanes: what the span
// loop (span_shading.cpp) and the tiny triangles' preparation (tiny_triangles.cpp) share.
// Compiled once per Highway target by the files that include it after
// <hwy/foreach_target.h>, hence the per-target include guard (Highway's "-inl" convention) in
// place of #pragma once.
#if defined(SOFTGL_PIPELINE_FRAGMENT_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOFTGL_PIPELINE_FRAGMENT_LANES_INL_H_
#undef SOFTGL_PIPELINE_FRAGMENT_LANES_INL_H_
#else
#define SOFTGL_PIPELINE_FRAGMENT_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include "depth/depth_test.hpp"
#include "pipeline/span_shading.hpp"

HWY_BEFORE_NAMESPACE();
namespace softgl::pipeline::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Floats set the lane count (16 with AVX-512); the depth's quantisation runs in double on
// each half; pixels are uint32 vectors of as many lanes.
using FloatTag = hn::ScalableTag<float>;
using HalfTag = hn::Half<FloatTag>;
using Int32Tag = hn::Rebind<std::int32_t, FloatTag>;
using PixelTag = hn::Rebind<std::uint32_t, FloatTag>;
using FloatVec = hn::Vec<FloatTag>;
using FloatMask = hn::Mask<FloatTag>;

// The lanes of `m` loaded from p[0 .. lanes - 1], the others 0, without reading the others:
// the span loop's blocks at a tile's edge hold pixels of the next tile, which another thread
// may be writing. AVX2 and AVX-512 load with masks (unaligned); Highway 1.0.3's MaskedLoad
// on the targets below them loads the whole vector with an aligned load instead, which read
// those pixels, and faulted where a row of a framebuffer of odd width left a block
// misaligned (UBSan, SSE4, 173 pixels a row): there the masked lanes are read one by one.
template <class D>
HWY_INLINE hn::Vec<D> masked_load_lanes(hn::Mask<D> m, D d, const hn::TFromD<D>* HWY_RESTRICT p) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
  return hn::MaskedLoad(m, d, p);
#else
  using T = hn::TFromD<D>;
  const hn::RebindToUnsigned<D> du;
  HWY_ALIGN hn::TFromD<decltype(du)> in_mask[hn::MaxLanes(d)];
  hn::Store(hn::VecFromMask(du, hn::RebindMask(du, m)), du, in_mask);
  HWY_ALIGN T lanes[hn::MaxLanes(d)] = {};
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) {
    if (in_mask[i] != 0) lanes[i] = p[i];
  }
  return hn::Load(d, lanes);
#endif
}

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

// NaN -> 0, else v clamped to [0, 1] (pack_rgba8's and depth_passes' clamps). x86's max
// returns its second operand when either is NaN (MAXPS), so Max(v, 0) is already 0 there:
// two instructions fewer a vector on every fragment's depth and colour channels.
HWY_INLINE FloatVec clamp01_nan_to_zero(FloatVec v) {
  const FloatTag df;
  const FloatVec clamped = hn::Min(hn::Max(v, hn::Zero(df)), hn::Set(df, 1.0f));
#if HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR
  return clamped;
#else
  return hn::IfThenElse(hn::IsNaN(v), hn::Zero(df), clamped);
#endif
}

// Truncation toward zero of floats known to lie well inside int32's range. Highway's
// ConvertTo also mends x86's overflow result (0x80000000 for a large positive value) with
// four more instructions a vector, which pack_rgba8's channels in [0.5, 255.5] never need.
HWY_INLINE hn::Vec<Int32Tag> truncate_in_range(FloatVec v) {
#if HWY_ARCH_X86 && HWY_TARGET == HWY_AVX2
  return hn::Vec<Int32Tag>{_mm256_cvttps_epi32(v.raw)};
#elif HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
  return hn::Vec<Int32Tag>{_mm512_cvttps_epi32(v.raw)};
#elif HWY_ARCH_X86 && (HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_SSSE3)
  return hn::Vec<Int32Tag>{_mm_cvttps_epi32(v.raw)};
#else
  return hn::ConvertTo(Int32Tag(), v);
#endif
}

// pack_rgba8 of one channel: NaN -> 0, clamped to [0, 1], v * 255 + 0.5 truncated.
HWY_INLINE hn::Vec<PixelTag> channel_bits(FloatVec v) {
  const FloatTag df;
  const FloatVec finite = clamp01_nan_to_zero(v);
  const FloatVec scaled = hn::Add(hn::Mul(finite, hn::Set(df, 255.0f)), hn::Set(df, 0.5f));
  return hn::BitCast(PixelTag(), truncate_in_range(scaled));
}

// depth_passes' clamp and quantisation of a vector of depths.
HWY_INLINE FloatVec quantised_depth_lanes(const SpanState& state, FloatVec z) {
  const FloatTag df;
  [[maybe_unused]] const HalfTag dh;  // unused by the one-lane scalar target
  const FloatVec clamped = clamp01_nan_to_zero(z);
  // Depths that quantise to themselves skip the conversions to double and back: with a
  // perspective projection most of the visible depths of a 24-bit buffer lie above 0.5.
  const FloatMask kept = clamped > hn::Set(df, state.depth_identity_above);
  if (hn::AllTrue(df, kept)) return clamped;
  // A 24-bit buffer's depths of [0.25, 0.5) in floats alone
  // (depth::quantise_24_bit_quarter_to_half): the middle of the bench's spheres lies there.
  if (state.depth_steps == depth::k24BitDepthSteps) {
    const FloatMask quarter_to_half = hn::AndNot(clamped < hn::Set(df, depth::kQuarterDepth),
                                                 clamped < hn::Set(df, depth::kHalfDepth));
    if (hn::AllTrue(df, hn::Or(kept, quarter_to_half))) {
      const FloatVec steps = hn::Floor(hn::Mul(clamped, hn::Set(df, depth::k24BitScale)));
      const FloatVec quantised = hn::Add(hn::Mul(steps, hn::Set(df, 1.0f / depth::k24BitScale)),
                                         hn::Set(df, depth::k24BitHalfStep));
      return hn::IfThenElse(kept, clamped, quantised);
    }
  }
#if HWY_TARGET == HWY_SCALAR
  return quantise_depth(df, clamped, state);
#else
  return hn::Combine(df, quantise_depth(dh, hn::UpperHalf(dh, clamped), state),
                     quantise_depth(dh, hn::LowerHalf(dh, clamped), state));
#endif
}

// pack_rgba8 of four channels, a pixel a lane: red in the low byte (channel_bits of each,
// shifted into place). On x86 each channel takes Min(1, v) * 255 + 0.5 truncated, and
// saturating packs (32 to 16 to 8 bits, then a byte shuffle within each 128-bit block) clamp
// and interleave them: the same bytes, 20 instructions a vector where the shifts and ORs of
// channel_bits took 28. Why they are the same: MINPS returns its second operand where either
// is NaN, so Min(1, v) keeps a NaN, which truncates to 0x80000000 and saturates to 0, as
// clamp01_nan_to_zero's 0 does; v > 1 (+inf too) becomes 1, as it does there; v < 0 (-inf
// too) gives v * 255 + 0.5 < 0.5, which truncates to 0 or below (0x80000000 where it leaves
// int32's range), and saturates to 0, as 0's 0.5 truncates to 0; v in [0, 1] takes the same
// operations as channel_bits.
HWY_INLINE hn::Vec<PixelTag> pack_rgba8_lanes(FloatVec red, FloatVec green, FloatVec blue,
                                              FloatVec alpha) {
#if HWY_ARCH_X86 && (HWY_TARGET <= HWY_AVX3 || HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_SSE4)
  const FloatTag df;
  const auto scaled = [&](FloatVec v) {  // Min is MINPS itself (Highway's x86 ops)
    const FloatVec at_most_one = hn::Min(hn::Set(df, 1.0f), v);
    return truncate_in_range(hn::Add(hn::Mul(at_most_one, hn::Set(df, 255.0f)), hn::Set(df, 0.5f)))
        .raw;
  };
  // Each 128-bit block holds bytes r0 r1 r2 r3 g0 .. a3 of its four pixels after the packs.
  const __m128i interleave = _mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
#if HWY_TARGET <= HWY_AVX3
  const __m512i planar = _mm512_packus_epi16(_mm512_packus_epi32(scaled(red), scaled(green)),
                                             _mm512_packus_epi32(scaled(blue), scaled(alpha)));
  return hn::Vec<PixelTag>{_mm512_shuffle_epi8(planar, _mm512_broadcast_i32x4(interleave))};
#elif HWY_TARGET == HWY_AVX2
  const __m256i planar = _mm256_packus_epi16(_mm256_packus_epi32(scaled(red), scaled(green)),
                                             _mm256_packus_epi32(scaled(blue), scaled(alpha)));
  return hn::Vec<PixelTag>{_mm256_shuffle_epi8(planar, _mm256_broadcastsi128_si256(interleave))};
#else
  const __m128i planar = _mm_packus_epi16(_mm_packus_epi32(scaled(red), scaled(green)),
                                          _mm_packus_epi32(scaled(blue), scaled(alpha)));
  return hn::Vec<PixelTag>{_mm_shuffle_epi8(planar, interleave)};
#endif
#else
  hn::Vec<PixelTag> packed = channel_bits(red);
  packed = hn::Or(packed, hn::ShiftLeftSame(channel_bits(green), 8));
  packed = hn::Or(packed, hn::ShiftLeftSame(channel_bits(blue), 16));
  return hn::Or(packed, hn::ShiftLeftSame(channel_bits(alpha), 24));
#endif
}

// interpolate (p0 c0 + p1 c1) + p2 c2 of each channel of the vertices' colours `color[k]`
// with the perspective weights, then pack_rgba8.
HWY_INLINE hn::Vec<PixelTag> gouraud_color(const FloatVec perspective[3],
                                           const FloatVec color[3][4]) {
  FloatVec value[4];
  for (int ch = 0; ch < 4; ++ch) {
    value[ch] = hn::Add(
        hn::Add(hn::Mul(perspective[0], color[0][ch]), hn::Mul(perspective[1], color[1][ch])),
        hn::Mul(perspective[2], color[2][ch]));
  }
  return pack_rgba8_lanes(value[0], value[1], value[2], value[3]);
}

}  // namespace softgl::pipeline::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
