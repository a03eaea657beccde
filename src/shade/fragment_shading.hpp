#pragma once
// Fragment processing (course text slide 4): the colour of one fragment under each shading
// model (slides 46-50).
#include <glm/geometric.hpp>

#include "core/vertex.hpp"
#include "softgl/draw.hpp"

namespace softgl::shade {

// Whether back-facing polygons take their vertices' back colours: under two-sided lighting
// (GL 2.1 section 2.14.1). Otherwise the back colour equals the front one, and it is not read:
// a draw that does not need it may leave it unwritten (vertex::needs_second_varyings).
inline bool back_colors_used(const DrawState& state) {
  return state.lighting && state.light.two_sided;
}

// Flat and Gouraud: the lit colour of the side that faces the viewer (GL 2.1 section 2.14.1:
// two-sided lighting picks the back colour for back-facing polygons).
inline const glm::vec4& facing_color(const DrawState& state, const Varyings& v, bool front_facing) {
  return front_facing || !back_colors_used(state) ? v.front_color : v.back_color;
}

// GL 2.1 section 3.9 (color sum): with GL_SEPARATE_SPECULAR_COLOR the secondary colour is
// added to the textured colour, clamped; a no-op otherwise (the secondary is 0).
inline glm::vec4 add_secondary(const DrawState& state, const glm::vec4& color,
                               const glm::vec3& secondary) {
  if (!state.lighting || !state.light.separate_specular) return color;
  return glm::vec4(glm::min(glm::vec3(color) + secondary, glm::vec3(1.0f)), color.a);
}

// The secondary colour of the facing side; read by add_secondary only under
// GL_SEPARATE_SPECULAR_COLOR with lighting, the draws whose vertices have it written.
inline const glm::vec3& facing_secondary(const DrawState& state, const Varyings& v,
                                         bool front_facing) {
  return front_facing || !back_colors_used(state) ? v.front_secondary : v.back_secondary;
}

// Phong shading: the interpolated normal renormalised, and the lighting equation evaluated at
// the fragment. Back-facing fragments under two-sided lighting use the flipped normal and the
// back material.
// With GL_SEPARATE_SPECULAR_COLOR the specular part goes to *secondary (when given) instead.
inline glm::vec4 shade_phong(const DrawState& state, const Varyings& v, bool front_facing,
                             glm::vec3* secondary = nullptr) {
  if (!state.lighting) return v.front_color;
  const float length = glm::length(v.eye_normal);
  glm::vec3 normal = length > 0.0f ? v.eye_normal / length : glm::vec3(0.0f, 0.0f, 1.0f);
  const Material* material = &state.light.front;
  if (!front_facing && state.light.two_sided) {
    normal = -normal;
    material = &state.light.back;
  }
  const SurfacePoint point{v.eye_position, normal, v.front_color};
  if (secondary != nullptr && state.light.separate_specular) {
    const SeparateColors colors = evaluate_lighting_separate(state.light, *material, point);
    *secondary = colors.secondary;
    return colors.primary;
  }
  return evaluate_lighting(state.light, *material, point);
}

}  // namespace softgl::shade
