// End-to-end properties of softgl::draw: interpolation, depth, culling, clipping, flat shading
// and the provoking vertex, masks and errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "draw_helpers.hpp"
#include "softgl/error.hpp"

namespace softgl {
namespace {

using test::draw_vertices;
using test::ndc_state;
using test::Vertices;

const glm::vec4 kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1}, kWhite{1, 1, 1, 1};

TEST(Pipeline, PerspectiveCorrectInterpolationMatchesTheAnalyticValue) {
  // A floor plane y = -1 from z = -1 to z = -20 seen in perspective; its red channel is the
  // object-space depth t = (-z - 1) / 19. At each pixel the analytic t comes from the ray
  // through the pixel centre; screen-linear interpolation would be far off.
  Framebuffer fb(64, 64);
  fb.clear_color({0, 0, 0, 1});
  DrawState s = ndc_state(fb);
  s.projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.5f, 50.0f);
  Vertices v;
  v.positions = {{-10, -1, -1, 1}, {10, -1, -1, 1}, {10, -1, -20, 1}, {-10, -1, -20, 1}};
  v.colors = {{0, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}};
  draw_vertices(fb, s, PrimitiveType::Quads, v);

  int checked = 0, far_from_affine = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 16; x < 48; ++x) {
      // Ray through the pixel centre: NDC (xn, yn) -> eye direction (xn, yn, -1) for 90 deg.
      const double yn = (y + 0.5) / 32.0 - 1.0;
      if (yn > -1.0 / 20.0 || yn < -1.0) continue;  // beyond the far edge or nearer than z=-1
      const double z_eye = -1.0 / -yn;              // y = -1 on the ray (xn, yn, -1) * s
      if (z_eye > -1.0 || z_eye < -20.0) continue;
      const double t = (-z_eye - 1.0) / 19.0;
      const int red = fb.rgba(x, y).r;
      EXPECT_NEAR(red, t * 255.0, 1.0) << x << "," << y;
      ++checked;
      // The affine (screen-linear) alternative, to show this test can tell them apart.
      const double yn_near = -1.0, yn_far = -1.0 / 20.0;
      const double affine = (yn - yn_near) / (yn_far - yn_near);
      if (std::abs(affine - t) * 255.0 > 20.0) ++far_from_affine;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(far_from_affine, 100);
}

TEST(Pipeline, DepthTestMakesDrawOrderIrrelevant) {
  // Two triangles that cross in depth, drawn in both orders: the same image.
  Vertices a, b;
  a.positions = {{-0.9f, -0.9f, -0.5f, 1}, {0.9f, -0.9f, 0.5f, 1}, {0.0f, 0.9f, 0.0f, 1}};
  a.colors = {kRed, kRed, kRed};
  b.positions = {{-0.9f, 0.9f, 0.5f, 1}, {0.0f, -0.9f, 0.0f, 1}, {0.9f, 0.9f, -0.5f, 1}};
  b.colors = {kBlue, kBlue, kBlue};
  auto render = [&](bool a_first) {
    Framebuffer fb(80, 80);
    fb.clear_color({0, 0, 0, 1});
    fb.clear_depth();
    DrawState s = ndc_state(fb);
    s.depth_test = true;
    draw_vertices(fb, s, PrimitiveType::Triangles, a_first ? a : b);
    draw_vertices(fb, s, PrimitiveType::Triangles, a_first ? b : a);
    return fb;
  };
  const Framebuffer one = render(true), two = render(false);
  int red = 0, blue = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 80; ++x) {
      ASSERT_EQ(one.pixel(x, y), two.pixel(x, y)) << x << "," << y;
      red += one.rgba(x, y).r == 255;
      blue += one.rgba(x, y).b == 255;
    }
  }
  EXPECT_GT(red, 300);  // both triangles win somewhere
  EXPECT_GT(blue, 300);
}

