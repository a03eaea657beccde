// Textures of model files (the texturing issue): glTF with external and embedded images,
// GLB, the shared Duck; PNG and JPEG decoding; missing and corrupt images end in a warning
// and an untextured mesh, never a failed load.
#include <gtest/gtest.h>

#include <fstream>

#include "scene/image_decode.hpp"
#include "softgl/error.hpp"
#include "softgl/framebuffer.hpp"
#include "softgl/image.hpp"
#include "softgl/mesh.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_textured(const Model& model) {
  ASSERT_FALSE(model.meshes.empty());
  bool any = false;
  for (const Mesh& mesh : model.meshes) {
    if (!mesh.texture) continue;
    any = true;
    EXPECT_EQ(mesh.texcoords.size(), mesh.positions.size());
    EXPECT_TRUE(mesh.texture->complete());
    EXPECT_EQ(mesh.texture->levels.back().width, 1);  // mipmaps down to 1 x 1
    EXPECT_EQ(mesh.texture->levels.back().height, 1);
  }
  EXPECT_TRUE(any) << "no mesh got its texture";
  EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
}

TEST(TextureImport, GltfWithAnExternalPng) {
  const Model model =
      load_model(test::assimp_models_dir() / "glTF2/BoxTextured-glTF/BoxTextured.gltf");
  expect_textured(model);
  // CesiumLogoFlat.png is 211 x 211 (not a power of two: mipmaps 105, 52, ... 1).
  EXPECT_EQ(model.meshes.front().texture->levels.front().width, 211);
  EXPECT_EQ(model.meshes.front().texture->levels[1].width, 105);
}

TEST(TextureImport, GltfWithAnEmbeddedImageAndGlb) {
  expect_textured(
      load_model(test::assimp_models_dir() / "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"));
  expect_textured(
      load_model(test::assimp_models_dir() / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"));
  expect_textured(load_model(test::shared_models_dir() / "Duck.glb"));
}

TEST(TextureImport, MissingOrCorruptImagesWarnAndLeaveTheMeshUntextured) {
  const fs::path dir = test::output_dir() / "texture_import";
  fs::create_directories(dir);
  const fs::path source = test::assimp_models_dir() / "glTF2/BoxTextured-glTF";
  for (const char* file : {"BoxTextured.gltf", "BoxTextured0.bin"}) {
    fs::copy_file(source / file, dir / file, fs::copy_options::overwrite_existing);
  }
  fs::remove(dir / "CesiumLogoFlat.png");
  Model model = load_model(dir / "BoxTextured.gltf");
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_NE(model.warnings.front().find("CesiumLogoFlat.png' is not used: no such file"),
            std::string::npos)
      << model.warnings.front();
  EXPECT_FALSE(model.meshes.front().texture);

  std::ofstream(dir / "CesiumLogoFlat.png", std::ios::binary) << "\x89PNG\r\n\x1a\n garbage";
  model = load_model(dir / "BoxTextured.gltf");
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_NE(model.warnings.front().find("PNG: "), std::string::npos) << model.warnings.front();
  EXPECT_FALSE(model.meshes.front().texture);
}

TEST(ImageDecode, PngRoundTripsThroughSoftglsOwnWriter) {
  Framebuffer fb(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      fb.color_data()[fb.index(x, y)] = pack_rgba8({x / 4.0f, y / 2.0f, 0.5f, 1.0f});
  const fs::path path = test::output_dir() / "decode_round_trip.png";
  write_png(fb, path);
  const TextureImage image = scene::decode_image(read_bytes(path));
  ASSERT_EQ(image.width, 5);
  ASSERT_EQ(image.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      EXPECT_EQ(image.at(x, y), fb.rgba(x, y)) << x << "," << y;  // both bottom row first
}

TEST(ImageDecode, JpegDecodesToItsSize) {
  const fs::path jpeg = test::assimp_models_dir() / "IRRMesh/brownground_1-1.jpg";
  const TextureImage image = scene::decode_image(read_bytes(jpeg));
  EXPECT_GT(image.width, 0);
  EXPECT_GT(image.height, 0);
  EXPECT_EQ(image.texels.size(), std::size_t(image.width) * std::size_t(image.height));
}

TEST(ImageDecode, EverythingElseIsAClearError) {
  EXPECT_THROW(scene::decode_image(std::vector<std::uint8_t>{'G', 'I', 'F', '8'}), Error);
  std::vector<std::uint8_t> truncated =
      read_bytes(test::assimp_models_dir() / "IRRMesh/brownground_1-1.jpg");
  truncated.resize(300);
  // A truncated JPEG decodes what it has (libjpeg fills the rest) or reports: never a crash.
  try {
    scene::decode_image(truncated);
  } catch (const Error&) {
  }
  EXPECT_THROW(scene::decode_image({}), Error);
}

}  // namespace
}  // namespace softgl
