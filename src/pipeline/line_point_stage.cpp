// Lines and points: outcodes and clipping (the text's four cases for segments; points are kept
// or dropped whole), the diamond-exit and point rasterization rules, depth, shading, merging.
#include <algorithm>
#include <cmath>

#include "pipeline/primitive_stages.hpp"
#include "raster/fixed_point.hpp"
#include "raster/line_raster.hpp"
#include "shade/fog.hpp"
#include "shade/fragment_shading.hpp"
#include "texture/sampler.hpp"

namespace softgl::pipeline {

namespace {

// The colour of a line or point fragment with varyings `v`: lines and points have no back
// side, so they take the front colour (GL 2.1 section 2.14.1) — unless they are the edges or
// vertices of a back-facing polygon in line or point mode, which keep the polygon's facing.
// Fog follows shading (GL 2.1 section 3.10).
// `lambda` is the texture's level of detail at the fragment (0 for points: see draw_point).
glm::vec4 shade_unfaced(const DrawContext& ctx, const Varyings& v, const Varyings& provoking,
                        bool back_facing, float lambda) {
  glm::vec4 color = v.front_color;
  glm::vec3 secondary(0.0f);  // GL_SEPARATE_SPECULAR_COLOR's, added after texturing
  switch (ctx.state.shading) {
    case ShadingModel::Flat:
      color = shade::facing_color(ctx.state, provoking, !back_facing);
      secondary = shade::facing_secondary(ctx.state, provoking, !back_facing);
      break;
    case ShadingModel::Gouraud:
      color = shade::facing_color(ctx.state, v, !back_facing);
      secondary = shade::facing_secondary(ctx.state, v, !back_facing);
      break;
    case ShadingModel::Phong:
      color = shade::shade_phong(ctx.state, v, !back_facing, &secondary);
      break;
  }
  if (const Texture2D* texture = ctx.state.texture.texture) {
    const glm::vec2 st = glm::vec2(v.texcoord) / v.texcoord.w;
    color = texture::apply_environment(ctx.state.texture, texture->format, color,
                                       texture::sample(*texture, st, lambda));
  }
  color = shade::add_secondary(ctx.state, color, secondary);
  return shade::apply_fog(ctx.state.fog, color, v.eye_position.z);
}

// The homogeneous clipper keeps lines inside the guard band, but for coordinates near float's
// range (1e36) its parameter loses the precision to do so, and window coordinates beyond
// 2^24 pixels would overflow the rasterizer's 64-bit products (raster/fixed_point.hpp). Such
// segments are cut again here, in double and in window space, to the guard band around the
// viewport. 1/w and varyings/w are affine in window space, so the cut stays perspective-correct.
// A cut end's varyings are kept in `cut_varyings`, which must outlive a and b.
bool keep_within_guard_band(const DrawContext& ctx, WindowVertex& a, WindowVertex& b,
                            Varyings (&cut_varyings)[2]) {
  const double limit_x = ctx.viewport.half_size.x + raster::kGuardBandPixels;
  const double limit_y = ctx.viewport.half_size.y + raster::kGuardBandPixels;
  const glm::dvec2 c(ctx.viewport.center);
  auto inside = [&](const WindowVertex& v) {
    return std::abs(v.xy.x - c.x) <= limit_x && std::abs(v.xy.y - c.y) <= limit_y;
  };
  if (inside(a) && inside(b)) return true;
  // Liang-Barsky on p(t) = a + t (b - a) against |x - cx| <= limit_x, |y - cy| <= limit_y.
  const glm::dvec2 pa(a.xy), d = glm::dvec2(b.xy) - pa;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {pa.x - (c.x - limit_x), (c.x + limit_x) - pa.x, pa.y - (c.y - limit_y),
                       (c.y + limit_y) - pa.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t);
    if (p[i] > 0.0) t1 = std::min(t1, t);
  }
  if (!(t0 <= t1)) return false;
  auto at = [&](double t, Varyings& varyings) {
    WindowVertex v;
    const float tf = static_cast<float>(t);
    v.xy = glm::vec2(pa + t * d);
    v.z = a.z + tf * (b.z - a.z);
    v.inv_w = a.inv_w + tf * (b.inv_w - a.inv_w);
    const float qa = (1.0f - tf) * a.inv_w, qb = tf * b.inv_w;
    varyings = lerp_varyings(*a.varyings, *b.varyings, qa + qb > 0.0f ? qb / (qa + qb) : tf);
    v.varyings = &varyings;
    v.front_color = varyings.front_color;
    v.eye_position = varyings.eye_position;
    v.eye_normal = varyings.eye_normal;
    return v;
  };
  const WindowVertex new_a = at(t0, cut_varyings[0]), new_b = at(t1, cut_varyings[1]);
  a = new_a;
  b = new_b;
  return std::isfinite(a.xy.x) && std::isfinite(a.xy.y) && std::isfinite(b.xy.x) &&
         std::isfinite(b.xy.y);
}

// (s, t) at parameter `t` of the segment a-b, perspective-correct (GL 2.1 equation 3.3).
glm::vec2 line_texcoord_at(const WindowVertex& a, const WindowVertex& b, float t) {
  const float qa = (1.0f - t) * a.inv_w, qb = t * b.inv_w;
  const float blend = qa + qb != 0.0f ? qb / (qa + qb) : t;
  const glm::vec4 tc = a.varyings->texcoord + blend * (b.varyings->texcoord - a.varyings->texcoord);
  return glm::vec2(tc) / tc.w;
}

// A line's level of detail at the fragment (x, y), as llvmpipe computes it (measured on
// Mesa 22.3 with x- and y-major lines of known texel scales: docs/GL.md "Textures"): the
// line's attributes change along its major axis only, the parameter at a pixel being the
// pixel centre's major coordinate's share of the segment, and the derivative is the
// difference across the fragment's 2x2 quad along that axis, as for triangles
// (quad_upper_row). The other derivative is 0, so a diagonal line takes the level of a
// horizontal line with the same texels per column.
float line_level_of_detail(const DrawContext& ctx, const WindowVertex& a, const WindowVertex& b,
                           int x, int y) {
  const Texture2D* texture = ctx.state.texture.texture;
  if (texture == nullptr ||
      (!texture->uses_mipmaps() && texture->min_filter == texture->mag_filter)) {
    return 0.0f;
  }
  const glm::vec2 d = b.xy - a.xy;
  const bool x_major = std::abs(d.x) >= std::abs(d.y);
  const float extent = x_major ? d.x : d.y;
  if (extent == 0.0f) return 0.0f;
  const auto texcoord_at = [&](int major) {
    const float start = x_major ? a.xy.x : a.xy.y;
    return line_texcoord_at(a, b, (static_cast<float>(major) + 0.5f - start) / extent);
  };
  texture::Derivatives derivatives;
  if (x_major) {
    const int x0 = x & ~1;
    derivatives.d_dx = texcoord_at(x0 + 1) - texcoord_at(x0);
  } else {
    const int y_top = quad_upper_row(y, ctx.target.height());
    derivatives.d_dy = texcoord_at(y_top - 1) - texcoord_at(y_top);
  }
  return texture::level_of_detail(*texture, derivatives);
}

}  // namespace