TEST(Pipeline, DepthFunctionsAndMask) {
  Vertices near_quad, far_quad;
  near_quad.positions = {
      {-1, -1, -0.5f, 1}, {1, -1, -0.5f, 1}, {1, 1, -0.5f, 1}, {-1, 1, -0.5f, 1}};
  near_quad.colors = {kRed, kRed, kRed, kRed};
  far_quad.positions = {{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, 0.5f, 1}};
  far_quad.colors = {kGreen, kGreen, kGreen, kGreen};
  struct Case {
    DepthFunc func;
    bool far_wins;
  };
  for (const Case c : {Case{DepthFunc::Less, false}, Case{DepthFunc::LessEqual, false},
                       Case{DepthFunc::Greater, true}, Case{DepthFunc::GreaterEqual, true},
                       Case{DepthFunc::Always, true}, Case{DepthFunc::NotEqual, true}}) {
    Framebuffer fb(8, 8);
    fb.clear_depth(c.func == DepthFunc::Greater || c.func == DepthFunc::GreaterEqual ? 0.0f : 1.0f);
    DrawState s = ndc_state(fb);
    s.depth_test = true;
    s.depth_func = c.func;
    draw_vertices(fb, s, PrimitiveType::Quads, near_quad);
    draw_vertices(fb, s, PrimitiveType::Quads, far_quad);
    EXPECT_EQ(fb.rgba(4, 4).g == 255, c.far_wins) << static_cast<int>(c.func);
  }
  // Never draws nothing; depth writes off let the far quad through under LESS.
  Framebuffer fb(8, 8);
  fb.clear_color({0, 0, 0, 1});
  DrawState s = ndc_state(fb);
  s.depth_test = true;
  s.depth_func = DepthFunc::Never;
  draw_vertices(fb, s, PrimitiveType::Quads, near_quad);
  EXPECT_EQ(fb.rgba(4, 4), glm::u8vec4(0, 0, 0, 255));
  s.depth_func = DepthFunc::Less;
  s.depth_write = false;
  draw_vertices(fb, s, PrimitiveType::Quads, near_quad);
  draw_vertices(fb, s, PrimitiveType::Quads, far_quad);
  EXPECT_EQ(fb.rgba(4, 4).g, 255);
  EXPECT_EQ(fb.depth(4, 4), 1.0f);
}

TEST(Pipeline, CullingFollowsGlCullFaceAndGlFrontFace) {
  Vertices ccw, cw;
  ccw.positions = {{-0.8f, -0.8f, 0, 1}, {0.8f, -0.8f, 0, 1}, {0, 0.8f, 0, 1}};
  cw.positions = {ccw.positions[0], ccw.positions[2], ccw.positions[1]};
  struct Case {
    CullMode mode;
    FrontFace front;
    bool ccw_drawn, cw_drawn;
  };
  for (const Case c : {Case{CullMode::None, FrontFace::CCW, true, true},
                       Case{CullMode::Back, FrontFace::CCW, true, false},
                       Case{CullMode::Front, FrontFace::CCW, false, true},
                       Case{CullMode::Back, FrontFace::CW, false, true},
                       Case{CullMode::Front, FrontFace::CW, true, false},
                       Case{CullMode::FrontAndBack, FrontFace::CCW, false, false}}) {
    for (const bool use_ccw : {true, false}) {
      Framebuffer fb(32, 32);
      fb.clear_color({0, 0, 0, 1});
      DrawState s = ndc_state(fb);
      s.cull = c.mode;
      s.front_face = c.front;
      const DrawStats stats = draw_vertices(fb, s, PrimitiveType::Triangles, use_ccw ? ccw : cw);
      const bool drawn = test::count_pixels_not(fb, pack_rgba8({0, 0, 0, 1})) > 0;
      EXPECT_EQ(drawn, use_ccw ? c.ccw_drawn : c.cw_drawn);
      EXPECT_EQ(stats.triangles_culled, drawn ? 0u : 1u);
    }
  }
}

