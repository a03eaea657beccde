// Enables and the rasterization / per-fragment state (GL 2.1 sections 2.11.1, 2.14.1, 3.4-3.6,
// 4.1, 4.2). State the pipeline cannot draw yet (blending, alpha test, polygon modes and
// offset, line widths) is validated and stored; docs/GL.md lists what that means for pictures.
#include <GL/gl.h>

#include <algorithm>

#include "gl/context.hpp"

using namespace softgl::gl;

namespace {

GLclampd clamp01(double v) {
  return std::clamp(v, 0.0, 1.0);
}

void set_capability(GLenum cap, bool on) {
  call<kCompiled>([=](Context& c) {
    bool* flag = c.capability(cap);
    if (flag == nullptr) return c.error(GL_INVALID_ENUM);
    *flag = on;
    // Section 2.14.3: enabling colour material applies the current colour at once.
    if (cap == GL_COLOR_MATERIAL && on) c.set_color(c.current_color);
  });
}

bool is_compare_func(GLenum f) {
  return f >= GL_NEVER && f <= GL_ALWAYS;
}

bool is_face(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

// SRC_ALPHA_SATURATE is a source factor in GL 2.1 (table 4.2); Mesa, following later GL
// versions, accepts it as a destination too, and so does this layer.
bool is_blend_factor(GLenum f) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA:
    case GL_SRC_ALPHA_SATURATE:
      return true;
    default:
      return false;
  }
}

}  // namespace

void GLAPIENTRY glEnable(GLenum cap) {
  set_capability(cap, true);
}
void GLAPIENTRY glDisable(GLenum cap) {
  set_capability(cap, false);
}

GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  return query<GLboolean>(GL_FALSE, [=](Context& c) -> GLboolean {
    // Section 6.1.1: glIsEnabled also answers for the client arrays.
    if (cap == GL_VERTEX_ARRAY) return c.vertex_array.enabled ? GL_TRUE : GL_FALSE;
    if (cap == GL_NORMAL_ARRAY) return c.normal_array.enabled ? GL_TRUE : GL_FALSE;
    if (cap == GL_COLOR_ARRAY) return c.color_array.enabled ? GL_TRUE : GL_FALSE;
    if (cap == GL_TEXTURE_COORD_ARRAY) return c.texcoord_array.enabled ? GL_TRUE : GL_FALSE;
    bool* flag = c.capability(cap);
    if (flag == nullptr) {
      c.error(GL_INVALID_ENUM);
      return GL_FALSE;
    }
    return *flag ? GL_TRUE : GL_FALSE;
  });
}

void GLAPIENTRY glDepthFunc(GLenum func) {
  call<kCompiled>([=](Context& c) {
    if (!is_compare_func(func)) return c.error(GL_INVALID_ENUM);
    c.depth_func = func;
  });
}

void GLAPIENTRY glDepthMask(GLboolean flag) {
  call<kCompiled>([=](Context& c) { c.depth_mask = flag != GL_FALSE; });
}

void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  call<kCompiled>([=](Context& c) { c.color_mask = {r != 0, g != 0, b != 0, a != 0}; });
}

void GLAPIENTRY glCullFace(GLenum mode) {
  call<kCompiled>([=](Context& c) {
    if (!is_face(mode)) return c.error(GL_INVALID_ENUM);
    c.cull_mode = mode;
  });
}

void GLAPIENTRY glFrontFace(GLenum mode) {
  call<kCompiled>([=](Context& c) {
    if (mode != GL_CW && mode != GL_CCW) return c.error(GL_INVALID_ENUM);
    c.front_face = mode;
  });
}

// GL_PHONG_WIN comes from the GL_WIN_phong_shading extension: lighting per fragment.
void GLAPIENTRY glShadeModel(GLenum mode) {
  call<kCompiled>([=](Context& c) {
    if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_WIN)
      return c.error(GL_INVALID_ENUM);
    c.shade_model = mode;
  });
}

void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  call<kCompiled>([=](Context& c) {
    if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE);
    c.scissor_box = {x, y, width, height};
  });
}

// Section 2.11.1: sizes are clamped to GL_MAX_VIEWPORT_DIMS.
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  call<kCompiled>([=](Context& c) {
    if (width < 0 || height < 0) return c.error(GL_INVALID_VALUE);
    constexpr GLsizei kMax = softgl::Framebuffer::kMaxDimension;
    c.viewport = {x, y, std::min(width, kMax), std::min(height, kMax)};
    c.viewport_initialised = true;
  });
}

void GLAPIENTRY glDepthRange(GLclampd near_value, GLclampd far_value) {
  call<kCompiled>([=](Context& c) {
    c.depth_near = clamp01(near_value);
    c.depth_far = clamp01(far_value);
  });
}