void draw_line(DrawContext& ctx, std::span<const ClipVertex> vertices,
               std::span<const VertexCodes> codes, const assembly::Primitive& primitive,
               bool back_facing) {
  const VertexCodes &ca = codes[primitive.v[0]], &cb = codes[primitive.v[1]];
  if (!ca.valid || !cb.valid) return;
  if ((ca.view_volume & cb.view_volume) || (ca.user & cb.user)) {  // case 2: both ends outside
                                                                   // one plane
    ++ctx.primitive_stats->primitives_trivially_rejected;
    return;
  }
  ClipVertex a = vertices[primitive.v[0]];
  ClipVertex b = vertices[primitive.v[1]];
  if ((ca.guard_band | cb.guard_band | ca.user | cb.user) == 0) {
    ++ctx.primitive_stats->primitives_trivially_accepted;  // case 1
  } else {
    ++ctx.primitive_stats->primitives_clipped;  // cases 3 and 4
    clip::ClipCounters counters;
    const bool kept = clip::clip_line_homogeneous(a, b, ctx.planes, &counters);
    ctx.primitive_stats->clip_intersections += counters.intersections;
    if (!kept) return;
  }
  WindowVertex wa, wb;
  if (!to_window(ctx, a, wa) || !to_window(ctx, b, wb)) return;
  Varyings cut_varyings[2];
  if (!keep_within_guard_band(ctx, wa, wb, cut_varyings)) return;
  const Varyings& provoking = vertices[primitive.provoking].varyings;
  const bool x_major = std::abs(wb.xy.x - wa.xy.x) >= std::abs(wb.xy.y - wa.xy.y);
  const int width = std::max(1, static_cast<int>(std::lround(ctx.state.line_width)));
  const int below = (width - 1) / 2;  // wide lines: a run of `width` fragments across the
                                      // minor axis, centred on the thin line's fragment
  raster::for_each_line_fragment(wa.xy, wb.xy, ctx.clip_rect, [&](int x, int y, float t) {
    const float z = (1.0f - t) * wa.z + t * wb.z;
    // Perspective-correct blend of the endpoint varyings (GL 2.1 equation 3.3).
    const float qa = (1.0f - t) * wa.inv_w, qb = t * wb.inv_w;
    auto shade = [&] {
      return shade_unfaced(ctx, lerp_varyings(*wa.varyings, *wb.varyings, qb / (qa + qb)),
                           provoking, back_facing, line_level_of_detail(ctx, wa, wb, x, y));
    };
    const PixelRect& r = ctx.tile_rect;
    if (width == 1) {
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) process_fragment(ctx, x, y, z, shade);
      return;
    }
    // GL 2.1 section 3.4.2.1: an x-major wide line covers, in each column, the fragments
    // y - (w-1)/2 ... of the thin line's row; y-major lines the same along rows.
    for (int k = -below; k < width - below; ++k) {
      const int fx = x_major ? x : x + k, fy = x_major ? y + k : y;
      if (fx < r.x0 || fx >= r.x1 || fy < r.y0 || fy >= r.y1) continue;
      process_fragment(ctx, fx, fy, z, shade);
    }
  });
}

void draw_point(DrawContext& ctx, std::span<const ClipVertex> vertices,
                std::span<const VertexCodes> codes, const assembly::Primitive& primitive,
                bool back_facing) {
  const VertexCodes& code = codes[primitive.v[0]];
  if (!code.valid) return;
  if (code.view_volume != 0 || code.user != 0) {  // a point outside is discarded whole
    ++ctx.primitive_stats->primitives_trivially_rejected;
    return;
  }
  ++ctx.primitive_stats->primitives_trivially_accepted;
  WindowVertex w;
  if (!to_window(ctx, vertices[primitive.v[0]], w)) return;
  // A point's texture coordinates do not change across it: no derivatives, the base level
  // under the magnification filter (as llvmpipe, measured: docs/GL.md).
  const glm::vec4 color =
      shade_unfaced(ctx, *w.varyings, vertices[primitive.provoking].varyings, back_facing, 0.0f);
  raster::for_each_point_fragment(w.xy, ctx.state.point_size, ctx.tile_rect, [&](int x, int y) {
    process_fragment(ctx, x, y, w.z, [&] { return color; });
  });
}

}  // namespace softgl::pipeline
