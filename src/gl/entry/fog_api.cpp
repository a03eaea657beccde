// glFog (GL 2.1 section 3.10). The scalar forms set a vector parameter to (param, 0, 0, 0), as
// Mesa does (the spec names no error for them); integer colours are normalised (table 2.9).
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

#include "gl/context.hpp"
#include "gl/convert.hpp"

using namespace softgl::gl;

namespace {

void set_fog(Context& c, GLenum pname, const glm::vec4& v) {
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum mode = enum_from_float(v[0]);
      if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) return c.error(GL_INVALID_ENUM);
      c.fog_mode = mode;
      return;
    }
    case GL_FOG_DENSITY:
      if (v[0] < 0.0f) return c.error(GL_INVALID_VALUE);
      c.fog_density = v[0];
      return;
    case GL_FOG_START:
      c.fog_start = v[0];
      return;
    case GL_FOG_END:
      c.fog_end = v[0];
      return;
    case GL_FOG_INDEX:
      c.fog_index = v[0];
      return;
    case GL_FOG_COLOR:
      c.fog_color = glm::clamp(v, 0.0f, 1.0f);
      return;
    case GL_FOG_COORD_SRC: {
      const GLenum source = enum_from_float(v[0]);
      if (source != GL_FRAGMENT_DEPTH && source != GL_FOG_COORD) return c.error(GL_INVALID_ENUM);
      c.fog_coord_src = source;
      return;
    }
    default:
      return c.error(GL_INVALID_ENUM);
  }
}

void fog(GLenum pname, const glm::vec4& v) {
  call<kCompiled>([=](Context& c) { set_fog(c, pname, v); });
}

}  // namespace

void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  fog(pname, glm::vec4(param, 0.0f, 0.0f, 0.0f));
}
void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  fog(pname, glm::vec4(static_cast<float>(param), 0.0f, 0.0f, 0.0f));
}
void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  glm::vec4 v(params[0], 0.0f, 0.0f, 0.0f);
  if (pname == GL_FOG_COLOR) v = glm::vec4(params[0], params[1], params[2], params[3]);
  fog(pname, v);
}
void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  glm::vec4 v(static_cast<float>(params[0]), 0.0f, 0.0f, 0.0f);
  if (pname == GL_FOG_COLOR) {
    for (int i = 0; i < 4; ++i) v[i] = normalized(params[i]);
  }
  fog(pname, v);
}
