#include "cull/cull.hpp"

namespace softgl::cull {

double twice_signed_area(std::span<const glm::vec2> polygon) {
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

double twice_signed_area(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
  const glm::dvec2 ab = glm::dvec2(b) - glm::dvec2(a);
  const glm::dvec2 ac = glm::dvec2(c) - glm::dvec2(a);
  return ab.x * ac.y - ab.y * ac.x;
}

}  // namespace softgl::cull
