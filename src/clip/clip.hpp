#pragma once
// Clipping in homogeneous clip space against -w <= x, y, z <= w (course text slides 5-9:
// Cohen-Sutherland outcodes and its four cases; Sutherland-Hodgman for polygons).
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/vertex.hpp"
#include "textbook/outcode_3d.hpp"

namespace softgl::clip {

// The 6-bit outcode of a clip-space point: the text's 4-bit Cohen-Sutherland code extended to
// the near and far planes. A bit is set when the point is outside that plane. The bits and
// their computation are the textbook's (textbook/outcode_3d.hpp): one definition, which the
// pipeline calls into.
using Outcode = textbook::Outcode3d;
inline constexpr Outcode kLeft = textbook::kOutLeft;      // x < -w
inline constexpr Outcode kRight = textbook::kOutRight;    // x >  w
inline constexpr Outcode kBottom = textbook::kOutBottom;  // y < -w
inline constexpr Outcode kTop = textbook::kOutTop;        // y >  w
inline constexpr Outcode kNear = textbook::kOutNear;      // z < -w
inline constexpr Outcode kFar = textbook::kOutFar;        // z >  w

// The x/y clip planes actually cut against are |x| <= guard.x * w and |y| <= guard.y * w
// (guard >= 1). A guard band larger than the view volume lets triangles that poke out of the
// viewport skip clipping while the fixed-point rasterizer still cannot overflow; the scissor
// to the viewport removes the pixels outside. guard = (1, 1) clips exactly to the view volume.
//
// Beyond the view volume, up to 8 of glClipPlane's user planes (GL 2.1 section 2.12), given in
// clip coordinates: a point p is inside user plane i when dot(user[i], p) >= 0. They are cut
// after the six planes of the view volume, in the order of their numbers.
inline constexpr int kMaxUserClipPlanes = 8;
struct ClipPlanes {
  glm::vec2 guard{1.0f, 1.0f};
  std::array<glm::vec4, kMaxUserClipPlanes> user{};
  std::uint8_t user_enabled = 0;  // bit i: user plane i is in use
};

// Outcode against the view volume.
Outcode compute_outcode(const glm::vec4& clip);
// Outcode against the guard-band planes in x/y and the real near/far planes.
Outcode compute_outcode(const glm::vec4& clip, const ClipPlanes& planes);
// Bit i set: the point is outside enabled user plane i.
using UserOutcode = std::uint8_t;
UserOutcode compute_user_outcode(const glm::vec4& clip, const ClipPlanes& planes);

// Outcodes of one processed vertex, computed once per vertex and shared by its primitives.
struct VertexCodes {
  Outcode view_volume = 0;  // against -w <= x, y, z <= w: trivial reject
  Outcode guard_band = 0;   // against the guard band in x/y: trivial accept
  UserOutcode user = 0;     // against the enabled glClipPlane planes: both
  // Two flags in the fourth byte, bits 0 and 1 (the x86-64 and AArch64 ABIs allocate
  // bit-fields from the lowest bit; tests/clip/outcode_test.cpp checks): the SIMD loops write
  // and read a vertex's codes as one 32-bit word (vertex_lanes.cpp, tiny_triangles.cpp).
  bool valid : 1 = true;  // every clip coordinate finite
  // The draw's window vertex of this vertex was made (pipeline::DrawContext::window_vertices):
  // it is inside the guard band, in front of the eye (w > 0) and within the setup's range.
  bool windowed : 1 = false;
};
static_assert(sizeof(VertexCodes) == 4 && offsetof(VertexCodes, view_volume) == 0 &&
                  offsetof(VertexCodes, guard_band) == 1 && offsetof(VertexCodes, user) == 2,
              "a vertex's codes in one 32-bit word");
// VertexCodes' word: view volume in bits 0-7, guard band 8-15, user planes 16-23, then the
// flags.
inline constexpr std::uint32_t kCodesValidBit = 1u << 24, kCodesWindowedBit = 1u << 25;

// What the clipper did, for the text's point that intersections are the cost to keep low
// (slide 6). Each call of the two clippers below (on a polygon of 3 or more vertices) adds 1
// to exactly one of the first three.
struct ClipCounters {
  std::uint64_t trivially_accepted = 0;  // slide 9 case 1: every outcode 0
  std::uint64_t trivially_rejected = 0;  // slide 9 case 2: the AND of the outcodes is not 0
  std::uint64_t clipped = 0;             // cases 3 and 4: cut plane by plane
  std::uint64_t intersections = 0;       // crossings of an edge with a plane computed
};

// Sutherland-Hodgman in homogeneous coordinates: clips the convex polygon `in` against every
// plane whose bit is set in the OR of its outcodes (against `planes`), in the fixed order near,
// far, left, right, bottom, top, then the user planes, writing the result to `out` (cleared first;
// it must not alias `in`). Winding is kept: the result lists its vertices in the same rotational
// order. A crossing is computed from the edge's inside end towards its outside end and put exactly
// on the plane, so two triangles sharing an edge get bit-identical new vertices on it (no cracks).
// New vertices' varyings come from lerp_varyings. Returns false when fewer than 3 vertices are
// left. Trivial cases are handled too (all outcodes 0: `out` is a copy of `in`; AND != 0:
// false, nothing computed), so a caller that already tested the outcodes loses nothing.
// Allocation-free once warm: `out` and a per-thread scratch polygon keep their capacity.
bool clip_polygon_homogeneous(std::span<const ClipVertex> in, const ClipPlanes& planes,
                              std::vector<ClipVertex>& out, ClipCounters* counters = nullptr);

// The text's four cases for a segment (slide 9) with the outcodes of its ends: both 0 -> kept
// as is; AND != 0 -> rejected (returns false); otherwise (cases 3 and 4) each end outside a
// plane is moved to where the segment enters the volume (Liang-Barsky on the homogeneous
// distances, one intersection counted per plane an end is outside of), and the segment is
// rejected if the entry lies beyond the exit (case 3 missing the volume). `a` and `b` are
// updated in place only when it returns true. The moved ends lie exactly on their plane and do
// not depend on the order of a and b.
bool clip_line_homogeneous(ClipVertex& a, ClipVertex& b, const ClipPlanes& planes,
                           ClipCounters* counters = nullptr);

}  // namespace softgl::clip
