// Matrix commands (GL 2.1 section 2.11.2). Matrices are kept in float, as GL state is; the
// double forms convert on entry.
#include <GL/gl.h>

#include "gl/context.hpp"

using namespace softgl::gl;

namespace {

glm::mat4 from_array(const auto* m) {
  glm::mat4 out;
  for (int i = 0; i < 16; ++i) out[i / 4][i % 4] = static_cast<float>(m[i]);  // column-major
  return out;
}

// glLoadTransposeMatrix / glMultTransposeMatrix (GL 2.1 section 2.11.2): the array is row-major.
glm::mat4 from_transposed_array(const auto* m) {
  return glm::transpose(from_array(m));
}

void multiply(const glm::mat4& m) {
  call<kCompiled>([=](Context& c) { c.matrices.multiply(m); });
}

void load(const glm::mat4& m) {
  call<kCompiled>([=](Context& c) { c.matrices.top() = m; });
}

glm::mat4 translation(float x, float y, float z) {
  glm::mat4 m(1.0f);
  m[3] = {x, y, z, 1.0f};
  return m;
}

glm::mat4 scaling(float x, float y, float z) {
  glm::mat4 m(1.0f);
  m[0][0] = x, m[1][1] = y, m[2][2] = z;
  return m;
}

}  // namespace

void GLAPIENTRY glMatrixMode(GLenum mode) {
  call<kCompiled>([=](Context& c) {
    if (!c.matrices.set_mode(mode)) c.error(GL_INVALID_ENUM);
  });
}

void GLAPIENTRY glLoadIdentity(void) {
  load(glm::mat4(1.0f));
}
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  load(from_array(m));
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  load(from_array(m));
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  multiply(from_array(m));
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  multiply(from_array(m));
}

void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) {
  load(from_transposed_array(m));
}
void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) {
  load(from_transposed_array(m));
}
void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) {
  multiply(from_transposed_array(m));
}
void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) {
  multiply(from_transposed_array(m));
}

// glClipPlane (GL 2.1 section 2.12): the plane is given in object coordinates and kept in eye
// coordinates, (p1 p2 p3 p4) M^-1 with M the modelview matrix at the call.
void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  const glm::vec4 object(static_cast<float>(equation[0]), static_cast<float>(equation[1]),
                         static_cast<float>(equation[2]), static_cast<float>(equation[3]));
  call<kCompiled>([=](Context& c) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes)
      return c.error(GL_INVALID_ENUM);
    const glm::mat4 inverse = glm::inverse(c.matrices.top(GL_MODELVIEW));
    c.clip_planes[plane - GL_CLIP_PLANE0] = object * inverse;  // a row vector times M^-1
  });
}

void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  query<int>(0, [=](Context& c) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes)
      return c.error(GL_INVALID_ENUM), 0;
    const glm::vec4& p = c.clip_planes[plane - GL_CLIP_PLANE0];
    for (int i = 0; i < 4; ++i) equation[i] = p[i];
    return 0;
  });
}

void GLAPIENTRY glPushMatrix(void) {
  call<kCompiled>([](Context& c) {
    if (!c.matrices.push()) c.error(GL_STACK_OVERFLOW);
  });
}

void GLAPIENTRY glPopMatrix(void) {
  call<kCompiled>([](Context& c) {
    if (!c.matrices.pop()) c.error(GL_STACK_UNDERFLOW);
  });
}

void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  multiply(translation(x, y, z));
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  multiply(translation(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  multiply(scaling(x, y, z));
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  multiply(scaling(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}
void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  multiply(rotation_matrix(angle, x, y, z));
}
void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  multiply(rotation_matrix(static_cast<float>(angle), static_cast<float>(x), static_cast<float>(y),
                           static_cast<float>(z)));
}

void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  call<kCompiled>([=](Context& c) {
    if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) return c.error(GL_INVALID_VALUE);
    c.matrices.multiply(frustum_matrix(l, r, b, t, n, f));
  });
}

void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  call<kCompiled>([=](Context& c) {
    if (l == r || b == t || n == f) return c.error(GL_INVALID_VALUE);
    c.matrices.multiply(ortho_matrix(l, r, b, t, n, f));
  });
}
