// The SIMD span loop (src/pipeline/span_shading.cpp) against the per-fragment path: the same
// random scenes drawn twice, once as the loop takes them and once with the alpha test on and
// set to GL_ALWAYS, which passes every fragment but sends the draw down the per-fragment path.
// Flat and Gouraud must give the same bytes (the loop repeats the path's arithmetic); Phong,
// whose highlight the loop computes with its own exp and log, within 1/255, with the same
// depth buffer and the same fragments.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include "draw_helpers.hpp"
#include "pipeline/tile_bins.hpp"

namespace softgl {
namespace {

struct Scene {
  DrawState state;
  test::Vertices vertices;
};

Scene random_lit_scene(std::uint32_t seed, ShadingModel shading) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), wide(-1.2f, 1.2f);
  Scene s;
  s.state.viewport = {0, 0, 173, 131};
  s.state.projection = glm::mat4(0.0f);  // a frustum: perspective-correct weights matter
  s.state.projection[0][0] = s.state.projection[1][1] = 1.6f;
  s.state.projection[2][2] = -1.2f;
  s.state.projection[2][3] = -1.0f;
  s.state.projection[3][2] = -0.4f;
  s.state.modelview[3] = glm::vec4(0.0f, 0.0f, -2.5f, 1.0f);
  s.state.shading = shading;
  s.state.depth_test = true;
  s.state.depth_func = seed % 3 == 0 ? DepthFunc::LessEqual : DepthFunc::Less;
  s.state.lighting = true;
  s.state.polygon_offset_fill = seed % 4 == 1;
  s.state.polygon_offset_factor = 1.5f;
  s.state.polygon_offset_units = 2.0f;
  if (seed % 5 == 2) s.state.color_mask = glm::bvec4(true, false, true, true);
  LightingState& light = s.state.light;
  light.local_viewer = seed % 2 == 0;
  light.two_sided = seed % 3 == 1;
  light.front.specular = glm::vec4(0.9f, 0.8f, 0.7f, 1.0f);
  // Zero, a whole number (powering by squares in the lanes) or any other value (exp and log).
  light.front.shininess = seed % 7 == 0   ? 0.0f
                          : seed % 2 == 0 ? static_cast<float>(1 + rng() % 128)
                                          : 1.0f + 127.0f * unit(rng);
  light.back.diffuse = glm::vec4(0.2f, 0.7f, 0.3f, 0.6f);
  light.back.specular = glm::vec4(0.5f);
  light.back.shininess = 12.0f;
  const int lights = 1 + static_cast<int>(seed % 3);
  for (int i = 0; i < lights; ++i) {
    Light& l = light.lights[static_cast<std::size_t>(i * 2)];  // not only the first ones
    l.enabled = true;
    l.position = glm::vec4(wide(rng), wide(rng), unit(rng) * 2.0f, i % 2 == 0 ? 1.0f : 0.0f);
    l.diffuse = glm::vec4(unit(rng), unit(rng), unit(rng), 1.0f);
    l.ambient = glm::vec4(0.1f);
    l.linear_attenuation = 0.3f * unit(rng);
    l.quadratic_attenuation = 0.2f * unit(rng);
  }
  for (int i = 0; i < 90; ++i) {
    s.vertices.positions.emplace_back(wide(rng), wide(rng), wide(rng), 1.0f);
    s.vertices.colors.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
    s.vertices.normals.push_back(glm::normalize(glm::vec3(wide(rng), wide(rng), 1.0f)));
  }
  return s;
}

Framebuffer draw_scene(const DrawState& state, const test::Vertices& v, DrawStats& stats) {
  Framebuffer fb(state.viewport.width, state.viewport.height);
  fb.clear_color({0.1f, 0.2f, 0.3f, 1.0f});
  fb.clear_depth(1.0f);
  for (int pass = 0; pass < 2; ++pass) {  // the second pass meets the first's depths
    stats += test::draw_vertices(fb, state, PrimitiveType::Triangles, v);
  }
  return fb;
}

int largest_channel_difference(std::uint32_t a, std::uint32_t b) {
  int largest = 0;
  for (int c = 0; c < 4; ++c) {
    largest = std::max(largest, std::abs(int((a >> (8 * c)) & 0xFF) - int((b >> (8 * c)) & 0xFF)));
  }
  return largest;
}