TEST(Pipeline, TriangleStripKeepsWindingSoBackFaceCullingKeepsEveryTriangle) {
  // A strip of 6 triangles starting counter-clockwise (top-left, bottom-left, bottom-right):
  // all of them face the viewer, none may be culled. Mirrored, all of them are culled.
  for (const float top : {0.5f, -0.5f}) {
    Vertices v;
    for (int i = 0; i < 8; ++i) {
      v.positions.push_back({-0.9f + 0.25f * static_cast<float>(i / 2), i % 2 ? -top : top, 0, 1});
    }
    Framebuffer fb(64, 64);
    DrawState s = ndc_state(fb);
    s.cull = CullMode::Back;
    const DrawStats stats = draw_vertices(fb, s, PrimitiveType::TriangleStrip, v);
    EXPECT_EQ(stats.primitives_assembled, 6u);
    EXPECT_EQ(stats.triangles_culled, top > 0 ? 0u : 6u);
    EXPECT_EQ(stats.triangles_rasterized, top > 0 ? 6u : 0u);
  }
}

TEST(Pipeline, FlatShadingUsesTheProvokingVertex) {
  // Triangle strip, flat: triangle i takes the colour of vertex i+2. Polygon: vertex 0.
  Vertices strip;
  strip.positions = {{-1, -1, 0, 1}, {-1, 1, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {1, -1, 0, 1}};
  strip.colors = {kWhite, kWhite, kRed, kGreen, kBlue};
  Framebuffer fb(40, 20);
  DrawState s = ndc_state(fb);
  s.shading = ShadingModel::Flat;
  draw_vertices(fb, s, PrimitiveType::TriangleStrip, strip);
  EXPECT_EQ(fb.rgba(2, 10), glm::u8vec4(255, 0, 0, 255));   // triangle 0: vertex 2
  EXPECT_EQ(fb.rgba(18, 15), glm::u8vec4(0, 255, 0, 255));  // triangle 1: vertex 3
  EXPECT_EQ(fb.rgba(25, 3), glm::u8vec4(0, 0, 255, 255));   // triangle 2: vertex 4

  Vertices polygon;
  polygon.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  polygon.colors = {kGreen, kRed, kRed, kBlue};
  draw_vertices(fb, s, PrimitiveType::Polygon, polygon);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(fb.rgba(x, y), glm::u8vec4(0, 255, 0, 255));
}

TEST(Pipeline, GouraudInterpolatesVertexColours) {
  Vertices v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  v.colors = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 0, 1}};
  Framebuffer fb(256, 4);
  DrawState s = ndc_state(fb);
  draw_vertices(fb, s, PrimitiveType::Quads, v);
  for (int x = 0; x < 256; ++x) EXPECT_NEAR(fb.rgba(x, 1).r, (x + 0.5) / 256.0 * 255.0, 0.51);
}

TEST(Pipeline, ClippingAgainstTheNearPlaneKeepsOnlyWhatIsInFront) {
  // A wall quad x in [-1, 1] crossing the eye plane (some w < 0). Orthographic-like check by
  // projection: the part in front of the near plane is drawn, nothing wraps around.
  Framebuffer fb(64, 64);
  fb.clear_color({0, 0, 0, 1});
  DrawState s = ndc_state(fb);
  s.projection = glm::perspective(glm::radians(90.0f), 1.0f, 1.0f, 10.0f);
  Vertices v;
  // A floor strip y = -1 running from behind the eye (z = +5) to z = -5.
  v.positions = {{-1, -1, 5, 1}, {1, -1, 5, 1}, {1, -1, -5, 1}, {-1, -1, -5, 1}};
  v.colors = {kRed, kRed, kRed, kRed};
  const DrawStats stats = draw_vertices(fb, s, PrimitiveType::Quads, v);
  EXPECT_EQ(stats.primitives_clipped, 2u);
  EXPECT_GT(stats.clip_intersections, 0u);
  // Rows above the horizon (y >= 32) see nothing of a floor; rows far below see it in the
  // middle columns only (|x_eye| <= 1 at depth -z: |xn| <= 1/-z, with -z = 1/-yn).
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double xn = (x + 0.5) / 32.0 - 1.0, yn = (y + 0.5) / 32.0 - 1.0;
      const bool red = fb.rgba(x, y).r == 255;
      if (yn >= -0.2) {
        ASSERT_FALSE(red) << x << "," << y;  // floor farther than z = -5 is not there
        continue;
      }
      const double depth = 1.0 / -yn;  // -z_eye on the floor y = -1
      if (depth < 1.0 - 1e-6) continue;
      const double half_width = 1.0 / depth;
      if (std::abs(xn) < half_width - 0.05) {
        EXPECT_TRUE(red) << x << "," << y;
      }
      if (std::abs(xn) > half_width + 0.05) {
        EXPECT_FALSE(red) << x << "," << y;
      }
    }
  }
}

