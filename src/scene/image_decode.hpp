#pragma once
// Decoding the images model files use as textures: PNG through libspng, JPEG through
// libjpeg-turbo, recognised by their first bytes. The result is one texture level, RGBA8,
// bottom row first (GL's t = 0).
#include <cstdint>
#include <span>

#include "softgl/texture.hpp"

namespace softgl::scene {

inline constexpr int kMaxTextureSide = 16384;  // as GL_MAX_TEXTURE_SIZE

// Throws softgl::Error naming what is wrong (not PNG or JPEG, corrupt, larger than
// kMaxTextureSide a side).
TextureImage decode_image(std::span<const std::uint8_t> bytes);

}  // namespace softgl::scene
