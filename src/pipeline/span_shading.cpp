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
#include <type_traits>

#include "pipeline/fragment_lanes-inl.hpp"
#include "pipeline/primitive_stages.hpp"
#include "pipeline/span_shading.hpp"
#include "raster/triangle_raster.hpp"
#include "shade/lighting_lanes-inl.hpp"

#ifndef SOFTGL_PIPELINE_SPAN_COMPRESS_TABLE
#define SOFTGL_PIPELINE_SPAN_COMPRESS_TABLE  // once, not once per target
#include <array>
namespace softgl::pipeline {
// For each mask of 8 lanes, the indices of its set lanes in order, 4 bits each, the first
// lowest: what compress_lanes moves where. At namespace scope: Highway 1.0.3's own AVX2
// Compress keeps this table in a local constexpr array that GCC 12 copies onto the stack on
// every call (1 KiB by rep movsq: 42% of the bunny's Phong frame with four calls a stamp).
constexpr std::array<std::uint32_t, 256> make_compress_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t mask = 0; mask < 256; ++mask) {
    std::uint32_t packed = 0, count = 0;
    for (std::uint32_t lane = 0; lane < 8; ++lane) {
      if ((mask >> lane) & 1u) packed |= lane << (4 * count++);
    }
    table[mask] = packed;
  }
  return table;
}
alignas(64) inline constexpr std::array<std::uint32_t, 256> kCompressTable = make_compress_table();
}  // namespace softgl::pipeline
#endif

HWY_BEFORE_NAMESPACE();
namespace softgl::pipeline::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace lanes = softgl::shade::HWY_NAMESPACE;
using lanes::Vec3Lanes;

// FloatTag, HalfTag, Int32Tag, PixelTag and the helpers of fragment_lanes-inl.hpp.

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

// (w0 v0 + w1 v1) + w2 v2 of three xyz vectors stored one after the other.
HWY_INLINE Vec3Lanes interpolate3(const FloatVec weights[3], const float* v) {
  const FloatTag df;
  Vec3Lanes r;
  FloatVec* out[3] = {&r.x, &r.y, &r.z};
  for (int c = 0; c < 3; ++c) {
    *out[c] = hn::Add(
        hn::Add(hn::Mul(weights[0], hn::Set(df, v[c])), hn::Mul(weights[1], hn::Set(df, v[3 + c]))),
        hn::Mul(weights[2], hn::Set(df, v[6 + c])));
  }
  return r;
}

// shade_phong + evaluate_lighting for the state LightingConstants covers, packed to RGBA8, at
// the interpolated eye `point` and `normal` of pixels of one side (SpanTriangle::side,
// flip_normal): K vectors of lanes at a time (light_sum_vectors).
template <std::size_t K>
HWY_INLINE void phong_colors(const SpanState& state, std::uint8_t side_lit, bool flip_normal,
                             const Vec3Lanes (&point)[K], Vec3Lanes (&normal)[K],
                             hn::Vec<PixelTag> (&packed)[K]) {
  const FloatTag df;
  const FloatVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  const shade::LightingConstants& lighting = *state.lighting;
  const shade::ConstantSide& side = lighting.sides[side_lit];
  Vec3Lanes to_viewer[K];
  for (std::size_t j = 0; j < K; ++j) {
    // The interpolated normal renormalised; (0, 0, 1) where it is zero; flipped for the back.
    const FloatVec length = hn::Sqrt(lanes::dot3(normal[j], normal[j]));
    const FloatMask has_length = length > zero;
    const FloatVec inv_length = hn::Div(one, length);
    normal[j].x = hn::IfThenElseZero(has_length, hn::Mul(normal[j].x, inv_length));
    normal[j].y = hn::IfThenElseZero(has_length, hn::Mul(normal[j].y, inv_length));
    normal[j].z = hn::IfThenElse(has_length, hn::Mul(normal[j].z, inv_length), one);
    if (flip_normal) normal[j] = lanes::scale3(normal[j], hn::Set(df, -1.0f));
    to_viewer[j] = lanes::to_viewer_lanes(lighting, point[j]);
  }
  FloatVec sum[K][3];
  lanes::light_sum_vectors<K>(lighting, side, point, normal, to_viewer, sum);
  for (std::size_t j = 0; j < K; ++j) {
    packed[j] = pack_rgba8_lanes(sum[j][0], sum[j][1], sum[j][2], hn::Set(df, side.alpha));
  }
}

// first, first + 1, ...: Highway 1.0.3's Iota(d, first) with a value known only at run time
// writes the lanes one by one to the stack and loads them as a vector, which waits for the
// stores (a failed store-to-load forward: 10% of sphere_6k's Phong samples on one load).
HWY_INLINE hn::Vec<PixelTag> consecutive_from(std::uint32_t first) {
  const PixelTag du;
  return hn::Add(hn::Set(du, first), hn::Iota(du, 0));
}

// Helpers are forced inline: vectors passed to an out-of-line call go through memory.

// What every block of one triangle shares, as vectors, made once per triangle.
struct BlockConstants {
  FloatVec lane;  // 0, 1, 2, ...: the lane's column from the block's first
  FloatVec dx[3], inv_w[3];
  FloatVec z0, dz1, dz2, depth_offset;
  FloatVec color[3][4];
  hn::Vec<PixelTag> write_mask, flat_color;
};

// Of a SpanTriangle, or of a CompactTriangle (primitive_stages.hpp), which names its fields the
// same way: the small triangles' loop below takes either.
template <class Triangle>
HWY_INLINE BlockConstants block_constants(const SpanState& state, const Triangle& t) {
  const FloatTag df;
  const PixelTag du;
  BlockConstants c;
  c.lane = hn::Iota(df, 0.0f);
  for (int k = 0; k < 3; ++k) {
    c.dx[k] = hn::Set(df, t.weights.dx[k]);
    c.inv_w[k] = hn::Set(df, t.inv_w[k]);
  }
  c.z0 = hn::Set(df, t.z0);
  c.dz1 = hn::Set(df, t.dz1);
  c.dz2 = hn::Set(df, t.dz2);
  c.depth_offset = hn::Set(df, t.depth_offset);
  for (int k = 0; k < 3; ++k) {
    for (int ch = 0; ch < 4; ++ch) c.color[k][ch] = hn::Set(df, t.vertex_values[4 * k + ch]);
  }
  c.write_mask = hn::Set(du, state.write_mask);
  c.flat_color = hn::Set(du, t.flat_color);
  return c;
}

