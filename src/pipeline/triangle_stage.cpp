// Triangles: trivial accept/reject by outcodes, homogeneous clipping, perspective division,
// facing and culling, half-space rasterization, depth test, shading and output merging.
#include <algorithm>
#include <array>
#include <cmath>

#include "cull/cull.hpp"
#include "pipeline/primitive_stages.hpp"
#include "raster/scanline_raster.hpp"
#include "raster/triangle_raster.hpp"
#include "shade/fog.hpp"
#include "shade/fragment_shading.hpp"
#include "texture/sampler.hpp"

namespace softgl::pipeline {

namespace {

// Screen-space (for depth) and perspective-correct (for varyings) barycentric weights of one
// covered pixel (gl-rules "Interpolation").
struct PixelWeights {
  float screen[3];
  float perspective[3];
  int x = 0, y = 0;  // the pixel
};

// The weights of pixel (x, y), inside the triangle or not (a 2x2 quad's helper pixels, for
// the derivatives of texture coordinates): the screen weights from the setup's planes, and
// the perspective-correct ones q_k / (q_0 + q_1 + q_2), q_k = s_k / w_k, as one reciprocal
// and three products (the SIMD span loop computes them in the same operations).
PixelWeights weights_at(const raster::TriangleSetup& t, int x, int y) {
  PixelWeights w;
  for (int k = 0; k < 3; ++k) {
    w.screen[k] = t.weights.at(k, x, y);
    w.perspective[k] = w.screen[k] * t.vertex[k]->inv_w;
  }
  const float inv_sum = 1.0f / ((w.perspective[0] + w.perspective[1]) + w.perspective[2]);
  for (int k = 0; k < 3; ++k) w.perspective[k] *= inv_sum;
  w.x = x;
  w.y = y;
  return w;
}

template <class Member>
Member interpolate(const raster::TriangleSetup& t, const float* weights, Member Varyings::*member) {
  return weights[0] * (t.vertex[0]->varyings->*member) +
         weights[1] * (t.vertex[1]->varyings->*member) +
         weights[2] * (t.vertex[2]->varyings->*member);
}

// glPolygonOffset (GL 2.1 section 3.5.5): factor * m + units * r, where m is the largest
// depth slope max(|dz/dx|, |dz/dy|) of the triangle in window space and r the smallest
// difference the depth buffer resolves.
float polygon_offset(const DrawState& state, const raster::TriangleSetup& t) {
  const glm::dvec2 a(t.vertex[0]->xy), b(t.vertex[1]->xy), c(t.vertex[2]->xy);
  const double za = t.vertex[0]->z, zb = t.vertex[1]->z, zc = t.vertex[2]->z;
  const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  double slope = 0.0;
  if (det != 0.0) {
    const double dzdx = ((zb - za) * (c.y - a.y) - (zc - za) * (b.y - a.y)) / det;
    const double dzdy = ((zc - za) * (b.x - a.x) - (zb - za) * (c.x - a.x)) / det;
    slope = std::max(std::abs(dzdx), std::abs(dzdy));
  }
  const int bits = std::clamp(state.depth_bits, 1, 32);
  const double r = 1.0 / (std::ldexp(1.0, bits) - 1.0);
  return static_cast<float>(state.polygon_offset_factor * slope + state.polygon_offset_units * r);
}

// Rasterizes one set-up triangle; `shade(weights)` returns the fragment's colour.
template <class Shade>
void fill_triangle(DrawContext& ctx, const raster::TriangleSetup& t, Shade&& shade) {
  const float depth_offset = ctx.state.polygon_offset_fill ? polygon_offset(ctx.state, t) : 0.0f;
  ++ctx.primitive_stats->triangles_rasterized;
  auto fragment = [&](int x, int y, const raster::EdgeValues&) {
    const PixelWeights w = weights_at(t, x, y);
    // z0 + b1 (z1 - z0) + b2 (z2 - z0): a triangle of constant depth gets exactly that depth
    // at every pixel, so coplanar geometry compares equal as it does in a fixed-point buffer.
    const float z0 = t.vertex[0]->z;
    const float z = z0 + w.screen[1] * (t.vertex[1]->z - z0) + w.screen[2] * (t.vertex[2]->z - z0);
    process_fragment(ctx, x, y, z + depth_offset, [&] { return shade(w); });
  };
  if (ctx.state.raster == RasterMethod::Scanline) {
    raster::for_each_covered_pixel_scanline(t, ctx.tile_rect, ctx.scanline_filler, fragment);
  } else {
    raster::for_each_covered_pixel(t, ctx.tile_rect, fragment);
  }
}

// The texture coordinates (s/q, t/q) at a pixel.
glm::vec2 texcoord_at(const raster::TriangleSetup& t, const PixelWeights& w) {
  const glm::vec4 tc = interpolate(t, w.perspective, &Varyings::texcoord);
  return glm::vec2(tc) / tc.w;
}

// Section 3.8.8's level of detail from the derivatives of (s, t), taken as llvmpipe takes
// them: finite differences across the 2x2 quad of pixels that holds the fragment, in x along
// the quad's upper row and in y down its left column (quad_upper_row). Measured on Mesa 22.3:
// taking the lower row as the origin changes the level blend of a perspective floor in a
// tenth of its pixels.
float level_of_detail_at(const raster::TriangleSetup& t, const PixelWeights& w,
                         const Texture2D& texture, int framebuffer_height) {
  const int x0 = w.x & ~1;
  const int y_top = quad_upper_row(w.y, framebuffer_height);
  const glm::vec2 origin = texcoord_at(t, weights_at(t, x0, y_top));
  texture::Derivatives d;
  d.d_dx = texcoord_at(t, weights_at(t, x0 + 1, y_top)) - origin;
  d.d_dy = texcoord_at(t, weights_at(t, x0, y_top - 1)) - origin;
  return texture::level_of_detail(texture, d);
}

// The fast path of fill_triangle (DrawContext::fast_spans, DrawContext::phong): the covered
// runs of each row through the SIMD span loop (span_shading.hpp), which computes per pixel
// what fill_triangle, weights_at, process_fragment and pack_rgba8 compute. The runs come from
// the half-space edges, or for Phong under the textbook rasterizer from the scanline fill (the
// loop's lighting is its own, so both rasterizers shade Phong with it and stay identical).
// In three parts, so that a tiled draw can set a triangle up once for all its tiles
// (prepare_triangle): the shading (span_shading_of), the geometry (span_geometry_of) and the
// runs inside the context's tile (shade_covered_spans).

// The shading of the triangle: flat (`colors` null: `flat_color` everywhere) or Gouraud
// (`colors` interpolated); for Phong the side lit is the back under two-sided lighting of a
// back-facing triangle, with its normal flipped (shade::shade_phong).
void span_colors_of(const raster::TriangleSetup& t, glm::vec4 Varyings::*colors,
                    const glm::vec4& flat_color, SpanTriangle& s) {
  s.shading = colors != nullptr ? SpanShading::Gouraud : SpanShading::Flat;
  if (colors != nullptr) {
    for (int k = 0; k < 3; ++k) {
      const glm::vec4& color = colors == &Varyings::front_color
                                   ? t.vertex[k]->front_color  // the window vertex's copy
                                   : t.vertex[k]->varyings->*colors;
      for (int c = 0; c < 4; ++c) s.vertex_values[4 * k + c] = color[c];
    }
  } else {
    // Read only for flat shading: `flat_color` is the provoking vertex's, one cache miss in
    // the draw's vertices away that Gouraud triangles need not pay.
    s.flat_color = pack_rgba8(flat_color);
  }
}

void span_phong_of(const DrawContext& ctx, const raster::TriangleSetup& t, bool front_facing,
                   SpanTriangle& s) {
  s.shading = SpanShading::Phong;
  for (int k = 0; k < 3; ++k) {
    const WindowVertex& v = *t.vertex[k];  // its copies of the eye position and normal
    for (int c = 0; c < 3; ++c) {
      s.vertex_values[3 * k + c] = v.eye_position[c];
      s.vertex_values[SpanTriangle::kEyeNormals + 3 * k + c] = v.eye_normal[c];
    }
  }
  const bool back = !front_facing && ctx.state.light.two_sided;
  s.side = back ? 1 : 0;
  s.flip_normal = back;
}

// Whether fill_shaded_triangle takes the span loop for the draw's state, and its shading.
bool spans_shade(const DrawContext& ctx) {
  const ShadingModel shading = ctx.state.shading;
  return (ctx.phong != nullptr && shading == ShadingModel::Phong) ||
         (ctx.fast_spans && shading != ShadingModel::Phong);
}

void span_shading_of(const DrawContext& ctx, const raster::TriangleSetup& t, bool front_facing,
                     const glm::vec4& flat_color, SpanTriangle& s) {
  switch (ctx.state.shading) {
    case ShadingModel::Phong:
      return span_phong_of(ctx, t, front_facing, s);
    case ShadingModel::Gouraud:
      return span_colors_of(t,
                            front_facing || !shade::back_colors_used(ctx.state)
                                ? &Varyings::front_color
                                : &Varyings::back_color,
                            flat_color, s);
    case ShadingModel::Flat:
      return span_colors_of(t, nullptr, flat_color, s);
  }
}

// The triangle's weights, 1/w, depth plane and polygon offset; counts it as rasterized.
void span_geometry_of(DrawContext& ctx, const raster::TriangleSetup& t, SpanTriangle& s) {
  s.weights = t.weights;
  for (int k = 0; k < 3; ++k) s.inv_w[k] = t.vertex[k]->inv_w;
  s.z0 = t.vertex[0]->z;
  s.dz1 = t.vertex[1]->z - s.z0;
  s.dz2 = t.vertex[2]->z - s.z0;
  s.depth_offset = ctx.state.polygon_offset_fill ? polygon_offset(ctx.state, t) : 0.0f;
  ++ctx.primitive_stats->triangles_rasterized;
}

// Both sides of the snapped vertices' bounding box within kSmallTriangleSize pixels.
bool is_small(const raster::TriangleSetup& t) {
  constexpr std::int64_t kLimit = std::int64_t{kSmallTriangleSize} * raster::kSubpixelScale;
  return std::max({t.x[0], t.x[1], t.x[2]}) - std::min({t.x[0], t.x[1], t.x[2]}) <= kLimit &&
         std::max({t.y[0], t.y[1], t.y[2]}) - std::min({t.y[0], t.y[1], t.y[2]}) <= kLimit;
}

// Where the span loop writes: the target's buffers, the context's tile writable.
SpanTarget span_target_of(const DrawContext& ctx) {
  return {ctx.target.color_data(), static_cast<std::size_t>(ctx.target.row_length()),
          ctx.target.depth_data(), static_cast<std::size_t>(ctx.target.width()),
          ctx.tile_rect.x0,        ctx.tile_rect.x1,
          ctx.tile_rect.y0,        ctx.tile_rect.y1};
}

// The covered runs of the triangle inside the context's tile, through the span loop; a small
// triangle of the half-space rasterizer through its coverage test in lanes instead
// (shade_small_triangle: no runs to find, a few lanes of rows at once).
void shade_covered_spans(DrawContext& ctx, const raster::TriangleSetup& t, const SpanTriangle& s,
                         bool small) {
  const SpanTarget target = span_target_of(ctx);
  if (ctx.state.raster == RasterMethod::HalfSpace && small) {
    const PixelRect r = raster::intersect(t.bounds, ctx.tile_rect);
    if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
    const raster::EdgeWalk walk(t, r);
    SmallTriangleEdges edges{r.x0, r.y0, r.x1, r.y1, {}, {}, {}};
    for (int i = 0; i < 3; ++i) {  // exact in 32 bits for a small triangle (span_shading.hpp)
      edges.origin[i] = static_cast<std::int32_t>(walk.row[i]);
      edges.step_x[i] = static_cast<std::int32_t>(walk.step_x[i]);
      edges.step_y[i] = static_cast<std::int32_t>(walk.step_y[i]);
    }
    std::uint64_t fragments = 0;
    ctx.stats.fragments_passed_depth +=
        shade_small_triangle(ctx.span_state, s, edges, target, &fragments, &ctx.phong_queue);
    ctx.stats.fragments_generated += fragments;
    if (!ctx.keep_phong_queue) flush_phong_queue(ctx);
    return;
  }
  std::vector<Span>& spans = ctx.spans;
  spans.clear();
  std::uint64_t fragments = 0;
  const auto add_span = [&](int y, int x_begin, int x_end) {
    spans.push_back({y, x_begin, x_end});
    fragments += static_cast<std::uint64_t>(x_end - x_begin);
  };
  if (ctx.state.raster == RasterMethod::Scanline) {
    raster::for_each_covered_span_scanline(t, ctx.tile_rect, ctx.scanline_filler, add_span);
  } else {
    raster::for_each_covered_span(t, ctx.tile_rect, add_span);
  }
  if (spans.empty()) return;
  ctx.stats.fragments_generated += fragments;
  ctx.stats.fragments_passed_depth +=
      shade_spans(ctx.span_state, s, spans.data(), spans.size(), target, &ctx.phong_queue);
  if (!ctx.keep_phong_queue) flush_phong_queue(ctx);
}

void fill_triangle_spans(DrawContext& ctx, const raster::TriangleSetup& t, SpanTriangle& s) {
  span_geometry_of(ctx, t, s);
  shade_covered_spans(ctx, t, s, is_small(t));
}

// Flat (`colors` null: `flat_color` everywhere) or Gouraud (`colors` interpolated) spans.
void fill_colored_spans(DrawContext& ctx, const raster::TriangleSetup& t,
                        glm::vec4 Varyings::*colors, const glm::vec4& flat_color) {
  SpanTriangle s;
  span_colors_of(t, colors, flat_color, s);
  fill_triangle_spans(ctx, t, s);
}

// Fills with `shade(weights)`, then texturing (sections 3.8, 3.13), the secondary colour
// `secondary(weights)` of GL_SEPARATE_SPECULAR_COLOR (section 3.9; called after shade) and
// fog (section 3.10: the eye depth interpolated perspective-correctly like any varying), each
// when it is on.
template <class Shade, class Secondary>
void fill_finished_triangle(DrawContext& ctx, const raster::TriangleSetup& t, Shade&& shade,
                            Secondary&& secondary) {
  const TextureState& tex = ctx.state.texture;
  const bool separate = ctx.state.lighting && ctx.state.light.separate_specular;
  if (!ctx.state.fog.enabled && tex.texture == nullptr && !separate) {
    return fill_triangle(ctx, t, shade);
  }
  // The level of detail matters only when minification and magnification differ.
  const bool needs_lod =
      tex.texture != nullptr &&
      (tex.texture->uses_mipmaps() || tex.texture->min_filter != tex.texture->mag_filter);
  fill_triangle(ctx, t, [&](const PixelWeights& w) {
    glm::vec4 color = shade(w);
    if (tex.texture != nullptr) {
      const float lambda =
          needs_lod ? level_of_detail_at(t, w, *tex.texture, ctx.target.height()) : 0.0f;
      const glm::vec4 texel = texture::sample(*tex.texture, texcoord_at(t, w), lambda);
      color = texture::apply_environment(tex, tex.texture->format, color, texel);
    }
    if (separate) color = shade::add_secondary(ctx.state, color, secondary(w));
    if (!ctx.state.fog.enabled) return color;
    const float eye_z = interpolate(t, w.perspective, &Varyings::eye_position).z;
    return shade::apply_fog(ctx.state.fog, color, eye_z);
  });
}

void fill_shaded_triangle(DrawContext& ctx, const raster::TriangleSetup& t, bool front_facing,
                          const glm::vec4& flat_color, const glm::vec3& flat_secondary) {
  const DrawState& state = ctx.state;
  if (spans_shade(ctx)) {
    SpanTriangle s;
    span_shading_of(ctx, t, front_facing, flat_color, s);
    fill_triangle_spans(ctx, t, s);
    return;
  }
  switch (state.shading) {
    case ShadingModel::Flat:
      fill_finished_triangle(
          ctx, t, [&](const PixelWeights&) { return flat_color; },
          [&](const PixelWeights&) { return flat_secondary; });
      return;
    case ShadingModel::Gouraud: {
      const bool front = front_facing || !shade::back_colors_used(state);  // facing_color
      auto color = front ? &Varyings::front_color : &Varyings::back_color;
      auto secondary = front ? &Varyings::front_secondary : &Varyings::back_secondary;
      fill_finished_triangle(
          ctx, t, [&](const PixelWeights& w) { return interpolate(t, w.perspective, color); },
          [&](const PixelWeights& w) { return interpolate(t, w.perspective, secondary); });
      return;
    }
    case ShadingModel::Phong: {
      glm::vec3 phong_secondary(0.0f);  // the fragment's, set by shade before it is read
      fill_finished_triangle(
          ctx, t,
          [&](const PixelWeights& w) {
            Varyings v;
            v.front_color = interpolate(t, w.perspective, &Varyings::front_color);
            v.eye_position = interpolate(t, w.perspective, &Varyings::eye_position);
            v.eye_normal = interpolate(t, w.perspective, &Varyings::eye_normal);
            return shade::shade_phong(state, v, front_facing, &phong_secondary);
          },
          [&](const PixelWeights&) { return phong_secondary; });
      return;
    }
  }
}

// glPolygonMode GL_LINE / GL_POINT (GL 2.1 section 3.5.4): the polygon's boundary edges as
// lines, or the vertices that start them as points, after facing and culling were decided on
// the polygon. They go through the line and point stages, whose clipping drops the parts
// outside the view volume (edges along clip boundaries are not polygon edges, as in Mesa).
void draw_unfilled(DrawContext& ctx, std::span<const ClipVertex> vertices,
                   std::span<const VertexCodes> codes, const assembly::Primitive& triangle,
                   PolygonMode mode, bool back_facing) {
  for (int i = 0; i < 3; ++i) {
    if (!(triangle.boundary_edges & (1u << i))) continue;
    assembly::Primitive p;
    p.provoking = triangle.provoking;
    if (mode == PolygonMode::Line) {
      p.v[0] = triangle.v[i];
      p.v[1] = triangle.v[(i + 1) % 3];
      p.count = 2;
      draw_line(ctx, vertices, codes, p, back_facing);
    } else {
      p.v[0] = triangle.v[i];
      p.count = 1;
      draw_point(ctx, vertices, codes, p, back_facing);
    }
  }
}

}  // namespace

void draw_triangle(DrawContext& ctx, std::span<const ClipVertex> vertices,
                   std::span<const VertexCodes> codes, const assembly::Primitive& primitive) {
  const std::uint32_t* ids = primitive.v;
  const VertexCodes &ca = codes[ids[0]], &cb = codes[ids[1]], &cc = codes[ids[2]];
  if (!ca.valid || !cb.valid || !cc.valid) return;  // NaN or Inf: nothing sensible to draw

  // The text's case 2: all vertices outside one plane -> rejected before any intersection.
  if ((ca.view_volume & cb.view_volume & cc.view_volume) || (ca.user & cb.user & cc.user)) {
    ++ctx.primitive_stats->primitives_trivially_rejected;
    return;
  }
  // The window vertices of the (clipped) polygon: a triangle inside the guard band uses the
  // draw's window vertices, made once per vertex (pipeline.cpp); a clipped one makes its own.
  std::array<WindowVertex, 16>& window = ctx.clipped_window;
  std::array<const WindowVertex*, 16> corners;
  std::array<glm::vec2, 16> window_xy;
  std::size_t n = 0;
  if ((ca.guard_band | cb.guard_band | cc.guard_band | ca.user | cb.user | cc.user) == 0) {
    ++ctx.primitive_stats->primitives_trivially_accepted;      // case 1, within the guard band
    if (!ca.windowed || !cb.windowed || !cc.windowed) return;  // w <= 0 or beyond setup's range
    n = 3;
    for (int k = 0; k < 3; ++k) corners[k] = &ctx.window_vertices[ids[k]];
  } else {
    ++ctx.primitive_stats->primitives_clipped;
    const std::array<ClipVertex, 3> input{vertices[ids[0]], vertices[ids[1]], vertices[ids[2]]};
    clip::ClipCounters counters;
    const bool kept = clip::clip_polygon_homogeneous(input, ctx.planes, ctx.clipped, &counters);
    ctx.primitive_stats->clip_intersections += counters.intersections;
    if (!kept) return;
    // Perspective division and viewport transform of the clipped polygon.
    n = std::min<std::size_t>(ctx.clipped.size(), window.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!to_window_in_setup_range(ctx, ctx.clipped[i], window[i])) return;
      corners[i] = &window[i];
    }
  }
  for (std::size_t i = 0; i < n; ++i) window_xy[i] = corners[i]->xy;

