#pragma once
// The tiled form of a draw's primitive loop: primitives binned to screen tiles (triangles of
// the span loop set up once, as they are binned), tiles drawn in parallel, each drawing its
// primitives in draw order (docs/ARCHITECTURE.md "Threads").
#include <functional>
#include <span>

#include "assembly/assembly.hpp"
#include "pipeline/primitive_stages.hpp"
#include "pipeline/tile_bins.hpp"
#include "pipeline/work_lists.hpp"

namespace softgl::pipeline {

// The most primitives a tiled draw takes (its bin entries' numbers); larger draws take the
// serial loop.
inline constexpr std::size_t kMaxTiledPrimitives = std::size_t{1} << 30;

// Draws `primitives` as the serial loop does, on up to `threads` threads, with the same pixels
// and the same counts in ctx.stats whatever the thread count: every pixel belongs to one tile,
// and a tile applies the primitives that touch it in their order. Each primitive's
// per-primitive counts are made by the first tile it is binned to. The primitives are
// assembled as pass 1 bins them; one naming a vertex id not below `vertex_limit` throws
// softgl::Error (assembly::check_indices) before anything is drawn.
void draw_primitives_tiled(DrawContext& ctx, std::span<const ClipVertex> vertices,
                           std::span<const VertexCodes> codes,
                           const assembly::PrimitiveSource& primitives, std::size_t vertex_limit,
                           int threads);

// Separate triangles (GL_TRIANGLES without indices: triangle i is vertices 3i, 3i + 1 and
// 3i + 2, provoked by the last) whose vertices pass 1 makes itself, a thousand triangles at a time
// into arrays of its own that stay in the cache while their triangles are prepared, instead
// of reading the draw's window vertices back from memory. make(first, last, codes, window)
// writes the codes and window vertices of vertices [first, last) to codes[0..] and
// window[0..] (vertex::ScreenOutputs::first).
struct SeparateTriangles {
  std::size_t count = 0;
  std::function<void(std::size_t, std::size_t, VertexCodes*, WindowVertex*)> make;
};

// Draws separate triangles the same way, each prepared from the vertices pass 1 makes: the
// draw has no ClipVertex records and no primitive list, so every triangle must be one
// prepare_triangle prepares or finishes. Returns false, with nothing drawn or counted, when
// one needs clipping: the caller then draws them the usual way.
bool draw_separate_triangles_tiled(DrawContext& ctx, const SeparateTriangles& triangles,
                                   int threads);

}  // namespace softgl::pipeline