// weights_at for lanes at `offset` = x - x0 of the weight planes (exact integers as floats),
// with `row` the lanes' row parts (WeightPlanes::row_part): screen weights, then
// q_k = s_k / w_k times 1 / (q_0 + q_1 + q_2). Flat shading reads only the screen weights
// (for the depth): its loop computes no perspective weights, and their division.
template <SpanShading kShading>
HWY_INLINE void lane_weights(const BlockConstants& c, const FloatVec row[3], FloatVec offset,
                             FloatVec screen[3], FloatVec perspective[3]) {
  const FloatTag df;
  for (int k = 0; k < 3; ++k) screen[k] = hn::Add(row[k], hn::Mul(c.dx[k], offset));
  if constexpr (kShading == SpanShading::Flat) return;
  for (int k = 0; k < 3; ++k) perspective[k] = hn::Mul(screen[k], c.inv_w[k]);
  const FloatVec inv_sum =
      hn::Div(hn::Set(df, 1.0f), hn::Add(hn::Add(perspective[0], perspective[1]), perspective[2]));
  for (int k = 0; k < 3; ++k) perspective[k] = hn::Mul(perspective[k], inv_sum);
}

// fill_triangle's depth, then depth_passes' clamp and quantisation.
HWY_INLINE FloatVec lane_depth(const SpanState& state, const BlockConstants& c,
                               const FloatVec screen[3]) {
  FloatVec z = hn::Add(c.z0, hn::Mul(screen[1], c.dz1));
  z = hn::Add(hn::Add(z, hn::Mul(screen[2], c.dz2)), c.depth_offset);
  return quantised_depth_lanes(state, z);
}

// The packed RGBA8 colour of the lanes, shaded as kShading (the triangle's `shading`): flat
// or Gouraud (Phong pixels are queued instead: queue_phong_lanes).
template <SpanShading kShading>
HWY_INLINE hn::Vec<PixelTag> lane_color(const BlockConstants& c, const FloatVec perspective[3]) {
  static_assert(kShading != SpanShading::Phong);
  if constexpr (kShading == SpanShading::Flat) return c.flat_color;
  return gouraud_color(perspective, c.color);
}

// Phong's queue (PhongQueue, span_shading.hpp): lit kPhongBatch vectors at a time once it
// holds them (phong_colors), the rest when flushed. Between calls it holds fewer than that,
// and a call queues at most one vector's worth. sphere_6k's Phong frame, one thread,
// 1920x1080, fastest of 30 frames, three interleaved runs (/tmp/abn.sh, see the commit):
// 1 vector 9.4-9.9 ms, 2: 7.5-7.9, 3: 6.9-7.6, 4: 6.8-7.3, 6: 7.0-7.9.
constexpr std::size_t kPhongBatch = 4;
static_assert((kPhongBatch + 1) * hn::MaxLanes(FloatTag()) <= kPhongQueueCapacity);

// Writes the lanes of `v` that `mask` selects to p[0..], in order, and returns how many;
// may write up to the lane count. Eight lanes (AVX2) through kCompressTable, others through
// Highway's CompressStore.
template <class D>
HWY_INLINE std::size_t compress_lanes(D d, hn::Vec<D> v, hn::Mask<D> mask, hn::TFromD<D>* p) {
  if constexpr (hn::MaxLanes(D()) == 8) {
    const hn::RebindToUnsigned<D> du;
    std::uint8_t bits = 0;
    hn::StoreMaskBits(d, mask, &bits);
    const auto shifts = hn::Mul(hn::Iota(du, 0), hn::Set(du, 4u));
    const auto indices =
        hn::And(hn::Shr(hn::Set(du, kCompressTable[bits]), shifts), hn::Set(du, 15u));
    hn::StoreU(hn::TableLookupLanes(v, hn::IndicesFromVec(d, indices)), d, p);
    return static_cast<std::size_t>(__builtin_popcount(bits));
  } else {
    return hn::CompressStore(v, mask, d, p);
  }
}

// Lights the first `n` (at most K times the lane count) queued pixels and writes their
// colours, in queue order: a later write of a pixel wins. Removes K vectors' worth from the
// queue.
template <std::size_t K>
HWY_INLINE void light_queued(const SpanState& state, PhongQueue& q, std::size_t n,
                             std::uint32_t* color) {
  const FloatTag df;
  const PixelTag du;
  const std::size_t lanes = hn::Lanes(df);
  for (std::size_t i = n; i < K * lanes; ++i) {  // lanes past the queue: lit, never written
    for (int k = 0; k < 3; ++k) q.point[k][i] = q.normal[k][i] = 0.0f;
  }
  Vec3Lanes point[K], normal[K];
  for (std::size_t j = 0; j < K; ++j) {
    const std::size_t at = j * lanes;
    point[j] = {hn::Load(df, q.point[0] + at), hn::Load(df, q.point[1] + at),
                hn::Load(df, q.point[2] + at)};
    normal[j] = {hn::Load(df, q.normal[0] + at), hn::Load(df, q.normal[1] + at),
                 hn::Load(df, q.normal[2] + at)};
  }
  hn::Vec<PixelTag> packed[K];
  phong_colors<K>(state, q.side, q.flip_normal, point, normal, packed);
  const std::uint32_t mask = state.write_mask;
  for (std::size_t j = 0; j < K; ++j) {
    const std::size_t at = j * lanes;
    if (at >= n) break;
    // A whole vector of consecutive pixels (a block of a row) is stored as one.
    const std::uint32_t first = q.pixel[at];
    if (mask == 0xFFFFFFFFu && n - at >= lanes &&
        hn::AllTrue(du, hn::Eq(hn::Load(du, q.pixel + at), consecutive_from(first)))) {
      hn::StoreU(packed[j], du, color + first);
      continue;
    }
    HWY_ALIGN std::uint32_t lit[hn::MaxLanes(du)];
    hn::Store(packed[j], du, lit);
    for (std::size_t i = 0; i < lanes && at + i < n; ++i) {
      std::uint32_t& pixel = color[q.pixel[at + i]];
      pixel = mask == 0xFFFFFFFFu ? lit[i] : (pixel & ~mask) | (lit[i] & mask);
    }
  }
  if (q.count <= K * lanes) {
    q.count = 0;
    return;
  }
  q.count -= K * lanes;  // below the lane count (PhongQueue's bound)
  for (int k = 0; k < 3; ++k) {
    hn::Store(hn::Load(df, q.point[k] + K * lanes), df, q.point[k]);
    hn::Store(hn::Load(df, q.normal[k] + K * lanes), df, q.normal[k]);
  }
  hn::Store(hn::Load(du, q.pixel + K * lanes), du, q.pixel);
}

