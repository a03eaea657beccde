// prepare_tiny_triangles (tiny_triangles.hpp), once per SIMD target through Highway's
// foreach_target, the best one picked at run time (HWY_DYNAMIC_DISPATCH). Each step names the
// scalar code whose operations it repeats: prepare_triangle and tiny_covered_centres
// (triangle_stage.cpp), raster::setup_triangle (triangle_setup.cpp), cull::twice_signed_area,
// fragment_of and quantised_depth.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pipeline/tiny_triangles.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <bit>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "cull/cull.hpp"
#include "pipeline/fragment_lanes-inl.hpp"
#include "pipeline/tiny_triangles.hpp"
#include "shade/fragment_shading.hpp"

#ifndef SOFTGL_PIPELINE_TINY_LAYOUT
#define SOFTGL_PIPELINE_TINY_LAYOUT  // once, not once per target
namespace softgl::pipeline::tiny_layout {
// Where the lanes gather a window vertex's fields from, in floats from its start.
inline constexpr int kStride = sizeof(WindowVertex) / sizeof(float);
inline constexpr int kX = offsetof(WindowVertex, xy) / sizeof(float);
inline constexpr int kZ = offsetof(WindowVertex, z) / sizeof(float);
inline constexpr int kInvW = offsetof(WindowVertex, inv_w) / sizeof(float);
inline constexpr int kColor = offsetof(WindowVertex, front_color) / sizeof(float);
inline constexpr int kEyePosition = offsetof(WindowVertex, eye_position) / sizeof(float);
inline constexpr int kEyeNormal = offsetof(WindowVertex, eye_normal) / sizeof(float);
static_assert(sizeof(WindowVertex) % sizeof(float) == 0 && offsetof(WindowVertex, xy) == 0 &&
              offsetof(WindowVertex, front_color) % sizeof(float) == 0 &&
              offsetof(WindowVertex, eye_position) % sizeof(float) == 0 &&
              offsetof(WindowVertex, eye_normal) % sizeof(float) == 0);
// The snapped coordinates of a triangle the lanes settle lie within this many subpixels of
// each other (16 pixels, the span loop's small triangles: kSmallTriangleSize): each edge's a
// and b, and each candidate centre's distance to a corner, are then at most 2^12, every edge
// value at most 2^25 in magnitude, exact in 32-bit lanes. Wider triangles are left to
// prepare_triangle. (8 pixels until 2026-12-22: the bunny's triangles of 8 to 16 pixels went
// one at a time through prepare_triangle, 4.7% of its one-thread frame.)
inline constexpr int kMaxExtent = 16 * raster::kSubpixelScale;
static_assert(kMaxExtent <= kSmallTriangleSize * raster::kSubpixelScale,
              "the lanes' records are small ones (PreparedTriangle::small)");
}  // namespace softgl::pipeline::tiny_layout
#endif

