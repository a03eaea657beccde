// The textbook path and the production path give the same pixels: whole models rasterized by
// the scanline ET/AET fill and by half-space edge functions, compared colour for colour and
// depth for depth (issue: "Where they can produce the same pixels, tests prove they do"). For
// flat and Gouraud colours the half-space side runs the SIMD span loop and the scanline side
// the per-fragment path, so this also proves the two compute the same bytes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "softgl/pipeline.hpp"
#include "softgl/render.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

// Renders `scene` with both raster methods and expects identical colour and depth buffers.
void expect_same_pixels(const Scene& scene, RenderOptions options, const char* what) {
  options.raster = RasterMethod::HalfSpace;
  DrawStats half_stats, scan_stats;
  const Framebuffer half = render_scene(scene, options, &half_stats);
  options.raster = RasterMethod::Scanline;
  const Framebuffer scan = render_scene(scene, options, &scan_stats);
  const std::size_t n = static_cast<std::size_t>(options.width) * options.height;
  EXPECT_GT(half_stats.fragments_generated, 0u) << what;
  EXPECT_EQ(half_stats.fragments_generated, scan_stats.fragments_generated) << what;
  std::size_t color_differences = 0, depth_differences = 0;
  for (std::size_t i = 0; i < n; ++i) {
    color_differences += half.color_data()[i] != scan.color_data()[i];
    depth_differences +=
        std::memcmp(&half.depth_data()[i], &scan.depth_data()[i], sizeof(float)) != 0;
  }
  EXPECT_EQ(color_differences, 0u) << what << " " << options.width << "x" << options.height;
  EXPECT_EQ(depth_differences, 0u) << what << " " << options.width << "x" << options.height;
}

TEST(RasterEquivalence, WholeModelsAtSeveralSizes) {
  const std::pair<const char*, std::filesystem::path> models[] = {
      {"bunny", test::glmark2_models_dir() / "bunny.obj"},
      {"horse", test::glmark2_models_dir() / "horse.3ds"},
      {"suzanne", test::shared_models_dir() / "suzanne.obj"},
  };
  for (const auto& [name, path] : models) {
    Scene scene;
    scene.model = load_model(path);
    for (const auto& [w, h] : {std::pair{64, 48}, std::pair{320, 240}, std::pair{1001, 333}}) {
      for (const ShadingModel shading :
           {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
        RenderOptions options;
        options.width = w;
        options.height = h;
        options.shading = shading;
        expect_same_pixels(scene, options, name);
      }
    }
  }
}

TEST(RasterEquivalence, BuiltinSceneWithoutCulling) {
  RenderOptions options;
  options.width = 400;
  options.height = 225;
  options.cull = CullMode::None;
  expect_same_pixels(builtin_scene(), options, "builtin");
}

TEST(RasterEquivalence, RandomTriangleSoupWithTiesOnPixelCentres) {
  // Vertices on a coarse grid of pixel centres and corners make ties on almost every edge.
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> grid(0, 64);
  std::vector<glm::vec4> positions;
  std::vector<glm::vec4> colors;
  for (int i = 0; i < 3000; ++i) {
    positions.push_back(
        {grid(rng) / 32.0f - 1.0f, grid(rng) / 32.0f - 1.0f, (grid(rng) - 32) / 40.0f, 1.0f});
    colors.push_back({grid(rng) / 64.0f, grid(rng) / 64.0f, grid(rng) / 64.0f, 1.0f});
  }
  Framebuffer images[2] = {Framebuffer(64, 64), Framebuffer(64, 64)};
  for (int m = 0; m < 2; ++m) {
    DrawState state;
    state.viewport = {0, 0, 64, 64};
    state.depth_test = true;
    state.depth_func = DepthFunc::LessEqual;
    state.raster = m == 0 ? RasterMethod::HalfSpace : RasterMethod::Scanline;
    images[m].enable_fragment_counts();
    DrawCall call;
    call.state = &state;
    call.vertices.positions = {&positions[0].x, 4, sizeof(glm::vec4), positions.size()};
    call.vertices.colors = {&colors[0].x, 4, sizeof(glm::vec4), colors.size()};
    call.vertices.vertex_count = positions.size();
    draw(call, images[m]);
  }
  EXPECT_EQ(images[0].fragment_count_buffer(), images[1].fragment_count_buffer());
  EXPECT_EQ(0, std::memcmp(images[0].color_data(), images[1].color_data(), 64 * 64 * 4));
}

}  // namespace
}  // namespace softgl
