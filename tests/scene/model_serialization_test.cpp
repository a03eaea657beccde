// The isolated import's answer format (src/scene/model_serialization.hpp): a Model survives
// the trip exactly, and no corrupted stream (every truncation, flipped bytes, random bytes,
// lying counts) gets past decode_answer as anything but a softgl::Error or a Model that keeps
// mesh.hpp's promises.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>

#include "scene/model_serialization.hpp"
#include "softgl/error.hpp"
#include "softgl/mesh.hpp"

namespace softgl {
namespace {

using scene::AnswerKind;
using scene::decode_answer;
using scene::encode_model_answer;

// Two meshes sharing one texture of two levels, colours, texture coordinates, warnings.
Model small_model() {
  auto texture = std::make_shared<Texture2D>();
  texture->format = TextureFormat::RGB;
  texture->min_filter = TextureFilter::LinearMipmapLinear;
  texture->wrap_t = TextureWrap::MirroredRepeat;
  texture->border_color = {0.25f, 0.5f, 0.75f, 1.0f};
  texture->levels = {{2, 2, {{1, 2, 3, 255}, {4, 5, 6, 255}, {7, 8, 9, 255}, {10, 11, 12, 255}}},
                     {1, 1, {{6, 7, 8, 255}}}};
  Model model;
  model.source = "small.obj";
  model.warnings = {"mesh 'a': dropped 1 triangles with NaN or infinite vertex positions"};
  for (int m = 0; m < 2; ++m) {
    Mesh mesh;
    mesh.name = m == 0 ? "a" : "b";
    mesh.material_name = "stone";
    mesh.material.diffuse = {0.1f, 0.2f, 0.3f, 1.0f};
    mesh.material.shininess = 12.5f;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, static_cast<float>(m)}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    mesh.texcoords = {{0, 0}, {1, 0}, {0, 1}};
    mesh.indices = {0, 1, 2};
    mesh.texture = texture;
    model.meshes.push_back(mesh);
  }
  model.meshes[1].colors.clear();
  return model;
}

TEST(ModelSerialization, AModelSurvivesTheTripExactlyAndMeshesStillShareTheirTexture) {
  const Model model = small_model();
  const scene::ImportAnswer answer = decode_answer(encode_model_answer(model));
  ASSERT_EQ(answer.kind, AnswerKind::Model);
  const Model& back = answer.model;
  EXPECT_EQ(back.source, model.source);
  EXPECT_EQ(back.warnings, model.warnings);
  ASSERT_EQ(back.meshes.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    const Mesh& a = model.meshes[m];
    const Mesh& b = back.meshes[m];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.material_name, a.material_name);
    EXPECT_EQ(std::memcmp(&b.material, &a.material, sizeof a.material), 0);
    EXPECT_EQ(b.positions, a.positions);
    EXPECT_EQ(b.normals, a.normals);
    EXPECT_EQ(b.colors, a.colors);
    EXPECT_EQ(b.texcoords, a.texcoords);
    EXPECT_EQ(b.indices, a.indices);
    ASSERT_NE(b.texture, nullptr);
    EXPECT_EQ(b.texture->levels.size(), 2u);
    EXPECT_EQ(b.texture->levels[0].texels, a.texture->levels[0].texels);
    EXPECT_EQ(b.texture->format, TextureFormat::RGB);
    EXPECT_EQ(b.texture->min_filter, TextureFilter::LinearMipmapLinear);
    EXPECT_EQ(b.texture->wrap_t, TextureWrap::MirroredRepeat);
    EXPECT_EQ(b.texture->border_color, a.texture->border_color);
  }
  EXPECT_EQ(back.meshes[0].texture, back.meshes[1].texture);
}

TEST(ModelSerialization, ErrorsAndOutOfMemorySurviveTheTrip) {
  const scene::ImportAnswer error = decode_answer(scene::encode_error_answer("it broke"));
  EXPECT_EQ(error.kind, AnswerKind::Error);
  EXPECT_EQ(error.message, "it broke");
  EXPECT_EQ(decode_answer(scene::encode_out_of_memory_answer()).kind, AnswerKind::OutOfMemory);
}

// What a decoded model must satisfy whatever bytes it came from.
void expect_sane(const Model& model) {
  for (const Mesh& mesh : model.meshes) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_TRUE(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
    ASSERT_TRUE(mesh.texcoords.empty() || mesh.texcoords.size() == mesh.positions.size());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
    if (mesh.texture) {
      for (const TextureImage& level : mesh.texture->levels) {
        ASSERT_EQ(level.texels.size(),
                  static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height));
      }
    }
  }
}

TEST(ModelSerialization, EveryTruncationIsAnError) {
  const std::string bytes = encode_model_answer(small_model());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(decode_answer(std::string_view(bytes).substr(0, n)), Error) << n << " bytes";
  }
  EXPECT_THROW(decode_answer(bytes + '\0'), Error) << "a byte too many";
}

// Every truncation with the header's payload length rewritten to match: the truncation must
// be found inside the payload, at the field where it ends.
TEST(ModelSerialization, EveryTruncationBehindAMatchingHeaderIsAnError) {
  const std::string bytes = encode_model_answer(small_model());
  constexpr std::size_t kHeader = 17;
  for (std::size_t n = kHeader; n < bytes.size(); ++n) {
    std::string cut = bytes.substr(0, n);
    const std::uint64_t payload = n - kHeader;
    std::memcpy(cut.data() + 9, &payload, sizeof payload);
    EXPECT_THROW(decode_answer(cut), Error) << n << " bytes";
  }
}

TEST(ModelSerialization, FlippedBytesGiveAnErrorOrASaneModel) {
  const std::string bytes = encode_model_answer(small_model());
  std::size_t errors = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (const unsigned char value : {0x00, 0xff, 0x80, 0x7f}) {
      std::string corrupt = bytes;
      if (static_cast<unsigned char>(corrupt[i]) == value) continue;
      corrupt[i] = static_cast<char>(value);
      try {
        const scene::ImportAnswer answer = decode_answer(corrupt);
        expect_sane(answer.model);
      } catch (const Error&) {
        ++errors;
      }
    }
  }
  EXPECT_GT(errors, bytes.size());  // counts, lengths, enums and indices were all checked
}

TEST(ModelSerialization, RandomBytesAreAnError) {
  std::mt19937 random(1234);
  const std::string header = encode_model_answer(Model{}).substr(0, 17);
  for (int i = 0; i < 3000; ++i) {
    std::string bytes(random() % 300, '\0');
    for (char& c : bytes) c = static_cast<char>(random());
    EXPECT_THROW(decode_answer(bytes), Error);
    // The same behind a valid header with a matching length: the payload is decoded.
    std::string framed = header + bytes;
    const std::uint64_t payload = bytes.size();
    std::memcpy(framed.data() + 9, &payload, sizeof payload);
    try {
      expect_sane(decode_answer(framed).model);
    } catch (const Error&) {
    }
  }
}

TEST(ModelSerialization, CountsBeyondTheStreamAreRejectedBeforeAllocating) {
  // A mesh list claiming 2^62 meshes: an Error saying so, not std::bad_alloc.
  Model model;
  std::string bytes = encode_model_answer(model);
  // source "" (8), warnings 0 (8), textures 0 (8), then the mesh count.
  const std::uint64_t huge = std::uint64_t{1} << 62;
  std::memcpy(bytes.data() + 17 + 24, &huge, sizeof huge);
  try {
    decode_answer(bytes);
    FAIL() << "decoded";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("the mesh list claims"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace softgl
