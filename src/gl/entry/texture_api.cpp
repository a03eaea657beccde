// Texturing commands (GL 2.1 sections 3.8 and 3.13): texture objects, images, parameters and
// the texture environment, with the errors the spec names and, where it leaves room, those
// Mesa 22 gives (measured; docs/GL.md "Textures").
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "gl/context.hpp"
#include "gl/convert.hpp"
#include "gl/textures.hpp"

using namespace softgl::gl;
using softgl::TextureEnvMode;
using softgl::TextureFilter;
using softgl::TextureImage;
using softgl::TextureWrap;

namespace {

bool is_pixel_type(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return true;
    default:
      return false;
  }
}

// The errors of glTexImage2D / glTexSubImage2D's format and type (section 3.8.1): an unknown
// format or type is GL_INVALID_ENUM; a depth or index format cannot feed a colour texture
// (GL_INVALID_OPERATION, as Mesa says).
GLenum format_error(GLenum format, GLenum type) {
  if (format == GL_DEPTH_COMPONENT || format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX)
    return is_pixel_type(type) ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
  if (texture_format_components(format) == 0 || !is_pixel_type(type)) return GL_INVALID_ENUM;
  return GL_NO_ERROR;
}

std::optional<TextureFilter> filter_of(GLenum f, bool minification) {
  switch (f) {
    case GL_NEAREST:
      return TextureFilter::Nearest;
    case GL_LINEAR:
      return TextureFilter::Linear;
    default:
      break;
  }
  if (!minification) return std::nullopt;
  switch (f) {
    case GL_NEAREST_MIPMAP_NEAREST:
      return TextureFilter::NearestMipmapNearest;
    case GL_LINEAR_MIPMAP_NEAREST:
      return TextureFilter::LinearMipmapNearest;
    case GL_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::NearestMipmapLinear;
    case GL_LINEAR_MIPMAP_LINEAR:
      return TextureFilter::LinearMipmapLinear;
    default:
      return std::nullopt;
  }
}

std::optional<TextureWrap> wrap_of(GLenum w) {
  switch (w) {
    case GL_REPEAT:
      return TextureWrap::Repeat;
    case GL_CLAMP:
      return TextureWrap::Clamp;
    case GL_CLAMP_TO_EDGE:
      return TextureWrap::ClampToEdge;
    case GL_CLAMP_TO_BORDER:
      return TextureWrap::ClampToBorder;
    case GL_MIRRORED_REPEAT:
      return TextureWrap::MirroredRepeat;
    default:
      return std::nullopt;
  }
}

// glTexParameter with the value as floats (one, or four for the border colour).
void set_parameter(Context& c, GLenum target, GLenum pname, const glm::vec4& v) {
  TextureObject* t = c.bound_texture(target);
  if (t == nullptr) return c.error(GL_INVALID_ENUM);
  const GLenum e = enum_from_float(v[0]);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
    case GL_TEXTURE_MAG_FILTER: {
      const bool min = pname == GL_TEXTURE_MIN_FILTER;
      const std::optional<TextureFilter> f = filter_of(e, min);
      if (!f) return c.error(GL_INVALID_ENUM);
      (min ? t->texture.min_filter : t->texture.mag_filter) = *f;
      (min ? t->min_filter : t->mag_filter) = e;
      return;
    }
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R: {
      const std::optional<TextureWrap> w = wrap_of(e);
      if (!w) return c.error(GL_INVALID_ENUM);
      if (pname == GL_TEXTURE_WRAP_S) t->texture.wrap_s = *w, t->wrap_s = e;
      if (pname == GL_TEXTURE_WRAP_T) t->texture.wrap_t = *w, t->wrap_t = e;
      if (pname == GL_TEXTURE_WRAP_R) t->wrap_r = e;
      return;
    }
    case GL_TEXTURE_BORDER_COLOR:
      t->texture.border_color = glm::clamp(v, 0.0f, 1.0f);
      return;
    case GL_TEXTURE_PRIORITY:
      t->priority = std::clamp(v[0], 0.0f, 1.0f);
      return;
    case GL_TEXTURE_MIN_LOD:
      t->texture.min_lod = v[0];
      return;
    case GL_TEXTURE_MAX_LOD:
      t->texture.max_lod = v[0];
      return;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL:
      if (!(v[0] >= 0.0f)) return c.error(GL_INVALID_VALUE);  // negative or NaN
      (pname == GL_TEXTURE_BASE_LEVEL ? t->texture.base_level : t->texture.max_level) =
          static_cast<int>(std::min(v[0], 1000.0f));
      return;
    case GL_GENERATE_MIPMAP:
      t->generate_mipmap = v[0] != 0.0f;
      return;
    default:
      return c.error(GL_INVALID_ENUM);
  }
}

