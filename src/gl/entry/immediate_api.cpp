// glBegin/glEnd and the per-vertex commands allowed between them (GL 2.1 sections 2.6-2.7),
// plus glRect (section 2.10). Integer colours and normals are normalised by table 2.9.
#include <GL/gl.h>

#include "gl/context.hpp"
#include "gl/convert.hpp"

using namespace softgl::gl;
using softgl::PrimitiveType;

namespace {

constexpr unsigned kPerVertex = kCompiled | kInsideBeginEnd;

// glBegin and glDrawArrays/Elements cast the mode to PrimitiveType: the values must be GL's.
constexpr bool same_value(PrimitiveType type, GLenum mode) {
  return static_cast<GLenum>(type) == mode;
}
static_assert(same_value(PrimitiveType::Points, GL_POINTS) &&
              same_value(PrimitiveType::Lines, GL_LINES) &&
              same_value(PrimitiveType::LineLoop, GL_LINE_LOOP) &&
              same_value(PrimitiveType::LineStrip, GL_LINE_STRIP) &&
              same_value(PrimitiveType::Triangles, GL_TRIANGLES) &&
              same_value(PrimitiveType::TriangleStrip, GL_TRIANGLE_STRIP) &&
              same_value(PrimitiveType::TriangleFan, GL_TRIANGLE_FAN) &&
              same_value(PrimitiveType::Quads, GL_QUADS) &&
              same_value(PrimitiveType::QuadStrip, GL_QUAD_STRIP) &&
              same_value(PrimitiveType::Polygon, GL_POLYGON));

void vertex(float x, float y, float z, float w) {
  call<kPerVertex>([=](Context& c) {
    if (c.in_begin_end) c.emit_vertex({x, y, z, w});
    // Outside Begin/End a vertex does nothing (section 2.6.3 leaves it undefined).
  });
}
void color(float r, float g, float b, float a) {
  call<kPerVertex>([=](Context& c) { c.set_color({r, g, b, a}); });
}
void normal(float x, float y, float z) {
  call<kPerVertex>([=](Context& c) { c.current_normal = {x, y, z}; });
}
void texcoord(float s, float t, float r, float q) {
  call<kPerVertex>([=](Context& c) { c.current_texcoord = {s, t, r, q}; });
}
template <class T>
float f(T v) {
  return static_cast<float>(v);
}
template <class T>
float n(T v) {
  return normalized(v);
}

}  // namespace

void GLAPIENTRY glBegin(GLenum mode) {
  call<kCompiled | kInsideBeginEnd>([=](Context& c) {
    if (c.in_begin_end) return c.error(GL_INVALID_OPERATION);
    if (mode > GL_POLYGON) return c.error(GL_INVALID_ENUM);
    c.in_begin_end = true;
    c.begin_mode = static_cast<PrimitiveType>(mode);  // same order as GL_POINTS..GL_POLYGON
    c.immediate.clear();
  });
}

void GLAPIENTRY glEnd(void) {
  call<kCompiled | kInsideBeginEnd>([=](Context& c) {
    if (!c.in_begin_end) return c.error(GL_INVALID_OPERATION);
    c.in_begin_end = false;
    c.draw_batch(c.begin_mode, c.immediate);
    c.immediate.clear();
  });
}

// glVertex{234}{sifd}[v]
#define SOFTGL_VERTEX(S, T)                          \
  void GLAPIENTRY glVertex2##S(T x, T y) {           \
    vertex(f(x), f(y), 0.0f, 1.0f);                  \
  }                                                  \
  void GLAPIENTRY glVertex3##S(T x, T y, T z) {      \
    vertex(f(x), f(y), f(z), 1.0f);                  \
  }                                                  \
  void GLAPIENTRY glVertex4##S(T x, T y, T z, T w) { \
    vertex(f(x), f(y), f(z), f(w));                  \
  }                                                  \
  void GLAPIENTRY glVertex2##S##v(const T* v) {      \
    vertex(f(v[0]), f(v[1]), 0.0f, 1.0f);            \
  }                                                  \
  void GLAPIENTRY glVertex3##S##v(const T* v) {      \
    vertex(f(v[0]), f(v[1]), f(v[2]), 1.0f);         \
  }                                                  \
  void GLAPIENTRY glVertex4##S##v(const T* v) {      \
    vertex(f(v[0]), f(v[1]), f(v[2]), f(v[3]));      \
  }
SOFTGL_VERTEX(s, GLshort)
SOFTGL_VERTEX(i, GLint)
SOFTGL_VERTEX(f, GLfloat)
SOFTGL_VERTEX(d, GLdouble)

