// Lights, the light model, materials and colour material (GL 2.1 section 2.14). Light
// positions are transformed by the modelview matrix current at the call, spot directions by
// its upper 3x3 (section 2.14.2), so the pipeline receives eye coordinates.
#include <GL/gl.h>

#include <cmath>

#include "gl/context.hpp"
#include "gl/convert.hpp"

using namespace softgl::gl;
using softgl::Light;
using softgl::Material;

namespace {

Light* light_of(Context& c, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + softgl::kMaxLights) return nullptr;
  return &c.light.lights[light - GL_LIGHT0];
}

// `v` holds the 1 to 4 values given. The spec names no error for a vector parameter given to
// glLightf, glLightModelf or glMaterialf; like Mesa, the scalar becomes (param, 0, 0, 0).
void set_light(Context& c, GLenum light, GLenum pname, const glm::vec4& v) {
  Light* l = light_of(c, light);
  if (l == nullptr) return c.error(GL_INVALID_ENUM);
  const glm::mat4& mv = c.matrices.top(GL_MODELVIEW);
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
    case GL_SPOT_DIRECTION:
      if (pname == GL_AMBIENT) l->ambient = v;
      if (pname == GL_DIFFUSE) l->diffuse = v;
      if (pname == GL_SPECULAR) l->specular = v;
      if (pname == GL_POSITION) l->position = mv * v;
      if (pname == GL_SPOT_DIRECTION) l->spot_direction = glm::mat3(mv) * glm::vec3(v);
      return;
    case GL_SPOT_EXPONENT:
      if (v.x < 0.0f || v.x > 128.0f) return c.error(GL_INVALID_VALUE);
      l->spot_exponent = v.x;
      return;
    case GL_SPOT_CUTOFF:
      if ((v.x < 0.0f || v.x > 90.0f) && v.x != 180.0f) return c.error(GL_INVALID_VALUE);
      l->spot_cutoff_degrees = v.x;
      return;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (v.x < 0.0f) return c.error(GL_INVALID_VALUE);
      if (pname == GL_CONSTANT_ATTENUATION) l->constant_attenuation = v.x;
      if (pname == GL_LINEAR_ATTENUATION) l->linear_attenuation = v.x;
      if (pname == GL_QUADRATIC_ATTENUATION) l->quadratic_attenuation = v.x;
      return;
    default:
      return c.error(GL_INVALID_ENUM);
  }
}

bool is_light_color(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
}

void set_light_model(Context& c, GLenum pname, const glm::vec4& v) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      c.light.global_ambient = v;
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      c.light.local_viewer = v.x != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      c.light.two_sided = v.x != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      if (v.x != GL_SINGLE_COLOR && v.x != GL_SEPARATE_SPECULAR_COLOR)
        return c.error(GL_INVALID_ENUM);
      c.light.separate_specular = v.x == GL_SEPARATE_SPECULAR_COLOR;
      return;
    default:
      return c.error(GL_INVALID_ENUM);
  }
}

void set_material(Context& c, GLenum face, GLenum pname, const glm::vec4& v) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
    return c.error(GL_INVALID_ENUM);
  if (pname == GL_SHININESS && (v.x < 0.0f || v.x > 128.0f)) return c.error(GL_INVALID_VALUE);
  for (Material* m : {&c.light.front, &c.light.back}) {
    if ((m == &c.light.front && face == GL_BACK) || (m == &c.light.back && face == GL_FRONT))
      continue;
    switch (pname) {
      case GL_AMBIENT:
        m->ambient = v;
        break;
      case GL_DIFFUSE:
        m->diffuse = v;
        break;
      case GL_SPECULAR:
        m->specular = v;
        break;
      case GL_EMISSION:
        m->emission = v;
        break;
      case GL_SHININESS:
        m->shininess = v.x;
        break;
      case GL_AMBIENT_AND_DIFFUSE:
        m->ambient = m->diffuse = v;
        break;
      case GL_COLOR_INDEXES:
        break;  // colour-index mode only; OSMesa contexts here are RGBA
      default:
        return c.error(GL_INVALID_ENUM);
    }
  }
}

glm::vec4 floats(const GLfloat* p, int n) {
  glm::vec4 v(0.0f);
  for (int i = 0; i < n; ++i) v[i] = p[i];
  return v;
}

// Integer light and material colours are normalised (table 2.9); other values are not.
glm::vec4 ints(const GLint* p, int n, bool color) {
  glm::vec4 v(0.0f);
  for (int i = 0; i < n; ++i) v[i] = color ? normalized(p[i]) : static_cast<float>(p[i]);
  return v;
}

int light_count(GLenum pname) {
  return pname == GL_SPOT_DIRECTION ? 3 : (is_light_color(pname) || pname == GL_POSITION) ? 4 : 1;
}

int material_count(GLenum pname) {
  return pname == GL_SHININESS ? 1 : pname == GL_COLOR_INDEXES ? 3 : 4;
}

}  // namespace

void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  call<kCompiled>(
      [=](Context& c) { set_light(c, light, pname, glm::vec4(param, 0.0f, 0.0f, 0.0f)); });
}
void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
  glLightf(light, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  const glm::vec4 v = floats(params, light_count(pname));
  call<kCompiled>([=](Context& c) { set_light(c, light, pname, v); });
}
void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) {
  const glm::vec4 v = ints(params, light_count(pname), is_light_color(pname));
  call<kCompiled>([=](Context& c) { set_light(c, light, pname, v); });
}