// Lights the queue's first batch (it holds at least kPhongBatch vectors).
HWY_INLINE void light_batch(const SpanState& state, PhongQueue& q, std::uint32_t* color) {
  light_queued<kPhongBatch>(state, q, kPhongBatch * hn::Lanes(FloatTag()), color);
}

// Lights every queued pixel (a vector or more per call).
HWY_INLINE void flush_queued(const SpanState& state, PhongQueue& q, std::uint32_t* color) {
  const std::size_t lanes = hn::Lanes(FloatTag());
  while (q.count > 0) {
    if (q.count > lanes) {
      light_queued<kPhongBatch>(state, q, std::min(q.count, kPhongBatch * lanes), color);
    } else {
      light_queued<1>(state, q, q.count, color);
    }
  }
}

// Makes the queue take the pixels of triangle t: a queue of the other side is lit first.
template <class Triangle>
HWY_INLINE void queue_side_of(const SpanState& state, const Triangle& t, PhongQueue& q,
                              std::uint32_t* color) {
  if (q.side == t.side && q.flip_normal == t.flip_normal) return;
  flush_queued(state, q, color);
  q.side = t.side;
  q.flip_normal = t.flip_normal;
}

// Queues the lanes of `pass` at colour-buffer indices `pixel`: the eye position and normal
// of triangle t interpolated with the lanes' perspective weights (as shade_phong
// interpolates them); lights a batch when the queue holds one. Returns how many it queued.
// A vector whose every lane passes (a whole block, mostly) is stored as it is: nothing to
// compress.
template <class Triangle>
HWY_INLINE std::size_t queue_phong_lanes(const SpanState& state, const Triangle& t,
                                         const FloatVec perspective[3], FloatMask pass,
                                         hn::Vec<PixelTag> pixel, PhongQueue& q,
                                         std::uint32_t* color) {
  const FloatTag df;
  const PixelTag du;
  const Vec3Lanes point = interpolate3(perspective, t.vertex_values);
  const Vec3Lanes normal = interpolate3(perspective, t.vertex_values + Triangle::kEyeNormals);
  const FloatVec* values[6] = {&point.x, &point.y, &point.z, &normal.x, &normal.y, &normal.z};
  float* queued[6] = {q.point[0], q.point[1], q.point[2], q.normal[0], q.normal[1], q.normal[2]};
  std::size_t added = hn::Lanes(df);
  if (hn::AllTrue(df, pass)) {
    for (int k = 0; k < 6; ++k) hn::StoreU(*values[k], df, queued[k] + q.count);
    hn::StoreU(pixel, du, q.pixel + q.count);
  } else {
    for (int k = 0; k < 6; ++k) compress_lanes(df, *values[k], pass, queued[k] + q.count);
    added = compress_lanes(du, pixel, hn::RebindMask(du, pass), q.pixel + q.count);
  }
  q.count += added;
  if (q.count >= kPhongBatch * hn::Lanes(df)) light_batch(state, q, color);
  return added;
}

// One block of lanes of row y from column x: the `covered` lanes weighted, depth-tested,
// shaded and written (Phong: queued, `queue` lit into `color`, the target's colour buffer).
// `row` holds the weights' row parts
// (WeightPlanes::row_part) of y; `whole_block`: the block lies in the writable columns
// (SpanTarget). Returns how many lanes passed the depth test.
template <SpanShading kShading, class Triangle>
HWY_INLINE std::size_t shade_block(const SpanState& state, const Triangle& t,
                                   const BlockConstants& c, const FloatVec row[3], int x,
                                   FloatMask covered, bool whole_block, std::uint32_t* color_row,
                                   float* depth_row, PhongQueue* queue, std::uint32_t* color) {
  const FloatTag df;
  const PixelTag du;
  FloatVec screen[3], perspective[3];
  lane_weights<kShading>(c, row, hn::Add(hn::Set(df, static_cast<float>(x - t.weights.x0)), c.lane),
                         screen, perspective);
  FloatMask pass = covered;
  if (state.depth_test) {
    const FloatVec quantised = lane_depth(state, c, screen);
    const FloatVec stored =
        whole_block ? hn::LoadU(df, depth_row + x) : masked_load_lanes(covered, df, depth_row + x);
    pass = hn::And(covered, depth_test_mask(state.depth_func, quantised, stored));
    if (state.depth_write && whole_block) {
      hn::StoreU(hn::IfThenElse(pass, quantised, stored), df, depth_row + x);
    } else if (state.depth_write) {
      hn::BlendedStore(quantised, pass, df, depth_row + x);
    }
  }
  if constexpr (kShading == SpanShading::Phong) {  // hidden blocks queue nothing
    if (hn::AllFalse(df, pass)) return 0;
    const auto first =
        static_cast<std::uint32_t>(color_row - color) + static_cast<std::uint32_t>(x);
    return queue_phong_lanes(state, t, perspective, pass, consecutive_from(first), *queue, color);
  } else {  // hidden blocks too: the branch would cost more than the shading it skips
    hn::Vec<PixelTag> packed = lane_color<kShading>(c, perspective);
    const hn::Mask<PixelTag> write = hn::RebindMask(du, pass);
    // A whole block is read, blended and written whole, as its depth is: AVX2's masked store
    // (vpmaskmovd) is slow on AMD (layers flat, 2 threads: 49.8 -> 27.7 ms, min of 6 runs).
    if (whole_block) {
      const hn::Vec<PixelTag> old = hn::LoadU(du, color_row + x);
      if (state.write_mask != 0xFFFFFFFFu) {
        packed = hn::Or(hn::AndNot(c.write_mask, old), hn::And(packed, c.write_mask));
      }
      hn::StoreU(hn::IfThenElse(write, packed, old), du, color_row + x);
      return hn::CountTrue(df, pass);
    }
    if (state.write_mask != 0xFFFFFFFFu) {
      const hn::Vec<PixelTag> old = masked_load_lanes(write, du, color_row + x);
      packed = hn::Or(hn::AndNot(c.write_mask, old), hn::And(packed, c.write_mask));
    }
    hn::BlendedStore(packed, write, du, color_row + x);
    return hn::CountTrue(df, pass);
  }
}