TEST(Pipeline, OutcodesRejectAndAcceptWithoutIntersections) {
  Framebuffer fb(16, 16);
  DrawState s = ndc_state(fb);
  Vertices v;
  v.positions = {{2, 0, 0, 1},         {3, 0, 0, 1},        {2, 1, 0, 1},  // right of the volume
                 {-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};  // inside
  const DrawStats stats = draw_vertices(fb, s, PrimitiveType::Triangles, v);
  EXPECT_EQ(stats.primitives_trivially_rejected, 1u);
  EXPECT_EQ(stats.primitives_trivially_accepted, 1u);
  EXPECT_EQ(stats.clip_intersections, 0u);
}

TEST(Pipeline, HugeCoordinatesInsideTheGuardBandAndBeyondDrawTheSamePixels) {
  // A triangle much larger than the viewport (clipped at the guard band) covers it entirely.
  for (const float scale : {3.0f, 1e3f, 1e6f, 1e30f}) {
    Framebuffer fb(32, 32);
    fb.clear_color({0, 0, 0, 1});
    DrawState s = ndc_state(fb);
    Vertices v;
    v.positions = {{-scale, -scale, 0, 1}, {scale * 3, -scale, 0, 1}, {-scale, scale * 3, 0, 1}};
    v.colors = {kRed, kRed, kRed};
    draw_vertices(fb, s, PrimitiveType::Triangles, v);
    EXPECT_EQ(test::count_pixels_not(fb, pack_rgba8({0, 0, 0, 1})), 32u * 32u) << scale;
  }
}

TEST(Pipeline, NonFiniteVerticesDropTheirPrimitivesOnly) {
  Framebuffer fb(16, 16);
  fb.clear_color({0, 0, 0, 1});
  DrawState s = ndc_state(fb);
  Vertices v;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  v.positions = {{nan, 0, 0, 1}, {1, 0, 0, 1},   {0, 1, 0, 1},  {inf, 0, 0, 1}, {1, 0, 0, 1},
                 {0, 1, 0, 0},   {-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}};
  v.colors.assign(9, kRed);
  draw_vertices(fb, s, PrimitiveType::Triangles, v);
  // Only the third triangle (the lower-left half) is drawn: the pixels with centres strictly
  // below the diagonal, i + j < 15 (the diagonal is a top-right edge, which owns no centres):
  // 15 + 14 + ... + 0 = 120.
  EXPECT_EQ(test::count_pixels_not(fb, pack_rgba8({0, 0, 0, 1})), 120u);
}

TEST(Pipeline, ColorMaskAndScissor) {
  Framebuffer fb(16, 16);
  fb.clear_color({0, 0, 0, 0});
  DrawState s = ndc_state(fb);
  s.color_mask = glm::bvec4(true, false, true, false);
  s.scissor = PixelRect{4, 4, 8, 8};
  Vertices v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  v.colors.assign(4, kWhite);
  draw_vertices(fb, s, PrimitiveType::Quads, v);
  EXPECT_EQ(test::count_pixels_not(fb, 0u), 16u);
  EXPECT_EQ(fb.rgba(5, 5), glm::u8vec4(255, 0, 255, 0));
  EXPECT_EQ(fb.rgba(3, 5), glm::u8vec4(0, 0, 0, 0));
}

// A draw without two-sided lighting reads no back colour: its processed vertices may keep an
// earlier draw's (the vertex loop leaves the varyings it does not need unwritten), and its
// back faces, and their edges in line mode, must show the front colour whatever that earlier
// draw was. The same draw after two earlier ones of different back materials gives the same
// pixels, on the span loop, the per-fragment path (an alpha test passing everything) and the
// line stage, flat and Gouraud, lit and unlit.
TEST(Pipeline, BackFacesWithoutTwoSidedLightingIgnoreAnEarlierDrawsBackColours) {
  Vertices v;
  for (int i = 0; i < 12; ++i) {  // triangles of both windings across the target
    const float x = -0.95f + 0.15f * static_cast<float>(i);
    const bool back = i % 2 == 1;
    v.positions.push_back({x, -0.8f, 0.0f, 1.0f});
    v.positions.push_back({back ? x : x + 0.3f, back ? 0.8f : -0.7f, 0.0f, 1.0f});
    v.positions.push_back({back ? x + 0.3f : x, back ? -0.7f : 0.8f, 0.0f, 1.0f});
    for (int k = 0; k < 3; ++k) {
      v.colors.push_back({0.2f + 0.05f * static_cast<float>(i), 0.5f, 0.8f, 1.0f});
      v.normals.push_back(glm::normalize(glm::vec3(0.1f * static_cast<float>(k), 0.2f, 1.0f)));
    }
  }
  Framebuffer fb(96, 64);
  // The back material's emission, not its diffuse colour: a back face's flipped normal faces
  // away from the light.
  const auto lit_state = [&](bool lighting, bool two_sided, const glm::vec4& back_emission) {
    DrawState s = ndc_state(fb);
    s.lighting = lighting;
    s.light.lights[0].enabled = true;
    s.light.two_sided = two_sided;
    s.light.back.emission = back_emission;
    return s;
  };
  for (const bool lighting : {true, false}) {
    for (const ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud}) {
      for (int path = 0; path < 3; ++path) {
        DrawState drawn = lit_state(lighting, false, {0.8f, 0.8f, 0.8f, 1.0f});
        drawn.shading = shading;
        if (path == 1) drawn.alpha_test = true;  // GL_ALWAYS: the per-fragment path
        if (path == 2) drawn.polygon_mode_back = PolygonMode::Line;
        std::vector<std::uint32_t> pictures[2];
        for (int earlier = 0; earlier < 2; ++earlier) {
          DrawState before = lit_state(true, true, earlier == 0 ? kRed : kGreen);
          before.shading = shading;
          fb.clear_color({0, 0, 0, 1});
          draw_vertices(fb, before, PrimitiveType::Triangles, v);
          fb.clear_color({0, 0, 0, 1});
          draw_vertices(fb, drawn, PrimitiveType::Triangles, v);
          for (int y = 0; y < fb.height(); ++y) {
            for (int x = 0; x < fb.width(); ++x) pictures[earlier].push_back(fb.pixel(x, y));
          }
        }
        EXPECT_GT(test::count_pixels_not(fb, pack_rgba8({0, 0, 0, 1})), 500u);
        EXPECT_EQ(pictures[0], pictures[1]) << "lighting " << lighting << ", shading "
                                            << static_cast<int>(shading) << ", path " << path;
      }
    }
  }
}