void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  call<kCompiled>(
      [=](Context& c) { set_light_model(c, pname, glm::vec4(param, 0.0f, 0.0f, 0.0f)); });
}
void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  glLightModelf(pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  const glm::vec4 v = floats(params, pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1);
  call<kCompiled>([=](Context& c) { set_light_model(c, pname, v); });
}
void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  const bool ambient = pname == GL_LIGHT_MODEL_AMBIENT;
  const glm::vec4 v = ints(params, ambient ? 4 : 1, ambient);
  call<kCompiled>([=](Context& c) { set_light_model(c, pname, v); });
}

// glMaterial is allowed between glBegin and glEnd (section 2.6.3).
void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  call<kCompiled | kInsideBeginEnd>(
      [=](Context& c) { set_material(c, face, pname, glm::vec4(param, 0.0f, 0.0f, 0.0f)); });
}
void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  glMaterialf(face, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  const glm::vec4 v = floats(params, material_count(pname));
  call<kCompiled | kInsideBeginEnd>([=](Context& c) { set_material(c, face, pname, v); });
}
void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  const glm::vec4 v = ints(params, material_count(pname), pname != GL_SHININESS);
  call<kCompiled | kInsideBeginEnd>([=](Context& c) { set_material(c, face, pname, v); });
}

void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  call<kCompiled>([=](Context& c) {
    const bool face_ok = face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
    const bool mode_ok = mode == GL_EMISSION || mode == GL_AMBIENT || mode == GL_DIFFUSE ||
                         mode == GL_SPECULAR || mode == GL_AMBIENT_AND_DIFFUSE;
    if (!face_ok || !mode_ok) return c.error(GL_INVALID_ENUM);
    c.color_material_face = face;
    c.color_material_mode = mode;
    if (c.color_material) c.set_color(c.current_color);
  });
}

// --- queries (section 6.1.3) ---

namespace {

bool light_value(Context& c, GLenum light, GLenum pname, glm::vec4& out) {
  Light* l = light_of(c, light);
  if (l == nullptr) return false;
  switch (pname) {
    case GL_AMBIENT:
      out = l->ambient;
      return true;
    case GL_DIFFUSE:
      out = l->diffuse;
      return true;
    case GL_SPECULAR:
      out = l->specular;
      return true;
    case GL_POSITION:
      out = l->position;
      return true;
    case GL_SPOT_DIRECTION:
      out = glm::vec4(l->spot_direction, 0.0f);
      return true;
    case GL_SPOT_EXPONENT:
      out = glm::vec4(l->spot_exponent);
      return true;
    case GL_SPOT_CUTOFF:
      out = glm::vec4(l->spot_cutoff_degrees);
      return true;
    case GL_CONSTANT_ATTENUATION:
      out = glm::vec4(l->constant_attenuation);
      return true;
    case GL_LINEAR_ATTENUATION:
      out = glm::vec4(l->linear_attenuation);
      return true;
    case GL_QUADRATIC_ATTENUATION:
      out = glm::vec4(l->quadratic_attenuation);
      return true;
    default:
      return false;
  }
}

bool material_value(Context& c, GLenum face, GLenum pname, glm::vec4& out) {
  if (face != GL_FRONT && face != GL_BACK) return false;
  const Material& m = face == GL_FRONT ? c.light.front : c.light.back;
  switch (pname) {
    case GL_AMBIENT:
      out = m.ambient;
      return true;
    case GL_DIFFUSE:
      out = m.diffuse;
      return true;
    case GL_SPECULAR:
      out = m.specular;
      return true;
    case GL_EMISSION:
      out = m.emission;
      return true;
    case GL_SHININESS:
      out = glm::vec4(m.shininess);
      return true;
    case GL_COLOR_INDEXES:
      out = glm::vec4(0.0f, 1.0f, 1.0f, 0.0f);
      return true;
    default:
      return false;
  }
}

}  // namespace

void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  query<int>(0, [=](Context& c) {
    glm::vec4 v;
    if (!light_value(c, light, pname, v)) return c.error(GL_INVALID_ENUM), 0;
    for (int i = 0; i < light_count(pname); ++i) params[i] = v[i];
    return 0;
  });
}

void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  query<int>(0, [=](Context& c) {
    glm::vec4 v;
    if (!light_value(c, light, pname, v)) return c.error(GL_INVALID_ENUM), 0;
    for (int i = 0; i < light_count(pname); ++i)
      params[i] =
          is_light_color(pname) ? color_to_int(v[i]) : static_cast<GLint>(std::lround(v[i]));
    return 0;
  });
}

void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  query<int>(0, [=](Context& c) {
    glm::vec4 v;
    if (!material_value(c, face, pname, v)) return c.error(GL_INVALID_ENUM), 0;
    for (int i = 0; i < material_count(pname); ++i) params[i] = v[i];
    return 0;
  });
}

void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  query<int>(0, [=](Context& c) {
    glm::vec4 v;
    if (!material_value(c, face, pname, v)) return c.error(GL_INVALID_ENUM), 0;
    const bool color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
    for (int i = 0; i < material_count(pname); ++i)
      params[i] = color ? color_to_int(v[i]) : static_cast<GLint>(std::lround(v[i]));
    return 0;
  });
}
