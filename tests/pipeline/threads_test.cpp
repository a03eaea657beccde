// The tiled draw (primitives binned to screen tiles; with DrawExecution::threads > 1 vertex
// processing and the tiles in parallel) gives the same colour and depth bytes and the same
// DrawStats as the serial loop (DrawExecution::tiles false), for every thread count including
// one, over random scenes that exercise each
// stage: clipping (near plane, guard band, user planes), culling, every primitive type, wide
// lines, large points, polygon modes, blending, depth, scissor, fog, textures,
// flat/Gouraud/Phong. `make test-tsan` runs these under ThreadSanitizer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <random>

#include "draw_helpers.hpp"
#include "pipeline/tiled_draw.hpp"

namespace softgl {
namespace {

struct Scene {
  DrawState state;
  PrimitiveType type = PrimitiveType::Triangles;
  test::Vertices vertices;
  std::vector<glm::vec2> texcoords;
  std::shared_ptr<Texture2D> texture;  // what state.texture.texture points at, or null
  std::vector<std::uint32_t> indices;  // drawn through these, or in order when empty
};

// A 32 x 32 trilinear texture of random texels (shared by the scenes that texture).
std::shared_ptr<Texture2D> random_texture(std::mt19937& rng) {
  auto texture = std::make_shared<Texture2D>();
  TextureImage base;
  base.width = base.height = 32;
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 32 * 32; ++i) {
    base.texels.emplace_back(byte(rng), byte(rng), byte(rng), byte(rng));
  }
  texture->levels.push_back(std::move(base));
  texture->min_filter = TextureFilter::LinearMipmapLinear;
  generate_mipmaps(*texture);
  return texture;
}

Scene random_scene(std::uint32_t seed, int width, int height) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), wide(-1.6f, 1.6f);
  Scene s;
  s.state.viewport = {0, 0, width, height};
  const float t = 0.6f;  // a frustum, so that some vertices go behind the near plane
  s.state.projection = glm::mat4(0.0f);
  s.state.projection[0][0] = 1.0f / t;
  s.state.projection[1][1] = 1.0f / t;
  s.state.projection[2][2] = -1.2f;
  s.state.projection[2][3] = -1.0f;
  s.state.projection[3][2] = -0.4f;
  s.state.modelview[3] = glm::vec4(0.0f, 0.0f, -2.0f, 1.0f);
  const PrimitiveType types[] = {PrimitiveType::Triangles, PrimitiveType::TriangleStrip,
                                 PrimitiveType::Quads,     PrimitiveType::Polygon,
                                 PrimitiveType::Lines,     PrimitiveType::LineLoop,
                                 PrimitiveType::Points,    PrimitiveType::QuadStrip};
  s.type = types[seed % std::size(types)];
  // The rest of the state drawn independently of the type, so every combination occurs.
  auto chance = [&](float p) { return unit(rng) < p; };
  s.state.depth_test = chance(0.7f);
  s.state.cull = chance(0.3f) ? CullMode::Back : CullMode::None;
  const float shading = unit(rng);
  s.state.shading = shading < 0.2f   ? ShadingModel::Flat
                    : shading < 0.5f ? ShadingModel::Phong
                                     : ShadingModel::Gouraud;
  s.state.lighting = chance(0.5f);
  s.state.light.lights[0].enabled = true;
  s.state.light.lights[0].position = glm::vec4(1.0f, 2.0f, 1.0f, 0.0f);
  s.state.blend = chance(0.2f);
  s.state.blend_src = BlendFactor::SrcAlpha;
  s.state.blend_dst = BlendFactor::OneMinusSrcAlpha;
  s.state.line_width = chance(0.5f) ? 7.0f : 1.0f;
  s.state.point_size = chance(0.5f) ? 9.0f : 1.0f;
  if (chance(0.25f)) s.state.polygon_mode_front = PolygonMode::Line;
  if (chance(0.25f)) s.state.polygon_mode_back = PolygonMode::Point;
  if (chance(0.15f)) s.state.scissor = PixelRect{13, 21, width - 40, height - 7};
  if (chance(0.2f)) {
    s.state.clip_planes[1] = glm::vec4(1.0f, 0.3f, 0.0f, 0.2f);
    s.state.clip_planes_enabled = 0b10;
  }
  s.state.fog.enabled = chance(0.15f);
  s.state.fog.density = 0.4f;
  if (chance(0.3f)) {  // textured: levels of detail from 2x2 quads that cross tile edges
    s.texture = random_texture(rng);
    s.state.texture.texture = s.texture.get();
    s.state.texture.env_mode = chance(0.5f) ? TextureEnvMode::Modulate : TextureEnvMode::Replace;
  }
  const int count = 60 + static_cast<int>(seed % 40) * 4;
  for (int i = 0; i < count; ++i) {
    // Mostly in view, some far outside (the guard band), some behind the eye.
    const float z = unit(rng) < 0.1f ? 2.5f : wide(rng);
    const float reach = unit(rng) < 0.05f ? 400.0f : 1.0f;
    s.vertices.positions.emplace_back(wide(rng) * reach, wide(rng) * reach, z, 1.0f);
    s.vertices.colors.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
    s.vertices.normals.push_back(glm::normalize(glm::vec3(wide(rng), wide(rng), 1.0f)));
    s.texcoords.emplace_back(4.0f * wide(rng), 4.0f * wide(rng));
  }
  return s;
}