// Stamps of small triangles: kWidth columns (4 or 8) by lanes / kWidth rows, lane i at
// (x + i % kWidth, y + i / kWidth), read and written as one kWidth-pixel piece of each row
// (load_stamp, store_stamp). Every lane is written back (the uncovered and hidden ones with
// the values just read), so a stamp must lie in the caller's tile (ShadeSmallTriangle
// checks). A pixel's values do not depend on the stamp's shape: each lane computes its own
// from its column and row.
struct StampConstants {
  hn::Vec<Int32Tag> column, row;  // i % kWidth, i / kWidth
};

template <int kWidth>
HWY_INLINE StampConstants stamp_constants() {
  static_assert(kWidth == 4 || kWidth == 8);
  const Int32Tag di;
  StampConstants s;
  const hn::Vec<Int32Tag> lane = hn::Iota(di, 0);
  s.column = hn::And(lane, hn::Set(di, kWidth - 1));
  constexpr int kColumnBits = kWidth == 4 ? 2 : 3;
  s.row = hn::ShiftRight<kColumnBits>(lane);
  return s;
}

// The stamp at `p`, rows `row_length` apart: the lower half of the lanes holds the first
// rows. Row pieces, not gathers and scatters: on AVX2 (AMD EPYC) gathers are slow and
// scatters are emulated lane by lane; bunny Phong, 2 threads, 1920x1080, medians of 5
// interleaved runs: 23.9 ms with gathers/scatters, 19.2 ms with row pieces.
template <int kWidth, class D, class T>
HWY_INLINE hn::Vec<D> load_stamp(D d, const T* p, std::size_t row_length) {
#if HWY_TARGET == HWY_SCALAR  // no halves; stamps are never taken with one lane
  return hn::LoadU(d, p + 0 * row_length);
#else
  if constexpr (hn::MaxLanes(D()) <= kWidth) {
    return hn::LoadU(d, p);
  } else {
    const hn::Half<D> dh;
    const std::size_t half_rows = hn::MaxLanes(dh) / kWidth;
    return hn::Combine(d, load_stamp<kWidth>(dh, p + half_rows * row_length, row_length),
                       load_stamp<kWidth>(dh, p, row_length));
  }
#endif
}

template <int kWidth, class D, class T>
HWY_INLINE void store_stamp(D d, hn::Vec<D> v, T* p, std::size_t row_length) {
#if HWY_TARGET == HWY_SCALAR
  hn::StoreU(v, d, p + 0 * row_length);
#else
  if constexpr (hn::MaxLanes(D()) <= kWidth) {
    hn::StoreU(v, d, p);
  } else {
    const hn::Half<D> dh;
    const std::size_t half_rows = hn::MaxLanes(dh) / kWidth;
    store_stamp<kWidth>(dh, hn::LowerHalf(dh, v), p, row_length);
    store_stamp<kWidth>(dh, hn::UpperHalf(dh, v), p + half_rows * row_length, row_length);
  }
#endif
}

template <SpanShading kShading, int kWidth, class Triangle>
HWY_INLINE std::size_t shade_stamp(const SpanState& state, const Triangle& t,
                                   const BlockConstants& c, const StampConstants& stamp, int x,
                                   int y, FloatMask covered, const SpanTarget& target,
                                   std::uint32_t* color, float* depth, PhongQueue* queue) {
  const FloatTag df;
  const PixelTag du;
  const Int32Tag di;
  // row_part per lane: base + dy (y - y0), then the columns: the row path's operations.
  const FloatVec lane_y = hn::ConvertTo(df, hn::Add(hn::Set(di, y - t.weights.y0), stamp.row));
  FloatVec row[3];
  for (int k = 0; k < 3; ++k) {
    row[k] = hn::Add(hn::Set(df, t.weights.base[k]), hn::Mul(hn::Set(df, t.weights.dy[k]), lane_y));
  }
  FloatVec screen[3], perspective[3];
  lane_weights<kShading>(c, row,
                         hn::ConvertTo(df, hn::Add(hn::Set(di, x - t.weights.x0), stamp.column)),
                         screen, perspective);
  FloatMask pass = covered;
  if (state.depth_test) {
    const FloatVec quantised = lane_depth(state, c, screen);
    const FloatVec stored = load_stamp<kWidth>(df, depth, target.depth_row_length);
    pass = hn::And(covered, depth_test_mask(state.depth_func, quantised, stored));
    if (state.depth_write) {
      store_stamp<kWidth>(df, hn::IfThenElse(pass, quantised, stored), depth,
                          target.depth_row_length);
    }
  }
  if (hn::AllFalse(df, pass)) return 0;
  if constexpr (kShading == SpanShading::Phong) {  // lit later, a vector at a time (PhongQueue)
    const hn::Vec<Int32Tag> row_length =
        hn::Set(di, static_cast<std::int32_t>(target.color_row_length));
    const hn::Vec<Int32Tag> pixel = hn::Add(
        hn::Set(di,
                static_cast<std::int32_t>(static_cast<std::size_t>(y) * target.color_row_length +
                                          static_cast<std::size_t>(x))),
        hn::Add(hn::Mul(stamp.row, row_length), stamp.column));
    return queue_phong_lanes(state, t, perspective, pass, hn::BitCast(du, pixel), *queue,
                             target.color);
  } else {
    hn::Vec<PixelTag> packed = lane_color<kShading>(c, perspective);
    const hn::Vec<PixelTag> old = load_stamp<kWidth>(du, color, target.color_row_length);
    if (state.write_mask != 0xFFFFFFFFu) {
      packed = hn::Or(hn::AndNot(c.write_mask, old), hn::And(packed, c.write_mask));
    }
    store_stamp<kWidth>(du, hn::IfThenElse(hn::RebindMask(du, pass), packed, old), color,
                        target.color_row_length);
    return hn::CountTrue(df, pass);
  }
}