TEST(Pipeline, MalformedCallsThrow) {
  Framebuffer fb(8, 8);
  DrawState s = ndc_state(fb);
  Vertices v;
  v.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
  const std::uint32_t bad[] = {0, 1, 3};
  EXPECT_THROW(draw_vertices(fb, s, PrimitiveType::Triangles, v, bad), Error);
  DrawCall no_state;
  EXPECT_THROW(draw(no_state, fb), Error);
  s.viewport = {0, 0, 0, 8};
  EXPECT_THROW(draw_vertices(fb, s, PrimitiveType::Triangles, v), Error);
}

// Primitive assembly checks the indices its primitives use (no pass of their own); the draw
// checks those of an incomplete trailing primitive. Either way an index beyond the positions
// throws, naming it, before any pixel is written, for every primitive type,
// the serial loop and the tiles on any thread count, and a viewport off the target.
TEST(Pipeline, IndicesBeyondThePositionsThrowBeforeAnyPixelIsWritten) {
  Vertices v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  struct Case {
    PrimitiveType type;
    std::vector<std::uint32_t> indices;
    std::uint32_t bad = 9;  // the bad index, 0 for none
  };
  const std::vector<Case> cases = {
      {PrimitiveType::Triangles, {0, 1, 2, 0, 9, 3}},
      {PrimitiveType::Triangles, {0, 1, 2, 0, 2, 3, 1, 9}},  // the trailing incomplete one
      {PrimitiveType::Triangles, {9, 1}},                    // no primitive at all
      {PrimitiveType::TriangleStrip, {0, 1, 3, 2, 9}},
      {PrimitiveType::TriangleFan, {0, 1, 2, 9}},
      {PrimitiveType::Quads, {0, 1, 2, 9}},  // the quad's provoking vertex, in both halves
      {PrimitiveType::Quads, {0, 1, 2, 3, 9, 1}},
      {PrimitiveType::QuadStrip, {0, 1, 3, 2, 9}},
      {PrimitiveType::Polygon, {9, 1, 2, 3}},  // the fan's centre and provoking vertex
      {PrimitiveType::Lines, {0, 2, 9, 1}},
      {PrimitiveType::Lines, {0, 2, 1}, 0},      // the trailing one is in range
      {PrimitiveType::Triangles, {0, 1, 4}, 4},  // the first beyond
      {PrimitiveType::Triangles, {3, 1, 2}, 0},  // the last there is
      {PrimitiveType::LineLoop, {0, 1, 9}},
      {PrimitiveType::Points, {0, 1, 2, 3, 9}},
  };
  const std::uint32_t background = pack_rgba8({0.25f, 0.5f, 0.75f, 1.0f});
  for (const Case& c : cases) {
    for (const bool off_target : {false, true}) {
      for (const DrawExecution execution :
           {DrawExecution{1, false}, DrawExecution{1, true}, DrawExecution{3, true}}) {
        Framebuffer fb(16, 16);
        fb.clear_color({0.25f, 0.5f, 0.75f, 1.0f});
        fb.clear_depth(1.0f);
        DrawState s = ndc_state(fb);
        s.point_size = 4.0f;
        if (off_target) s.viewport = {32, 32, 16, 16};
        DrawCall call;
        call.primitive = c.type;
        call.state = &s;
        call.vertices.positions = {&v.positions[0].x, 4, sizeof(glm::vec4), v.positions.size()};
        call.vertices.indices = c.indices;
        const std::string what = "type " + std::to_string(static_cast<int>(c.type)) +
                                 ", off target " + std::to_string(off_target) + ", threads " +
                                 std::to_string(execution.threads) + ", tiles " +
                                 std::to_string(execution.tiles);
        if (c.bad == 0) {
          EXPECT_NO_THROW(draw(call, fb, nullptr, execution)) << what;
          continue;
        }
        try {
          draw(call, fb, nullptr, execution);
          ADD_FAILURE() << "no error: " << what;
        } catch (const Error& e) {
          EXPECT_EQ(std::string(e.what()),
                    "draw: index " + std::to_string(c.bad) + " is out of range (4 positions)")
              << what;
        }
        EXPECT_EQ(test::count_pixels_not(fb, background), 0u) << what;
      }
    }
  }
}

TEST(Pipeline, LinesAndPointsThroughThePipeline) {
  Framebuffer fb(16, 16);
  fb.clear_color({0, 0, 0, 1});
  DrawState s = ndc_state(fb);
  Vertices v;
  // Pixel-centre endpoints (0.5, 8.5) -> (15.5, 8.5) in window coordinates.
  v.positions = {{-1 + 1.0f / 16, 1.0f / 16 + 0.0f, 0, 1}, {1 - 1.0f / 16, 1.0f / 16, 0, 1}};
  v.colors = {kRed, kRed};
  draw_vertices(fb, s, PrimitiveType::Lines, v);
  for (int x = 0; x < 16; ++x) EXPECT_EQ(fb.rgba(x, 8).r == 255, x < 15) << x;  // half-open
  Vertices p;
  p.positions = {{0.01f, 0.01f, 0, 1}, {5, 5, 0, 1}};
  p.colors = {kGreen, kGreen};
  const DrawStats stats = draw_vertices(fb, s, PrimitiveType::Points, p);
  EXPECT_EQ(fb.rgba(8, 8).g, 255);
  EXPECT_EQ(stats.primitives_trivially_rejected, 1u);
}

}  // namespace
}  // namespace softgl