struct Result {
  Framebuffer fb;
  DrawStats stats;
};

// The draw of `scene`'s vertices (which it must outlive).
DrawCall call_of(const Scene& scene) {
  const test::Vertices& v = scene.vertices;
  DrawCall call;
  call.primitive = scene.type;
  call.state = &scene.state;
  call.vertices.positions = {&v.positions[0].x, 4, sizeof(glm::vec4), v.positions.size()};
  call.vertices.colors = {&v.colors[0].x, 4, sizeof(glm::vec4), v.colors.size()};
  call.vertices.normals = {&v.normals[0].x, 3, sizeof(glm::vec3), v.normals.size()};
  if (scene.texture != nullptr) {
    call.vertices.texcoords = {&scene.texcoords[0].x, 2, sizeof(glm::vec2), scene.texcoords.size()};
  }
  call.vertices.vertex_count = v.positions.size();
  call.vertices.indices = scene.indices;
  return call;
}

// `clear_colour_between`: a clear of the colour alone between the two draws, which the
// target defers (Framebuffer::has_pending_clear) and a tiled draw writes tile by tile.
// `threads` 0: the serial loop (DrawExecution::tiles false), the reference.
Result render(const Scene& scene, int threads, int width, int height,
              bool clear_colour_between = false) {
  Result r{Framebuffer(width, height), {}};
  r.fb.clear_color({0.1f, 0.2f, 0.3f, 1.0f});
  r.fb.clear_depth(1.0f);
  const DrawCall call = call_of(scene);
  // Twice, so that the second draw blends and depth-tests against the first.
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1 && clear_colour_between) {
      r.fb.clear_color({0.7f, 0.1f, 0.4f, 0.5f});
      EXPECT_TRUE(r.fb.has_pending_clear());
    }
    DrawStats s;
    draw(call, r.fb, &s, DrawExecution{std::max(threads, 1), threads > 0});
    r.stats += s;
  }
  return r;
}

void expect_same(const Result& a, const Result& b) {
  const std::size_t pixels = std::size_t(a.fb.width()) * std::size_t(a.fb.height());
  EXPECT_EQ(std::memcmp(a.fb.color_data(), b.fb.color_data(), pixels * 4), 0) << "colour";
  EXPECT_EQ(std::memcmp(a.fb.depth_data(), b.fb.depth_data(), pixels * sizeof(float)), 0)
      << "depth";
  EXPECT_EQ(a.stats.primitives_assembled, b.stats.primitives_assembled);
  EXPECT_EQ(a.stats.primitives_trivially_accepted, b.stats.primitives_trivially_accepted);
  EXPECT_EQ(a.stats.primitives_trivially_rejected, b.stats.primitives_trivially_rejected);
  EXPECT_EQ(a.stats.primitives_clipped, b.stats.primitives_clipped);
  EXPECT_EQ(a.stats.clip_intersections, b.stats.clip_intersections);
  EXPECT_EQ(a.stats.triangles_culled, b.stats.triangles_culled);
  EXPECT_EQ(a.stats.triangles_rasterized, b.stats.triangles_rasterized);
  EXPECT_EQ(a.stats.fragments_generated, b.stats.fragments_generated);
  EXPECT_EQ(a.stats.fragments_passed_depth, b.stats.fragments_passed_depth);
}