TEST(SpanShading, MatchesThePerFragmentPath) {
  for (const ShadingModel shading :
       {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
    std::size_t pixels_compared = 0;
    int largest = 0;
    for (std::uint32_t seed = 0; seed < 24; ++seed) {
      SCOPED_TRACE(seed);
      const Scene scene = random_lit_scene(seed, shading);
      DrawState per_fragment = scene.state;
      per_fragment.alpha_test = true;  // GL_ALWAYS: every fragment passes, per fragment
      per_fragment.alpha_func = DepthFunc::Always;
      DrawStats fast_stats, slow_stats;
      const Framebuffer fast = draw_scene(scene.state, scene.vertices, fast_stats);
      const Framebuffer slow = draw_scene(per_fragment, scene.vertices, slow_stats);
      ASSERT_GT(fast_stats.fragments_generated, 0u);
      EXPECT_EQ(fast_stats.fragments_generated, slow_stats.fragments_generated);
      EXPECT_EQ(fast_stats.fragments_passed_depth, slow_stats.fragments_passed_depth);
      const std::size_t n = std::size_t(fast.width()) * std::size_t(fast.height());
      EXPECT_EQ(std::memcmp(fast.depth_data(), slow.depth_data(), n * sizeof(float)), 0);
      for (std::size_t i = 0; i < n; ++i) {
        largest = std::max(largest,
                           largest_channel_difference(fast.color_data()[i], slow.color_data()[i]));
        pixels_compared += fast.color_data()[i] != 0;
      }
    }
    EXPECT_GT(pixels_compared, 100000u);
    if (shading == ShadingModel::Phong) {
      EXPECT_LE(largest, 1) << "Phong";
    } else {
      EXPECT_EQ(largest, 0) << (shading == ShadingModel::Flat ? "flat" : "Gouraud");
    }
  }
}

// random_lit_scene's state on a 300 x 200 target with clip = eye coordinates (each vertex
// chooses its own w) and no polygon offset, and no vertices yet: for scenes of small triangles
// placed in pixels.
Scene small_triangles_state(std::uint32_t seed, ShadingModel shading) {
  Scene scene = random_lit_scene(seed, shading);
  scene.state.viewport = {0, 0, 300, 200};
  scene.state.projection = glm::mat4(1.0f);
  scene.state.modelview = glm::mat4(1.0f);
  scene.state.polygon_offset_fill = false;
  scene.vertices = {};
  return scene;
}

// Small triangles, which the loop draws by stamps (4 x 4 or 8 x 2 pixels with 16 lanes,
// 4 x 2 or 8 x 1 with 8, whichever takes fewer over the triangle's box) where the stamps lie
// in the tile, else by rows: wide and low, tall and narrow, and about square ones of up to
// 16 pixels a side at random depths and w, many across the edges of the tiles
// (pipeline::kTileWidth, kTileHeight), against the per-fragment path as above.
TEST(SpanShading, SmallTrianglesMatchThePerFragmentPath) {
  for (const ShadingModel shading :
       {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
    int largest = 0;
    std::size_t fragments = 0;
    for (std::uint32_t seed = 0; seed < 6; ++seed) {
      SCOPED_TRACE(seed);
      Scene scene = small_triangles_state(seed, shading);
      std::mt19937 rng(seed * 7919u + 1u);
      std::uniform_real_distribution<float> unit(0.0f, 1.0f);
      test::Vertices& v = scene.vertices;
      for (int t = 0; t < 600; ++t) {
        const int kind = t % 3;  // wide, tall, about square
        const float w_box = kind == 1 ? 1.0f + 2.0f * unit(rng) : 1.0f + 15.0f * unit(rng);
        const float h_box = kind == 0 ? 1.0f + 2.0f * unit(rng) : 1.0f + 15.0f * unit(rng);
        // Half of them near a tile edge (the 300 x 200 frame holds one of each direction),
        // the rest anywhere.
        static_assert(pipeline::kTileWidth < 280 && pipeline::kTileHeight < 180);
        constexpr auto kEdgeX = static_cast<float>(pipeline::kTileWidth);
        constexpr auto kEdgeY = static_cast<float>(pipeline::kTileHeight);
        const bool near_edge = t % 2 == 0;
        const float x0 =
            near_edge && t % 8 >= 4 ? kEdgeX - 12.0f + 24.0f * unit(rng) : 280.0f * unit(rng);
        const float y0 =
            near_edge && t % 8 < 6 ? kEdgeY - 12.0f + 24.0f * unit(rng) : 180.0f * unit(rng);
        for (int k = 0; k < 3; ++k) {
          const float px = x0 + w_box * unit(rng), py = y0 + h_box * unit(rng);
          const float w = 0.5f + 1.5f * unit(rng);
          const float ndc_x = px / 150.0f - 1.0f, ndc_y = py / 100.0f - 1.0f;
          const float ndc_z = 1.8f * unit(rng) - 0.9f;
          v.positions.emplace_back(ndc_x * w, ndc_y * w, ndc_z * w, w);
          v.colors.emplace_back(unit(rng), unit(rng), unit(rng), unit(rng));
          v.normals.push_back(glm::normalize(glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, 1.0f)));
        }
      }
      DrawState per_fragment = scene.state;
      per_fragment.alpha_test = true;
      per_fragment.alpha_func = DepthFunc::Always;
      DrawStats fast_stats, slow_stats;
      const Framebuffer fast = draw_scene(scene.state, v, fast_stats);
      const Framebuffer slow = draw_scene(per_fragment, v, slow_stats);
      EXPECT_EQ(fast_stats.fragments_generated, slow_stats.fragments_generated);
      EXPECT_EQ(fast_stats.fragments_passed_depth, slow_stats.fragments_passed_depth);
      fragments += fast_stats.fragments_generated;
      const std::size_t n = std::size_t(fast.width()) * std::size_t(fast.height());
      EXPECT_EQ(std::memcmp(fast.depth_data(), slow.depth_data(), n * sizeof(float)), 0);
      for (std::size_t i = 0; i < n; ++i) {
        largest = std::max(largest,
                           largest_channel_difference(fast.color_data()[i], slow.color_data()[i]));
      }
    }
    EXPECT_GT(fragments, 10000u);
    EXPECT_LE(largest, shading == ShadingModel::Phong ? 1 : 0);
  }
}

// Unlit vertex colours of NaN, infinities and values beyond [0, 1], which the loops pack
// with their own clamps (pack_rgba8_lanes: saturating packs on x86): `triangles` drawn by
// the loops must give the bytes pack_rgba8 gives on the per-fragment path.
void expect_odd_colours_pack_as_the_per_fragment_path(Scene scene, const char* what) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float values[] = {nan, inf, -inf, -0.5f, 1.5f, 0.3f, -0.0f, 1.0f, 3e9f, -3e9f};
  scene.state.lighting = false;
  std::mt19937 rng(3);
  for (glm::vec4& color : scene.vertices.colors) {
    for (int c = 0; c < 4; ++c) color[c] = values[rng() % std::size(values)];
  }
  for (const ShadingModel shading : {ShadingModel::Flat, ShadingModel::Gouraud}) {
    SCOPED_TRACE(shading == ShadingModel::Flat ? "flat" : "Gouraud");
    scene.state.shading = shading;
    DrawState per_fragment = scene.state;
    per_fragment.alpha_test = true;
    per_fragment.alpha_func = DepthFunc::Always;
    DrawStats fast_stats, slow_stats;
    const Framebuffer fast = draw_scene(scene.state, scene.vertices, fast_stats);
    const Framebuffer slow = draw_scene(per_fragment, scene.vertices, slow_stats);
    ASSERT_GT(fast_stats.fragments_generated, 1000u) << what;
    const std::size_t n = std::size_t(fast.width()) * std::size_t(fast.height());
    EXPECT_EQ(std::memcmp(fast.color_data(), slow.color_data(), n * 4), 0) << what;
  }
}