// glColor{34}{b,s,i,f,d,ub,us,ui}[v]
#define SOFTGL_COLOR(S, T)                          \
  void GLAPIENTRY glColor3##S(T r, T g, T b) {      \
    color(n(r), n(g), n(b), 1.0f);                  \
  }                                                 \
  void GLAPIENTRY glColor4##S(T r, T g, T b, T a) { \
    color(n(r), n(g), n(b), n(a));                  \
  }                                                 \
  void GLAPIENTRY glColor3##S##v(const T* v) {      \
    color(n(v[0]), n(v[1]), n(v[2]), 1.0f);         \
  }                                                 \
  void GLAPIENTRY glColor4##S##v(const T* v) {      \
    color(n(v[0]), n(v[1]), n(v[2]), n(v[3]));      \
  }
SOFTGL_COLOR(b, GLbyte)
SOFTGL_COLOR(s, GLshort)
SOFTGL_COLOR(i, GLint)
SOFTGL_COLOR(f, GLfloat)
SOFTGL_COLOR(d, GLdouble)
SOFTGL_COLOR(ub, GLubyte)
SOFTGL_COLOR(us, GLushort)
SOFTGL_COLOR(ui, GLuint)

// glNormal3{bsifd}[v]
#define SOFTGL_NORMAL(S, T)                     \
  void GLAPIENTRY glNormal3##S(T x, T y, T z) { \
    normal(n(x), n(y), n(z));                   \
  }                                             \
  void GLAPIENTRY glNormal3##S##v(const T* v) { \
    normal(n(v[0]), n(v[1]), n(v[2]));          \
  }
SOFTGL_NORMAL(b, GLbyte)
SOFTGL_NORMAL(s, GLshort)
SOFTGL_NORMAL(i, GLint)
SOFTGL_NORMAL(f, GLfloat)
SOFTGL_NORMAL(d, GLdouble)

// glTexCoord{1234}{sifd}[v]: kept as current state for the texturing issue.
#define SOFTGL_TEXCOORD(S, T)                          \
  void GLAPIENTRY glTexCoord1##S(T s) {                \
    texcoord(f(s), 0.0f, 0.0f, 1.0f);                  \
  }                                                    \
  void GLAPIENTRY glTexCoord2##S(T s, T t) {           \
    texcoord(f(s), f(t), 0.0f, 1.0f);                  \
  }                                                    \
  void GLAPIENTRY glTexCoord3##S(T s, T t, T r) {      \
    texcoord(f(s), f(t), f(r), 1.0f);                  \
  }                                                    \
  void GLAPIENTRY glTexCoord4##S(T s, T t, T r, T q) { \
    texcoord(f(s), f(t), f(r), f(q));                  \
  }                                                    \
  void GLAPIENTRY glTexCoord1##S##v(const T* v) {      \
    texcoord(f(v[0]), 0.0f, 0.0f, 1.0f);               \
  }                                                    \
  void GLAPIENTRY glTexCoord2##S##v(const T* v) {      \
    texcoord(f(v[0]), f(v[1]), 0.0f, 1.0f);            \
  }                                                    \
  void GLAPIENTRY glTexCoord3##S##v(const T* v) {      \
    texcoord(f(v[0]), f(v[1]), f(v[2]), 1.0f);         \
  }                                                    \
  void GLAPIENTRY glTexCoord4##S##v(const T* v) {      \
    texcoord(f(v[0]), f(v[1]), f(v[2]), f(v[3]));      \
  }
SOFTGL_TEXCOORD(s, GLshort)
SOFTGL_TEXCOORD(i, GLint)
SOFTGL_TEXCOORD(f, GLfloat)
SOFTGL_TEXCOORD(d, GLdouble)

// glRect (section 2.10): exactly Begin(POLYGON) with the four corners counter-clockwise.
namespace {
void rect(float x1, float y1, float x2, float y2) {
  call<kCompiled>([=](Context& c) {
    VertexBatch batch;
    for (const glm::vec2 p : {glm::vec2(x1, y1), {x2, y1}, {x2, y2}, {x1, y2}}) {
      batch.positions.emplace_back(p, 0.0f, 1.0f);
      batch.normals.push_back(c.current_normal);
      batch.colors.push_back(c.current_color);
      batch.texcoords.push_back(c.current_texcoord);
    }
    c.draw_batch(PrimitiveType::Polygon, batch);
  });
}
}  // namespace
#define SOFTGL_RECT(S, T)                                \
  void GLAPIENTRY glRect##S(T x1, T y1, T x2, T y2) {    \
    rect(f(x1), f(y1), f(x2), f(y2));                    \
  }                                                      \
  void GLAPIENTRY glRect##S##v(const T* a, const T* b) { \
    rect(f(a[0]), f(a[1]), f(b[0]), f(b[1]));            \
  }
SOFTGL_RECT(s, GLshort)
SOFTGL_RECT(i, GLint)
SOFTGL_RECT(f, GLfloat)
SOFTGL_RECT(d, GLdouble)