TEST(Threads, EveryThreadCountDrawsTheSameBytesAndCounts) {
  // 3 x 2 tiles that do not divide the frame, so edge tiles are partial.
  constexpr int kWidth = 2 * pipeline::kTileWidth + 44, kHeight = pipeline::kTileHeight + 72;
  for (std::uint32_t seed = 0; seed < 96; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = random_scene(seed, kWidth, kHeight);
    const Result serial = render(scene, 0, kWidth, kHeight);
    ASSERT_GT(serial.stats.fragments_generated, 0u) << "the scene draws nothing";
    for (const int threads : {1, 2, 3, 8}) {
      SCOPED_TRACE(threads);
      expect_same(serial, render(scene, threads, kWidth, kHeight));
    }
  }
}

// Triangles of about a pixel, which a tiled draw shades while it prepares them (16-byte
// fragments: tiled_draw.cpp) and the serial loop through the span loop's stamps: under a
// perspective, flat and Gouraud, every depth function, depth writes on and off, colour masks,
// polygon offset, both facings, some at pixel centres where the tie rule decides, drawn twice.
// All inside the guard band but one large triangle in a third of the scenes: the draws with
// none make no ClipVertex records and have the tiled draw make their vertices as it prepares
// their triangles (draw_separate_triangles_tiled); the others give that up at the large
// triangle and make them after the codes (pipeline.cpp).
Scene tiny_scene(std::uint32_t seed, int width, int height) {
  Scene s = random_scene(seed, width, height);  // its frustum and light
  std::mt19937 rng(seed * 7919u + 1u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), spot(-0.9f, 0.9f);
  auto chance = [&](float p) { return unit(rng) < p; };
  s.type = PrimitiveType::Triangles;
  s.state = DrawState{};
  s.state.viewport = {0, 0, width, height};
  s.state.projection = random_scene(seed, width, height).state.projection;
  s.state.modelview[3] = glm::vec4(0.0f, 0.0f, -1.2f, 1.0f);  // all within near and far
  s.state.shading = chance(0.5f) ? ShadingModel::Flat : ShadingModel::Gouraud;
  s.state.lighting = chance(0.5f);
  s.state.light.lights[0].enabled = true;
  s.state.light.lights[0].position = glm::vec4(1.0f, 2.0f, 1.0f, 1.0f);
  s.state.depth_test = chance(0.8f);
  const DepthFunc funcs[] = {DepthFunc::Less,        DepthFunc::LessEqual, DepthFunc::Greater,
                             DepthFunc::Equal,       DepthFunc::NotEqual,  DepthFunc::Always,
                             DepthFunc::GreaterEqual};
  s.state.depth_func = funcs[seed % std::size(funcs)];
  s.state.depth_write = chance(0.8f);
  s.state.cull = chance(0.5f) ? CullMode::Back : CullMode::None;
  if (chance(0.3f)) s.state.color_mask = glm::bvec4(true, false, true, false);
  s.state.polygon_offset_fill = chance(0.3f);
  s.state.polygon_offset_factor = 1.5f;
  s.state.polygon_offset_units = 2.0f;
  s.vertices = {};
  const float pixel = 2.0f * 0.6f * 1.2f / static_cast<float>(width);  // at z = -1.2
  for (int i = 0; i < 1500; ++i) {
    const float size = pixel * (0.3f + 2.2f * unit(rng));
    glm::vec3 a(spot(rng), spot(rng), 0.5f * spot(rng));
    if (chance(0.2f)) a = glm::round(a / pixel) * pixel;  // corners on a pixel grid
    const glm::vec3 corners[3] = {a, a + glm::vec3(size, 0.0f, 0.1f * size),
                                  a + glm::vec3(chance(0.5f) ? 0.0f : size, size, 0.0f)};
    const bool flip = chance(0.3f);  // the other facing
    for (int k = 0; k < 3; ++k) {
      const glm::vec3& p = corners[flip ? 2 - k : k];
      s.vertices.positions.emplace_back(p, 1.0f);
      s.vertices.colors.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
      s.vertices.normals.push_back(glm::normalize(glm::vec3(spot(rng), spot(rng), 1.0f)));
      s.texcoords.emplace_back(0.0f, 0.0f);
    }
  }
  if (seed % 3 == 0) {  // one triangle far beyond the guard band: clipped, from the records
    for (const glm::vec3 p : {glm::vec3(-0.5f, -0.5f, 0.0f), glm::vec3(900.0f, -0.4f, 0.0f),
                              glm::vec3(-0.4f, 0.5f, 0.0f)}) {
      s.vertices.positions.emplace_back(p, 1.0f);
      s.vertices.colors.emplace_back(0.9f, 0.5f, 0.1f, 1.0f);
      s.vertices.normals.emplace_back(0.0f, 0.0f, 1.0f);
      s.texcoords.emplace_back(0.0f, 0.0f);
    }
  }
  return s;
}