// Triangles of one to six pixels a side, which the tiled draw's lanes prepare (their
// fragments packed there, or records drawn by stamps).
Scene tiny_unlit_scene() {
  Scene scene = small_triangles_state(11, ShadingModel::Flat);
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  test::Vertices& v = scene.vertices;
  for (int t = 0; t < 3000; ++t) {
    const float size = 1.0f + 5.0f * unit(rng);
    const float x0 = 292.0f * unit(rng), y0 = 192.0f * unit(rng);
    for (int k = 0; k < 3; ++k) {
      const float px = x0 + size * unit(rng), py = y0 + size * unit(rng);
      v.positions.emplace_back(px / 150.0f - 1.0f, py / 100.0f - 1.0f, 1.8f * unit(rng) - 0.9f,
                               1.0f);
      v.colors.emplace_back(0.0f);
      v.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  return scene;
}

TEST(SpanShading, ColoursOutsideTheUnitRangeAndNaNPackAsThePerFragmentPath) {
  expect_odd_colours_pack_as_the_per_fragment_path(random_lit_scene(11, ShadingModel::Flat),
                                                   "large triangles");
  expect_odd_colours_pack_as_the_per_fragment_path(tiny_unlit_scene(), "tiny triangles");
}

// The same on every SIMD target the build compiled that the machine can execute: each has
// its own packing (fragment_lanes-inl.hpp).
TEST(SpanShading, EverySimdTargetPacksOddColoursAsThePerFragmentPath) {
  test::for_each_simd_target([] {
    expect_odd_colours_pack_as_the_per_fragment_path(random_lit_scene(11, ShadingModel::Flat),
                                                     "large triangles");
    expect_odd_colours_pack_as_the_per_fragment_path(tiny_unlit_scene(), "tiny triangles");
  });
}

}  // namespace
}  // namespace softgl
