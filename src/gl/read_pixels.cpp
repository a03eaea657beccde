#include "gl/read_pixels.hpp"

#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/convert.hpp"

namespace softgl::gl {

namespace {

// Components of a colour format, as indices into (R, G, B, A); -1 stands for luminance.
int format_components(GLenum format, int out[4]) {
  switch (format) {
    case GL_RED:
      out[0] = 0;
      return 1;
    case GL_GREEN:
      out[0] = 1;
      return 1;
    case GL_BLUE:
      out[0] = 2;
      return 1;
    case GL_ALPHA:
      out[0] = 3;
      return 1;
    case GL_RGB:
      out[0] = 0, out[1] = 1, out[2] = 2;
      return 3;
    case GL_BGR:
      out[0] = 2, out[1] = 1, out[2] = 0;
      return 3;
    case GL_RGBA:
      out[0] = 0, out[1] = 1, out[2] = 2, out[3] = 3;
      return 4;
    case GL_BGRA:
      out[0] = 2, out[1] = 1, out[2] = 0, out[3] = 3;
      return 4;
    case GL_LUMINANCE:
      out[0] = -1;
      return 1;
    case GL_LUMINANCE_ALPHA:
      out[0] = -1, out[1] = 3;
      return 2;
    case GL_DEPTH_COMPONENT:
      out[0] = 0;
      return 1;
    default:
      return 0;
  }
}

// Section 4.3.2, table 2.9 inverted: a value in [0, 1] to the component type.
void store(std::uint8_t* dst, GLenum type, double v, bool swap) {
  v = std::clamp(v, 0.0, 1.0);
  std::uint8_t bytes[4];
  int size = component_size(type);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      bytes[0] = static_cast<GLubyte>(std::lround(v * 255.0));
      break;
    case GL_BYTE:
      bytes[0] =
          static_cast<std::uint8_t>(static_cast<GLbyte>(std::lround((v * 255.0 - 1.0) / 2.0)));
      break;
    case GL_UNSIGNED_SHORT: {
      const GLushort s = static_cast<GLushort>(std::lround(v * 65535.0));
      std::memcpy(bytes, &s, 2);
      break;
    }
    case GL_SHORT: {
      const GLshort s = static_cast<GLshort>(std::lround((v * 65535.0 - 1.0) / 2.0));
      std::memcpy(bytes, &s, 2);
      break;
    }
    case GL_UNSIGNED_INT: {
      const GLuint u = static_cast<GLuint>(std::llround(v * 4294967295.0));
      std::memcpy(bytes, &u, 4);
      break;
    }
    case GL_INT: {
      const GLint i = static_cast<GLint>(std::llround((v * 4294967295.0 - 1.0) / 2.0));
      std::memcpy(bytes, &i, 4);
      break;
    }
    default: {
      const GLfloat f = static_cast<GLfloat>(v);
      std::memcpy(bytes, &f, 4);
      break;
    }
  }
  if (swap) std::reverse(bytes, bytes + size);
  std::memcpy(dst, bytes, static_cast<std::size_t>(size));
}

bool is_read_type(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_BYTE || type == GL_UNSIGNED_SHORT ||
         type == GL_SHORT || type == GL_UNSIGNED_INT || type == GL_INT || type == GL_FLOAT;
}

}  // namespace

void read_pixels(Context& c, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                 GLenum type, void* pixels) {
  if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE);
  int comps[4];
  const int n = format_components(format, comps);
  if (format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX) {
    // No stencil buffer (GL_STENCIL_BITS is 0) and an RGBA colour buffer: section 4.3.2.
    return c.error(is_read_type(type) ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
  }
  if (n == 0 || !is_read_type(type)) return c.error(GL_INVALID_ENUM);
  if (format == GL_DEPTH_COMPONENT && c.depth_bits() == 0) return c.error(GL_INVALID_OPERATION);
  // glReadBuffer(GL_NONE): there is no colour buffer to read (Mesa's behaviour).
  if (format != GL_DEPTH_COMPONENT && c.read_buffer == GL_NONE)
    return c.error(GL_INVALID_OPERATION);
  if (!c.bound() || pixels == nullptr) return;
  c.sync_user_buffer();

  const std::size_t size = static_cast<std::size_t>(component_size(type));
  const std::size_t group = size * static_cast<std::size_t>(n);
  const std::size_t row_pixels =
      static_cast<std::size_t>(c.pack_row_length > 0 ? c.pack_row_length : width);
  std::size_t stride = row_pixels * group;
  const std::size_t align = static_cast<std::size_t>(c.pack_alignment);
  if (size < align) stride = (stride + align - 1) / align * align;
  std::uint8_t* base = static_cast<std::uint8_t*>(pixels) +
                       static_cast<std::size_t>(c.pack_skip_rows) * stride +
                       static_cast<std::size_t>(c.pack_skip_pixels) * group;
  const bool swap = c.pack_swap_bytes && size > 1;
  const Framebuffer& fb = c.framebuffer();
  for (int j = 0; j < height; ++j) {
    const std::int64_t py = static_cast<std::int64_t>(y) + j;  // no overflow near INT_MAX
    if (py < 0 || py >= fb.height()) continue;  // outside the window: undefined, left alone
    for (int i = 0; i < width; ++i) {
      const std::int64_t px = static_cast<std::int64_t>(x) + i;
      if (px < 0 || px >= fb.width()) continue;
      std::uint8_t* dst =
          base + static_cast<std::size_t>(j) * stride + static_cast<std::size_t>(i) * group;
      if (format == GL_DEPTH_COMPONENT) {
        store(dst, type, fb.depth(static_cast<int>(px), static_cast<int>(py)), swap);
        continue;
      }
      const glm::u8vec4 p = fb.rgba(static_cast<int>(px), static_cast<int>(py));
      for (int k = 0; k < n; ++k) {
        // Section 4.3.2: luminance is R + G + B, clamped.
        const double v = comps[k] < 0 ? (p.r + p.g + p.b) / 255.0 : p[comps[k]] / 255.0;
        store(dst + static_cast<std::size_t>(k) * size, type, v, swap);
      }
    }
  }
}

}  // namespace softgl::gl
