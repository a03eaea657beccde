#pragma once
// The per-primitive part of the pipeline, one function per kind of primitive: clip, cull,
// rasterize, shade, merge. Each receives the processed vertices of the draw and their outcodes.
#include <span>

#include "assembly/assembly.hpp"
#include "pipeline/draw_context.hpp"
#include "raster/triangle_setup.hpp"

namespace softgl::pipeline {

using clip::VertexCodes;  // clip/clip.hpp

// The upper row of the 2x2 quad that holds row `y`, in GL's rows (y up), as llvmpipe forms
// quads for texture derivatives: it counts rows from the top of the framebuffer (Gallium's y
// points down; OSMesa flips the rows afterwards), so quads start at even rows counted from the
// top, and their upper row is the one of the parity of height - 1. Measured on Mesa 22.3
// (docs/GL.md "Textures"). The quad's columns start at even x.
inline int quad_upper_row(int y, int framebuffer_height) {
  const int top_parity = (framebuffer_height - 1) & 1;
  return (y & 1) == top_parity ? y : y + 1;
}

void draw_triangle(DrawContext& ctx, std::span<const ClipVertex> vertices,
                   std::span<const VertexCodes> codes, const assembly::Primitive& primitive);

// A triangle set up once for the span loop, drawn in each tile it touches (tiled_draw.cpp):
// the tiles then read one compact record each instead of the vertices, and the setup is not
// repeated per tile. A draw writes one per visible triangle and reads it back in each of its
// tiles, so it keeps only what the loop needs: the shading and weights, the edge functions
// and the candidate pixels of the setup (raster::TriangleSetup), and whether the loop tests
// the coverage itself (span_shading.hpp, kSmallTriangleSize).
struct PreparedTriangle {
  SpanTriangle span;
  // The edge functions (raster::EdgeFunction) in 16 bytes each, not 32: a and b are
  // differences of snapped coordinates, below 2^30 for any vertex setup accepts
  // (raster::kMaxWindowCoordinate) and below 2^25 in the guard band, where prepared triangles
  // lie; the biases of the three edges (0 or -1) are bits 0..2 of edge_biases.
  struct Edge {
    std::int32_t a = 0, b = 0;
    std::int64_t c = 0;
  } edge[3];
  PixelRect bounds;
  std::uint8_t edge_biases = 0;
  bool small = false;
};
static_assert(sizeof(PreparedTriangle) <= 224, "a prepared triangle in 3.5 cache lines");

// A small triangle the lanes prepared (tiny_triangles.hpp), in three cache lines: the fields
// of SpanTriangle that its stamps read, under the same names, so that the small triangles'
// loop takes either (span_shading.cpp), and its edges as that loop starts them
// (SmallTriangleEdges: 32-bit values at the box's first pixel centre, the tie rule's bias
// included, and 32-bit steps), in place of a PreparedTriangle's 64-bit edge functions, box,
// bias bits and flags. What the lanes never make is a constant: no polygon offset
// (prepares_tiny_triangles), the front side (they take no back faces), a small triangle. The
// bunny's 30,844 records a frame are written in pass 1 and read in pass 2, from memory or from
// the other core: three lines each, not four (docs/PERFORMANCE.md, the sixteenth slice).
struct alignas(64) CompactTriangle {
  raster::WeightPlanes weights;  // x0, y0: the box's first pixel
  float inv_w[3] = {};
  float z0 = 0.0f, dz1 = 0.0f, dz2 = 0.0f;
  float vertex_values[18] = {};  // SpanTriangle::vertex_values
  std::uint32_t flat_color = 0;  // flat: the packed colour of every fragment
  SpanShading shading = SpanShading::Flat;
  std::int32_t origin[3] = {}, step_x[3] = {}, step_y[3] = {};  // SmallTriangleEdges'
  std::int32_t x1 = 0, y1 = 0;                                  // the box's end
  static constexpr float depth_offset = 0.0f;
  static constexpr std::uint8_t side = 0;
  static constexpr bool flip_normal = false;
  static constexpr int kEyeNormals = SpanTriangle::kEyeNormals;