  // Facing from the window-space area of the whole polygon (GL 2.1 section 2.14.1).
  const double area = cull::twice_signed_area(std::span(window_xy.data(), n));
  if (area == 0.0) return;
  const bool front_facing = cull::is_front_facing(area, ctx.state.front_face);
  const bool culled = cull::is_culled(front_facing, ctx.state.cull);
  if (culled) {
    ++ctx.primitive_stats->triangles_culled;
    if (!ctx.state.show_culled_as) return;
  }
  const PolygonMode mode =
      front_facing ? ctx.state.polygon_mode_front : ctx.state.polygon_mode_back;
  if (!culled && mode != PolygonMode::Fill) {
    draw_unfilled(ctx, vertices, codes, primitive, mode, !front_facing);
    return;
  }

  // The clipped polygon is convex: a fan around its first vertex covers it, and the shared
  // diagonals are watertight under the tie-break rule.
  raster::TriangleSetup setup;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!raster::setup_triangle(*corners[0], *corners[i], *corners[i + 1], ctx.clip_rect, setup)) {
      continue;
    }
    if (culled && ctx.fast_spans) {
      fill_colored_spans(ctx, setup, nullptr, *ctx.state.show_culled_as);
    } else if (culled) {
      fill_triangle(ctx, setup, [&](const PixelWeights&) { return *ctx.state.show_culled_as; });
    } else {
      const Varyings& provoking = vertices[primitive.provoking].varyings;
      fill_shaded_triangle(ctx, setup, front_facing,
                           shade::facing_color(ctx.state, provoking, front_facing),
                           shade::facing_secondary(ctx.state, provoking, front_facing));
    }
  }
}