// The block of lanes holding column x: blocks start at multiples of the lane count
// (SpanTarget).
HWY_INLINE int block_start(int x, std::size_t lanes) {
  return x - (x & (static_cast<int>(lanes) - 1));
}

// The row path's blocks of lanes over columns [x_begin, x_end).
HWY_INLINE int row_blocks(int x_begin, int x_end, std::size_t lanes) {
  const int first = block_start(x_begin, lanes);
  return (x_end - first + static_cast<int>(lanes) - 1) / static_cast<int>(lanes);
}

// The spans of rows y and y + 1 (a and b) by stamps of kWidth columns and two rows, where
// they take fewer vectors than the two rows' blocks (a triangle's short runs: sphere_6k's
// rows of about 18 pixels touch two blocks of 16 lanes each, half of their lanes idle) and
// every stamp lies in the writable rows and columns (SpanTarget). A lane's values do not
// depend on the stamp's shape (shade_stamp), so the pixels are the row path's. Returns
// false, having drawn nothing, where the rows' blocks are kept. Gouraud and Phong only: a
// flat lane costs too little for the stamps' own work (two row pieces a buffer, the lanes'
// rows and runs) to pay; round robins against the rows alone, 1920x1080, median of the
// rounds' ratios of the fastest frames: sphere_6k Gouraud one thread 0.935, two 0.936, Phong
// 0.946-0.959, flat 1.059; the layers Gouraud 0.977; the bunny, the dragon, sphere_1m within
// 1% (their triangles mostly take the small ones' stamps or fragments).
template <SpanShading kShading, int kWidth>
HWY_INLINE bool shade_span_pair(const SpanState& state, const SpanTriangle& t,
                                const BlockConstants& c, const StampConstants& stamp, const Span& a,
                                const Span& b, const SpanTarget& target, PhongQueue* queue,
                                std::uint64_t* passed) {
  const Int32Tag di;
  const FloatTag df;
  const std::size_t lanes = hn::Lanes(df);
  const int x0 = block_start(std::min(a.x_begin, b.x_begin), kWidth);
  const int x1 = std::max(a.x_end, b.x_end);
  const int stamps = (x1 - x0 + kWidth - 1) / kWidth;
  if (stamps >= row_blocks(a.x_begin, a.x_end, lanes) + row_blocks(b.x_begin, b.x_end, lanes) ||
      x0 < target.writable_x0 || x0 + stamps * kWidth > target.writable_x1 ||
      a.y < target.writable_y0 || a.y + 2 > target.writable_y1) {
    return false;
  }
  // Lanes of the first row take a's run, of the second b's.
  const auto second = stamp.row > hn::Zero(di);
  const hn::Vec<Int32Tag> begin =
      hn::IfThenElse(second, hn::Set(di, b.x_begin), hn::Set(di, a.x_begin));
  const hn::Vec<Int32Tag> end = hn::IfThenElse(second, hn::Set(di, b.x_end), hn::Set(di, a.x_end));
  std::uint32_t* color = target.color + static_cast<std::size_t>(a.y) * target.color_row_length;
  float* depth = target.depth + static_cast<std::size_t>(a.y) * target.depth_row_length;
  for (int x = x0; x < x1; x += kWidth) {
    const hn::Vec<Int32Tag> column = hn::Add(hn::Set(di, x), stamp.column);
    const FloatMask covered = hn::RebindMask(df, hn::AndNot(column < begin, column < end));
    if (hn::AllFalse(df, covered)) continue;
    *passed += shade_stamp<kShading, kWidth>(state, t, c, stamp, x, a.y, covered, target, color + x,
                                             depth + x, queue);
  }
  return true;
}

// ShadeSpans for a triangle shaded as kShading.
template <SpanShading kShading>
HWY_INLINE std::uint64_t shade_spans_as(const SpanState& state, const SpanTriangle& t,
                                        const Span* spans, std::size_t count,
                                        const SpanTarget& target, PhongQueue* queue) {
  const FloatTag df;
  const std::size_t lanes = hn::Lanes(df);
  const BlockConstants c = block_constants(state, t);
  if constexpr (kShading == SpanShading::Phong) queue_side_of(state, t, *queue, target.color);
  // Two rows of half the lanes each: 8 x 2 stamps with 16 lanes, 4 x 2 with 8 (none with 4).
  constexpr int kPairWidth = static_cast<int>(hn::MaxLanes(df) / 2);
  constexpr bool kPairs = kShading != SpanShading::Flat && (kPairWidth == 4 || kPairWidth == 8);
  [[maybe_unused]] StampConstants stamp;
  if constexpr (kPairs) stamp = stamp_constants<kPairWidth>();
  std::uint64_t passed = 0;
  for (std::size_t n = 0; n < count; ++n) {
    const Span& span = spans[n];
    if constexpr (kPairs) {
      if (n + 1 < count && spans[n + 1].y == span.y + 1 &&
          shade_span_pair<kShading, kPairWidth>(state, t, c, stamp, span, spans[n + 1], target,
                                                queue, &passed)) {
        ++n;
        continue;
      }
    }
    // WeightPlanes::at: (base + dy (y - y0)) + dx (x - x0), the row's part once.
    FloatVec row[3];
    for (int k = 0; k < 3; ++k) row[k] = hn::Set(df, t.weights.row_part(k, span.y));
    std::uint32_t* color_row =
        target.color + static_cast<std::size_t>(span.y) * target.color_row_length;
    float* depth_row = target.depth + static_cast<std::size_t>(span.y) * target.depth_row_length;
    // The lanes of the first block before x_begin are not covered.
    for (int x = block_start(span.x_begin, lanes); x < span.x_end; x += static_cast<int>(lanes)) {
      const FloatMask covered =
          hn::AndNot(hn::FirstN(df, static_cast<std::size_t>(std::max(span.x_begin - x, 0))),
                     hn::FirstN(df, static_cast<std::size_t>(span.x_end - x)));
      const bool whole_block =
          x >= target.writable_x0 && x + static_cast<int>(lanes) <= target.writable_x1;
      passed += shade_block<kShading>(state, t, c, row, x, covered, whole_block, color_row,
                                      depth_row, queue, target.color);
    }
  }
  return passed;
}

