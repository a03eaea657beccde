#pragma once
// The diffuse (base colour) texture of an Assimp material: embedded in the file (glTF data
// URIs, GLB buffers; Assimp names them "*0", "*1", ...) or a file beside the model (OBJ/MTL
// map_Kd, glTF uri), decoded and with its mipmaps, sampled trilinearly with GL_REPEAT.
#include <filesystem>
#include <memory>
#include <string>

#include "softgl/texture.hpp"

struct aiScene;
struct aiMaterial;

namespace softgl::scene {

struct ImportedTexture {
  std::shared_ptr<const Texture2D> texture;  // null: none, or it could not be used
  std::string warning;                       // why a texture the material names is not used
};

ImportedTexture import_texture(const aiScene& scene, const aiMaterial* material,
                               const std::filesystem::path& model_path);

}  // namespace softgl::scene
