#include "scene/texture_import.hpp"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "scene/image_decode.hpp"
#include "softgl/error.hpp"

namespace softgl::scene {

namespace {

// The largest texture file read: 256 MiB, far above any real texture (16384 x 16384 RGBA PNG
// compresses below that), so a hostile path cannot make the import read gigabytes.
constexpr std::uintmax_t kMaxTextureFileBytes = 256u << 20;

std::vector<std::uint8_t> read_file(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw Error("no such file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || size > kMaxTextureFileBytes) throw Error("larger than 256 MiB");
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw Error("cannot be read");
  return bytes;
}

// An embedded texture: compressed bytes (mHeight == 0) or raw BGRA texels.
TextureImage decode_embedded(const aiTexture& t) {
  if (t.mHeight == 0) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(t.pcData);
    return decode_image(std::span(bytes, t.mWidth));
  }
  if (t.mWidth > static_cast<unsigned>(kMaxTextureSide) ||
      t.mHeight > static_cast<unsigned>(kMaxTextureSide))
    throw Error("larger than 16384 a side");
  TextureImage image;
  image.width = static_cast<int>(t.mWidth);
  image.height = static_cast<int>(t.mHeight);
  for (int y = image.height - 1; y >= 0; --y) {  // Assimp's rows run top first
    for (int x = 0; x < image.width; ++x) {
      const aiTexel& texel = t.pcData[static_cast<std::size_t>(y) * t.mWidth + x];
      image.texels.emplace_back(texel.r, texel.g, texel.b, texel.a);
    }
  }
  return image;
}

}  // namespace

ImportedTexture import_texture(const aiScene& scene, const aiMaterial* material,
                               const std::filesystem::path& model_path) {
  ImportedTexture result;
  if (material == nullptr) return result;
  aiString name;
  if (material->GetTexture(aiTextureType_DIFFUSE, 0, &name) != AI_SUCCESS &&
      material->GetTexture(aiTextureType_BASE_COLOR, 0, &name) != AI_SUCCESS) {
    return result;
  }
  const std::string reference = name.C_Str();
  try {
    auto texture = std::make_shared<Texture2D>();
    if (const aiTexture* embedded = scene.GetEmbeddedTexture(name.C_Str())) {
      texture->levels.push_back(decode_embedded(*embedded));
    } else {
      std::string relative = reference;
      for (char& c : relative) c = c == '\\' ? '/' : c;  // paths written on Windows
      texture->levels.push_back(
          decode_image(read_file(model_path.parent_path() / std::filesystem::path(relative))));
    }
    texture->min_filter = TextureFilter::LinearMipmapLinear;
    texture->mag_filter = TextureFilter::Linear;
    generate_mipmaps(*texture);
    result.texture = std::move(texture);
  } catch (const Error& e) {
    result.warning = "texture '" + reference + "' is not used: " + e.what();
  } catch (const std::bad_alloc&) {
    result.warning = "texture '" + reference + "' is not used: out of memory";
  }
  return result;
}

}  // namespace softgl::scene