// body(shading) with the triangle's shading as a compile-time constant: one loop for each
// shading, with no shading branch in its blocks.
template <class Body>
HWY_INLINE std::uint64_t with_shading(SpanShading shading, Body&& body) {
  switch (shading) {
    case SpanShading::Flat:
      return body(std::integral_constant<SpanShading, SpanShading::Flat>{});
    case SpanShading::Gouraud:
      return body(std::integral_constant<SpanShading, SpanShading::Gouraud>{});
    case SpanShading::Phong:
      break;
  }
  return body(std::integral_constant<SpanShading, SpanShading::Phong>{});
}

std::uint64_t ShadeSpans(const SpanState& state, const SpanTriangle& t, const Span* spans,
                         std::size_t count, const SpanTarget& target, PhongQueue* queue) {
  return with_shading(t.shading, [&](auto shading) {
    return shade_spans_as<decltype(shading)::value>(state, t, spans, count, target, queue);
  });
}

// The end of the stamps of kWidth columns over the triangle's box, past its last column and
// row; whether they all lie in the caller's tile (every lane of a stamp is written back).
template <int kWidth>
HWY_INLINE bool stamps_fit(const SmallTriangleEdges& e, const SpanTarget& target,
                           std::size_t lanes) {
  const int rows = static_cast<int>(lanes) / kWidth;
  const int stamps_x1 = e.x0 + (e.x1 - e.x0 + kWidth - 1) / kWidth * kWidth;
  const int stamps_y1 = e.y0 + (e.y1 - e.y0 + rows - 1) / rows * rows;
  return e.x0 >= target.writable_x0 && stamps_x1 <= target.writable_x1 &&
         e.y0 >= target.writable_y0 && stamps_y1 <= target.writable_y1;
}

// How many stamps of kWidth columns cover a box of w x h pixels.
template <int kWidth>
HWY_INLINE int stamp_count(int w, int h, std::size_t lanes) {
  const int rows = static_cast<int>(lanes) / kWidth;
  return (w + kWidth - 1) / kWidth * ((h + rows - 1) / rows);
}

// The triangle's pixels by stamps of kWidth columns (stamps_fit holds): the fragments that
// pass, their count generated into *generated.
template <SpanShading kShading, int kWidth, class Triangle>
HWY_INLINE std::uint64_t shade_stamps(const SpanState& state, const Triangle& t,
                                      const BlockConstants& c, const SmallTriangleEdges& e,
                                      const SpanTarget& target, std::uint64_t* generated,
                                      PhongQueue* queue) {
  const FloatTag df;
  const Int32Tag di;
  const int stamp_rows = static_cast<int>(hn::Lanes(df)) / kWidth;
  const StampConstants stamp = stamp_constants<kWidth>();
  hn::Vec<Int32Tag> step_x[3], step_y[3];
  for (int i = 0; i < 3; ++i) {
    step_x[i] = hn::Set(di, e.step_x[i]);
    step_y[i] = hn::Set(di, e.step_y[i]);
  }
  std::uint64_t passed = 0;
  for (int y = e.y0; y < e.y1; y += stamp_rows) {
    for (int x = e.x0; x < e.x1; x += kWidth) {
      // The exact edge tests at each lane's pixel, as in the rows of shade_small_triangle_as.
      hn::Vec<Int32Tag> any_negative = hn::Zero(di);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t corner =
            e.origin[i] + e.step_x[i] * (x - e.x0) + e.step_y[i] * (y - e.y0);
        any_negative = hn::Or(
            any_negative, hn::Add(hn::Add(hn::Set(di, corner), hn::Mul(step_x[i], stamp.column)),
                                  hn::Mul(step_y[i], stamp.row)));
      }
      const auto in_box =
          hn::And(stamp.column < hn::Set(di, e.x1 - x), stamp.row < hn::Set(di, e.y1 - y));
      const FloatMask covered = hn::RebindMask(df, hn::And(any_negative > hn::Set(di, -1), in_box));
      if (hn::AllFalse(df, covered)) continue;
      *generated += hn::CountTrue(df, covered);
      passed += shade_stamp<kShading, kWidth>(
          state, t, c, stamp, x, y, covered, target,
          target.color + static_cast<std::size_t>(y) * target.color_row_length + x,
          target.depth + static_cast<std::size_t>(y) * target.depth_row_length + x, queue);
    }
  }
  return passed;
}