  PixelRect bounds() const { return {weights.x0, weights.y0, x1, y1}; }
};
static_assert(sizeof(CompactTriangle) == 192, "a compact triangle in 3 cache lines");

// Asks for the record's lines ahead of its use: a tile's records are scattered through its
// chunks' arrays (tiled_draw.cpp), written long before, and miss the cache unless asked for
// early. Into the first-level cache (kLocality 3, prefetcht0) or the second (2, prefetcht1).
// A tile asks for its records in two steps (tiled_draw.cpp): kFarAhead bin entries ahead of
// their use into the second level, then a run's records into the first as the run begins.
inline constexpr std::size_t kFarAhead = 64;
template <int kLocality = 3, class Record>
inline void prefetch_prepared_triangle(const Record& record) {
  const char* bytes = reinterpret_cast<const char*>(&record);
  for (std::size_t offset = 0; offset < sizeof(Record); offset += 64) {
    __builtin_prefetch(bytes + offset, 0, kLocality);
  }
}

// One fragment of a tiny flat or Gouraud triangle, shaded while the triangle is prepared
// (prepare_triangle): its pixel, its quantised depth and its packed colour, all that is left
// for its tile is the depth test and the write (draw_prepared_fragments). A triangle of about
// a pixel takes one such 16-byte record instead of a PreparedTriangle, and its tile no
// setup of the loop's edges, stamps or blocks.
struct PreparedFragment {
  std::int32_t x = 0, y = 0;
  float depth = 0.0f;
  std::uint32_t color = 0;
};
// What the lanes leave of a Phong fragment besides its PreparedFragment: the eye position and
// normal interpolated at its pixel as the span loop interpolates them (queue_phong_lanes),
// lit in its tile only if it passes the depth test (draw_prepared_phong_fragments).
struct PhongFragmentValues {
  float point[3] = {}, normal[3] = {};
};
// A triangle settles its fragments so when its candidate pixels are at most this many: 8, not
// 4, since 2026-12-23 — a 16-byte fragment a covered pixel instead of a 224-byte record drawn
// by stamps (docs/PERFORMANCE.md, the fourteenth slice).
inline constexpr int kMaxPreparedFragments = 8;

// Whether the draw's triangles can be prepared: the half-space rasterizer, the span loop's
// shading, filled polygons, no culled faces shown.
bool prepares_triangles(const DrawContext& ctx);

enum class Preparation {
  Prepared,   // `out` holds the triangle: draw_prepared_triangle in each tile of its bounds
  Finished,   // nothing to draw (invalid, rejected, culled, degenerate, off the target)
  General,    // it needs clipping: draw_triangle in each tile, nothing counted yet
  Fragments,  // tiny and covering pixels: `fragments` holds them (draw_prepared_fragments)
};

// The fragments of a tiny triangle (Preparation::Fragments), in the order the loop visits
// them.
struct TinyFragments {
  PreparedFragment fragment[kMaxPreparedFragments];
  int count = 0;
};

// draw_triangle up to the span loop, with the same counts into ctx.primitive_stats. With
// `fragments`, a flat or Gouraud triangle of at most kMaxPreparedFragments candidate pixels
// is shaded here into it instead of prepared.
Preparation prepare_triangle(DrawContext& ctx, std::span<const ClipVertex> vertices,
                             std::span<const VertexCodes> codes,
                             const assembly::Primitive& primitive, PreparedTriangle& out,
                             TinyFragments* fragments = nullptr);
// The prepared triangle's pixels inside ctx.tile_rect.
void draw_prepared_triangle(DrawContext& ctx, const PreparedTriangle& triangle);
// draw_prepared_triangle of triangles[0], triangles[1], ... for as long as they are small ones
// of one shading (shade_small_records, span_shading.hpp), in one call; returns how many it
// drew: the next one, if any, is draw_prepared_triangle's.
std::size_t draw_prepared_small_triangles(DrawContext& ctx,
                                          const PreparedTriangle* const* triangles,
                                          std::size_t count);
// draw_prepared_small_triangles for compact triangles (CompactTriangle): draws all `count`.
// Phong pixels join ctx.phong_queue, as in draw_prepared_small_triangles.
void draw_compact_triangles(DrawContext& ctx, const CompactTriangle* const* triangles,
                            std::size_t count);
// The depth test and writes of prepared fragments fragment_at(0) .. fragment_at(count - 1) in
// that order, as the span loop makes them (their pixels lie in ctx.tile_rect): the test
// against the stored depth, the depth written where it passes and writes are on (nothing
// tested or written without the test), then passed_at(k, f, colour-buffer index) for each
// that passes; the counts. Inline, with the buffers looked up once for a run of them: tiny_1m's
// tiles take a million a frame, and one out-of-line call each was 65 instructions a fragment.
template <class FragmentAt, class Passed>
void test_prepared_fragments(DrawContext& ctx, std::size_t count, FragmentAt&& fragment_at,
                             Passed&& passed_at) {
  const SpanState& state = ctx.span_state;
  float* const depth = ctx.target.depth_data();
  const auto depth_row = static_cast<std::size_t>(ctx.target.width());
  const auto color_row = static_cast<std::size_t>(ctx.target.row_length());
  std::uint64_t passed = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const PreparedFragment& f = fragment_at(k);
    const auto x = static_cast<std::size_t>(f.x), y = static_cast<std::size_t>(f.y);
    if (state.depth_test) {
      float& stored = depth[y * depth_row + x];
      if (!depth::depth_test_passes(state.depth_func, f.depth, stored)) continue;
      if (state.depth_write) stored = f.depth;
    }
    ++passed;
    passed_at(k, f, y * color_row + x);
  }
  ctx.stats.fragments_generated += count;
  ctx.stats.fragments_passed_depth += passed;
}

