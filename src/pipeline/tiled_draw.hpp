#pragma once
// The tiled form of a draw's primitive loop: primitives binned to screen tiles (triangles of
// the span loop set up once, as they are binned), tiles drawn in parallel, each drawing its
// primitives in draw order (docs/ARCHITECTURE.md "Threads").
#include <functional>
#include <span>

#include "assembly/assembly.hpp"
#include "pipeline/primitive_stages.hpp"

namespace softgl::pipeline {

// 128: measured against 64 (1920x1080, 2 threads) 25.7 -> 21.8 ms on the layers, the others
// equal or better: a tile's rows are 8 blocks of 16 lanes, not 4, for the per-row and
// per-triangle work to spread over; its colour and depth (128 KB) still fit the L2 cache.
inline constexpr int kTileSize = 128;  // pixels a side

// Draws `primitives` as the serial loop does, on up to `threads` threads, with the same pixels
// and the same counts in ctx.stats whatever the thread count: every pixel belongs to one tile,
// and a tile applies the primitives that touch it in their order. Each primitive's
// per-primitive counts are made by the first tile it is binned to.
void draw_primitives_tiled(DrawContext& ctx, std::span<const ClipVertex> vertices,
                           std::span<const VertexCodes> codes,
                           std::span<const assembly::Primitive> primitives, int threads);

// Runs body(i) for i in [0, count) on up to `threads` threads (oneTBB), in chunks of `grain`.
void parallel_for_range(std::size_t count, std::size_t grain, int threads,
                        const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace softgl::pipeline
