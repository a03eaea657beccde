#pragma once
// Back-face culling (course text slide 30; GL 2.1 section 2.14.1 "facing" and 3.5.1):
// a polygon's facing comes from the sign of its area in window coordinates.
#include <glm/glm.hpp>
#include <span>

#include "softgl/draw.hpp"

namespace softgl::cull {

// Twice the signed window-space area, sum of x_i * y_{i+1} - x_{i+1} * y_i over the polygon's
// edges (GL 2.1 equation 2.6, times two): positive for counter-clockwise vertices in GL's
// y-up window. Inline: every triangle of a draw is faced by it, most of them culled.
inline double twice_signed_area(std::span<const glm::vec2> polygon) {
  // Computed in double: the products of window coordinates of large viewports lose the sign
  // of thin triangles in float.
  double sum = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 p(polygon[i]);
    const glm::dvec2 q(polygon[i + 1 < n ? i + 1 : 0]);  // no division per edge
    sum += p.x * q.y - q.x * p.y;
  }
  return sum;
}
double twice_signed_area(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c);

// glFrontFace: CCW (the default) makes positive-area polygons front facing.
inline bool is_front_facing(double twice_area, FrontFace front_face) {
  return front_face == FrontFace::CCW ? twice_area > 0.0 : twice_area < 0.0;
}

// glCullFace with GL_CULL_FACE enabled (CullMode::None: disabled).
inline bool is_culled(bool front_facing, CullMode mode) {
  switch (mode) {
    case CullMode::None:
      return false;
    case CullMode::Back:
      return !front_facing;
    case CullMode::Front:
      return front_facing;
    case CullMode::FrontAndBack:
      return true;
  }
  return false;
}

}  // namespace softgl::cull
