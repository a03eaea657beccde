// Real model files of every supported format rendered end to end in each shading model:
// coverage, framing, lighting and agreement between the shading models.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "softgl/image.hpp"
#include "softgl/render.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

struct ModelCase {
  const char* name;
  std::filesystem::path path;
  std::size_t min_colors = 50;  // distinct Gouraud colours: curved surfaces vary a lot
};

void PrintTo(const ModelCase& c, std::ostream* os) {
  *os << c.name;
}

std::vector<ModelCase> model_cases() {
  const auto a = test::assimp_models_dir();
  const auto g = test::glmark2_models_dir();
  const auto s = test::shared_models_dir();
  return {
      {"bunny_obj", g / "bunny.obj"},
      {"horse_3ds", g / "horse.3ds"},
      {"spider_obj", a / "OBJ" / "spider.obj"},
      {"spider_stl_ascii", a / "STL" / "Spider_ascii.stl"},
      {"spider_stl_binary", a / "STL" / "Spider_binary.stl"},
      {"wuson_ply", a / "PLY" / "Wuson.ply"},
      // Three faces in view, each flat under directional lights: three colours.
      {"box_gltf", a / "glTF2" / "BoxTextured-glTF" / "BoxTextured.gltf", 3},
      {"engine_glb", a / "glTF2" / "2CylinderEngine-glTF-Binary" / "2CylinderEngine.glb"},
      {"duck_glb", s / "Duck.glb"},
      {"suzanne_obj", s / "suzanne.obj"},
  };
}

class ModelRender : public testing::TestWithParam<ModelCase> {};

TEST_P(ModelRender, EveryShadingModelCoversTheSamePixelsAndIsLit) {
  const ModelCase& c = GetParam();
  ASSERT_TRUE(std::filesystem::exists(c.path))
      << c.path << " (scripts/install-deps.sh installs it)";
  Scene scene;
  scene.model = load_model(c.path);
  RenderOptions options;
  options.width = 240;
  options.height = 180;
  options.background = {0, 0, 0, 0};  // alpha 0 marks the background: lit pixels have alpha 1

  // The framing camera's view of the model's bounds: every covered pixel lies inside it.
  const Camera camera = resolve_camera(scene, options);
  const glm::mat4 mvp = camera.projection(240.0f / 180.0f) * camera.view();
  const Bounds b = scene.model.bounds();
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                           i & 4 ? b.max.z : b.min.z);
    const glm::vec4 clip = mvp * glm::vec4(corner, 1.0f);
    ASSERT_GT(clip.w, 0.0f);
    const glm::vec2 window = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(240, 180);
    lo = glm::min(lo, window);
    hi = glm::max(hi, window);
  }
  EXPECT_GE(lo.x, -1.0f);  // the bounds are framed: inside the picture
  EXPECT_GE(lo.y, -1.0f);
  EXPECT_LE(hi.x, 241.0f);
  EXPECT_LE(hi.y, 181.0f);

  std::vector<Framebuffer> images;
  for (const ShadingModel m : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
    options.shading = m;
    DrawStats stats;
    images.push_back(render_scene(scene, options, &stats));
    EXPECT_GT(stats.triangles_rasterized, 0u);
    write_png(images.back(), test::output_dir() / (std::string(c.name) + "_" +
                                                   std::to_string(static_cast<int>(m)) + ".png"));
  }
  std::size_t covered = 0;
  std::set<std::uint32_t> colors;
  for (int y = 0; y < 180; ++y) {
    for (int x = 0; x < 240; ++x) {
      const bool is_covered = images[0].rgba(x, y).a != 0;
      ASSERT_EQ(is_covered, images[1].rgba(x, y).a != 0) << c.name << " " << x << "," << y;
      ASSERT_EQ(is_covered, images[2].rgba(x, y).a != 0) << c.name << " " << x << "," << y;
      if (!is_covered) continue;
      ++covered;
      colors.insert(images[1].pixel(x, y));
      EXPECT_TRUE(x >= lo.x - 1 && x <= hi.x + 1 && y >= lo.y - 1 && y <= hi.y + 1) << c.name;
    }
  }
  EXPECT_GT(covered, 240u * 180u / 50u) << c.name;  // the model fills a fair part of the frame
  EXPECT_LT(covered, 240u * 180u) << c.name;
  EXPECT_GE(colors.size(), c.min_colors) << c.name << ": lighting varies over the surface";
}

INSTANTIATE_TEST_SUITE_P(Formats, ModelRender, testing::ValuesIn(model_cases()),
                         [](const testing::TestParamInfo<ModelCase>& info) {
                           return info.param.name;
                         });

TEST(BuiltinScene, RendersTheTeapotSpheresAndFloor) {
  RenderOptions options;
  options.width = 320;
  options.height = 180;
  DrawStats stats;
  const Framebuffer image = render_scene(builtin_scene(), options, &stats);
  write_png(image, test::output_dir() / "builtin.png");
  EXPECT_GT(stats.triangles_rasterized, 1000u);
  const std::uint32_t background = pack_rgba8(options.background);
  std::size_t covered = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) covered += image.pixel(x, y) != background;
  EXPECT_GT(covered, 320u * 180u / 4u);
}

}  // namespace
}  // namespace softgl

namespace softgl {
namespace {

// The texturing issue's models drawn textured: the Cesium logo's blue and green appear on the
// box and the truck, and nowhere without textures (their materials are white or grey).
std::size_t logo_pixels(const Framebuffer& fb) {
  std::size_t n = 0;
  for (int y = 0; y < fb.height(); ++y) {
    for (int x = 0; x < fb.width(); ++x) {
      const glm::u8vec4 c = fb.rgba(x, y);
      const bool green = c.g > c.r + 40 && c.g > c.b + 20;
      const bool blue = c.b > c.r + 40 && c.b > c.g + 10;
      n += green || blue;
    }
  }
  return n;
}

TEST(TexturedModels, BoxAndMilkTruckShowTheirTextures) {
  for (const char* file :
       {"glTF2/BoxTextured-glTF/BoxTextured.gltf", "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf"}) {
    SCOPED_TRACE(file);
    Scene scene;
    scene.model = load_model(test::assimp_models_dir() / file);
    RenderOptions options;
    options.width = 240;
    options.height = 180;
    options.background = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const Framebuffer textured = render_scene(scene, options);
    options.textures = false;
    const Framebuffer plain = render_scene(scene, options);
    EXPECT_GT(logo_pixels(textured), 500u);
    EXPECT_EQ(logo_pixels(plain), 0u);
    write_png(textured,
              test::output_dir() / (std::filesystem::path(file).stem().string() + "_textured.png"));
  }
}

}  // namespace
}  // namespace softgl