// The scenes scene_of(seed, 300, 200) for seeds 0..seeds-1 on 1, 2 and 8 threads against the
// serial loop; each must generate more than `least_generated` fragments.
template <class SceneOf>
void expect_tiles_draw_the_serial_loops(SceneOf scene_of, std::uint32_t seeds,
                                        std::uint64_t least_generated) {
  constexpr int kWidth = 300, kHeight = 200;
  for (std::uint32_t seed = 0; seed < seeds; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = scene_of(seed, kWidth, kHeight);
    const Result serial = render(scene, 0, kWidth, kHeight);
    ASSERT_GT(serial.stats.fragments_generated, least_generated) << "the scene draws little";
    for (const int threads : {1, 2, 8}) {
      SCOPED_TRACE(threads);
      expect_same(serial, render(scene, threads, kWidth, kHeight));
    }
  }
}

TEST(Threads, TinyTrianglesShadedWhilePreparedAreTheSerialLoops) {
  expect_tiles_draw_the_serial_loops(tiny_scene, 28, 500);
}

// Separate triangles from a fraction of a pixel to 17 pixels and more, which a tiled draw
// prepares 16 at a time in SIMD lanes and settles there when tiny (tiny_triangles.hpp), the
// others one at a time: every culling mode and front face, lighting, a scissor cutting the
// candidates, degenerate ones (a repeated corner, collinear corners), triangles as wide and
// tall as the lanes' reach (tiny_layout::kMaxExtent, 16 pixels) and a pixel either side of it,
// slivers longer than it, some with only a few candidates in the frame, some wholly outside it
// (trivially rejected), rows and columns of up
// to four candidates, corners on pixel centres and edges where the tie rule decides, and a
// count that leaves the last vector of lanes part full.
Scene tiny_lanes_scene(std::uint32_t seed, int width, int height) {
  Scene s = tiny_scene(seed, width, height);  // its frustum, light, depth and masks
  std::mt19937 rng(seed * 15485863u + 5u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), spot(-0.9f, 0.9f);
  auto chance = [&](float p) { return unit(rng) < p; };
  const CullMode culls[] = {CullMode::None, CullMode::Back, CullMode::Front};
  s.state.cull = culls[(seed / 2) % std::size(culls)];
  s.state.front_face = chance(0.5f) ? FrontFace::CCW : FrontFace::CW;
  s.state.lighting = chance(0.6f);
  s.state.polygon_offset_fill = chance(0.1f);
  if (chance(0.4f)) s.state.scissor = PixelRect{31, 17, width - 70, height - 45};
  s.vertices = {};
  s.texcoords.clear();
  const float pixel = 2.0f * 0.6f * 1.2f / static_cast<float>(width);  // at z = -1.2
  const int count = 1200 + static_cast<int>(seed % 16);
  for (int i = 0; i < count; ++i) {
    glm::vec3 a(spot(rng), spot(rng), 0.5f * spot(rng));
    const float kind = unit(rng);
    glm::vec3 u, v;      // the other corners from a
    if (kind < 0.45f) {  // tiny
      const float size = pixel * (0.2f + 1.8f * unit(rng));
      u = glm::vec3(size * (0.5f + unit(rng)), size * spot(rng), 0.1f * size);
      v = glm::vec3(size * spot(rng), size * (0.5f + unit(rng)), -0.1f * size);
    } else if (kind < 0.6f) {  // a row or column of up to four candidates
      const float length = pixel * (1.0f + 3.0f * unit(rng)), across = pixel * 0.8f * unit(rng);
      u = chance(0.5f) ? glm::vec3(length, 0.0f, 0.0f) : glm::vec3(0.0f, length, 0.0f);
      v = u.x != 0.0f ? glm::vec3(length * unit(rng), across, 0.0f)
                      : glm::vec3(across, length * unit(rng), 0.0f);
    } else if (kind < 0.7f) {  // a sliver up to 24 pixels long
      const float length = pixel * (4.0f + 20.0f * unit(rng));
      u = glm::vec3(length, length * 0.3f * spot(rng), 0.0f);
      v = u * (0.5f + 0.1f * spot(rng)) + glm::vec3(0.0f, pixel * 0.3f * unit(rng), 0.0f);
    } else if (kind < 0.75f) {  // a sliver 10 to 40 pixels long, all but a pixel or two
      // left of the frame: a few candidates, corners farther apart than the lanes reach
      const float length = pixel * (10.0f + 30.0f * unit(rng));
      const float frame_left = -0.5f * pixel * static_cast<float>(width);  // at z = 0
      a = glm::vec3(frame_left + 1.5f * pixel * unit(rng), spot(rng), 0.0f);
      u = glm::vec3(-length, 0.4f * pixel * spot(rng), 0.0f);
      v = glm::vec3(-0.5f * length, 0.7f * pixel * unit(rng), 0.0f);
    } else if (kind < 0.8f) {  // degenerate: a repeated corner, or three in a line
      u = glm::vec3(pixel * spot(rng), pixel * spot(rng), 0.0f);
      v = chance(0.5f) ? u : 2.0f * u;
    } else if (kind < 0.9f) {  // up to a dozen pixels
      const float size = pixel * (2.0f + 10.0f * unit(rng));
      u = glm::vec3(size, size * 0.4f * spot(rng), 0.2f * size);
      v = glm::vec3(size * spot(rng), size, 0.0f);
    } else if (kind < 0.95f) {  // 15 to 17 pixels wide and tall, about the lanes' reach
      const float size = pixel * (15.0f + 2.0f * unit(rng));  // (on the grid: exactly)
      u = glm::vec3(size, size * 0.3f * unit(rng), 0.1f * size);
      v = glm::vec3(size * 0.3f * unit(rng), size, 0.0f);
    } else {  // a few pixels, wholly beyond the left, right, bottom or top of the frame
      const float size = pixel * (1.0f + 4.0f * unit(rng));
      const float beyond = 0.8f + 0.4f * unit(rng);  // the frame's edges: about +-0.72, +-0.5
      const int side = static_cast<int>(4.0f * unit(rng)) % 4;
      a = side < 2 ? glm::vec3(side == 0 ? -beyond : beyond, spot(rng), 0.0f)
                   : glm::vec3(spot(rng), side == 2 ? -beyond : beyond, 0.0f);
      u = glm::vec3(size, size * spot(rng), 0.0f);
      v = glm::vec3(size * spot(rng), size, 0.0f);
      // Now and then, beyond the right, a corner whose clip x overflows to infinity: not valid,
      // so its triangle is dropped uncounted, not rejected.
      if (side == 1 && chance(0.3f)) u.x = 3.4e38f;
    }
    if (chance(0.25f)) {  // corners on pixel centres or edges
      const glm::vec3 grid = chance(0.5f) ? glm::vec3(0.5f * pixel) : glm::vec3(pixel);
      a = glm::round(a / grid) * grid;
      u = glm::round(u / grid) * grid;
      v = glm::round(v / grid) * grid;
    }
    const glm::vec3 corners[3] = {a, a + u, a + v};
    const bool flip = chance(0.5f);
    for (int k = 0; k < 3; ++k) {
      // Now and then a corner at the eye, w = 0: clip (0, 0, 0, 0) has every outcode 0 but no
      // window position (VertexCodes::windowed), so its triangle is dropped; the lanes must
      // not read the window vertex it does not have.
      if (chance(0.01f)) {
        s.vertices.positions.emplace_back(0.0f);
      } else {
        s.vertices.positions.emplace_back(corners[flip ? 2 - k : k], 1.0f);
      }
      s.vertices.colors.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
      s.vertices.normals.push_back(glm::normalize(glm::vec3(spot(rng), spot(rng), 1.0f)));
      s.texcoords.emplace_back(0.0f, 0.0f);
    }
  }
  return s;
}

