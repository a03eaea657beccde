// Segment clipping with the course text's four Cohen-Sutherland cases (slide 9), the
// intersections of cases 3 and 4 found parametrically on homogeneous distances (Liang-Barsky):
// the segment a + t (b - a) is inside plane p where d_a + t (d_b - d_a) >= 0.
#include "clip/clip.hpp"
#include "clip/planes.hpp"

namespace softgl::clip {

namespace {

// How far an end moves towards the other one: it is replaced by
// other + s (end - other), the point where it crosses the plane (none: it stays). Planes 0-5
// are the view volume's (detail::kPlanes), 6 and up the user planes.
struct EndCut {
  float s = 1.0f;
  int plane = -1;
};

constexpr int kFirstUserPlane = static_cast<int>(detail::kPlanes.size());

float distance_to(const glm::vec4& p, int plane, const ClipPlanes& planes) {
  return plane < kFirstUserPlane ? detail::signed_distance(p, detail::kPlanes[plane], planes)
                                 : glm::dot(planes.user[plane - kFirstUserPlane], p);
}

ClipVertex moved_end(const ClipVertex& end, const ClipVertex& other, const EndCut& cut,
                     const ClipPlanes& planes) {
  if (cut.plane < 0) return end;
  const float d_other = distance_to(other.clip, cut.plane, planes);
  const float d_end = distance_to(end.clip, cut.plane, planes);
  if (cut.plane >= kFirstUserPlane) return detail::intersect_user(other, end, d_other, d_end);
  return detail::intersect(other, end, d_other, d_end, detail::kPlanes[cut.plane], planes);
}

}  // namespace

bool clip_line_homogeneous(ClipVertex& a, ClipVertex& b, const ClipPlanes& planes,
                           ClipCounters* counters) {
  ClipCounters local;
  ClipCounters& count = counters ? *counters : local;
  const Outcode code_a = compute_outcode(a.clip, planes);
  const Outcode code_b = compute_outcode(b.clip, planes);
  const UserOutcode user_a = compute_user_outcode(a.clip, planes);
  const UserOutcode user_b = compute_user_outcode(b.clip, planes);
  if ((code_a | code_b) == 0 && (user_a | user_b) == 0) {  // case 1: inside
    ++count.trivially_accepted;
    return true;
  }
  if ((code_a & code_b) != 0 || (user_a & user_b) != 0) {  // case 2: both beyond one plane
    ++count.trivially_rejected;
    return false;
  }
  ++count.clipped;

  // Cases 3 and 4. An end outside plane p has the other end inside it (else case 2), so each
  // crossing is measured from the inside end, s = d_in / (d_in - d_out), the same way the
  // polygon clipper does: the result does not depend on which end is called a. Of the planes
  // an end is outside of, the one crossed last on the way in (the smallest s) is where the
  // segment really enters the volume.
  EndCut cut_a;
  EndCut cut_b;
  auto consider = [&](int plane, bool a_outside) {
    const float d_a = distance_to(a.clip, plane, planes);
    const float d_b = distance_to(b.clip, plane, planes);
    EndCut& cut = a_outside ? cut_a : cut_b;
    const float d_in = a_outside ? d_b : d_a;
    const float d_out = a_outside ? d_a : d_b;
    const float s = d_in / (d_in - d_out);
    ++count.intersections;
    if (s < cut.s) cut = {s, plane};
  };
  const Outcode outside = code_a | code_b;
  for (int i = 0; i < kFirstUserPlane; ++i) {
    const Outcode bit = detail::kPlanes[i].bit;
    if (outside & bit) consider(i, (code_a & bit) != 0);
  }
  for (int i = 0; i < kMaxUserClipPlanes; ++i) {
    if ((user_a | user_b) >> i & 1) consider(kFirstUserPlane + i, (user_a >> i & 1) != 0);
  }
  // In terms of t along a -> b, a enters at t_enter = 1 - s_a and b leaves at t_exit = s_b;
  // nothing is left when t_enter > t_exit, i.e. s_a + s_b < 1 (case 3 missing the volume).
  if (cut_a.s + cut_b.s < 1.0f) return false;

  const ClipVertex new_a = moved_end(a, b, cut_a, planes);
  const ClipVertex new_b = moved_end(b, a, cut_b, planes);
  a = new_a;
  b = new_b;
  return true;
}

}  // namespace softgl::clip