HWY_BEFORE_NAMESPACE();
namespace softgl::pipeline::HWY_NAMESPACE {
namespace layout = tiny_layout;

using Int32Vec = hn::Vec<Int32Tag>;
using Int32Mask = hn::Mask<Int32Tag>;
using PixelVec = hn::Vec<PixelTag>;
constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(float);
static_assert(kTinyBatch % kMaxLanes == 0, "whole vectors of triangles in a batch");

// The double arithmetic runs on parts of a float vector whose doubles fill one vector: its
// halves, or the one lane of the scalar target.
#if HWY_TARGET == HWY_SCALAR
constexpr int kParts = 1;
using PartTag = FloatTag;
#else
constexpr int kParts = 2;
using PartTag = HalfTag;
#endif
using DoubleTag = hn::Rebind<double, PartTag>;
using DoubleVec = hn::Vec<DoubleTag>;

// Part p (0 the lower) of a float or int32 vector, as doubles.
template <class V>
HWY_INLINE DoubleVec part_as_double(V v, int p) {
#if HWY_TARGET == HWY_SCALAR
  (void)p;
  return hn::PromoteTo(DoubleTag(), v);
#else
  const hn::Half<hn::DFromV<V> > dh;
  return hn::PromoteTo(DoubleTag(), p == 0 ? hn::LowerHalf(dh, v) : hn::UpperHalf(dh, v));
#endif
}

// The float vector of parts[0] (lower) and parts[1], each rounded once to float.
HWY_INLINE FloatVec join_as_float(const DoubleVec parts[kParts]) {
#if HWY_TARGET == HWY_SCALAR
  return hn::DemoteTo(FloatTag(), parts[0]);
#else
  const HalfTag dh;
  return hn::Combine(FloatTag(), hn::DemoteTo(dh, parts[1]), hn::DemoteTo(dh, parts[0]));
#endif
}

// One corner of a vector of triangles, gathered from its window vertex and codes: first what
// the accept, facing and setup read, the rest (gather_shading) only for a vector that has a
// triangle to shade.
struct Corner {
  FloatVec x, y, z, inv_w, color[4];
  FloatVec eye[6];  // Phong: the eye position and normal (the window vertex's copies)
  Int32Vec codes;   // the vertex's VertexCodes word
  Int32Vec snapped_x, snapped_y;
};

// Field `offset` (in floats) of the window vertices `vertex`.
HWY_INLINE FloatVec gather_field(const WindowVertex* window, Int32Vec vertex, int offset) {
  const Int32Tag di;
  const Int32Vec fields = hn::Mul(vertex, hn::Set(di, layout::kStride));
  return hn::GatherIndex(FloatTag(), reinterpret_cast<const float*>(window),
                         hn::Add(fields, hn::Set(di, offset)));
}

#if HWY_TARGET != HWY_SCALAR
// Vector d of 16-byte blocks, block b the four floats at blocks[b].
template <class D>
HWY_INLINE hn::Vec<D> load_blocks(D d, const float* const* blocks) {
  constexpr std::size_t kBlocks = hn::MaxLanes(D()) / 4;
  if constexpr (kBlocks == 1) {
    return hn::LoadU(d, blocks[0]);
  } else {
    const hn::Half<D> dh;
    return hn::Combine(d, load_blocks(dh, blocks + kBlocks / 2), load_blocks(dh, blocks));
  }
}

#endif

// Fields offset..offset+3 (in floats) of the window vertices vertex[0..lanes-1], a vector
// each: gather_field's values, from one 16-byte load per lane, put together a block of four
// lanes at a time and transposed within the blocks. A gather of 16 lanes costs about 4 ns on
// this project's AMD EPYC (Zen 5), four times what the loads and shuffles of four fields do
// (see the commit); the scalar target keeps the gathers.
template <class D>
HWY_INLINE void load_fields4(D d, const WindowVertex* window, const std::int32_t* vertex,
                             int offset, hn::Vec<D> out[4]) {
#if HWY_TARGET == HWY_SCALAR
  (void)d;
  const Int32Vec lanes = hn::Load(Int32Tag(), vertex);
  for (int f = 0; f < 4; ++f) out[f] = gather_field(window, lanes, offset + f);
#else
  static_assert(hn::MaxLanes(D()) % 4 == 0);
  constexpr std::size_t kBlocks = hn::MaxLanes(D()) / 4;
  const float* at[4][kBlocks];  // at[k][b]: lane 4 b + k
  for (std::size_t b = 0; b < kBlocks; ++b) {
    for (int k = 0; k < 4; ++k) {
      at[k][b] = reinterpret_cast<const float*>(window + vertex[4 * b + k]) + offset;
    }
  }
  const hn::Vec<D> a = load_blocks(d, at[0]), b = load_blocks(d, at[1]);
  const hn::Vec<D> c = load_blocks(d, at[2]), e = load_blocks(d, at[3]);
  const hn::Repartition<std::uint64_t, D> d64;
  const auto ab_low = hn::BitCast(d64, hn::InterleaveLower(d, a, b));   // a0 b0 a1 b1
  const auto ce_low = hn::BitCast(d64, hn::InterleaveLower(d, c, e));   // c0 e0 c1 e1
  const auto ab_high = hn::BitCast(d64, hn::InterleaveUpper(d, a, b));  // a2 b2 a3 b3
  const auto ce_high = hn::BitCast(d64, hn::InterleaveUpper(d, c, e));  // c2 e2 c3 e3
  out[0] = hn::BitCast(d, hn::InterleaveLower(d64, ab_low, ce_low));
  out[1] = hn::BitCast(d, hn::InterleaveUpper(d64, ab_low, ce_low));
  out[2] = hn::BitCast(d, hn::InterleaveLower(d64, ab_high, ce_high));
  out[3] = hn::BitCast(d, hn::InterleaveUpper(d64, ab_high, ce_high));
#endif
}

// raster::snap_to_subpixel in float: d = 256 v is exact, and its rounding half away from
// zero, trunc(d) plus the sign where |d - trunc(d)| >= 1/2, is exact as well; the result lies
// within the setup's range (raster::kMaxWindowCoordinate), well inside int32.
HWY_INLINE Int32Vec snap(FloatVec v) {
  const FloatTag df;
  const FloatVec d = hn::Mul(v, hn::Set(df, static_cast<float>(raster::kSubpixelScale)));
  const FloatVec whole = hn::Trunc(d);
  const FloatVec away = hn::IfThenElse(d < hn::Zero(df), hn::Set(df, -1.0f), hn::Set(df, 1.0f));
  const FloatMask rounds_away = hn::Abs(hn::Sub(d, whole)) >= hn::Set(df, 0.5f);
  return hn::ConvertTo(Int32Tag(), hn::Add(whole, hn::IfThenElseZero(rounds_away, away)));
}

HWY_INLINE Corner gather_corner(const WindowVertex* window, const VertexCodes* codes,
                                Int32Vec vertex, const std::int32_t* vertex_lanes) {
  const Int32Tag di;
  Corner c;
  static_assert(layout::kZ == layout::kX + 2 && layout::kInvW == layout::kX + 3);
  FloatVec position[4];  // x, y, z, 1 / w
  load_fields4(FloatTag(), window, vertex_lanes, layout::kX, position);
  c.x = position[0];
  c.y = position[1];
  c.z = position[2];
  c.inv_w = position[3];
  c.codes = hn::GatherIndex(di, reinterpret_cast<const std::int32_t*>(codes), vertex);
  c.snapped_x = snap(c.x);
  c.snapped_y = snap(c.y);
  return c;
}

// What the corner's shading interpolates: the front colour (Gouraud) or the eye position and
// normal (Phong); zeros for what it does not read.
HWY_INLINE void gather_shading(const WindowVertex* window, const std::int32_t* vertex_lanes,
                               SpanShading shading, Corner& c) {
  const FloatTag df;
  for (int ch = 0; ch < 4; ++ch) c.color[ch] = hn::Zero(df);
  for (int e = 0; e < 6; ++e) c.eye[e] = hn::Zero(df);
  if (shading == SpanShading::Gouraud) {
    load_fields4(df, window, vertex_lanes, layout::kColor, c.color);
  } else if (shading == SpanShading::Phong) {
    // Position x y z and normal x; then position z and normal x y z (the last four floats).
    static_assert(layout::kEyeNormal == layout::kEyePosition + 3 &&
                  layout::kEyeNormal + 3 == layout::kStride);
    FloatVec first[4], last[4];
    load_fields4(df, window, vertex_lanes, layout::kEyePosition, first);
    load_fields4(df, window, vertex_lanes, layout::kEyeNormal - 1, last);
    for (int e = 0; e < 3; ++e) {
      c.eye[e] = first[e];
      c.eye[3 + e] = last[1 + e];
    }
  }
}

// a - b, held to +-2^12: exact for the triangles the lanes settle (tiny_layout::kMaxExtent),
// and no overflow in the products of the others' lanes, whose results are not used.
HWY_INLINE Int32Vec bounded_difference(Int32Vec a, Int32Vec b) {
  const Int32Tag di;
  constexpr int kBound = 1 << 12;
  static_assert(layout::kMaxExtent <= kBound);
  return hn::Min(hn::Max(hn::Sub(a, b), hn::Set(di, -kBound)), hn::Set(di, kBound));
}

// Rows r[0..N-1] of N 32-bit lanes each (N the vector's lanes) transposed in place: r[j]
// becomes lane j of every row. Four rows at a time within each 16-byte block (two rounds of
// interleaves), then the blocks of the four-row groups put together (N 8 or 16).
template <class D>
HWY_INLINE void transpose_square(D d, hn::Vec<D>* r) {
#if HWY_TARGET == HWY_SCALAR  // one lane: a row is its own column
  (void)d, (void)r;
#else
  constexpr std::size_t kN = hn::MaxLanes(D());
  static_assert(kN == 4 || kN == 8 || kN == 16);
  const hn::Repartition<std::uint64_t, D> d64;
  using V = hn::Vec<D>;
  V c[kN];  // c[4 g + k]: column k of each block of rows 4 g .. 4 g + 3
  for (std::size_t g = 0; g < kN / 4; ++g) {
    const V* q = r + 4 * g;
    const V t0 = hn::InterleaveLower(d, q[0], q[1]), t1 = hn::InterleaveUpper(d, q[0], q[1]);
    const V t2 = hn::InterleaveLower(d, q[2], q[3]), t3 = hn::InterleaveUpper(d, q[2], q[3]);
    const auto wide = [&](V v) { return hn::BitCast(d64, v); };
    c[4 * g + 0] = hn::BitCast(d, hn::InterleaveLower(d64, wide(t0), wide(t2)));
    c[4 * g + 1] = hn::BitCast(d, hn::InterleaveUpper(d64, wide(t0), wide(t2)));
    c[4 * g + 2] = hn::BitCast(d, hn::InterleaveLower(d64, wide(t1), wide(t3)));
    c[4 * g + 3] = hn::BitCast(d, hn::InterleaveUpper(d64, wide(t1), wide(t3)));
  }
  // Column 4 b + k: block b of c[k], c[4 + k], ... in turn.
  for (std::size_t k = 0; k < 4; ++k) {
    if constexpr (kN == 4) {
      r[k] = c[k];
    } else if constexpr (kN == 8) {
      r[k] = hn::ConcatLowerLower(d, c[4 + k], c[k]);
      r[4 + k] = hn::ConcatUpperUpper(d, c[4 + k], c[k]);
    } else {
      const V x0 = hn::OddEvenBlocks(hn::SwapAdjacentBlocks(c[4 + k]), c[k]);
      const V x1 = hn::OddEvenBlocks(c[4 + k], hn::SwapAdjacentBlocks(c[k]));
      const V x2 = hn::OddEvenBlocks(hn::SwapAdjacentBlocks(c[12 + k]), c[8 + k]);
      const V x3 = hn::OddEvenBlocks(c[12 + k], hn::SwapAdjacentBlocks(c[8 + k]));
      r[k] = hn::ConcatLowerLower(d, x2, x0);
      r[4 + k] = hn::ConcatLowerLower(d, x3, x1);
      r[8 + k] = hn::ConcatUpperUpper(d, x2, x0);
      r[12 + k] = hn::ConcatUpperUpper(d, x3, x1);
    }
  }
#endif
}

// A CompactTriangle's 48 words, by offset: what write_records puts where.
namespace record_words {
inline constexpr std::size_t kCount = sizeof(CompactTriangle) / sizeof(std::int32_t);
inline constexpr std::size_t kWeights = offsetof(CompactTriangle, weights) / 4;
inline constexpr std::size_t kBase = kWeights + offsetof(raster::WeightPlanes, base) / 4;
inline constexpr std::size_t kDx = kWeights + offsetof(raster::WeightPlanes, dx) / 4;
inline constexpr std::size_t kDy = kWeights + offsetof(raster::WeightPlanes, dy) / 4;
inline constexpr std::size_t kInvW = offsetof(CompactTriangle, inv_w) / 4;
inline constexpr std::size_t kZ0 = offsetof(CompactTriangle, z0) / 4;
inline constexpr std::size_t kDz1 = offsetof(CompactTriangle, dz1) / 4;
inline constexpr std::size_t kDz2 = offsetof(CompactTriangle, dz2) / 4;
inline constexpr std::size_t kValues = offsetof(CompactTriangle, vertex_values) / 4;
inline constexpr std::size_t kFlatColor = offsetof(CompactTriangle, flat_color) / 4;
inline constexpr std::size_t kShading = offsetof(CompactTriangle, shading) / 4;
inline constexpr std::size_t kOrigin = offsetof(CompactTriangle, origin) / 4;
inline constexpr std::size_t kStepX = offsetof(CompactTriangle, step_x) / 4;
inline constexpr std::size_t kStepY = offsetof(CompactTriangle, step_y) / 4;
inline constexpr std::size_t kX1 = offsetof(CompactTriangle, x1) / 4;
inline constexpr std::size_t kY1 = offsetof(CompactTriangle, y1) / 4;
static_assert(kCount == 48 && kCount % kMaxLanes == 0 && offsetof(raster::WeightPlanes, x0) == 0 &&
              offsetof(raster::WeightPlanes, y0) == 4 &&
              offsetof(CompactTriangle, shading) % 4 == 0 && kY1 == kCount - 1 &&
              std::is_trivially_copyable_v<CompactTriangle>);
}  // namespace record_words

// The records of the `prepared` lanes (prepare_triangle's span_shading_of, span_geometry_of
// and edges; the fields a flat, Gouraud or front-side Phong triangle's shading reads) into
// records[count++] in lane order, the slot of each into slots[lane]. A record's 48 words are
// made as 48 vectors (one word of every lane's record each), transposed a square of them at
// a time (transpose_square), so that each record is written as whole vectors. Field by field
// from arrays of the lanes' values, stored just before and read back a word at a time, the
// bunny's frame was 2-4% slower (round robins of frame_bench, two threads, median of the
// rounds' ratios: Gouraud 0.979, flat 0.974, Phong 0.963; one thread 0.973; sphere_1m 0.982),
// and 7% slower with the words so read from the vectors made here (a try, dropped).
// Each edge at the box's first pixel centre as shade_small_records starts a
// PreparedTriangle's (SmallTriangleEdges): a (px - x) + b (py - y) + bias, which `edge_at_first`
// holds without the bias, exact in 32 bits for the lanes' triangles (layout::kMaxExtent), and
// steps of a and b times a pixel's subpixels. Words a shading does not read are written 0.
HWY_INLINE void write_records(Int32Mask prepared, const Int32Vec edge_at_first[3],
                              const Int32Vec edge_a[3], const Int32Vec edge_b[3],
                              const Int32Vec bias[3], Int32Vec box_x0, Int32Vec box_x1,
                              Int32Vec box_y0, Int32Vec box_y1, const FloatVec base[3],
                              const FloatVec step_x[3], const FloatVec step_y[3], const Corner v[3],
                              PixelVec flat, SpanShading shading, CompactTriangle* records,
                              std::uint32_t& count, std::uint8_t* slots) {
  namespace w = record_words;
  const Int32Tag di;
  const auto word = [&](auto vec) { return hn::BitCast(di, vec); };
  constexpr std::size_t kN = hn::MaxLanes(Int32Tag());
  Int32Vec words[w::kCount];
  for (Int32Vec& each : words) each = hn::Zero(di);
  words[w::kWeights] = box_x0;
  words[w::kWeights + 1] = box_y0;
  for (int k = 0; k < 3; ++k) {
    words[w::kBase + k] = word(base[k]);
    words[w::kDx + k] = word(step_x[k]);
    words[w::kDy + k] = word(step_y[k]);
    words[w::kInvW + k] = word(v[k].inv_w);
    words[w::kOrigin + k] = hn::Add(edge_at_first[k], bias[k]);
    words[w::kStepX + k] = hn::ShiftLeft<raster::kSubpixelBits>(edge_a[k]);
    words[w::kStepY + k] = hn::ShiftLeft<raster::kSubpixelBits>(edge_b[k]);
  }
  words[w::kZ0] = word(v[0].z);
  words[w::kDz1] = word(hn::Sub(v[1].z, v[0].z));
  words[w::kDz2] = word(hn::Sub(v[2].z, v[0].z));
  for (int k = 0; k < 3; ++k) {
    if (shading == SpanShading::Gouraud) {
      for (int ch = 0; ch < 4; ++ch) words[w::kValues + 4 * k + ch] = word(v[k].color[ch]);
    } else if (shading == SpanShading::Phong) {  // SpanTriangle::vertex_values' Phong layout
      for (int e = 0; e < 3; ++e) {
        words[w::kValues + 3 * k + e] = word(v[k].eye[e]);
        words[w::kValues + SpanTriangle::kEyeNormals + 3 * k + e] = word(v[k].eye[3 + e]);
      }
    }
  }
  words[w::kFlatColor] = word(flat);  // 0 unless flat
  // The shading in the word's first byte, the rest of the word padding.
  static_assert(std::endian::native == std::endian::little);
  words[w::kShading] = hn::Set(di, static_cast<std::int32_t>(shading));
  words[w::kX1] = box_x1;
  words[w::kY1] = box_y1;
  for (std::size_t square = 0; square < w::kCount; square += kN) {
    transpose_square(di, words + square);
  }
  // words[square + i]: words square .. square + kN - 1 of lane i's record.
  std::uint8_t mask_bytes[8] = {};
  hn::StoreMaskBits(di, prepared, mask_bytes);
  std::uint32_t lane_bits = 0;
  std::memcpy(&lane_bits, mask_bytes, sizeof(lane_bits));
  lane_bits &= kN >= 32 ? ~0u : (1u << kN) - 1u;
  for (; lane_bits != 0; lane_bits &= lane_bits - 1) {
    const auto i = static_cast<std::size_t>(std::countr_zero(lane_bits));
    slots[i] = static_cast<std::uint8_t>(count);
    auto* to = reinterpret_cast<std::int32_t*>(records + count++);
    for (std::size_t square = 0; square < w::kCount; square += kN) {
      hn::Store(words[square + i], di, to + square);
    }
  }
}

void PrepareTinyTriangles(const DrawContext& ctx, const VertexCodes* codes,
                          const TinyCorners& corners, std::size_t n, TinyBatch& out,
                          CompactTriangle* records) {
  const FloatTag df;
  const Int32Tag di;
  const PixelTag du;
  const std::size_t lanes_total = hn::Lanes(df);
  const DrawState& state = ctx.state;
  const bool gouraud = state.shading == ShadingModel::Gouraud;
  const bool phong = state.shading == ShadingModel::Phong;
  const SpanShading shading =
      gouraud ? SpanShading::Gouraud : (phong ? SpanShading::Phong : SpanShading::Flat);
  const bool ccw = state.front_face == FrontFace::CCW;
  const bool cull_front = cull::is_culled(true, state.cull);
  const bool cull_back = cull::is_culled(false, state.cull);
  const bool back_colors = shade::back_colors_used(state);
  const Int32Vec zero = hn::Zero(di), one = hn::Set(di, 1);
  const Int32Mask every = hn::FirstN(di, lanes_total), none = hn::FirstN(di, 0);
  out.accepted = out.culled = out.rasterized = out.rejected = out.records = 0;

  for (std::size_t t0 = 0; t0 < n; t0 += lanes_total) {
    const std::size_t m = std::min(lanes_total, n - t0);
    // Lanes past the last primitive, and those of points and lines, take the first
    // primitive's corners (read, never settled).
    const auto load_index = [&](const std::uint32_t* lanes) {
      return hn::BitCast(di, hn::Load(du, lanes + t0));
    };
    const Int32Vec provoking = load_index(corners.provoking);
    const Int32Mask live =
        hn::AndNot(hn::Eq(provoking, hn::Set(di, static_cast<int>(TinyCorners::kNoTriangle))),
                   hn::FirstN(di, m));
    Int32Vec index[3];
    for (int k = 0; k < 3; ++k) {
      index[k] = hn::IfThenElse(live, load_index(corners.corner[k]),
                                hn::Set(di, static_cast<int>(corners.corner[0][0])));
    }
    const WindowVertex* window = ctx.window_vertices.data();
    HWY_ALIGN std::int32_t index_lanes[3][kMaxLanes];
    Corner v[3];
    for (int k = 0; k < 3; ++k) {
      hn::Store(index[k], di, index_lanes[k]);
      v[k] = gather_corner(window, codes, index[k], index_lanes[k]);
    }
    // Flat takes the provoking vertex's front colour from its window vertex when it is a
    // corner (else the triangle is the scalar path's: prepare_triangle reads the varyings).
    const Int32Mask corner_provokes =
        hn::Or(hn::Or(hn::Eq(provoking, index[0]), hn::Eq(provoking, index[1])),
               hn::Eq(provoking, index[2]));
    // Each lane's outcome and covered candidates: Scalar, else Prepared where it has a record,
    // else Fragments where a candidate is covered, else Finished.
    const auto settle = [&](Int32Mask scalar, Int32Vec covered_bits, Int32Mask prepared) {
      const auto as_lanes = [&](TinyOutcome o) { return hn::Set(di, static_cast<int>(o)); };
      const Int32Vec outcome =
          hn::IfThenElse(scalar, as_lanes(TinyOutcome::Scalar),
                         hn::IfThenElse(prepared, as_lanes(TinyOutcome::Prepared),
                                        hn::IfThenElse(hn::Ne(covered_bits, zero),
                                                       as_lanes(TinyOutcome::Fragments),
                                                       as_lanes(TinyOutcome::Finished))));
      HWY_ALIGN std::int32_t outcome_lanes[kMaxLanes], covered_lanes[kMaxLanes];
      hn::Store(outcome, di, outcome_lanes);
      hn::Store(covered_bits, di, covered_lanes);
      for (std::size_t i = 0; i < m; ++i) {
        out.outcome[t0 + i] = static_cast<TinyOutcome>(outcome_lanes[i]);
        out.covered[t0 + i] = static_cast<std::uint8_t>(covered_lanes[i]);
      }
    };

    // prepare_triangle's trivial accept: every corner valid and windowed, none beyond the
    // guard band or a user plane, not all beyond one view-volume plane. Anything else is the
    // scalar path's (rejection, clipping, an unplaceable corner).
    const Int32Vec all = hn::And(hn::And(v[0].codes, v[1].codes), v[2].codes);
    const Int32Vec any = hn::Or(hn::Or(v[0].codes, v[1].codes), v[2].codes);
    constexpr auto kFlags =
        static_cast<std::int32_t>(clip::kCodesValidBit | clip::kCodesWindowedBit);
    const Int32Mask accepted = hn::And(
        hn::And(live, hn::Eq(hn::And(all, hn::Set(di, kFlags | 0xFF)), hn::Set(di, kFlags))),
        hn::Eq(hn::And(any, hn::Set(di, 0x00FFFF00)), zero));
    // Its trivial reject (the text's case 2): every corner valid, all beyond one view-volume
    // or user plane. Finished here, counted as prepare_triangle counts it: a mesh that runs
    // off the frame (sphere_1m) rejects many, which went one at a time to prepare_triangle.
    const Int32Mask rejected = hn::And(
        hn::And(live,
                hn::Ne(hn::And(all, hn::Set(di, static_cast<std::int32_t>(clip::kCodesValidBit))),
                       zero)),
        hn::Ne(hn::And(all, hn::Set(di, 0x00FF00FF)), zero));
    out.rejected += static_cast<std::uint32_t>(hn::CountTrue(di, rejected));
    const Int32Mask neither = hn::AndNot(rejected, hn::Not(accepted));  // the scalar path's

    // Facing from cull::twice_signed_area in double, its sign as -1, 0 or 1.
    DoubleVec sign_parts[kParts];
    for (int p = 0; p < kParts; ++p) {
      const DoubleTag dd;
      const DoubleVec ax = part_as_double(v[0].x, p), ay = part_as_double(v[0].y, p);
      const DoubleVec abx = hn::Sub(part_as_double(v[1].x, p), ax);
      const DoubleVec aby = hn::Sub(part_as_double(v[1].y, p), ay);
      const DoubleVec acx = hn::Sub(part_as_double(v[2].x, p), ax);
      const DoubleVec acy = hn::Sub(part_as_double(v[2].y, p), ay);
      const DoubleVec area = hn::Sub(hn::Mul(abx, acy), hn::Mul(aby, acx));
      sign_parts[p] = hn::IfThenElse(area > hn::Zero(dd), hn::Set(dd, 1.0),
                                     hn::IfThenElseZero(area < hn::Zero(dd), hn::Set(dd, -1.0)));
    }
    const FloatVec sign = join_as_float(sign_parts);
    const Int32Mask has_area = hn::RebindMask(di, hn::Ne(sign, hn::Zero(df)));
    const Int32Mask front = hn::RebindMask(di, ccw ? sign > hn::Zero(df) : sign < hn::Zero(df));
    const Int32Mask culled = hn::And(has_area, hn::Or(hn::And(front, cull_front ? every : none),
                                                      hn::AndNot(front, cull_back ? every : none)));
    const Int32Mask faces = hn::AndNot(culled, has_area);  // goes on to the setup
    if (hn::AllFalse(di, faces)) {  // all culled, degenerate or the scalar path's
      out.accepted += static_cast<std::uint32_t>(hn::CountTrue(di, accepted));
      out.culled += static_cast<std::uint32_t>(hn::CountTrue(di, hn::And(accepted, culled)));
      settle(neither, zero, none);
      continue;
    }

    // raster::setup_triangle on the snapped corners.
    Int32Vec x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = v[k].snapped_x;
      y[k] = v[k].snapped_y;
    }
    const Int32Vec min_x = hn::Min(hn::Min(x[0], x[1]), x[2]);
    const Int32Vec max_x = hn::Max(hn::Max(x[0], x[1]), x[2]);
    const Int32Vec min_y = hn::Min(hn::Min(y[0], y[1]), y[2]);
    const Int32Vec max_y = hn::Max(hn::Max(y[0], y[1]), y[2]);
    const Int32Vec extent_limit = hn::Set(di, layout::kMaxExtent);
    // (Highway 1.0 has no <= or >= of integer lanes: not >, not <.)
    const Int32Mask narrow = hn::Not(hn::Or(hn::Gt(hn::Sub(max_x, min_x), extent_limit),
                                            hn::Gt(hn::Sub(max_y, min_y), extent_limit)));
    const Int32Vec twice_area =
        hn::Sub(hn::Mul(bounded_difference(x[1], x[0]), bounded_difference(y[2], y[0])),
                hn::Mul(bounded_difference(y[1], y[0]), bounded_difference(x[2], x[0])));
    const Int32Mask clockwise = hn::Lt(twice_area, zero);  // swap corners 1 and 2
    const Int32Mask snapped_area = hn::Ne(twice_area, zero);
    for (Int32Vec* c : {x, y}) {
      const Int32Vec c1 = c[1];
      c[1] = hn::IfThenElse(clockwise, c[2], c[1]);
      c[2] = hn::IfThenElse(clockwise, c1, c[2]);
    }
    const Int32Vec area = hn::Abs(twice_area);

    // The edges: a = y_i - y_j, b = x_j - x_i, the tie-break bias 0 for a left or bottom
    // edge (a > 0, or a == 0 and b > 0), else -1.
    Int32Vec edge_a[3], edge_b[3], bias[3];
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      edge_a[i] = bounded_difference(y[i], y[j]);
      edge_b[i] = bounded_difference(x[j], x[i]);
      const Int32Mask owns = hn::Or(hn::Gt(edge_a[i], zero),
                                    hn::And(hn::Eq(edge_a[i], zero), hn::Gt(edge_b[i], zero)));
      bias[i] = hn::IfThenZeroElse(owns, hn::Set(di, -1));
    }
    // The candidate pixels: centres within the snapped box, in the clip rectangle.
    const Int32Vec half = hn::Set(di, raster::kHalfPixel);
    const PixelRect& clip = ctx.clip_rect;
    // ceil((min - 1/2) / 256) and floor((max - 1/2) / 256) + 1 by arithmetic shifts, as
    // raster::ceil_subpixels_to_pixels and floor_subpixels_to_pixels compute them.
    const auto first_centre = [&](Int32Vec min, int clip_first) {
      return hn::Max(hn::Neg(hn::ShiftRight<raster::kSubpixelBits>(hn::Neg(hn::Sub(min, half)))),
                     hn::Set(di, clip_first));
    };
    const auto past_last_centre = [&](Int32Vec max, int clip_past) {
      return hn::Min(hn::Add(hn::ShiftRight<raster::kSubpixelBits>(hn::Sub(max, half)), one),
                     hn::Set(di, clip_past));
    };
    const Int32Vec box_x0 = first_centre(min_x, clip.x0), box_x1 = past_last_centre(max_x, clip.x1);
    const Int32Vec box_y0 = first_centre(min_y, clip.y0), box_y1 = past_last_centre(max_y, clip.y1);
    const Int32Mask has_box = hn::And(hn::Lt(box_x0, box_x1), hn::Lt(box_y0, box_y1));
    const Int32Vec box_w = hn::Min(hn::Max(hn::Sub(box_x1, box_x0), zero), hn::Set(di, 64));
    const Int32Vec box_h = hn::Min(hn::Max(hn::Sub(box_y1, box_y0), zero), hn::Set(di, 64));
    const Int32Vec candidates = hn::Mul(box_w, box_h);
    const Int32Mask set_up = hn::And(hn::And(faces, snapped_area), has_box);