// The parameter's value as floats and how many there are, or 0 for an unknown pname.
int get_parameter(const TextureObject& t, GLenum pname, float* out) {
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      return out[0] = static_cast<float>(t.min_filter), 1;
    case GL_TEXTURE_MAG_FILTER:
      return out[0] = static_cast<float>(t.mag_filter), 1;
    case GL_TEXTURE_WRAP_S:
      return out[0] = static_cast<float>(t.wrap_s), 1;
    case GL_TEXTURE_WRAP_T:
      return out[0] = static_cast<float>(t.wrap_t), 1;
    case GL_TEXTURE_WRAP_R:
      return out[0] = static_cast<float>(t.wrap_r), 1;
    case GL_TEXTURE_BORDER_COLOR:
      for (int i = 0; i < 4; ++i) out[i] = t.texture.border_color[i];
      return 4;
    case GL_TEXTURE_PRIORITY:
      return out[0] = t.priority, 1;
    case GL_TEXTURE_RESIDENT:
      return out[0] = 1.0f, 1;
    case GL_TEXTURE_MIN_LOD:
      return out[0] = t.texture.min_lod, 1;
    case GL_TEXTURE_MAX_LOD:
      return out[0] = t.texture.max_lod, 1;
    case GL_TEXTURE_BASE_LEVEL:
      return out[0] = static_cast<float>(t.texture.base_level), 1;
    case GL_TEXTURE_MAX_LEVEL:
      return out[0] = static_cast<float>(t.texture.max_level), 1;
    case GL_GENERATE_MIPMAP:
      return out[0] = t.generate_mipmap ? 1.0f : 0.0f, 1;
    default:
      return 0;
  }
}

void set_environment(Context& c, GLenum target, GLenum pname, const glm::vec4& v) {
  if (target != GL_TEXTURE_ENV) return c.error(GL_INVALID_ENUM);
  if (pname == GL_TEXTURE_ENV_COLOR) {
    c.tex_env_color = glm::clamp(v, 0.0f, 1.0f);
    return;
  }
  if (pname != GL_TEXTURE_ENV_MODE) return c.error(GL_INVALID_ENUM);
  switch (enum_from_float(v[0])) {
    case GL_MODULATE:
    case GL_REPLACE:
    case GL_DECAL:
    case GL_BLEND:
    case GL_ADD:
      c.tex_env_mode = enum_from_float(v[0]);
      return;
    default:
      return c.error(GL_INVALID_ENUM);  // GL_COMBINE is not offered (docs/GL.md)
  }
}

// The level-size rule of section 3.8.1 with Mesa's limits: 0 <= level < 15, sizes up to
// 16384 >> level plus the border, border 0 or 1.
bool level_and_size_valid(GLint level, GLsizei width, GLsizei height, GLint border) {
  if (level < 0 || level >= kMaxTextureLevels || border < 0 || border > 1) return false;
  const int limit = (kMaxTextureSize >> level) + 2 * border;
  return width >= 2 * border && height >= 2 * border && width <= limit && height <= limit;
}

