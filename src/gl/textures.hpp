#pragma once
// Texture objects of GL 1.1 (GL 2.1 section 3.8.12) and the conversion of client images into
// their levels (section 3.8.1: unpacking, conversion to RGBA, then to the base internal
// format, table 3.15).
#include <GL/gl.h>

#include <cstddef>
#include <optional>
#include <vector>

#include "softgl/texture.hpp"

namespace softgl::gl {

class Context;

inline constexpr int kMaxTextureSize = 16384;  // GL_MAX_TEXTURE_SIZE, Mesa's
inline constexpr int kMaxTextureLevels = 15;   // log2(16384) + 1

struct TextureObject {
  GLenum target = 0;  // GL_TEXTURE_1D or GL_TEXTURE_2D once first bound; 0 before
  Texture2D texture;
  std::vector<GLint> internal_formats;  // per level, as the program gave it
  bool generate_mipmap = false;         // GL_GENERATE_MIPMAP (GL 1.4)
  GLenum wrap_r = GL_REPEAT;            // stored for glGet; 2D textures do not use it
  GLfloat priority = 1.0f;
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
};

// The base internal format of `internal_format` (1-4, the unsized and the sized names of
// table 3.16), or nothing when it is not one.
std::optional<TextureFormat> base_format(GLint internal_format);

// The number of components of a client pixel format for glTexImage (RED ... BGRA), or 0.
int texture_format_components(GLenum format);

// Reads a width x height client image of `format`/`type` under the context's unpack state and
// converts every texel to RGBA8 in the base format `base` (table 3.15's expansion: L becomes
// (L, L, L, 1), ...). `pixels` may be null: the texels are then 0.
std::vector<glm::u8vec4> unpack_texture_image(const Context& c, int width, int height,
                                              GLenum format, GLenum type, const void* pixels,
                                              TextureFormat base);

}  // namespace softgl::gl