    // Which triangles are the scalar path's: facing ones needing the back colours (which a
    // window vertex does not hold) or a flat colour from the varyings, or too wide for the
    // lanes' integers.
    const Int32Mask back_needed = back_colors ? hn::Not(front) : none;
    const Int32Mask color_elsewhere =
        shading == SpanShading::Flat ? hn::Not(corner_provokes) : none;
    const Int32Mask scalar =
        hn::Or(neither, hn::And(hn::And(accepted, faces),
                                hn::Or(hn::Or(back_needed, color_elsewhere), hn::Not(narrow))));
    const Int32Mask settled = hn::AndNot(scalar, accepted);
    // Set up: tiny ones to shade here, the others to prepare (a PreparedTriangle record).
    const Int32Mask drawn = hn::And(settled, set_up);
    // (Phong's tiny ones leave fragments with their eye positions and normals, not colours:
    // the tiles light only what passes the depth test. prepare_triangle gives them records,
    // whose pixels the tiles light with the same values: the same picture.)
    const Int32Mask large = hn::And(drawn, hn::Gt(candidates, hn::Set(di, kMaxPreparedFragments)));
    out.accepted += static_cast<std::uint32_t>(hn::CountTrue(di, settled));
    out.culled += static_cast<std::uint32_t>(hn::CountTrue(di, hn::And(settled, culled)));
    out.rasterized += static_cast<std::uint32_t>(hn::CountTrue(di, drawn));
    if (hn::AllFalse(di, drawn)) {  // nothing to shade or prepare
      settle(scalar, zero, none);
      continue;
    }