void regenerate_if_asked(TextureObject& t, GLint level) {
  if (t.generate_mipmap && level == t.texture.base_level) generate_mipmaps(t.texture);
}

}  // namespace

void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  call<kNotCompiled>([=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE);
    GLuint name = 1;
    for (GLsizei i = 0; i < n; ++i) {
      while (c.textures.count(name) || c.generated_textures.count(name)) ++name;
      c.generated_textures.insert(name);
      textures[i] = name;
    }
  });
}

void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  call<kNotCompiled>([=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = textures[i];
      if (name == 0) continue;
      c.textures.erase(name);
      c.generated_textures.erase(name);
      // Section 3.8.12: a deleted texture that is bound reverts the binding to 0.
      if (c.texture_binding_1d == name) c.texture_binding_1d = 0;
      if (c.texture_binding_2d == name) c.texture_binding_2d = 0;
    }
  });
}

GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  return query<GLboolean>(GL_FALSE, [=](Context& c) -> GLboolean {
    return texture != 0 && c.textures.count(texture) ? GL_TRUE : GL_FALSE;
  });
}

void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  call<kCompiled>([=](Context& c) {
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return c.error(GL_INVALID_ENUM);
    if (texture != 0) {
      TextureObject& t = c.textures[texture];  // binding an unused name creates the object
      if (t.target != 0 && t.target != target) return c.error(GL_INVALID_OPERATION);
      t.target = target;
      c.generated_textures.erase(texture);
    }
    (target == GL_TEXTURE_2D ? c.texture_binding_2d : c.texture_binding_1d) = texture;
  });
}

void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const GLvoid* pixels) {
  // The image is read now (a list keeps a copy, section 5.4); errors are reported when the
  // command executes.
  Context* current = current_context();
  if (current == nullptr) return;
  GLenum error = GL_NO_ERROR;
  const std::optional<softgl::TextureFormat> base = base_format(internal_format);
  if (target != GL_TEXTURE_2D) {
    error = GL_INVALID_ENUM;
  } else if (format_error(format, type) == GL_INVALID_ENUM) {
    error = GL_INVALID_ENUM;
  } else if (!base || !level_and_size_valid(level, width, height, border)) {
    error = GL_INVALID_VALUE;
  } else {
    error = format_error(format, type);
  }
  auto image = std::make_shared<TextureImage>();
  if (error == GL_NO_ERROR) {
    // A border of 1 is accepted and stripped, as Mesa does: the interior is the image.
    const int w = width, h = height;
    image->width = w - 2 * border;
    image->height = h - 2 * border;
    std::vector<glm::u8vec4> all =
        unpack_texture_image(*current, w, h, format, type, pixels, *base);
    image->texels.reserve(static_cast<std::size_t>(image->width) *
                          static_cast<std::size_t>(image->height));
    for (int y = border; y < h - border; ++y)
      for (int x = border; x < w - border; ++x)
        image->texels.push_back(all[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                    static_cast<std::size_t>(x)]);
  }
  call<kCompiled>([=](Context& c) {
    if (error != GL_NO_ERROR) return c.error(error);
    TextureObject& t = *c.bound_texture(GL_TEXTURE_2D);
    const auto l = static_cast<std::size_t>(level);
    if (t.texture.levels.size() <= l) t.texture.levels.resize(l + 1);
    if (t.internal_formats.size() <= l) t.internal_formats.resize(l + 1, 1);
    t.texture.levels[l] = *image;
    t.internal_formats[l] = internal_format;
    // One texture object has one base format: that of its latest image (levels of other
    // formats make it incomplete in GL; here they are converted alike).
    t.texture.format = *base;
    regenerate_if_asked(t, level);
  });
}

