#pragma once
// The six clip planes as signed distances in homogeneous clip space, shared by the polygon and
// the line clipper (course text slides 5-9; GL 2.1 spec section 2.12, "Clipping").
//
// For the plane x >= -g w the distance is d = g w + x, for x <= g w it is d = g w - x (g the
// guard factor, 1 for z); a point is inside when d >= 0. This matches compute_outcode bit for
// bit: a float sum is zero only when its exact value is, so d < 0 exactly when the outcode
// sets the plane's bit. A point where d_in >= 0 and d_out < 0 at the ends of an edge gives the
// crossing at t = d_in / (d_in - d_out) from the inside end, where d interpolates to 0.
#include <array>
#include <glm/glm.hpp>

#include "clip/clip.hpp"

namespace softgl::clip::detail {

struct Plane {
  Outcode bit;
  int axis;    // 0: x, 1: y, 2: z
  float side;  // +1: the lower bound (coordinate >= -g w), -1: the upper bound (<= g w)
};

// Near and far first: they remove what lies behind the eye (w < 0 cannot satisfy both), so the
// x/y planes and the guard band work on points with w >= 0. The order is fixed, which is what
// makes neighbouring triangles compute the same vertices on their shared edges.
inline constexpr std::array<Plane, 6> kPlanes{{
    {kNear, 2, +1.0f},
    {kFar, 2, -1.0f},
    {kLeft, 0, +1.0f},
    {kRight, 0, -1.0f},
    {kBottom, 1, +1.0f},
    {kTop, 1, -1.0f},
}};

inline float guard_factor(const Plane& plane, const ClipPlanes& planes) {
  return plane.axis == 0 ? planes.guard.x : plane.axis == 1 ? planes.guard.y : 1.0f;
}

inline float signed_distance(const glm::vec4& p, const Plane& plane, const ClipPlanes& planes) {
  return guard_factor(plane, planes) * p.w + plane.side * p[plane.axis];
}

// The point of the edge from `inside` (d_inside >= 0) to `outside` (d_outside < 0) on the
// plane. The coordinate the plane bounds is then set to -side * g * w, so the point is exactly
// on the plane despite rounding in t. Depending only on the two ends and the plane, in that
// order, the result is bit-identical for every primitive that has this edge.
inline ClipVertex intersect(const ClipVertex& inside, const ClipVertex& outside, float d_inside,
                            float d_outside, const Plane& plane, const ClipPlanes& planes) {
  const float t = d_inside / (d_inside - d_outside);
  ClipVertex v;
  v.clip = inside.clip + t * (outside.clip - inside.clip);
  v.clip[plane.axis] = -plane.side * guard_factor(plane, planes) * v.clip.w;
  v.varyings = lerp_varyings(inside.varyings, outside.varyings, t);
  return v;
}

// The same for a user plane: d = dot(plane, p); the crossing is not snapped, as the plane is
// not aligned with a coordinate.
inline ClipVertex intersect_user(const ClipVertex& inside, const ClipVertex& outside,
                                 float d_inside, float d_outside) {
  const float t = d_inside / (d_inside - d_outside);
  ClipVertex v;
  v.clip = inside.clip + t * (outside.clip - inside.clip);
  v.varyings = lerp_varyings(inside.varyings, outside.varyings, t);
  return v;
}

}  // namespace softgl::clip::detail
