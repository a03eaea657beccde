#pragma once
// What every primitive stage of one draw shares: the state, the target, the viewport
// transform, the clip planes and the counters.
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "clip/clip.hpp"
#include "core/vertex.hpp"
#include "depth/depth_test.hpp"
#include "output/blend.hpp"
#include "pipeline/span_shading.hpp"
#include "raster/fixed_point.hpp"
#include "softgl/draw.hpp"
#include "softgl/framebuffer.hpp"
#include "textbook/scanline_fill.hpp"

namespace softgl::pipeline {

// What a draw decides once and every context of it (the whole draw's, each tile's) shares:
// a tiled draw copies it into each tile's context whole (tiled_draw.cpp).
struct DrawConstants {
  PixelRect clip_rect{};  // viewport, framebuffer and scissor intersected: what is drawn
  // The pixels this context writes: clip_rect for a whole draw, one tile of it in a tiled
  // draw. Every decision about a primitive (clipping, setup, line traversal) uses clip_rect,
  // so a primitive gives each pixel the same fragment whichever tile draws it.
  PixelRect tile_rect{};
  clip::ClipPlanes planes{};  // the guard band (raster/fixed_point.hpp)
  ViewportTransform viewport{};
  std::uint32_t write_mask = ~0u;            // bytes of a pixel that glColorMask lets through
  std::uint32_t* fragment_counts = nullptr;  // the target's overdraw counters, or null
  double depth_steps = 16777215.0;           // 2^depth_bits - 1
  double depth_step = 1.0 / 16777215.0;      // 1 / depth_steps
  // Flat and Gouraud triangles of the half-space rasterizer take the SIMD span loop
  // (span_shading.hpp) when the state needs none of what it leaves out; span_state is its
  // copy of the draw's depth and mask state.
  bool fast_spans = false;
  SpanState span_state{};
  // The window vertex of every vertex the draw processed, where VertexCodes::windowed says
  // it has one (inside the guard band): made once per vertex, shared by its triangles.
  std::span<const WindowVertex> window_vertices;
  // Phong shading through the span loop, for the lighting state it covers
  // (shade/lighting_constants.hpp); null: shade::shade_phong per fragment.
  const shade::LightingConstants* phong = nullptr;
};

struct DrawContext : DrawConstants {
  DrawContext(const DrawState& s, Framebuffer& t, DrawStats& st)
      : state(s), target(t), stats(st), primitive_stats(&st) {}

