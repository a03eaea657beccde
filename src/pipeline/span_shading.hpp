#pragma once
// The fast fragment loop: one run of covered pixels of one triangle on one row, shaded,
// depth-tested and written several pixels at a time with Google Highway (SSE4, AVX2 or
// AVX-512, chosen at run time). It covers the common state: flat or Gouraud colours, any depth
// function, depth writes on or off, polygon offset, colour masks; no alpha test, blending,
// fog, texture or overdraw counting (those take the per-fragment path in triangle_stage.cpp).
//
// Every lane computes what the per-fragment path computes for its pixel, in the same IEEE
// operations in the same order (the build turns off floating-point contraction), so the
// picture is the same bytes whichever path, target or thread drew it.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "raster/triangle_setup.hpp"
#include "shade/lighting_constants.hpp"
#include "softgl/draw.hpp"

namespace softgl::pipeline {

enum class SpanShading : std::uint8_t { Flat, Gouraud, Phong };

// What the loop needs of one set-up triangle.
struct SpanTriangle {
  raster::WeightPlanes weights;  // the screen weights (triangle_setup.hpp)
  float inv_w[3] = {};
  float z0 = 0.0f, dz1 = 0.0f, dz2 = 0.0f;  // z = z0 + s1 dz1 + s2 dz2, screen weights s
  float depth_offset = 0.0f;                // glPolygonOffset's, or 0
  // What the shading interpolates, per vertex k: Gouraud the colours (rgba at 4k..4k+3),
  // Phong the eye positions (xyz at 3k..3k+2) and eye normals (at 9 + 3k..). One array for
  // either: a tiled draw keeps a SpanTriangle per visible triangle (PreparedTriangle).
  float vertex_values[18] = {};
  std::uint32_t flat_color = 0;  // flat: the packed colour of every fragment
  SpanShading shading = SpanShading::Flat;
  // Phong: the side lit and whether its normal is flipped (the back of two-sided lighting);
  // the lighting is the draw's (SpanState::lighting).
  std::uint8_t side = 0;
  bool flip_normal = false;