TEST(Threads, TinyTrianglesPreparedInLanesAreTheSerialLoops) {
  expect_tiles_draw_the_serial_loops(tiny_lanes_scene, 32, 300);
}

// tiny_lanes_scene through indices, which the tiled draw prepares from the draw's window
// vertices (its indexed path, not the separate triangles'): in order or shuffled a triangle at
// a time, two-sided lighting in half the scenes (back faces take their back colours from the
// varyings: the scalar path's), Phong in a fifth, and in a third of them as parallelogram
// quads, whose first triangle's provoking vertex (the quad's last) is not one of its corners.
Scene tiny_lanes_indexed_scene(std::uint32_t seed, int width, int height) {
  Scene s = tiny_lanes_scene(seed, width, height);
  std::mt19937 rng(seed * 7u + 11u);
  s.state.lighting = seed % 4 != 3;
  s.state.light.two_sided = seed % 2 == 0;
  if (seed % 5 == 2) {  // Phong through the span loop: records from the lanes, none shaded
    s.state.shading = ShadingModel::Phong;
    s.state.lighting = true;
    s.state.light.front.shininess = 24.0f;
    s.state.light.front.specular = glm::vec4(0.8f, 0.7f, 0.6f, 1.0f);
  }
  s.state.light.back.diffuse = glm::vec4(0.2f, 0.9f, 0.3f, 1.0f);
  const std::size_t triangles = s.vertices.positions.size() / 3;
  if (seed % 3 == 1) {  // the triangle (a, b, c) as the quad a, b, b + c - a, c
    s.type = PrimitiveType::Quads;
    test::Vertices quads;
    // Drawn within the view volume: a draw that needs clipping splits its quads along v1-v3
    // (assembly::QuadSplit), where v3 is a corner of both halves.
    const glm::vec4 inside(0.42f, 0.42f, 1.0f, 1.0f);
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::size_t a = 3 * t, b = a + 1, c = a + 2;
      const glm::vec4 pa = s.vertices.positions[a] * inside;
      const glm::vec4 pb = s.vertices.positions[b] * inside;
      const glm::vec4 pc = s.vertices.positions[c] * inside;
      const glm::vec4 corners[4] = {pa, pb, pb + pc - pa, pc};
      const std::size_t from[4] = {a, b, c, c};
      for (int k = 0; k < 4; ++k) {
        quads.positions.emplace_back(glm::vec3(corners[k]), 1.0f);
        quads.colors.push_back(s.vertices.colors[from[k]] * (k == 3 ? 0.5f : 1.0f));
        quads.normals.push_back(s.vertices.normals[from[k]]);
      }
    }
    s.vertices = quads;
    s.texcoords.assign(s.vertices.positions.size(), glm::vec2(0.0f));
  }
  const std::size_t per = s.type == PrimitiveType::Quads ? 4 : 3;
  std::vector<std::uint32_t> order(s.vertices.positions.size() / per);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  if (seed % 2 == 1) std::shuffle(order.begin(), order.end(), rng);
  for (const std::uint32_t primitive : order) {
    for (std::size_t k = 0; k < per; ++k) {
      s.indices.push_back(static_cast<std::uint32_t>(primitive * per + k));
    }
  }
  return s;
}