namespace {

// The covered centres (the exact edge tests of raster::for_each_covered_pixel) of a
// triangle of at most kTinyCandidates candidate pixels, into x and y in that walk's order;
// -1 for a larger triangle. Triangles of about a pixel miss every centre about half the time
// (measured: 334k of 711k set-up triangles a frame of tiny_1m); found here, they take no
// record, no bin entry and no tile's time, and the others can be shaded here
// (PreparedFragment).
constexpr int kTinyCandidates = kMaxPreparedFragments;

// The depth and colour the span loop gives pixel (x, y) of the flat or Gouraud triangle `s`
// (set up as `t`), in the per-fragment path's operations, which are the loop's lanes' in the
// same order (span_shading.hpp; SpanShading.MatchesThePerFragmentPath): weights_at,
// fill_triangle's depth plus the offset, depth_passes' quantisation, interpolate and
// pack_rgba8 on the colours span_colors_of chose; flat, as the loop's flat lanes, computes
// only the screen weights of the depth (no perspective weights, no division).
PreparedFragment fragment_of(const DrawContext& ctx, const raster::TriangleSetup& t,
                             const SpanTriangle& s, int x, int y) {
  if (s.shading != SpanShading::Gouraud) {  // flat: the depth's screen weights alone
    const float z = s.z0 + t.weights.at(1, x, y) * s.dz1 + t.weights.at(2, x, y) * s.dz2;
    return {x, y, quantised_depth(ctx, z + s.depth_offset), s.flat_color};
  }
  const PixelWeights w = weights_at(t, x, y);
  const float z = s.z0 + w.screen[1] * s.dz1 + w.screen[2] * s.dz2;
  const float* v = s.vertex_values;
  glm::vec4 color;
  for (int c = 0; c < 4; ++c) {
    color[c] = w.perspective[0] * v[c] + w.perspective[1] * v[4 + c] + w.perspective[2] * v[8 + c];
  }
  return {x, y, quantised_depth(ctx, z + s.depth_offset), pack_rgba8(color)};
}

int tiny_covered_centres(const raster::TriangleSetup& t, int* x, int* y) {
  const PixelRect& b = t.bounds;
  if ((b.x1 - b.x0) * (b.y1 - b.y0) > kTinyCandidates) return -1;
  int covered = 0;
  raster::for_each_covered_pixel(t, b, [&](int px, int py, const raster::EdgeValues&) {
    x[covered] = px;
    y[covered] = py;
    ++covered;
  });
  return covered;
}

}  // namespace

