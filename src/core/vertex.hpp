#pragma once
// The vertex as it leaves vertex processing and travels through assembly, clipping and
// rasterization: a clip-space position and the varyings interpolated across primitives.
#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>

namespace softgl {

// Attributes carried from vertex processing to fragments. The clipper blends them linearly in
// clip space (t * a + (1 - t) * b, gl-rules "Clipping"); the rasterizer interpolates them
// perspective-correctly (gl-rules "Interpolation").
//
// In two parts, each in one cache line of a ClipVertex: what every draw reads first, then
// (from back_color on) what only some draws read — the back colour of two-sided lighting,
// texture coordinates, GL_SEPARATE_SPECULAR_COLOR's secondaries. The SIMD vertex loop leaves
// the second line unwritten where the draw reads none of it (vertex::needs_second_varyings): a
// geometry-bound draw's time goes to writing its processed vertices.
struct Varyings {
  // Gouraud and flat: the lit front colour. Phong: the current (vertex) colour, which colour
  // material needs per fragment. Lighting off: the current colour.
  glm::vec4 front_color{1.0f};
  glm::vec3 eye_position{0.0f};
  glm::vec3 eye_normal{0.0f, 0.0f, 1.0f};
  // The lit back colour under two-sided lighting (Gouraud and flat); else equal to front_color
  // (read through shade::facing_color, which takes front_color then).
  alignas(16) glm::vec4 back_color{1.0f};
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};
  // GL_SEPARATE_SPECULAR_COLOR (Gouraud and flat): the specular parts of the front and back
  // colours, added after texturing; zero otherwise.
  glm::vec3 front_secondary{0.0f};
  glm::vec3 back_secondary{0.0f};
};

// a + t (b - a) for every varying.
inline Varyings lerp_varyings(const Varyings& a, const Varyings& b, float t) {
  Varyings r;
  r.front_color = a.front_color + t * (b.front_color - a.front_color);
  r.back_color = a.back_color + t * (b.back_color - a.back_color);
  r.eye_position = a.eye_position + t * (b.eye_position - a.eye_position);
  r.eye_normal = a.eye_normal + t * (b.eye_normal - a.eye_normal);
  r.texcoord = a.texcoord + t * (b.texcoord - a.texcoord);
  r.front_secondary = a.front_secondary + t * (b.front_secondary - a.front_secondary);
  r.back_secondary = a.back_secondary + t * (b.back_secondary - a.back_secondary);
  return r;
}

struct alignas(64) ClipVertex {
  glm::vec4 clip{0.0f, 0.0f, 0.0f, 1.0f};  // clip coordinates (projection * modelview * object)
  Varyings varyings;
};
static_assert(sizeof(ClipVertex) == 128 && offsetof(ClipVertex, varyings) == 16 &&
                  offsetof(Varyings, back_color) == 48,
              "a ClipVertex's second cache line starts at back_color (Varyings)");

// A clipped vertex after the perspective division and the viewport transform
// (gl-rules "Coordinates"). Its varyings stay where they were made (the draw's processed
// vertex, the clipper's output, the end of a cut line) and it points at them: a draw makes a
// window vertex per vertex, and a copy of the varyings would be four times its size. They
// must outlive it.
//
// It keeps copies of the varyings the span loop reads (pipeline/span_shading.hpp) in its own
// cache line: a triangle reads its three window vertices for setup anyway, and the varyings
// of a mesh's vertices, read in the mesh's order, are another cache miss each away. The SIMD
// vertex loop writes the eye position and normal only for draws that read them (Phong's span
// loop: vertex::ScreenMapping::eye_copies).
struct alignas(64) WindowVertex {
  glm::vec2 xy{0.0f};  // window coordinates in pixels, y up
  float z = 0.0f;      // window depth in [near, far] of glDepthRange
  float inv_w = 1.0f;  // 1 / w_clip, for perspective-correct interpolation
  const Varyings* varyings = nullptr;
  glm::vec4 front_color{1.0f};             // varyings->front_color (Gouraud)
  glm::vec3 eye_position{0.0f};            // varyings->eye_position (Phong)
  glm::vec3 eye_normal{0.0f, 0.0f, 1.0f};  // varyings->eye_normal (Phong)
};
static_assert(sizeof(WindowVertex) == 64);

// One draw's viewport transform (gl-rules "Coordinates"): window x, y = center + ndc * half_size,
// window z = depth_scale * ndc z + depth_offset.
struct ViewportTransform {
  glm::vec2 center{0.0f};
  glm::vec2 half_size{0.0f};
  float depth_scale = 0.5f;   // (f - n) / 2 of glDepthRange
  float depth_offset = 0.5f;  // (n + f) / 2
};

// Perspective division and viewport transform. Returns false for a vertex that cannot be
// placed (w <= 0 or a non-finite result), which the caller drops. `out` points at v's
// varyings: v must outlive it. (The SIMD vertex loop, vertex/vertex_lanes.cpp, does the same
// float operations in the same order.)
inline bool to_window(const ViewportTransform& t, const ClipVertex& v, WindowVertex& out) {
  if (!(v.clip.w > 0.0f)) return false;
  const float inv_w = 1.0f / v.clip.w;
  const glm::vec3 ndc = glm::vec3(v.clip) * inv_w;
  out.xy = t.center + glm::vec2(ndc) * t.half_size;
  out.z = t.depth_scale * ndc.z + t.depth_offset;
  out.inv_w = inv_w;
  out.varyings = &v.varyings;
  out.front_color = v.varyings.front_color;
  out.eye_position = v.varyings.eye_position;
  out.eye_normal = v.varyings.eye_normal;
  return std::isfinite(out.xy.x) && std::isfinite(out.xy.y) && std::isfinite(out.z);
}

}  // namespace softgl