TEST(Threads, TinyIndexedTrianglesPreparedInLanesAreTheSerialLoops) {
  expect_tiles_draw_the_serial_loops(tiny_lanes_indexed_scene, 24, 300);
}

TEST(Threads, TinyTrianglesAllCulledInLanesAreCountedAsTheSerialLoopCountsThem) {
  constexpr int kWidth = 300, kHeight = 200;
  for (std::uint32_t seed = 0; seed < 4; ++seed) {
    SCOPED_TRACE(seed);
    Scene scene = tiny_lanes_scene(seed, kWidth, kHeight);
    scene.state.cull = CullMode::FrontAndBack;
    const Result serial = render(scene, 0, kWidth, kHeight);
    ASSERT_GT(serial.stats.triangles_culled, 1000u);
    for (const int threads : {1, 2}) expect_same(serial, render(scene, threads, kWidth, kHeight));
  }
}

// Phong triangles through the span loop, which a tile lights a vector of queued pixels at a
// time across its triangles (PhongQueue) and the serial loop after each triangle: small ones
// (stamps) and large ones (runs: full blocks queued whole, the rest compressed) overlapping
// under depth functions that let later triangles overwrite earlier ones' queued pixels, both
// facings under two-sided lighting (the queue changes side), colour masks, back faces drawn
// as outlines, and in a third of the scenes a triangle to clip, drawn by the tile's general
// path between queued ones.
Scene phong_scene(std::uint32_t seed, int width, int height) {
  Scene s = tiny_scene(seed, width, height);  // its frustum, light and masks
  std::mt19937 rng(seed * 104729u + 3u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), spot(-0.9f, 0.9f);
  auto chance = [&](float p) { return unit(rng) < p; };
  s.state.shading = ShadingModel::Phong;
  s.state.lighting = true;
  s.state.light.two_sided = chance(0.6f);
  s.state.light.local_viewer = chance(0.3f);
  s.state.light.front.shininess = 24.0f;
  s.state.light.front.specular = glm::vec4(0.8f, 0.7f, 0.6f, 1.0f);
  s.state.light.back.diffuse = glm::vec4(0.2f, 0.9f, 0.3f, 1.0f);
  s.state.cull = chance(0.25f) ? CullMode::Back : CullMode::None;
  const DepthFunc funcs[] = {DepthFunc::Always, DepthFunc::Less, DepthFunc::LessEqual,
                             DepthFunc::NotEqual};  // Always: every later pixel wins
  s.state.depth_func = funcs[seed % std::size(funcs)];
  s.state.polygon_offset_fill = false;
  // Back faces as lines in some: every triangle takes the tile's general path, filled ones
  // queued and outlines written between them.
  if (seed % 5 == 1) s.state.polygon_mode_back = PolygonMode::Line;
  s.vertices = {};
  s.texcoords.clear();
  for (int i = 0; i < 400; ++i) {
    const float size = chance(0.8f) ? 0.002f + 0.03f * unit(rng) : 0.1f + 0.4f * unit(rng);
    const glm::vec3 a(spot(rng), spot(rng), 0.5f * spot(rng));
    const glm::vec3 corners[3] = {a, a + glm::vec3(size, 0.2f * size * spot(rng), 0.3f * size),
                                  a + glm::vec3(size * spot(rng), size, -0.2f * size)};
    const bool flip = chance(0.4f);
    for (int k = 0; k < 3; ++k) {
      s.vertices.positions.emplace_back(corners[flip ? 2 - k : k], 1.0f);
      s.vertices.colors.emplace_back(unit(rng), unit(rng), unit(rng), 1.0f);
      s.vertices.normals.push_back(glm::normalize(glm::vec3(spot(rng), spot(rng), 1.0f)));
      s.texcoords.emplace_back(0.0f, 0.0f);
    }
  }
  if (seed % 3 == 0) {  // one triangle far beyond the guard band, among the others
    const glm::vec3 big[3] = {glm::vec3(-0.5f, -0.5f, 0.1f), glm::vec3(900.0f, -0.4f, 0.1f),
                              glm::vec3(-0.4f, 0.5f, 0.1f)};
    const auto at = s.vertices.positions.begin() + 3 * 200;
    s.vertices.positions.insert(
        at, {glm::vec4(big[0], 1.0f), glm::vec4(big[1], 1.0f), glm::vec4(big[2], 1.0f)});
    s.vertices.colors.insert(s.vertices.colors.begin(), 3, glm::vec4(1.0f));
    s.vertices.normals.insert(s.vertices.normals.begin(), 3, glm::vec3(0.0f, 0.0f, 1.0f));
    s.texcoords.insert(s.texcoords.begin(), 3, glm::vec2(0.0f));
  }
  return s;
}