// ShadeSmallTriangle for a triangle shaded as kShading: a SpanTriangle, or a CompactTriangle.
template <SpanShading kShading, class Triangle>
HWY_INLINE std::uint64_t shade_small_triangle_as(const SpanState& state, const Triangle& t,
                                                 const SmallTriangleEdges& e,
                                                 const SpanTarget& target, std::uint64_t* fragments,
                                                 PhongQueue* queue) {
  const FloatTag df;
  const Int32Tag di;
  const std::size_t lanes = hn::Lanes(df);
  const BlockConstants c = block_constants(state, t);
  if constexpr (kShading == SpanShading::Phong) queue_side_of(state, t, *queue, target.color);
  std::uint64_t passed = 0, generated = 0;

  // Stamps (StampConstants) where the lanes make at least two rows of four (or one of eight)
  // and every stamp over the triangle's pixels lies in the caller's tile: one stamp for a
  // triangle of up to 4 x 4 pixels (AVX-512), where rows would take four blocks of lanes,
  // mostly empty. Eight columns where they take fewer stamps over the box than four (a
  // wide, low box; the bunny's small triangles, one thread: about a fifth fewer stamps).
  if (lanes >= 8) {
    const int w = e.x1 - e.x0, h = e.y1 - e.y0;
    if (stamp_count<8>(w, h, lanes) < stamp_count<4>(w, h, lanes) &&
        stamps_fit<8>(e, target, lanes)) {
      passed = shade_stamps<kShading, 8>(state, t, c, e, target, &generated, queue);
      *fragments = generated;
      return passed;
    }
    if (stamps_fit<4>(e, target, lanes)) {
      passed = shade_stamps<kShading, 4>(state, t, c, e, target, &generated, queue);
      *fragments = generated;
      return passed;
    }
  }

  const hn::Vec<Int32Tag> lane = hn::Iota(di, 0);
  hn::Vec<Int32Tag> step_x[3];
  for (int i = 0; i < 3; ++i) step_x[i] = hn::Set(di, e.step_x[i]);
  std::int32_t row_edge[3] = {e.origin[0], e.origin[1], e.origin[2]};
  for (int y = e.y0; y < e.y1; ++y) {
    FloatVec row[3];
    for (int k = 0; k < 3; ++k) row[k] = hn::Set(df, t.weights.row_part(k, y));
    std::uint32_t* color_row = target.color + static_cast<std::size_t>(y) * target.color_row_length;
    float* depth_row = target.depth + static_cast<std::size_t>(y) * target.depth_row_length;
    for (int x = block_start(e.x0, lanes); x < e.x1; x += static_cast<int>(lanes)) {
      // The exact edge tests (raster::for_each_covered_pixel) of the block's columns: covered
      // where all three biased edge values are >= 0, i.e. their OR has a clear sign bit.
      const hn::Vec<Int32Tag> column = hn::Add(hn::Set(di, x - e.x0), lane);
      hn::Vec<Int32Tag> any_negative = hn::Zero(di);
      for (int i = 0; i < 3; ++i) {
        any_negative =
            hn::Or(any_negative, hn::Add(hn::Set(di, row_edge[i]), hn::Mul(step_x[i], column)));
      }
      const FloatMask inside = hn::RebindMask(df, any_negative > hn::Set(di, -1));
      const FloatMask covered = hn::And(
          inside, hn::AndNot(hn::FirstN(df, static_cast<std::size_t>(std::max(e.x0 - x, 0))),
                             hn::FirstN(df, static_cast<std::size_t>(e.x1 - x))));
      if (hn::AllFalse(df, covered)) continue;
      generated += hn::CountTrue(df, covered);
      const bool whole_block =
          x >= target.writable_x0 && x + static_cast<int>(lanes) <= target.writable_x1;
      passed += shade_block<kShading>(state, t, c, row, x, covered, whole_block, color_row,
                                      depth_row, queue, target.color);
    }
    for (int i = 0; i < 3; ++i) row_edge[i] += e.step_y[i];
  }
  *fragments = generated;
  return passed;
}

std::uint64_t ShadeSmallTriangle(const SpanState& state, const SpanTriangle& t,
                                 const SmallTriangleEdges& e, const SpanTarget& target,
                                 std::uint64_t* fragments, PhongQueue* queue) {
  return with_shading(t.shading, [&](auto shading) {
    return shade_small_triangle_as<decltype(shading)::value>(state, t, e, target, fragments, queue);
  });
}

// A record's triangle for the small triangles' loop, and whether it is a small one: a
// PreparedTriangle's SpanTriangle and flag; a CompactTriangle is both, always small. Then its
// edges over its box inside `writable` (false where that is empty).
HWY_INLINE const SpanTriangle& triangle_of(const PreparedTriangle& r) {
  return r.span;
}
HWY_INLINE bool is_small(const PreparedTriangle& r) {
  return r.small;
}
HWY_INLINE const CompactTriangle& triangle_of(const CompactTriangle& r) {
  return r;
}
HWY_INLINE bool is_small(const CompactTriangle&) {
  return true;
}
// draw_prepared_triangle's edges and raster::EdgeWalk at the box's first centre: exact in 32
// bits for a small triangle (SmallTriangleEdges).
HWY_INLINE bool small_edges_of(const PreparedTriangle& r, const PixelRect& writable,
                               SmallTriangleEdges& e) {
  const PixelRect box = raster::intersect(r.bounds, writable);
  if (box.x0 >= box.x1 || box.y0 >= box.y1) return false;
  e = {box.x0, box.y0, box.x1, box.y1, {}, {}, {}};
  const std::int64_t px0 = raster::pixel_center_fixed(box.x0);
  const std::int64_t py0 = raster::pixel_center_fixed(box.y0);
  for (int i = 0; i < 3; ++i) {
    const PreparedTriangle::Edge& edge = r.edge[i];
    const std::int64_t bias = (r.edge_biases >> i) & 1u ? -1 : 0;
    e.origin[i] = static_cast<std::int32_t>(std::int64_t{edge.a} * px0 +
                                            std::int64_t{edge.b} * py0 + edge.c + bias);
    e.step_x[i] = static_cast<std::int32_t>(std::int64_t{edge.a} * raster::kSubpixelScale);
    e.step_y[i] = static_cast<std::int32_t>(std::int64_t{edge.b} * raster::kSubpixelScale);
  }
  return true;
}
// A compact triangle holds them at its box's first centre: moved to the first centre inside
// `writable` in wrapping 32-bit sums, congruent modulo 2^32 to the 64-bit values the
// PreparedTriangle overload truncates, so the same bits.
HWY_INLINE bool small_edges_of(const CompactTriangle& r, const PixelRect& writable,
                               SmallTriangleEdges& e) {
  const PixelRect box = raster::intersect(r.bounds(), writable);
  if (box.x0 >= box.x1 || box.y0 >= box.y1) return false;
  e = {box.x0, box.y0, box.x1, box.y1, {}, {}, {}};
  const auto columns = static_cast<std::uint32_t>(box.x0 - r.weights.x0);
  const auto rows = static_cast<std::uint32_t>(box.y0 - r.weights.y0);
  for (int i = 0; i < 3; ++i) {
    e.origin[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(r.origin[i]) +
                                            static_cast<std::uint32_t>(r.step_x[i]) * columns +
                                            static_cast<std::uint32_t>(r.step_y[i]) * rows);
    e.step_x[i] = r.step_x[i];
    e.step_y[i] = r.step_y[i];
  }
  return true;
}

