// glClipPlane's user planes (GL 2.1 section 2.12) in the polygon and line clippers: cut after
// the view volume, with the same four cases, worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clip/clip.hpp"

namespace softgl::clip {
namespace {

ClipVertex vertex(const glm::vec4& clip, float red = 1.0f) {
  ClipVertex v;
  v.clip = clip;
  v.varyings.front_color = glm::vec4(red, 0.0f, 0.0f, 1.0f);
  return v;
}

// x + y >= 0 as plane 2; plane 0 stays off, so it must not cut although it is not zero.
ClipPlanes diagonal_plane() {
  ClipPlanes planes;
  planes.user[0] = {-1.0f, 0.0f, 0.0f, 0.0f};
  planes.user[2] = {1.0f, 1.0f, 0.0f, 0.0f};
  planes.user_enabled = 0b100;
  return planes;
}

TEST(UserClipPlanes, OutcodeHasABitPerEnabledPlaneOutside) {
  const ClipPlanes planes = diagonal_plane();
  EXPECT_EQ(compute_user_outcode({-0.5f, 0.2f, 0.0f, 1.0f}, planes), 0b100);
  EXPECT_EQ(compute_user_outcode({0.5f, 0.2f, 0.0f, 1.0f}, planes), 0);   // plane 0 is off
  EXPECT_EQ(compute_user_outcode({-0.5f, 0.5f, 0.0f, 1.0f}, planes), 0);  // on the plane: in
}

TEST(UserClipPlanes, TriangleIsCutWhereThePlaneCrossesItsEdges) {
  // (-0.4, -0.4) is outside x + y >= 0 and the other two vertices inside: the two edges
  // leaving it cross the plane.
  const std::vector<ClipVertex> triangle{vertex({-0.4f, -0.4f, 0.0f, 1.0f}, 0.0f),
                                         vertex({0.6f, -0.4f, 0.0f, 1.0f}, 1.0f),
                                         vertex({-0.4f, 0.6f, 0.0f, 1.0f}, 1.0f)};
  std::vector<ClipVertex> out;
  ClipCounters counters;
  ASSERT_TRUE(clip_polygon_homogeneous(triangle, diagonal_plane(), out, &counters));
  EXPECT_EQ(counters.clipped, 1u);
  EXPECT_EQ(counters.intersections, 2u);
  // The cut replaces (-0.4, -0.4) by (0.4, -0.4) and (-0.4, 0.4), each 0.8 of the way from it:
  // their red is 0.8.
  ASSERT_EQ(out.size(), 4u);
  int on_plane = 0;
  for (const ClipVertex& v : out) {
    EXPECT_GE(v.clip.x + v.clip.y, -1e-6f);
    if (std::abs(v.clip.x + v.clip.y) < 1e-6f) {
      ++on_plane;
      EXPECT_NEAR(v.varyings.front_color.r, 0.8f, 1e-6f);
      EXPECT_NEAR(std::abs(v.clip.x), 0.4f, 1e-6f);
    }
  }
  EXPECT_EQ(on_plane, 2);
}

TEST(UserClipPlanes, TriangleWhollyOutsideAUserPlaneIsRejected) {
  const std::vector<ClipVertex> triangle{vertex({-0.9f, -0.1f, 0.0f, 1.0f}),
                                         vertex({-0.2f, -0.3f, 0.0f, 1.0f}),
                                         vertex({-0.5f, 0.2f, 0.0f, 1.0f})};
  std::vector<ClipVertex> out;
  ClipCounters counters;
  EXPECT_FALSE(clip_polygon_homogeneous(triangle, diagonal_plane(), out, &counters));
  EXPECT_EQ(counters.trivially_rejected, 1u);
  EXPECT_EQ(counters.intersections, 0u);
}

TEST(UserClipPlanes, ViewVolumeAndUserPlaneCutTheSamePolygon) {
  // A big triangle cut by x <= w (right plane) and by x + y >= 0: every vertex of the result
  // satisfies both.
  const std::vector<ClipVertex> triangle{vertex({-0.5f, -0.5f, 0.0f, 1.0f}),
                                         vertex({3.0f, -0.5f, 0.0f, 1.0f}),
                                         vertex({-0.5f, 0.9f, 0.0f, 1.0f})};
  std::vector<ClipVertex> out;
  ASSERT_TRUE(clip_polygon_homogeneous(triangle, diagonal_plane(), out));
  EXPECT_GE(out.size(), 4u);
  for (const ClipVertex& v : out) {
    EXPECT_LE(v.clip.x, v.clip.w);
    EXPECT_GE(v.clip.x + v.clip.y, -1e-6f);
  }
}

TEST(UserClipPlanes, LineEndOutsideMovesOntoThePlane) {
  ClipVertex a = vertex({-0.6f, 0.2f, 0.0f, 1.0f}, 0.0f);  // x + y = -0.4: outside
  ClipVertex b = vertex({0.4f, 0.2f, 0.0f, 1.0f}, 1.0f);   // x + y = 0.6
  ASSERT_TRUE(clip_line_homogeneous(a, b, diagonal_plane()));
  EXPECT_NEAR(a.clip.x, -0.2f, 1e-6f);  // 0.4 of the way from a
  EXPECT_NEAR(a.varyings.front_color.r, 0.4f, 1e-6f);
  EXPECT_EQ(b.clip, glm::vec4(0.4f, 0.2f, 0.0f, 1.0f));
}

TEST(UserClipPlanes, LineWhollyOutsideIsRejected) {
  ClipVertex a = vertex({-0.6f, 0.2f, 0.0f, 1.0f});
  ClipVertex b = vertex({-0.4f, -0.2f, 0.0f, 1.0f});
  EXPECT_FALSE(clip_line_homogeneous(a, b, diagonal_plane()));
}

}  // namespace
}  // namespace softgl::clip