void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                GLsizei width, GLsizei height, GLenum format, GLenum type,
                                const GLvoid* pixels) {
  Context* current = current_context();
  if (current == nullptr) return;
  GLenum error = GL_NO_ERROR;
  if (target != GL_TEXTURE_2D || format_error(format, type) == GL_INVALID_ENUM) {
    error = GL_INVALID_ENUM;
  } else if (level < 0 || level >= kMaxTextureLevels || width < 0 || height < 0) {
    error = GL_INVALID_VALUE;
  } else {
    error = format_error(format, type);
  }
  // The texels are converted when the command executes, to the format the level has then;
  // the client memory is copied now.
  auto texels = std::make_shared<std::vector<glm::u8vec4>>();
  auto formats = std::make_shared<std::array<std::vector<glm::u8vec4>, 6>>();
  if (error == GL_NO_ERROR) {
    for (int f = 0; f < 6; ++f) {
      (*formats)[static_cast<std::size_t>(f)] = unpack_texture_image(
          *current, width, height, format, type, pixels, static_cast<softgl::TextureFormat>(f));
    }
  }
  call<kCompiled>([=](Context& c) {
    if (error != GL_NO_ERROR) return c.error(error);
    TextureObject& t = *c.bound_texture(GL_TEXTURE_2D);
    const auto l = static_cast<std::size_t>(level);
    // Section 3.8.2: the level must exist and the rectangle lie inside it.
    if (l >= t.texture.levels.size() || t.texture.levels[l].width == 0)
      return c.error(GL_INVALID_OPERATION);
    TextureImage& image = t.texture.levels[l];
    if (xoffset < 0 || yoffset < 0 || xoffset + width > image.width ||
        yoffset + height > image.height)
      return c.error(GL_INVALID_VALUE);
    const auto& source = (*formats)[static_cast<std::size_t>(t.texture.format)];
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        image.texels[static_cast<std::size_t>(yoffset + y) * static_cast<std::size_t>(image.width) +
                     static_cast<std::size_t>(xoffset + x)] =
            source[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(x)];
    regenerate_if_asked(t, level);
  });
}

void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  call<kCompiled>(
      [=](Context& c) { set_parameter(c, target, pname, glm::vec4(param, 0.0f, 0.0f, 0.0f)); });
}
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  glTexParameterf(target, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  glm::vec4 v(params[0], 0.0f, 0.0f, 0.0f);
  if (pname == GL_TEXTURE_BORDER_COLOR) v = glm::vec4(params[0], params[1], params[2], params[3]);
  call<kCompiled>([=](Context& c) { set_parameter(c, target, pname, v); });
}
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  glm::vec4 v(static_cast<float>(params[0]), 0.0f, 0.0f, 0.0f);
  if (pname == GL_TEXTURE_BORDER_COLOR)
    for (int i = 0; i < 4; ++i) v[i] = normalized(params[i]);
  call<kCompiled>([=](Context& c) { set_parameter(c, target, pname, v); });
}

void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  query<int>(0, [=](Context& c) {
    const TextureObject* t = c.bound_texture(target);
    float v[4];
    const int n = t ? get_parameter(*t, pname, v) : 0;
    if (n == 0) return c.error(GL_INVALID_ENUM), 0;
    std::copy(v, v + n, params);
    return 0;
  });
}
void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  query<int>(0, [=](Context& c) {
    const TextureObject* t = c.bound_texture(target);
    float v[4];
    const int n = t ? get_parameter(*t, pname, v) : 0;
    if (n == 0) return c.error(GL_INVALID_ENUM), 0;
    for (int i = 0; i < n; ++i)
      params[i] = pname == GL_TEXTURE_BORDER_COLOR ? color_to_int(v[i])
                                                   : static_cast<GLint>(std::lround(v[i]));
    return 0;
  });
}