    // The shading's corners, in the setup's counter-clockwise order.
    for (int k = 0; k < 3; ++k) gather_shading(window, index_lanes[k], shading, v[k]);
    const FloatMask clockwise_f = hn::RebindMask(df, clockwise);
    const auto swap_floats = [&](FloatVec& f1, FloatVec& f2) {
      const FloatVec first_one = f1;
      f1 = hn::IfThenElse(clockwise_f, f2, f1);
      f2 = hn::IfThenElse(clockwise_f, first_one, f2);
    };
    swap_floats(v[1].z, v[2].z);
    swap_floats(v[1].inv_w, v[2].inv_w);
    for (int ch = 0; ch < 4 && gouraud; ++ch) swap_floats(v[1].color[ch], v[2].color[ch]);
    for (int e = 0; e < 6 && phong; ++e) swap_floats(v[1].eye[e], v[2].eye[e]);
    FloatVec flat_channel[4] = {hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};
    if (shading == SpanShading::Flat) {
      HWY_ALIGN std::int32_t from[kMaxLanes];
      hn::Store(hn::IfThenElse(corner_provokes, provoking, index[0]), di, from);
      load_fields4(df, window, from, layout::kColor, flat_channel);
    }

    // The tiny ones' candidates tested (for_each_covered_pixel's order), then the weight
    // planes at the box's first pixel, over twice the area in double.
    Int32Vec column[kMaxPreparedFragments], row[kMaxPreparedFragments];
    Int32Mask covered[kMaxPreparedFragments];
    Int32Vec edge_at_first[3];
    {
      // E_i = a (px - x_i) + b (py - y_i) at the box's first centre: the setup's a px + b py +
      // c, exactly; the next candidates' by steps of a (a column) and b (a row) times a
      // pixel's subpixels, exact too for the triangles the lanes settle (kMaxExtent).
      const Int32Vec px = hn::Add(hn::ShiftLeft<raster::kSubpixelBits>(box_x0), half);
      const Int32Vec py = hn::Add(hn::ShiftLeft<raster::kSubpixelBits>(box_y0), half);
      Int32Vec edge[3], edge_row[3], column_step[3], row_step[3];
      for (int i = 0; i < 3; ++i) {
        edge_at_first[i] = hn::Add(hn::Mul(edge_a[i], bounded_difference(px, x[i])),
                                   hn::Mul(edge_b[i], bounded_difference(py, y[i])));
        edge[i] = edge_row[i] = hn::Add(edge_at_first[i], bias[i]);
        column_step[i] = hn::ShiftLeft<raster::kSubpixelBits>(edge_a[i]);
        row_step[i] = hn::ShiftLeft<raster::kSubpixelBits>(edge_b[i]);
      }
      // Candidates past the fourth only where a lane has them: testing all eight in every
      // vector made the bunny's one-thread Gouraud frame 2.5% slower than before, 0.5% so.
      constexpr int kMostCandidates = 4;
      const Int32Mask tiny = hn::AndNot(large, drawn);
      const int tested =
          hn::AllFalse(di, hn::And(tiny, hn::Gt(candidates, hn::Set(di, kMostCandidates))))
              ? kMostCandidates
              : kMaxPreparedFragments;
      for (int s = tested; s < kMaxPreparedFragments; ++s) covered[s] = none;
      for (int s = 0; s < tested; ++s) {
        if (s == 0) {
          column[s] = row[s] = zero;
        } else {  // the next candidate (for_each_covered_pixel's order: columns, then rows)
          column[s] = hn::Add(column[s - 1], one);
          const Int32Mask wraps = hn::Eq(column[s], box_w);
          column[s] = hn::IfThenZeroElse(wraps, column[s]);
          row[s] = hn::IfThenElse(wraps, hn::Add(row[s - 1], one), row[s - 1]);
          for (int i = 0; i < 3; ++i) {
            edge_row[i] = hn::IfThenElse(wraps, hn::Add(edge_row[i], row_step[i]), edge_row[i]);
            edge[i] = hn::IfThenElse(wraps, edge_row[i], hn::Add(edge[i], column_step[i]));
          }
        }
        covered[s] = hn::And(tiny, hn::Lt(hn::Set(di, s), candidates));
        for (int i = 0; i < 3; ++i) covered[s] = hn::AndNot(hn::Lt(edge[i], zero), covered[s]);
      }
    }
    FloatVec base[3], step_x[3], step_y[3];
    {
      DoubleVec base_parts[3][kParts], dx_parts[3][kParts], dy_parts[3][kParts];
      const DoubleTag dd;
      for (int p = 0; p < kParts; ++p) {
        const DoubleVec inv_area = hn::Div(hn::Set(dd, 1.0), part_as_double(area, p));
        for (int k = 0; k < 3; ++k) {
          const int e = (k + 1) % 3;  // the edge opposite vertex k
          base_parts[k][p] = hn::Mul(part_as_double(edge_at_first[e], p), inv_area);
          dx_parts[k][p] =
              hn::Mul(part_as_double(hn::ShiftLeft<raster::kSubpixelBits>(edge_a[e]), p), inv_area);
          dy_parts[k][p] =
              hn::Mul(part_as_double(hn::ShiftLeft<raster::kSubpixelBits>(edge_b[e]), p), inv_area);
        }
      }
      for (int k = 0; k < 3; ++k) {
        base[k] = join_as_float(base_parts[k]);
        step_x[k] = join_as_float(dx_parts[k]);
        step_y[k] = join_as_float(dy_parts[k]);
      }
    }