bool prepares_triangles(const DrawContext& ctx) {
  const DrawState& state = ctx.state;
  return state.raster == RasterMethod::HalfSpace && spans_shade(ctx) && !state.show_culled_as &&
         state.polygon_mode_front == PolygonMode::Fill &&
         state.polygon_mode_back == PolygonMode::Fill;
}

// draw_triangle's stages up to the span loop, for a triangle inside the guard band, in the
// same order with the same counts.
Preparation prepare_triangle(DrawContext& ctx, std::span<const ClipVertex> vertices,
                             std::span<const VertexCodes> codes,
                             const assembly::Primitive& primitive, PreparedTriangle& out,
                             TinyFragments* fragments) {
  const std::uint32_t* ids = primitive.v;
  const VertexCodes &ca = codes[ids[0]], &cb = codes[ids[1]], &cc = codes[ids[2]];
  if (!ca.valid || !cb.valid || !cc.valid) return Preparation::Finished;
  if ((ca.view_volume & cb.view_volume & cc.view_volume) || (ca.user & cb.user & cc.user)) {
    ++ctx.primitive_stats->primitives_trivially_rejected;
    return Preparation::Finished;
  }
  if ((ca.guard_band | cb.guard_band | cc.guard_band | ca.user | cb.user | cc.user) != 0) {
    return Preparation::General;  // clipping: draw_triangle, tile by tile
  }
  ++ctx.primitive_stats->primitives_trivially_accepted;
  if (!ca.windowed || !cb.windowed || !cc.windowed) return Preparation::Finished;
  const WindowVertex* corners[3] = {&ctx.window_vertices[ids[0]], &ctx.window_vertices[ids[1]],
                                    &ctx.window_vertices[ids[2]]};
  const std::array<glm::vec2, 3> window_xy{corners[0]->xy, corners[1]->xy, corners[2]->xy};
  const double area = cull::twice_signed_area(std::span(window_xy.data(), 3));
  if (area == 0.0) return Preparation::Finished;
  const bool front_facing = cull::is_front_facing(area, ctx.state.front_face);
  if (cull::is_culled(front_facing, ctx.state.cull)) {
    ++ctx.primitive_stats->triangles_culled;
    return Preparation::Finished;
  }
  raster::TriangleSetup& setup = ctx.setup;
  if (!raster::setup_triangle(*corners[0], *corners[1], *corners[2], ctx.clip_rect, setup)) {
    return Preparation::Finished;
  }
  int covered_x[kTinyCandidates], covered_y[kTinyCandidates];
  const int covered = tiny_covered_centres(setup, covered_x, covered_y);
  if (covered == 0) {  // rasterized, as the serial loop counts it, to no pixel
    ++ctx.primitive_stats->triangles_rasterized;
    return Preparation::Finished;
  }
  // The record is not reset first: span_shading_of and span_geometry_of write every field
  // the triangle's shading reads (the others keep an earlier triangle's values, unread).
  // Flat shading's colour, the provoking vertex's: from the copy of its front colour in its
  // window vertex when it is a corner of the triangle (loaded for the setup already; a
  // triangle of a GL_TRIANGLES draw is provoked by its last corner) and the front colour is
  // the one facing_color picks (a front face, or back colours unused), else from its varyings,
  // a cache miss away in the draw's processed vertices. Only flat triangles read it
  // (span_colors_of). A draw that makes no records (pipeline.cpp) relies on the first case.
  const std::uint32_t p = primitive.provoking;
  const bool corner_provokes = p == ids[0] || p == ids[1] || p == ids[2];
  const glm::vec4& flat_color =
      corner_provokes && (front_facing || !shade::back_colors_used(ctx.state))
          ? ctx.window_vertices[p].front_color
          : shade::facing_color(ctx.state, vertices[p].varyings, front_facing);
  if (fragments != nullptr && covered > 0 && ctx.state.shading != ShadingModel::Phong) {
    // Shaded now into 16 bytes a fragment (fragment_of). Not Phong: its lighting is the
    // costly part, and the tiles light only what passes the depth test.
    SpanTriangle s;
    span_shading_of(ctx, setup, front_facing, flat_color, s);
    span_geometry_of(ctx, setup, s);
    fragments->count = covered;
    for (int k = 0; k < covered; ++k) {
      fragments->fragment[k] = fragment_of(ctx, setup, s, covered_x[k], covered_y[k]);
    }
    return Preparation::Fragments;
  }
  span_shading_of(ctx, setup, front_facing, flat_color, out.span);
  span_geometry_of(ctx, setup, out.span);
  out.edge_biases = 0;
  for (int i = 0; i < 3; ++i) {
    const raster::EdgeFunction& e = setup.edge[i];
    out.edge[i] = {static_cast<std::int32_t>(e.a), static_cast<std::int32_t>(e.b), e.c};
    if (e.bias != 0) out.edge_biases |= static_cast<std::uint8_t>(1u << i);
  }
  out.bounds = setup.bounds;
  out.small = is_small(setup);
  return Preparation::Prepared;
}