void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  call<kCompiled>(
      [=](Context& c) { c.clear_color = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f); });
}

void GLAPIENTRY glClearDepth(GLclampd depth) {
  call<kCompiled>([=](Context& c) { c.clear_depth = clamp01(depth); });
}

// Section 4.2.3: the clear honours the scissor test, the colour mask and the depth mask.
void GLAPIENTRY glClear(GLbitfield mask) {
  call<kCompiled>([=](Context& c) {
    constexpr GLbitfield kKnown =
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
    if (mask & ~kKnown) return c.error(GL_INVALID_VALUE);
    if (!c.bound()) return;
    std::optional<softgl::PixelRect> scissor;
    if (c.scissor_test) {
      scissor = c.scissor_rect();
    }
    if ((mask & GL_COLOR_BUFFER_BIT) && c.draw_buffer != GL_NONE)
      c.framebuffer().clear_color(c.clear_color, c.color_mask, scissor);
    if ((mask & GL_DEPTH_BUFFER_BIT) && c.depth_mask && c.depth_bits() > 0)
      c.framebuffer().clear_depth(static_cast<float>(c.clear_depth), scissor);
  });
}

void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  call<kCompiled>([=](Context& c) {
    if (!is_blend_factor(sfactor) || !is_blend_factor(dfactor)) return c.error(GL_INVALID_ENUM);
    c.blend_src = sfactor;
    c.blend_dst = dfactor;
  });
}

// glDrawBuffer / glReadBuffer (GL 2.1 sections 4.2.1, 4.3.2). OSMesa has one colour buffer,
// which Mesa's OSMesa presents as both front and back left: every name of it is accepted,
// right, stereo and aux buffers do not exist (GL_INVALID_OPERATION), anything else is
// GL_INVALID_ENUM. GL_NONE is accepted by both, as Mesa does.
GLenum color_buffer_error(GLenum buffer) {
  switch (buffer) {
    case GL_NONE:
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK:
      return GL_NO_ERROR;
    case GL_RIGHT:
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT:
      return GL_INVALID_OPERATION;
    default:
      return buffer >= GL_AUX0 && buffer < GL_AUX0 + 4 ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
  }
}

void GLAPIENTRY glDrawBuffer(GLenum buffer) {
  call<kCompiled>([=](Context& c) {
    if (const GLenum e = color_buffer_error(buffer); e != GL_NO_ERROR) return c.error(e);
    c.draw_buffer = buffer;
  });
}

void GLAPIENTRY glReadBuffer(GLenum buffer) {
  call<kCompiled>([=](Context& c) {
    if (const GLenum e = color_buffer_error(buffer); e != GL_NO_ERROR) return c.error(e);
    c.read_buffer = buffer;
  });
}

// The imaging subset's blend colour and equations (GL 2.1 section 4.1.8), which Mesa offers.
void GLAPIENTRY glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  call<kCompiled>(
      [=](Context& c) { c.blend_color = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f); });
}

void GLAPIENTRY glBlendEquation(GLenum mode) {
  call<kCompiled>([=](Context& c) {
    switch (mode) {
      case GL_FUNC_ADD:
      case GL_FUNC_SUBTRACT:
      case GL_FUNC_REVERSE_SUBTRACT:
      case GL_MIN:
      case GL_MAX:
        c.blend_equation = mode;
        return;
      default:
        return c.error(GL_INVALID_ENUM);
    }
  });
}

void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  call<kCompiled>([=](Context& c) {
    if (!is_compare_func(func)) return c.error(GL_INVALID_ENUM);
    c.alpha_func = func;
    c.alpha_ref = std::clamp(ref, 0.0f, 1.0f);
  });
}

void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  call<kCompiled>([=](Context& c) {
    if (!is_face(face) || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL))
      return c.error(GL_INVALID_ENUM);
    if (face != GL_BACK) c.polygon_mode_front = mode;
    if (face != GL_FRONT) c.polygon_mode_back = mode;
  });
}

void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  call<kCompiled>([=](Context& c) {
    c.polygon_offset_factor = factor;
    c.polygon_offset_units = units;
  });
}

void GLAPIENTRY glLineWidth(GLfloat width) {
  call<kCompiled>([=](Context& c) {
    if (!(width > 0.0f)) return c.error(GL_INVALID_VALUE);
    c.line_width = width;
  });
}

void GLAPIENTRY glPointSize(GLfloat size) {
  call<kCompiled>([=](Context& c) {
    if (!(size > 0.0f)) return c.error(GL_INVALID_VALUE);
    c.point_size = size;
  });
}
