// One draw through the stages of the course text's slide 4, in order:
//   vertex processing -> primitive assembly -> clipping -> culling -> rasterization ->
//   fragment processing -> output merging.
#include "softgl/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "assembly/assembly.hpp"
#include "pipeline/primitive_stages.hpp"
#include "pipeline/tiled_draw.hpp"
#include "raster/fixed_point.hpp"
#include "softgl/error.hpp"
#include "vertex/vertex_processing.hpp"

namespace softgl {

namespace {

// Indices, vertices and primitives per chunk of the serial-looking passes that threads share.
constexpr std::size_t kIndexChunk = 65536;

using assembly::check_indices;

// The largest of two vertex ids, kept by threads that assemble parts of one draw.
void keep_largest(std::atomic<std::uint32_t>& largest, std::uint32_t id) {
  std::uint32_t seen = largest.load(std::memory_order_relaxed);
  while (id > seen && !largest.compare_exchange_weak(seen, id, std::memory_order_relaxed)) {
  }
}

void validate(const DrawCall& call, const Framebuffer& target) {
  const Viewport& vp = call.state->viewport;
  if (vp.width <= 0 || vp.height <= 0 || vp.width > Framebuffer::kMaxDimension ||
      vp.height > Framebuffer::kMaxDimension || std::abs(vp.x) > raster::kMaxViewportOrigin ||
      std::abs(vp.y) > raster::kMaxViewportOrigin) {
    throw Error("draw: viewport " + std::to_string(vp.width) + "x" + std::to_string(vp.height) +
                " at (" + std::to_string(vp.x) + ", " + std::to_string(vp.y) +
                ") is outside the supported range");
  }
  const VertexStream& s = call.vertices;
  const std::size_t available = s.positions.empty() ? 0 : s.positions.count;
  if (s.indices.empty() && s.vertex_count > available) {
    throw Error("draw: " + std::to_string(s.vertex_count) + " vertices requested but only " +
                std::to_string(available) + " positions given");
  }
  // The indices the primitives use are checked by primitive assembly, which reads them anyway
  // (no pass of its own over a mesh's millions of indices, nothing read through one before);
  // here those of an incomplete trailing primitive, which no stage reads.
  check_indices(s.indices, assembly::elements_used(call.primitive, s.indices.size()),
                s.indices.size(), available);
  for (const AttributeArray* a : {&s.normals, &s.colors, &s.texcoords}) {
    if (!a->empty() && a->count < (s.indices.empty() ? s.vertex_count : available)) {
      throw Error("draw: an attribute array is shorter than the position array");
    }
  }
  (void)target;
}

PixelRect clip_rect_of(const DrawState& state, const Framebuffer& target) {
  const Viewport& vp = state.viewport;
  PixelRect r{std::max(vp.x, 0), std::max(vp.y, 0), std::min(vp.x + vp.width, target.width()),
              std::min(vp.y + vp.height, target.height())};
  if (state.scissor) {
    r.x0 = std::max(r.x0, state.scissor->x0);
    r.y0 = std::max(r.y0, state.scissor->y0);
    r.x1 = std::min(r.x1, state.scissor->x1);
    r.y1 = std::min(r.y1, state.scissor->y1);
  }
  return r;
}

struct DrawBuffers {
  std::vector<ClipVertex> vertices;
  std::vector<WindowVertex> window_vertices;
  shade::LightingConstants phong;  // Phong shading in the span loop
  std::vector<pipeline::VertexCodes> codes;
  std::vector<assembly::Primitive> primitives;
};

// Whether every triangle of the primitive type is provoked by one of its own corners
// (assembly.cpp): not a quad's first half, provoked by the quad's fourth vertex.
bool provoked_by_a_corner(PrimitiveType type) {
  return type == PrimitiveType::Triangles || type == PrimitiveType::TriangleStrip ||
         type == PrimitiveType::TriangleFan;
}

std::uint32_t color_write_mask(glm::bvec4 mask) {
  std::uint32_t bits = 0;
  for (int c = 0; c < 4; ++c) {
    if (mask[c]) bits |= 0xFFu << (8 * c);
  }
  return bits;
}

}  // namespace

void draw(const DrawCall& call, Framebuffer& target, DrawStats* stats_out,
          const DrawExecution& execution) {
  if (call.state == nullptr) throw Error("draw: no state given");
  const DrawState& state = *call.state;
  const bool tiles = execution.tiles && state.raster != RasterMethod::Scanline;
  const int threads = tiles ? std::clamp(execution.threads, 1, 256) : 1;
  validate(call, target);
  const VertexStream& stream = call.vertices;
  DrawStats stats;

  const std::size_t vertex_total =
      stream.indices.empty() ? stream.vertex_count : stream.positions.count;
  // What every vertex id of a primitive must stay below: validate's `available` for an
  // indexed draw (checked by assembly, which reads the indices), else the vertex count.
  const std::size_t vertex_limit =
      stream.indices.empty() || !stream.positions.empty() ? vertex_total : 0;
  // The per-draw buffers are kept by the thread between draws (cleared, capacity kept): a
  // program drawing the same mesh every frame allocates, and faults in, nothing once warm.
  // Plain references to them, because a lambda run on a worker thread that named the
  // thread_local itself would get that thread's own copy.
  thread_local DrawBuffers buffers;
  std::vector<ClipVertex>& vertices = buffers.vertices;
  std::vector<pipeline::VertexCodes>& codes = buffers.codes;
  std::vector<assembly::Primitive>& primitives = buffers.primitives;
  // The guard band: x/y clipping only where a vertex leaves kGuardBandPixels around the
  // viewport (raster/fixed_point.hpp explains why the rasterizer is exact inside it).
  pipeline::DrawContext ctx(state, target, stats);
  ctx.clip_rect = clip_rect_of(state, target);
  ctx.tile_rect = ctx.clip_rect;
  const Viewport& vp = state.viewport;
  ctx.planes.guard =
      glm::vec2(1.0f + 2.0f * raster::kGuardBandPixels / static_cast<float>(vp.width),
                1.0f + 2.0f * raster::kGuardBandPixels / static_cast<float>(vp.height));
  // User clip planes in clip coordinates: dot(p_eye, e) = dot(P^-1 c, e) = dot(c, P^-T e), the
  // projection at the draw (Mesa transforms them the same way).
  ctx.planes.user_enabled = state.clip_planes_enabled;
  if (state.clip_planes_enabled != 0) {
    const glm::mat4 to_clip = glm::transpose(glm::inverse(state.projection));
    for (int i = 0; i < clip::kMaxUserClipPlanes; ++i) {
      ctx.planes.user[i] = to_clip * state.clip_planes[i];
    }
  }
  ctx.viewport.half_size = glm::vec2(vp.width, vp.height) * 0.5f;
  ctx.viewport.center = glm::vec2(vp.x, vp.y) + ctx.viewport.half_size;
  const float n = std::clamp(state.depth_range_near, 0.0f, 1.0f);
  const float f = std::clamp(state.depth_range_far, 0.0f, 1.0f);
  ctx.viewport.depth_scale = (f - n) * 0.5f;
  ctx.viewport.depth_offset = (n + f) * 0.5f;
  ctx.write_mask = color_write_mask(state.color_mask);
  ctx.fragment_counts = target.fragment_counts();
  ctx.depth_steps = std::ldexp(1.0, std::clamp(state.depth_bits, 1, 24)) - 1.0;
  ctx.depth_step = 1.0 / ctx.depth_steps;
  // What the span loop leaves to the per-fragment path: the alpha test, blending, fog,
  // textures, overdraw counts, and GL_SEPARATE_SPECULAR_COLOR's two colours per fragment.
  const bool plain_fragments = !(state.lighting && state.light.separate_specular) &&
                               !state.alpha_test && !state.blend && !state.fog.enabled &&
                               state.texture.texture == nullptr && ctx.fragment_counts == nullptr;
  // Flat and Gouraud through the loop under the half-space rasterizer (the scanline one keeps
  // the per-fragment path, which RasterEquivalence compares it with); Phong under both.
  ctx.fast_spans = plain_fragments && state.raster == RasterMethod::HalfSpace;
  if (plain_fragments && state.shading == ShadingModel::Phong && state.lighting &&
      shade::make_lighting_constants(state.light, buffers.phong)) {
    ctx.phong = &buffers.phong;  // Phong lighting per pixel in the span loop
  }
  ctx.span_state = {state.depth_test,
                    state.depth_write,
                    state.depth_func,
                    ctx.depth_steps,
                    ctx.depth_step,
                    depth::depth_quantisation_identity_above(std::clamp(state.depth_bits, 1, 24)),
                    ctx.write_mask,
                    ctx.phong};

  // Vertex processing: every vertex the draw can reference, once, and in the same pass its
  // outcodes (the text's Cohen-Sutherland codes, slide 8, in 3D) and, inside the guard band,
  // the window vertex its triangles share.
  const vertex::VertexProcessor vertex_processor(state);
  const vertex::ScreenMapping mapping{ctx.planes, ctx.viewport, raster::kMaxWindowCoordinate,
                                      ctx.phong != nullptr};
  std::vector<WindowVertex>& window_vertices = buffers.window_vertices;
  const std::size_t elements = stream.indices.empty() ? stream.vertex_count : stream.indices.size();
  const std::size_t primitive_total = assembly::primitive_count(call.primitive, elements);
  // The primitives binned to tiles, or the serial loop (below).
  const bool tiled = tiles && primitive_total < pipeline::kMaxTiledPrimitives;
  // Window vertices and codes alone, no ClipVertex records (128 bytes a vertex written, a
  // geometry-bound draw's largest memory traffic), where the tiled draw prepares every
  // triangle and no stage reads a record: each triangle's provoking vertex is one of its
  // corners (its window vertex holds the flat colour), one-sided lighting without textures
  // or secondary colours (needs_second_varyings), no user clip planes, and no vertex beyond
  // the guard band — found in the pass itself; then the records are made after all.
  const bool window_alone = tiled && vertex_processor.makes_window_vertices_alone() &&
                            pipeline::prepares_triangles(ctx) &&
                            provoked_by_a_corner(call.primitive) &&
                            !vertex::needs_second_varyings(state) && state.clip_planes_enabled == 0;
  // Separate triangles of such a draw (GL_TRIANGLES without indices: tiny_1m, triangle soups)
  // have their vertices made in the tiled draw's first pass, a thousand at a time, so that
  // their window vertices never leave the cache (tiled_draw.hpp); if one needs clipping the
  // draw goes on below as any other.
  const bool on_target = ctx.clip_rect.x0 < ctx.clip_rect.x1 && ctx.clip_rect.y0 < ctx.clip_rect.y1;
  if (window_alone && on_target && stream.indices.empty() &&
      call.primitive == PrimitiveType::Triangles) {
    const pipeline::SeparateTriangles separate{
        primitive_total, [&](std::size_t first, std::size_t last, pipeline::VertexCodes* made_codes,
                             WindowVertex* made_window) {
          vertex_processor.process(stream, first, last, nullptr,
                                   {&mapping, made_codes, made_window, first});
        }};
    stats.vertices_processed = vertex_total;
    stats.primitives_assembled = primitive_total;
    if (pipeline::draw_separate_triangles_tiled(ctx, separate, threads)) {
      if (stats_out) *stats_out = stats;
      return;
    }
  }
  if (!window_alone) vertices.resize(vertex_total);
  codes.resize(vertex_total);
  window_vertices.resize(vertex_total);
  const vertex::ScreenOutputs screen{&mapping, codes.data(), window_vertices.data(), 0,
                                     pipeline::pass_threads(threads) > 1};
  // Whether any vertex is outside the view volume or a user plane, and whether any is beyond
  // the guard band (clipping), from each batch's codes while they are in the cache.
  std::atomic<unsigned> outside_bits{0}, clipping_bits{0};
  pipeline::parallel_for_range(vertex_total, 4096, threads, [&](std::size_t i0, std::size_t i1) {
    vertex_processor.process(stream, i0, i1, window_alone ? nullptr : vertices.data(), screen);
    unsigned bits = 0, clipping = 0;
    for (std::size_t i = i0; i < i1; ++i) {
      bits |= codes[i].view_volume | codes[i].user;
      clipping |= codes[i].guard_band | codes[i].user;
    }
    if (bits != 0) outside_bits.fetch_or(bits, std::memory_order_relaxed);
    if (clipping != 0) clipping_bits.fetch_or(clipping, std::memory_order_relaxed);
  });
  const bool records_skipped = window_alone && clipping_bits.load() == 0;
  if (window_alone && !records_skipped) {  // a triangle may be clipped: it reads the records
    vertices.resize(vertex_total);
    pipeline::parallel_for_range(vertex_total, 4096, threads, [&](std::size_t i0, std::size_t i1) {
      vertex_processor.process(stream, i0, i1, vertices.data(), screen);
    });
  }
  // Nothing may read a record the pass did not make: an empty span where it made none.
  const std::span<const ClipVertex> records =
      records_skipped ? std::span<const ClipVertex>{} : std::span<const ClipVertex>(vertices);
  stats.vertices_processed = vertex_total;
  ctx.window_vertices = window_vertices;
  if (!on_target) {
    check_indices(stream.indices, 0, stream.indices.size(), vertex_limit);  // as assembly would
    if (stats_out) *stats_out = stats;
    return;  // nothing of the viewport is on the target
  }
  // Primitive assembly, then each primitive through clipping, culling, raster and merging in
  // draw order (the order is what makes the picture deterministic).
  // Quads split as llvmpipe splits them: along v1-v3 in a draw that needs clipping
  // (assembly.hpp, QuadSplit).
  const assembly::QuadSplit quad_split =
      outside_bits.load() != 0 ? assembly::QuadSplit::AlongV1V3 : assembly::QuadSplit::AlongV0V2;
  stats.primitives_assembled = primitive_total;
  // The primitives binned to tiles (tiled_draw.hpp), on one thread too: each triangle set up
  // once while binning, each tile's pixels in the cache while its primitives draw, the
  // deferred clear written tile by tile. Measured against the serial loop on one thread
  // (frame_bench 1920x1080 Gouraud, min of 4 interleaved runs): sphere_1m 121.8 -> 83.6 ms,
  // tiny_1m 215.6 -> 205.1, layers 97.8 -> 91.7, bunny and sphere_6k equal. (Bin entries hold
  // 30-bit primitive numbers: larger draws take the serial loop.) Its first pass assembles
  // the primitives (and checks their indices) as it bins them: no list of them is made.
  const assembly::PrimitiveSource source{call.primitive, elements, stream.indices, quad_split};
  if (tiled) {
    pipeline::draw_primitives_tiled(ctx, records, codes, source, vertex_limit, threads);
    if (stats_out) *stats_out = stats;
    return;
  }
  // The serial loop's list. Resized, not cleared: the kept list of a mesh drawn again is
  // written over, in parallel parts (each primitive follows from its number).
  primitives.resize(primitive_total);
  std::atomic<std::uint32_t> largest_id{0};
  pipeline::parallel_for_range(
      primitives.size(), kIndexChunk, threads, [&](std::size_t first, std::size_t last) {
        keep_largest(largest_id, source.assemble(first, last, primitives.data() + first));
      });
  // An index beyond the vertices: nothing has read through it, nothing is drawn.
  if (primitive_total > 0 && largest_id.load() >= vertex_limit) {
    check_indices(stream.indices, 0, stream.indices.size(), vertex_limit);
  }
  target.resolve_pending_clear();  // a deferred clear (Framebuffer), before the first pixel
  for (const assembly::Primitive& p : primitives) {
    switch (p.count) {
      case 3:
        pipeline::draw_triangle(ctx, vertices, codes, p);
        break;
      case 2:
        pipeline::draw_line(ctx, vertices, codes, p);
        break;
      default:
        pipeline::draw_point(ctx, vertices, codes, p);
        break;
    }
  }
  if (stats_out) *stats_out = stats;
}

}  // namespace softgl
