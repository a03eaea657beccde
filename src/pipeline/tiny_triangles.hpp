#pragma once
// Small triangles prepared several at a time, one triangle a SIMD lane: what
// prepare_triangle (primitive_stages.hpp) does with a triangle of a tiled draw whose corners
// lie within a few pixels of each other — the trivial accept or reject by the outcodes,
// facing and culling, the snapped setup, and then either (at most kMaxPreparedFragments candidate
// pixels) the exact coverage of its candidate centres and the shading of the covered ones,
// or its PreparedTriangle record — in the same integer and IEEE operations in the same
// order, so every fragment, record and count is the one prepare_triangle makes. One
// exception, for speed: a tiny Phong triangle's covered centres become fragments carrying
// the eye position and normal interpolated there (PhongFragmentValues), which their tile
// lights if they pass the depth test, where prepare_triangle makes a record whose pixels the
// tile lights with the same values: the same picture. A triangle the lanes cannot settle so
// (clipping, a longer triangle, the back side of two-sided lighting) is left to
// prepare_triangle.
//
// Why: 1M separate tiny triangles spend about half their frame in prepare_triangle and its
// setup one at a time (callgrind, docs/PERFORMANCE.md), nearly all of it on triangles that
// end culled, cover no centre, or give a fragment or two.
#include <cstddef>
#include <cstdint>

#include "pipeline/primitive_stages.hpp"

namespace softgl::pipeline {

// How many triangles prepare_tiny_triangles takes at a time: a whole number of vectors for
// every target (1, 4, 8 or 16 lanes).
inline constexpr std::size_t kTinyBatch = 16;

enum class TinyOutcome : std::uint8_t {
  Scalar,     // not settled in lanes: prepare_triangle, as if the lanes had not seen it
  Finished,   // nothing to draw (trivially rejected, culled, degenerate, off the target,
              // no centre)
  Fragments,  // fragment[s][i] for each bit s of covered[i], in that order
  Prepared,   // records[record_slot[i]] holds it (CompactTriangle)
};

struct TinyBatch {
  TinyOutcome outcome[kTinyBatch];
  std::uint8_t covered[kTinyBatch];  // bit s: candidate s is covered (Fragments)
  // By candidate, then triangle: each candidate's fragments of a vector of triangles are
  // stored at once (x, y, depth, colour interleaved).
  PreparedFragment fragment[kMaxPreparedFragments][kTinyBatch];
  std::uint8_t record_slot[kTinyBatch];  // Prepared: its record, from the caller's first
  std::uint32_t records = 0;             // how many records were written
  // prepare_triangle's counts for the triangles settled here (none for the Scalar ones):
  // trivially accepted, culled, rasterized, trivially rejected.
  std::uint32_t accepted = 0, culled = 0, rasterized = 0, rejected = 0;
  // Phong: each fragment's eye position (x y z) and normal (x y z), by candidate, value and
  // triangle; the fragment's colour is left 0. (Last: the fields above stay as compact as
  // they were for the other shadings.)
  float phong_values[kMaxPreparedFragments][6][kTinyBatch];
};

// The vertices of kTinyBatch primitives, indices into ctx.window_vertices and the codes:
// corner[k][i] is corner k of primitive i, provoking[i] its provoking vertex, or kNoTriangle
// for a point or line (left to the scalar path).
struct TinyCorners {
  static constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;
  alignas(64) std::uint32_t corner[3][kTinyBatch];
  alignas(64) std::uint32_t provoking[kTinyBatch];

  // Primitive i's vertices.
  void set(std::size_t i, const assembly::Primitive& p) {
    for (int k = 0; k < 3; ++k) corner[k][i] = p.v[k];
    provoking[i] = p.count == 3 ? p.provoking : kNoTriangle;
  }
};

// Whether prepare_tiny_triangles serves the draw: prepares_triangles (flat, Gouraud, or Phong
// through the span loop), no polygon offset, and window vertex indices that its gathers can
// address.
bool prepares_tiny_triangles(const DrawContext& ctx);

// The primitives i = 0..n-1 (n <= kTinyBatch) of `corners`, with their vertices' window
// vertices in ctx.window_vertices and codes in `codes`, into `out`; the records of the
// Prepared ones into records[0 .. out.records - 1] (room for n), in primitive order, written
// in place (a copy through the batch cost the bunny 5% of its frame), as CompactTriangle
// records. A flat triangle whose provoking vertex is not one of its corners is the scalar
// path's (its colour is in the varyings).
void prepare_tiny_triangles(const DrawContext& ctx, const VertexCodes* codes,
                            const TinyCorners& corners, std::size_t n, TinyBatch& out,
                            CompactTriangle* records);

}  // namespace softgl::pipeline