void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  query<int>(0, [=](Context& c) {
    const TextureObject* t = c.bound_texture(target);
    if (t == nullptr) return c.error(GL_INVALID_ENUM), 0;
    if (level < 0 || level >= kMaxTextureLevels) return c.error(GL_INVALID_VALUE), 0;
    const auto l = static_cast<std::size_t>(level);
    const bool present = l < t->texture.levels.size() && t->texture.levels[l].width > 0;
    const softgl::TextureFormat f = t->texture.format;
    using F = softgl::TextureFormat;
    const bool rgb = present && (f == F::RGB || f == F::RGBA);
    const bool alpha = present && (f == F::Alpha || f == F::LuminanceAlpha || f == F::RGBA);
    const bool luminance = present && (f == F::Luminance || f == F::LuminanceAlpha);
    switch (pname) {
      case GL_TEXTURE_WIDTH:
        return *params = present ? t->texture.levels[l].width : 0, 0;
      case GL_TEXTURE_HEIGHT:
        return *params = present ? t->texture.levels[l].height : 0, 0;
      case GL_TEXTURE_BORDER:
        return *params = 0, 0;
      case GL_TEXTURE_INTERNAL_FORMAT:  // also GL_TEXTURE_COMPONENTS
        return *params = present ? t->internal_formats[l] : 1, 0;
      case GL_TEXTURE_RED_SIZE:
      case GL_TEXTURE_GREEN_SIZE:
      case GL_TEXTURE_BLUE_SIZE:
        return *params = rgb ? 8 : 0, 0;
      case GL_TEXTURE_ALPHA_SIZE:
        return *params = alpha ? 8 : 0, 0;
      case GL_TEXTURE_LUMINANCE_SIZE:
        return *params = luminance ? 8 : 0, 0;
      case GL_TEXTURE_INTENSITY_SIZE:
        return *params = present && f == F::Intensity ? 8 : 0, 0;
      default:
        return c.error(GL_INVALID_ENUM), 0;
    }
  });
}
void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                         GLfloat* params) {
  GLint v = 0;
  glGetTexLevelParameteriv(target, level, pname, &v);
  *params = static_cast<GLfloat>(v);
}

void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  call<kCompiled>(
      [=](Context& c) { set_environment(c, target, pname, glm::vec4(param, 0.0f, 0.0f, 0.0f)); });
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  glTexEnvf(target, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  glm::vec4 v(params[0], 0.0f, 0.0f, 0.0f);
  if (pname == GL_TEXTURE_ENV_COLOR) v = glm::vec4(params[0], params[1], params[2], params[3]);
  call<kCompiled>([=](Context& c) { set_environment(c, target, pname, v); });
}
void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  glm::vec4 v(static_cast<float>(params[0]), 0.0f, 0.0f, 0.0f);
  if (pname == GL_TEXTURE_ENV_COLOR)
    for (int i = 0; i < 4; ++i) v[i] = normalized(params[i]);
  call<kCompiled>([=](Context& c) { set_environment(c, target, pname, v); });
}

void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  query<int>(0, [=](Context& c) {
    if (target != GL_TEXTURE_ENV) return c.error(GL_INVALID_ENUM), 0;
    if (pname == GL_TEXTURE_ENV_MODE) return *params = static_cast<GLfloat>(c.tex_env_mode), 0;
    if (pname != GL_TEXTURE_ENV_COLOR) return c.error(GL_INVALID_ENUM), 0;
    for (int i = 0; i < 4; ++i) params[i] = c.tex_env_color[i];
    return 0;
  });
}
void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  query<int>(0, [=](Context& c) {
    if (target != GL_TEXTURE_ENV) return c.error(GL_INVALID_ENUM), 0;
    if (pname == GL_TEXTURE_ENV_MODE) return *params = static_cast<GLint>(c.tex_env_mode), 0;
    if (pname != GL_TEXTURE_ENV_COLOR) return c.error(GL_INVALID_ENUM), 0;
    for (int i = 0; i < 4; ++i) params[i] = color_to_int(c.tex_env_color[i]);
    return 0;
  });
}
