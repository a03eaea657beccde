// Sutherland-Hodgman polygon clipping in homogeneous clip space (course text slides 5-6; GL 2.1
// spec section 2.12): the polygon is cut by one plane at a time, and only by the planes that
// one of its vertices is outside of, since intersections are the cost to keep low (slide 6).
#include <bit>
#include <vector>

#include "clip/clip.hpp"
#include "clip/planes.hpp"

namespace softgl::clip {

namespace {

// Reused between calls, so clipping allocates nothing once warm; one per thread because the
// pipeline may clip on several threads.
std::vector<ClipVertex>& scratch_polygon() {
  thread_local std::vector<ClipVertex> polygon;
  return polygon;
}

// One Sutherland-Hodgman pass: walks the edges (previous, current) of `in` and keeps the part
// where distance(p) >= 0. An edge that crosses the plane contributes its crossing, always
// computed from its inside end (cross(inside, outside, d_inside, d_outside)), so an edge shared
// with a neighbour gives the same vertex. A vertex exactly on the plane (d == 0) is inside and
// is its own crossing: no new vertex.
template <class Distance, class Cross>
void clip_against(std::span<const ClipVertex> in, Distance distance, Cross cross,
                  std::vector<ClipVertex>& out, std::uint64_t& intersections) {
  out.clear();
  const ClipVertex* previous = &in.back();
  float d_previous = distance(previous->clip);
  for (const ClipVertex& current : in) {
    const float d_current = distance(current.clip);
    if (d_previous > 0.0f && d_current < 0.0f) {  // leaving
      out.push_back(cross(*previous, current, d_previous, d_current));
      ++intersections;
    } else if (d_previous < 0.0f && d_current > 0.0f) {  // entering
      out.push_back(cross(current, *previous, d_current, d_previous));
      ++intersections;
    }
    if (d_current >= 0.0f) out.push_back(current);
    previous = &current;
    d_previous = d_current;
  }
}

}  // namespace

bool clip_polygon_homogeneous(std::span<const ClipVertex> in, const ClipPlanes& planes,
                              std::vector<ClipVertex>& out, ClipCounters* counters) {
  ClipCounters local;
  ClipCounters& count = counters ? *counters : local;
  out.clear();
  if (in.size() < 3) return false;

  Outcode any_outside = 0;
  Outcode all_outside = 0xff;
  UserOutcode any_user_outside = 0;
  UserOutcode all_user_outside = 0xff;
  for (const ClipVertex& v : in) {
    const Outcode code = compute_outcode(v.clip, planes);
    any_outside |= code;
    all_outside &= code;
    const UserOutcode user = compute_user_outcode(v.clip, planes);
    any_user_outside |= user;
    all_user_outside &= user;
  }
  if (all_outside != 0 || all_user_outside != 0) {  // all beyond one plane (slide 9, case 2)
    ++count.trivially_rejected;
    return false;
  }
  if (any_outside == 0 && any_user_outside == 0) {  // every vertex inside (slide 9, case 1)
    ++count.trivially_accepted;
    out.assign(in.begin(), in.end());
    return true;
  }
  ++count.clipped;

  // Ping-pong between `out` and the scratch polygon, arranged so that the last pass writes to
  // `out`: with k planes to cut, the first pass writes to `out` when k is odd.
  std::vector<ClipVertex>& scratch = scratch_polygon();
  int passes_left = std::popcount(any_user_outside);
  for (const detail::Plane& plane : detail::kPlanes) passes_left += (any_outside & plane.bit) != 0;
  std::span<const ClipVertex> polygon = in;
  auto pass = [&](auto distance, auto cross) {
    std::vector<ClipVertex>& target = (passes_left % 2 == 1) ? out : scratch;
    clip_against(polygon, distance, cross, target, count.intersections);
    --passes_left;
    polygon = target;
    return target.size() >= 3;
  };
  for (const detail::Plane& plane : detail::kPlanes) {
    if ((any_outside & plane.bit) == 0) continue;
    const bool kept =
        pass([&](const glm::vec4& p) { return detail::signed_distance(p, plane, planes); },
             [&](const ClipVertex& inside, const ClipVertex& outside, float d_in, float d_out) {
               return detail::intersect(inside, outside, d_in, d_out, plane, planes);
             });
    if (!kept) {
      out.clear();
      return false;
    }
  }
  for (int i = 0; i < kMaxUserClipPlanes; ++i) {
    if ((any_user_outside >> i & 1) == 0) continue;
    const glm::vec4 plane = planes.user[i];
    const bool kept =
        pass([&](const glm::vec4& p) { return glm::dot(plane, p); }, detail::intersect_user);
    if (!kept) {
      out.clear();
      return false;
    }
  }
  return true;
}

}  // namespace softgl::clip