  const DrawState& state;
  Framebuffer& target;
  // Counters: per fragment into `stats`; per primitive (assembled, accepted, clipped, culled,
  // rasterized) into *primitive_stats, which a tiled draw points at the stats of the one tile
  // that counts the primitive (pipeline.cpp), so that every count is made once.
  DrawStats& stats;
  DrawStats* primitive_stats;
  std::vector<Span> spans;  // scratch: one triangle's runs, reused by every triangle
  // scratch: a prepared triangle's setup, reused (set up or filled whole per triangle rather
  // than zeroed first: a 100-byte zeroing per triangle was ~2% of a bunny frame)
  raster::TriangleSetup setup;
  std::vector<ClipVertex> clipped;              // scratch for the clipper
  std::array<WindowVertex, 16> clipped_window;  // scratch: a clipped polygon's window vertices
  textbook::ScanlineFiller scanline_filler;     // the ET and AET, reused by every triangle
  // The span loop's Phong pixels waiting for their lighting (span_shading.hpp): lit after
  // each triangle, or, where keep_phong_queue is set (a tile of a tiled draw), when a vector
  // fills and by flush_phong_queue before any other colour write of the context and at its
  // end.
  PhongQueue phong_queue;
  bool keep_phong_queue = false;
};

// Perspective division and viewport transform (softgl::to_window, core/vertex.hpp).
inline bool to_window(const DrawContext& ctx, const ClipVertex& v, WindowVertex& out) {
  return softgl::to_window(ctx.viewport, v, out);
}

// to_window, and false too for a vertex beyond kMaxWindowCoordinate: the clipper keeps
// vertices in the guard band; this only catches what float precision lets slip at coordinates
// near 1e36, so that setup's integers can never overflow.
inline bool to_window_in_setup_range(const DrawContext& ctx, const ClipVertex& v,
                                     WindowVertex& out) {
  return to_window(ctx, v, out) && std::abs(out.xy.x) <= raster::kMaxWindowCoordinate &&
         std::abs(out.xy.y) <= raster::kMaxWindowCoordinate;
}

// Output merging of one fragment that passed its tests (course text slide 4): blending when
// enabled, then glColorMask. `index` is the pixel's index in the colour buffer
// (Framebuffer::index).
inline void write_color(DrawContext& ctx, std::size_t index, glm::vec4 color) {
  std::uint32_t& pixel = ctx.target.color_data()[index];
  if (ctx.state.blend) {
    color = glm::clamp(color, glm::vec4(0.0f), glm::vec4(1.0f));
    const glm::vec4 dst = glm::vec4(unpack_rgba8(pixel)) / 255.0f;
    color = output::blend(
        {ctx.state.blend_src, ctx.state.blend_dst, ctx.state.blend_equation, ctx.state.blend_color},
        color, dst);
  }
  pixel = (pixel & ~ctx.write_mask) | (pack_rgba8(color) & ctx.write_mask);
}

// A depth clamped to [0, 1] and quantised to the buffer's depth_bits (default 24), as a
// fixed-point depth buffer stores it (llvmpipe's): depths closer than one step compare equal,
// which is what makes GL_LESS reject a coplanar second pass.
inline float quantised_depth(const DrawConstants& ctx, float z) {
  z = std::fmin(1.0f, std::fmax(0.0f, z));
  // Round to the nearest step, ties to even, as nearbyint would, without the library call:
  // for 0 <= v < 2^52, (v + 2^52) - 2^52 is v rounded to an integer in double arithmetic.
  constexpr double kRound = 4503599627370496.0;  // 2^52
  const double steps = (static_cast<double>(z) * ctx.depth_steps + kRound) - kRound;
  // steps * (1 / depth_steps) rounds to the same float as steps / depth_steps for every step
  // of every depth size 1..24 bits (tested exhaustively: DepthQuantisation), and a multiply
  // is several times cheaper than a division.
  return static_cast<float>(steps * ctx.depth_step);
}

// The depth stage for one fragment at `index` in the depth buffer (Framebuffer::depth_index):
// the depth quantised before the test.
inline bool depth_passes(DrawContext& ctx, std::size_t index, float z) {
  if (!ctx.state.depth_test) {  // no test, no write (depth::depth_stage): nothing to quantise
    ++ctx.stats.fragments_passed_depth;
    return true;
  }
  z = quantised_depth(ctx, z);
  if (!depth::depth_stage(ctx.state, z, ctx.target.depth_data()[index])) return false;
  ++ctx.stats.fragments_passed_depth;
  return true;
}

// The per-fragment operations in GL's order (GL 2.1 chapter 4.1) for the fragment at (x, y)
// with window depth z: alpha test, depth test, blending and masks. `shade()` computes the
// fragment's colour; without the alpha test it runs only for fragments that pass the depth
// test (nothing else can discard them), with it before the depth test, as GL orders them.
template <class Shade>
void process_fragment(DrawContext& ctx, int x, int y, float z, Shade&& shade) {
  const std::size_t depth_index = ctx.target.depth_index(x, y);
  ++ctx.stats.fragments_generated;
  if (ctx.fragment_counts) ++ctx.fragment_counts[depth_index];
  if (!ctx.state.alpha_test) {
    if (depth_passes(ctx, depth_index, z)) write_color(ctx, ctx.target.index(x, y), shade());
    return;
  }
  const glm::vec4 color = shade();
  const float alpha = std::fmin(1.0f, std::fmax(0.0f, color.a));
  const float reference = std::fmin(1.0f, std::fmax(0.0f, ctx.state.alpha_ref));
  if (!depth::depth_test_passes(ctx.state.alpha_func, alpha, reference)) return;
  if (depth_passes(ctx, depth_index, z)) write_color(ctx, ctx.target.index(x, y), color);
}

}  // namespace softgl::pipeline