// ShadeSmallRecords for records shaded as kShading (PreparedTriangle or CompactTriangle).
template <SpanShading kShading, class Record>
HWY_INLINE std::size_t shade_small_records_as(const SpanState& state, const Record* const* records,
                                              std::size_t count, const SpanTarget& target,
                                              std::uint64_t* fragments, std::uint64_t* passed,
                                              PhongQueue* queue) {
  const PixelRect writable{target.writable_x0, target.writable_y0, target.writable_x1,
                           target.writable_y1};
  std::size_t k = 0;
  for (; k < count; ++k) {
    const Record& r = *records[k];
    if (!is_small(r) || triangle_of(r).shading != kShading) break;
    SmallTriangleEdges e;
    if (!small_edges_of(r, writable, e)) continue;
    std::uint64_t generated = 0;
    *passed +=
        shade_small_triangle_as<kShading>(state, triangle_of(r), e, target, &generated, queue);
    *fragments += generated;
  }
  return k;
}

// shade_small_records_as for the shading of the first record (ShadeSmallRecords,
// ShadeCompactRecords).
template <class Record>
HWY_INLINE std::size_t shade_records_of_first_shading(const SpanState& state,
                                                      const Record* const* records,
                                                      std::size_t count, const SpanTarget& target,
                                                      std::uint64_t* fragments,
                                                      std::uint64_t* passed, PhongQueue* queue) {
  if (count == 0) return 0;
  return with_shading(triangle_of(*records[0]).shading, [&](auto shading) {
    return shade_small_records_as<decltype(shading)::value>(state, records, count, target,
                                                            fragments, passed, queue);
  });
}

std::size_t ShadeSmallRecords(const SpanState& state, const PreparedTriangle* const* records,
                              std::size_t count, const SpanTarget& target, std::uint64_t* fragments,
                              std::uint64_t* passed, PhongQueue* queue) {
  return shade_records_of_first_shading(state, records, count, target, fragments, passed, queue);
}

std::size_t ShadeCompactRecords(const SpanState& state, const CompactTriangle* const* records,
                                std::size_t count, const SpanTarget& target,
                                std::uint64_t* fragments, std::uint64_t* passed,
                                PhongQueue* queue) {
  return shade_records_of_first_shading(state, records, count, target, fragments, passed, queue);
}

std::size_t PhongBatchPixels() {
  return kPhongBatch * hn::Lanes(FloatTag());
}

void LightPhongBatch(const SpanState& state, PhongQueue& queue, std::uint32_t* color) {
  light_batch(state, queue, color);
}

void FlushPhongQueue(const SpanState& state, PhongQueue& queue, std::uint32_t* color) {
  flush_queued(state, queue, color);
}

}  // namespace softgl::pipeline::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace softgl::pipeline {

HWY_EXPORT(ShadeSpans);
HWY_EXPORT(ShadeSmallTriangle);
HWY_EXPORT(ShadeSmallRecords);
HWY_EXPORT(ShadeCompactRecords);
HWY_EXPORT(FlushPhongQueue);
HWY_EXPORT(PhongBatchPixels);
HWY_EXPORT(LightPhongBatch);

std::size_t phong_batch_pixels() {
  return HWY_DYNAMIC_DISPATCH(PhongBatchPixels)();
}

void light_phong_batch(const SpanState& state, PhongQueue& queue, std::uint32_t* color) {
  HWY_DYNAMIC_DISPATCH(LightPhongBatch)(state, queue, color);
}

std::uint64_t shade_spans(const SpanState& state, const SpanTriangle& triangle, const Span* spans,
                          std::size_t count, const SpanTarget& target, PhongQueue* phong_queue) {
  return HWY_DYNAMIC_DISPATCH(ShadeSpans)(state, triangle, spans, count, target, phong_queue);
}

std::uint64_t shade_small_triangle(const SpanState& state, const SpanTriangle& triangle,
                                   const SmallTriangleEdges& edges, const SpanTarget& target,
                                   std::uint64_t* fragments, PhongQueue* phong_queue) {
  return HWY_DYNAMIC_DISPATCH(ShadeSmallTriangle)(state, triangle, edges, target, fragments,
                                                  phong_queue);
}

std::size_t shade_small_records(const SpanState& state, const PreparedTriangle* const* records,
                                std::size_t count, const SpanTarget& target,
                                std::uint64_t* fragments, std::uint64_t* passed,
                                PhongQueue* phong_queue) {
  return HWY_DYNAMIC_DISPATCH(ShadeSmallRecords)(state, records, count, target, fragments, passed,
                                                 phong_queue);
}

std::size_t shade_compact_records(const SpanState& state, const CompactTriangle* const* records,
                                  std::size_t count, const SpanTarget& target,
                                  std::uint64_t* fragments, std::uint64_t* passed,
                                  PhongQueue* phong_queue) {
  return HWY_DYNAMIC_DISPATCH(ShadeCompactRecords)(state, records, count, target, fragments, passed,
                                                   phong_queue);
}

void flush_phong_queue(const SpanState& state, PhongQueue& queue, std::uint32_t* color) {
  if (queue.count > 0) HWY_DYNAMIC_DISPATCH(FlushPhongQueue)(state, queue, color);
}

}  // namespace softgl::pipeline
#endif