  static constexpr int kEyeNormals = 9;  // where Phong's normals start in vertex_values
};

// The draw's part of the loop's state.
struct SpanState {
  bool depth_test = false;
  bool depth_write = true;
  DepthFunc depth_func = DepthFunc::Less;
  double depth_steps = 16777215.0;  // 2^depth_bits - 1
  double depth_step = 1.0 / 16777215.0;
  // Above it the quantisation leaves depths as they are (depth_quantisation_identity_above).
  float depth_identity_above = 0.5f;
  std::uint32_t write_mask = 0xFFFFFFFFu;
  // Phong: the lighting (per-pixel lighting in the loop covers the state LightingConstants
  // covers); one for the draw, not a copy of the pointer in each triangle's record.
  const shade::LightingConstants* lighting = nullptr;
};

// One run of covered pixels x_begin <= x < x_end on row y (pixel centres (x + 1/2, y + 1/2)).
struct Span {
  int y = 0, x_begin = 0, x_end = 0;
};

// Where the loop writes: pixel (x, y) is color[y * color_row_length + x] and
// depth[y * depth_row_length + x].
// Columns [writable_x0, writable_x1) are the caller's to write (its tile): the loop reads
// and writes the depth buffer in whole blocks of lanes aligned to multiples of the lane count
// (a store forwards to the next load of the same block; the parts of a block two neighbouring
// triangles write would not forward, and every such load would wait for the store to reach
// the cache), rewriting the values it read where its triangle does not cover them; blocks
// that reach outside the writable columns use masked loads and stores instead.
struct SpanTarget {
  std::uint32_t* color = nullptr;
  std::size_t color_row_length = 0;
  float* depth = nullptr;
  std::size_t depth_row_length = 0;
  int writable_x0 = 0, writable_x1 = 0;
  // Rows [writable_y0, writable_y1) likewise: a small triangle's stamps (ShadeSmallTriangle)
  // write whole stamps of pixels, and take the rows' path where a stamp would leave them.
  int writable_y0 = 0, writable_y1 = 0;
};

// A triangle small enough for the loop to test its coverage itself, lanes at a time, instead
// of taking runs: both sides of the snapped vertices' bounding box at most
// kSmallTriangleSize pixels. x0..x1, y0..y1: the pixels to test (the candidate pixels inside
// the caller's tile); origin: the three edge functions at the centre of pixel (x0, y0),
// biased by the tie rule (covered where all three are >= 0: raster::EdgeWalk); step_x and
// step_y: their changes per pixel. For such a box every edge value at a centre the loop
// tests, and every step, is below 2^27 in magnitude: exact in 32 bits.
inline constexpr int kSmallTriangleSize = 16;
struct SmallTriangleEdges {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::int32_t origin[3] = {}, step_x[3] = {}, step_y[3] = {};
};

// Phong's lighting is most of a lit pixel's time, and one triangle's pixels rarely fill whole
// vectors of lanes (a small triangle's stamps, the ends of a row's run): the loop queues each
// pixel that passes the depth test — its interpolated eye position and normal, and its index
// in the colour buffer — and lights the queue a few whole vectors at a time, across triangles,
// writing the colours in the order the pixels were queued (whole blocks too: lighting several
// vectors at once keeps the core busy where one vector's chain of divisions, square roots,
// Log and Exp would leave it waiting). Lanes are lit independently, so
// each pixel gets the bits it would have got lit alone; a later triangle's pixel queued after
// an earlier one's at the same place is written after it, as drawing in order writes it. The
// depth is written when the pixel is queued; only the colour waits. The queue holds pixels of
// one side (`side`, `flip_normal`: SpanTriangle's) and of one draw's SpanState; whoever keeps
// it across triangles flushes it (flush_phong_queue) before any other write of the colour
// buffer it points into, and at the end.
inline constexpr std::size_t kPhongQueueCapacity = 128;  // (batch + 1) x widest target's lanes
struct PhongQueue {
  std::size_t count = 0;  // below the batch's lane count between triangles
  std::uint8_t side = 0;
  bool flip_normal = false;
  alignas(64) float point[3][kPhongQueueCapacity];
  alignas(64) float normal[3][kPhongQueueCapacity];
  alignas(64) std::uint32_t pixel[kPhongQueueCapacity];  // y * color_row_length + x
};

// How many queued pixels the loop lights at once (a few vectors of the target's lanes): a
// queue is below it between calls of the loop.
std::size_t phong_batch_pixels();
// Lights and writes the first phong_batch_pixels() of `queue`, which holds at least that
// many, into `color`; keeps the rest.
void light_phong_batch(const SpanState& state, PhongQueue& queue, std::uint32_t* color);
// Lights and writes every pixel in `queue` into `color` (SpanTarget::color); empties it.
void flush_phong_queue(const SpanState& state, PhongQueue& queue, std::uint32_t* color);

// Shades every covered pixel of a small triangle: the same pixels, with the same values, as
// shade_spans on its runs. Returns how many passed the depth test; *fragments: how many were
// covered. A Phong triangle's pixels join `phong_queue` (not null for Phong), lit when it
// fills, its last ones left queued.
std::uint64_t shade_small_triangle(const SpanState& state, const SpanTriangle& triangle,
                                   const SmallTriangleEdges& edges, const SpanTarget& target,
                                   std::uint64_t* fragments, PhongQueue* phong_queue);

struct PreparedTriangle;  // primitive_stages.hpp

// Shades prepared triangles records[0], records[1], ... inside the target's writable
// rectangle, each as shade_small_triangle does with the edges at its box's first centre, for as
// long as they are small ones (PreparedTriangle::small) shaded as the first is: one call for a
// run of a tile's records, where the calls for each one (the edges copied into a setup and
// walked in 64 bits, the target and the dispatch looked up again, the counts written back)
// took 7.6% of the bunny's one-thread Gouraud frame (perf). Returns how many it took; adds their
// covered pixels to *fragments and those that passed the depth test to *passed. Phong pixels join
// `phong_queue`.
std::size_t shade_small_records(const SpanState& state, const PreparedTriangle* const* records,
                                std::size_t count, const SpanTarget& target,
                                std::uint64_t* fragments, std::uint64_t* passed,
                                PhongQueue* phong_queue);

struct CompactTriangle;  // primitive_stages.hpp

// shade_small_records for compact triangles (all small): shades records[0], records[1], ...
// for as long as they are of the first one's shading; returns how many.
std::size_t shade_compact_records(const SpanState& state, const CompactTriangle* const* records,
                                  std::size_t count, const SpanTarget& target,
                                  std::uint64_t* fragments, std::uint64_t* passed,
                                  PhongQueue* phong_queue);

// Shades every pixel of `spans` (the runs of one triangle). Returns how many passed the depth
// test. Phong pixels join `phong_queue` as in shade_small_triangle.
std::uint64_t shade_spans(const SpanState& state, const SpanTriangle& triangle, const Span* spans,
                          std::size_t count, const SpanTarget& target, PhongQueue* phong_queue);

}  // namespace softgl::pipeline