TEST(Threads, PhongPixelsLitAcrossTrianglesAreTheSerialLoops) {
  expect_tiles_draw_the_serial_loops(phong_scene, 24, 2000);
}

// The tests above run the SIMD target Highway's dispatch picks for this machine; these run
// every target the build compiled that the machine can execute (AVX-512, AVX2, SSE4, ...),
// each against the serial loops of the same target: the vertex lanes, the tiny triangles'
// lanes (their loads of four fields, block by block, differ with the lane count), the span
// loop and the Phong queue's batches.
TEST(Threads, EverySimdTargetDrawsTheSerialLoops) {
  test::for_each_simd_target([] {
    expect_tiles_draw_the_serial_loops(tiny_lanes_scene, 4, 300);
    expect_tiles_draw_the_serial_loops(tiny_lanes_indexed_scene, 5, 300);
    expect_tiles_draw_the_serial_loops(phong_scene, 4, 2000);
  });
}

TEST(Threads, ClearsDeferredBetweenDrawsAreTheSameOnEveryThreadCount) {
  // The serial loop writes the deferred clear before drawing; tiles write it tile by tile,
  // keeping the first draw's depth, and clear the pixels no primitive touches too.
  constexpr int kWidth = 300, kHeight = 200;
  for (std::uint32_t seed = 0; seed < 32; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = random_scene(seed, kWidth, kHeight);
    const Result serial = render(scene, 0, kWidth, kHeight, true);
    EXPECT_FALSE(serial.fb.has_pending_clear());
    for (const int threads : {1, 2, 8}) {
      SCOPED_TRACE(threads);
      const Result tiled = render(scene, threads, kWidth, kHeight, true);
      EXPECT_FALSE(tiled.fb.has_pending_color_clear()) << "written by the tiles, not on reading";
      expect_same(serial, tiled);
    }
  }
}