void draw_prepared_triangle(DrawContext& ctx, const PreparedTriangle& triangle) {
  raster::TriangleSetup& setup = ctx.setup;  // what the coverage walk reads: edges, bounds
  for (int i = 0; i < 3; ++i) {
    const PreparedTriangle::Edge& e = triangle.edge[i];
    setup.edge[i] = {e.a, e.b, e.c, (triangle.edge_biases >> i) & 1u ? -1 : 0};
  }
  setup.bounds = triangle.bounds;
  shade_covered_spans(ctx, setup, triangle.span, triangle.small);
}

std::size_t draw_prepared_small_triangles(DrawContext& ctx,
                                          const PreparedTriangle* const* triangles,
                                          std::size_t count) {
  if (ctx.state.raster != RasterMethod::HalfSpace) return 0;  // shade_covered_spans' condition
  std::uint64_t fragments = 0, passed = 0;
  const std::size_t drawn = shade_small_records(
      ctx.span_state, triangles, count, span_target_of(ctx), &fragments, &passed, &ctx.phong_queue);
  ctx.stats.fragments_generated += fragments;
  ctx.stats.fragments_passed_depth += passed;
  if (!ctx.keep_phong_queue) flush_phong_queue(ctx);
  return drawn;
}

void draw_compact_triangles(DrawContext& ctx, const CompactTriangle* const* triangles,
                            std::size_t count) {
  // The lanes prepare them only for the half-space rasterizer (prepares_triangles).
  std::uint64_t fragments = 0, passed = 0;
  const SpanTarget target = span_target_of(ctx);
  for (std::size_t drawn = 0; drawn < count;) {  // a run of one shading at a time
    drawn += shade_compact_records(ctx.span_state, triangles + drawn, count - drawn, target,
                                   &fragments, &passed, &ctx.phong_queue);
  }
  ctx.stats.fragments_generated += fragments;
  ctx.stats.fragments_passed_depth += passed;
  if (!ctx.keep_phong_queue) flush_phong_queue(ctx);
}

}  // namespace softgl::pipeline