    // fragment_of at each covered candidate: screen weights (base + dy row) + dx column, the
    // depth (z0 + s1 dz1) + s2 dz2 quantised, the colour (perspective weights for Gouraud,
    // the provoking corner's, the last before any swap, for flat).
    const FloatVec z0 = v[0].z, dz1 = hn::Sub(v[1].z, z0), dz2 = hn::Sub(v[2].z, z0);
    PixelVec flat = hn::Zero(du);
    if (shading == SpanShading::Flat) {
      flat = pack_rgba8_lanes(flat_channel[0], flat_channel[1], flat_channel[2], flat_channel[3]);
    }
    const FloatVec colors[3][4] = {{v[0].color[0], v[0].color[1], v[0].color[2], v[0].color[3]},
                                   {v[1].color[0], v[1].color[1], v[1].color[2], v[1].color[3]},
                                   {v[2].color[0], v[2].color[1], v[2].color[2], v[2].color[3]}};
    Int32Vec covered_bits = zero;
    for (int s = 0; s < kMaxPreparedFragments; ++s) {
      covered_bits = hn::Or(covered_bits, hn::IfThenElseZero(covered[s], hn::Set(di, 1 << s)));
    }
    const Int32Mask prepared = large;
    for (int s = 0; s < kMaxPreparedFragments; ++s) {
      if (hn::AllFalse(di, covered[s])) continue;
      const FloatVec offset_x = hn::ConvertTo(df, column[s]);
      const FloatVec offset_y = hn::ConvertTo(df, row[s]);
      FloatVec screen[3];
      for (int k = 0; k < 3; ++k) {
        screen[k] =
            hn::Add(hn::Add(base[k], hn::Mul(step_y[k], offset_y)), hn::Mul(step_x[k], offset_x));
      }
      FloatVec z = hn::Add(hn::Add(z0, hn::Mul(screen[1], dz1)), hn::Mul(screen[2], dz2));
      z = hn::Add(z, hn::Zero(df));  // the polygon offset, 0
      const FloatVec depth = quantised_depth_lanes(ctx.span_state, z);
      PixelVec color = flat;
      if (gouraud || phong) {
        FloatVec perspective[3] = {hn::Mul(screen[0], v[0].inv_w), hn::Mul(screen[1], v[1].inv_w),
                                   hn::Mul(screen[2], v[2].inv_w)};
        const FloatVec inv_sum = hn::Div(
            hn::Set(df, 1.0f), hn::Add(hn::Add(perspective[0], perspective[1]), perspective[2]));
        for (FloatVec& w : perspective) w = hn::Mul(w, inv_sum);
        if (gouraud) color = gouraud_color(perspective, colors);
        // Phong: interpolate3 of the span loop (span_shading.cpp) on the record's values.
        for (int e = 0; e < 6 && phong; ++e) {
          const FloatVec value = hn::Add(
              hn::Add(hn::Mul(perspective[0], v[0].eye[e]), hn::Mul(perspective[1], v[1].eye[e])),
              hn::Mul(perspective[2], v[2].eye[e]));
          hn::StoreU(value, df, out.phong_values[s][e] + t0);
        }
      }
      const PixelVec px = hn::BitCast(du, hn::Add(box_x0, column[s]));
      const PixelVec py = hn::BitCast(du, hn::Add(box_y0, row[s]));
      static_assert(sizeof(PreparedFragment) == 4 * sizeof(std::uint32_t));
      hn::StoreInterleaved4(px, py, hn::BitCast(du, depth), color, du,
                            reinterpret_cast<std::uint32_t*>(&out.fragment[s][t0]));
    }

    if (!hn::AllFalse(di, prepared)) {
      write_records(prepared, edge_at_first, edge_a, edge_b, bias, box_x0, box_x1, box_y0, box_y1,
                    base, step_x, step_y, v, flat, shading, records, out.records,
                    out.record_slot + t0);
    }
    settle(scalar, covered_bits, prepared);
  }
}

}  // namespace softgl::pipeline::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace softgl::pipeline {

HWY_EXPORT(PrepareTinyTriangles);

bool prepares_tiny_triangles(const DrawContext& ctx) {
  // Every gathered field's index (vertex * 16 + field) fits int32.
  constexpr std::size_t kMaxVertices = std::size_t{1} << 26;
  return prepares_triangles(ctx) && !ctx.state.polygon_offset_fill &&
         ctx.window_vertices.size() < kMaxVertices;
}

void prepare_tiny_triangles(const DrawContext& ctx, const VertexCodes* codes,
                            const TinyCorners& corners, std::size_t n, TinyBatch& out,
                            CompactTriangle* records) {
  HWY_DYNAMIC_DISPATCH(PrepareTinyTriangles)(ctx, codes, corners, n, out, records);
}

}  // namespace softgl::pipeline
#endif