// Scenes drawn small in one corner of the target leave most tiles untouched: their depth
// clear stays pending (Framebuffer::defer_depth_clear) through the next draws and clears —
// a depth clear alone, a colour clear alone, both — and the colour and depth bytes are the
// serial loop's in the end.
TEST(Threads, DepthClearsLeftInUntouchedTilesAreTheSameOnEveryThreadCount) {
  constexpr int kWidth = 300, kHeight = 200;
  const auto draw_sequence = [&](const Scene& a, const Scene& b, int threads, bool* deferred) {
    Framebuffer fb(kWidth, kHeight);
    const auto draw_scene = [&](const Scene& scene) {
      draw(call_of(scene), fb, nullptr, DrawExecution{std::max(threads, 1), threads > 0});
    };
    fb.clear_color({0.1f, 0.2f, 0.3f, 1.0f});
    fb.clear_depth(1.0f);
    draw_scene(a);
    *deferred = fb.has_pending_clear() && !fb.has_pending_color_clear();
    fb.clear_depth(0.7f);
    draw_scene(b);
    fb.clear_color({0.7f, 0.1f, 0.4f, 0.5f});
    draw_scene(a);
    fb.clear_color({0.3f, 0.3f, 0.3f, 1.0f});
    fb.clear_depth(0.9f);
    draw_scene(b);
    return fb;
  };
  const auto in_corner = [](Scene scene, float x, float y) {
    scene.state.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(x, y, -1.0f)) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(0.15f, 0.15f, 1.0f));
    scene.state.scissor.reset();  // the draw's area is the whole target
    // None far outside or beyond the near and far planes: a primitive to clip may touch any
    // tile (it is binned to all).
    for (glm::vec4& p : scene.vertices.positions) {
      p = glm::vec4(glm::clamp(glm::vec2(p), -1.6f, 1.6f), glm::clamp(p.z, -0.2f, 0.2f), 1.0f);
    }
    scene.state.clip_planes_enabled = 0;
    return scene;
  };
  for (std::uint32_t seed = 0; seed < 24; ++seed) {
    SCOPED_TRACE(seed);
    const Scene a = in_corner(random_scene(seed, kWidth, kHeight), -0.4f, -0.3f);
    const Scene b = in_corner(random_scene(seed + 100, kWidth, kHeight), 0.4f, 0.3f);
    bool deferred = false;
    const Framebuffer serial = draw_sequence(a, b, 0, &deferred);
    for (const int threads : {1, 2, 8}) {
      SCOPED_TRACE(threads);
      const Framebuffer tiled = draw_sequence(a, b, threads, &deferred);
      EXPECT_TRUE(deferred) << "the first draw left the depth of its empty tiles pending";
      const std::size_t pixels = std::size_t{kWidth} * kHeight;
      EXPECT_EQ(std::memcmp(serial.color_data(), tiled.color_data(), pixels * 4), 0);
      EXPECT_EQ(std::memcmp(serial.depth_data(), tiled.depth_data(), pixels * 4), 0);
    }
  }
}

TEST(Threads, LargeIndexedMeshIsTheSameOnFourThreads) {
  // More primitives than several binning chunks (4096) and vertices than one vertex batch.
  constexpr int kWidth = 320, kHeight = 200;
  Scene scene = random_scene(8, kWidth, kHeight);
  scene.type = PrimitiveType::Triangles;
  scene.state.polygon_mode_front = scene.state.polygon_mode_back = PolygonMode::Fill;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> wide(-1.2f, 1.2f), small(-0.03f, 0.03f);
  while (scene.vertices.positions.size() < 60000) {
    // Small triangles all over the frame, each near its first vertex.
    const glm::vec3 c(wide(rng), wide(rng), wide(rng));
    for (int k = 0; k < 3; ++k) {
      scene.vertices.positions.emplace_back(c.x + small(rng), c.y + small(rng), c.z, 1.0f);
      scene.vertices.colors.emplace_back(0.5f + 0.4f * wide(rng), 0.5f, 0.5f, 1.0f);
      scene.vertices.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  expect_same(render(scene, 0, kWidth, kHeight), render(scene, 4, kWidth, kHeight));
}

}  // namespace
}  // namespace softgl
