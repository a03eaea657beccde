#include "gl/textures.hpp"

#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "gl/context.hpp"
#include "gl/convert.hpp"

namespace softgl::gl {

std::optional<TextureFormat> base_format(GLint f) {
  switch (f) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
      return TextureFormat::Alpha;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      return TextureFormat::Luminance;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      return TextureFormat::LuminanceAlpha;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      return TextureFormat::Intensity;
    case 3:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
      return TextureFormat::RGB;
    case 4:
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
      return TextureFormat::RGBA;
    default:
      return std::nullopt;
  }
}

int texture_format_components(GLenum format) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
      return 1;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    default:
      return 0;
  }
}

namespace {

// The client pixel as RGBA (section 3.6.4's conversion: missing colour components 0, missing
// alpha 1; luminance fills R, G and B).
glm::vec4 to_rgba(GLenum format, const float* v) {
  switch (format) {
    case GL_RED:
      return {v[0], 0.0f, 0.0f, 1.0f};
    case GL_GREEN:
      return {0.0f, v[0], 0.0f, 1.0f};
    case GL_BLUE:
      return {0.0f, 0.0f, v[0], 1.0f};
    case GL_ALPHA:
      return {0.0f, 0.0f, 0.0f, v[0]};
    case GL_LUMINANCE:
      return {v[0], v[0], v[0], 1.0f};
    case GL_LUMINANCE_ALPHA:
      return {v[0], v[0], v[0], v[1]};
    case GL_RGB:
      return {v[0], v[1], v[2], 1.0f};
    case GL_BGR:
      return {v[2], v[1], v[0], 1.0f};
    case GL_BGRA:
      return {v[2], v[1], v[0], v[3]};
    default:
      return {v[0], v[1], v[2], v[3]};
  }
}

// Table 3.15: what the base format keeps of (R, G, B, A), stored as RGBA.
glm::vec4 to_base(TextureFormat base, const glm::vec4& c) {
  switch (base) {
    case TextureFormat::Alpha:
      return {0.0f, 0.0f, 0.0f, c.a};
    case TextureFormat::Luminance:
      return {c.r, c.r, c.r, 1.0f};
    case TextureFormat::LuminanceAlpha:
      return {c.r, c.r, c.r, c.a};
    case TextureFormat::Intensity:
      return {c.r, c.r, c.r, c.r};
    case TextureFormat::RGB:
      return {c.r, c.g, c.b, 1.0f};
    case TextureFormat::RGBA:
      return c;
  }
  return c;
}

glm::u8vec4 to_u8(const glm::vec4& c) {
  const glm::vec4 v = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return glm::u8vec4(v);
}

}  // namespace

std::vector<glm::u8vec4> unpack_texture_image(const Context& c, int width, int height,
                                              GLenum format, GLenum type, const void* pixels,
                                              TextureFormat base) {
  std::vector<glm::u8vec4> texels(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
      to_u8(to_base(base, glm::vec4(0.0f))));
  if (pixels == nullptr) return texels;
  // Section 3.6.4 (unpacking): rows of row_length (or width) pixels, each row padded to the
  // unpack alignment, starting skip_rows rows and skip_pixels pixels in.
  const int components = texture_format_components(format);
  const std::size_t size = static_cast<std::size_t>(component_size(type));
  const std::size_t pixel_bytes = size * static_cast<std::size_t>(components);
  const std::size_t row_pixels =
      static_cast<std::size_t>(c.unpack_row_length > 0 ? c.unpack_row_length : width);
  const std::size_t alignment = static_cast<std::size_t>(c.unpack_alignment);
  std::size_t row_bytes = row_pixels * pixel_bytes;
  if (size < alignment) row_bytes = (row_bytes + alignment - 1) / alignment * alignment;
  const auto* base_bytes = static_cast<const std::uint8_t*>(pixels) +
                           static_cast<std::size_t>(c.unpack_skip_rows) * row_bytes +
                           static_cast<std::size_t>(c.unpack_skip_pixels) * pixel_bytes;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = base_bytes + static_cast<std::size_t>(y) * row_bytes +
                              static_cast<std::size_t>(x) * pixel_bytes;
      float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
      for (int k = 0; k < components; ++k) {
        v[k] = std::clamp(read_component(p, type, k, true), 0.0f, 1.0f);
      }
      texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
             static_cast<std::size_t>(x)] = to_u8(to_base(base, to_rgba(format, v)));
    }
  }
  return texels;
}

}  // namespace softgl::gl

namespace softgl::gl {

TextureObject* Context::bound_texture(GLenum target) {
  const bool two_d = target == GL_TEXTURE_2D;
  if (!two_d && target != GL_TEXTURE_1D) return nullptr;
  const GLuint name = two_d ? texture_binding_2d : texture_binding_1d;
  if (name == 0) return two_d ? &default_texture_2d : &default_texture_1d;
  return &textures[name];
}

}  // namespace softgl::gl