// test_prepared_fragments, each colour that passes written through the colour mask.
template <class FragmentAt>
void draw_prepared_fragments(DrawContext& ctx, std::size_t count, FragmentAt&& fragment_at) {
  std::uint32_t* const color = ctx.target.color_data();
  const std::uint32_t mask = ctx.span_state.write_mask;
  test_prepared_fragments(ctx, count, fragment_at,
                          [&](std::size_t, const PreparedFragment& f, std::size_t index) {
                            std::uint32_t& pixel = color[index];
                            pixel = (pixel & ~mask) | (f.color & mask);
                          });
}

// draw_prepared_fragments for the fragments of a Phong draw: those that pass the depth test
// join the context's Phong queue (DrawContext::phong_queue, a tile's: keep_phong_queue) with
// their values (PhongFragmentValues), lit a batch at a time with the span loop's pixels, in
// the order they were queued; their colour is written then.
template <class FragmentAt, class ValuesAt>
void draw_prepared_phong_fragments(DrawContext& ctx, std::size_t count, FragmentAt&& fragment_at,
                                   ValuesAt&& values_at) {
  const SpanState& state = ctx.span_state;
  std::uint32_t* const color = ctx.target.color_data();
  PhongQueue& queue = ctx.phong_queue;
  // The lanes' fragments are of front faces: the front side, the normal as it is.
  if (queue.side != 0 || queue.flip_normal) {
    flush_phong_queue(state, queue, color);
    queue.side = 0;
    queue.flip_normal = false;
  }
  const std::size_t batch = phong_batch_pixels();
  test_prepared_fragments(ctx, count, fragment_at,
                          [&](std::size_t k, const PreparedFragment&, std::size_t index) {
                            const PhongFragmentValues& values = values_at(k);
                            const std::size_t at = queue.count++;
                            for (int c = 0; c < 3; ++c) {
                              queue.point[c][at] = values.point[c];
                              queue.normal[c][at] = values.normal[c];
                            }
                            queue.pixel[at] = static_cast<std::uint32_t>(index);
                            if (queue.count >= batch) light_phong_batch(state, queue, color);
                          });
}
// Lights and writes the Phong pixels the context's span loop queued (DrawContext::phong_queue).
// Inline: every triangle of the serial loop and every general primitive of a tile asks, and
// the queue is empty for all but Phong draws.
inline void flush_phong_queue(DrawContext& ctx) {
  if (ctx.phong_queue.count > 0) {
    flush_phong_queue(ctx.span_state, ctx.phong_queue, ctx.target.color_data());
  }
}
// `back_facing`: the line or point is an edge or vertex of a back-facing polygon drawn with
// glPolygonMode(GL_LINE / GL_POINT), and takes the back colours of two-sided lighting.
void draw_line(DrawContext& ctx, std::span<const ClipVertex> vertices,
               std::span<const VertexCodes> codes, const assembly::Primitive& primitive,
               bool back_facing = false);
void draw_point(DrawContext& ctx, std::span<const ClipVertex> vertices,
                std::span<const VertexCodes> codes, const assembly::Primitive& primitive,
                bool back_facing = false);

}  // namespace softgl::pipeline
