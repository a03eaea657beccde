#pragma once
// GL's conversions of integer components to floats (GL 2.1 table 2.9): unsigned c maps to
// c / (2^b - 1), signed c to (2c + 1) / (2^b - 1). Used for colours and normals, never for
// positions or texture coordinates, which keep their integer values.
#include <GL/gl.h>

#include <algorithm>

#include <cstdint>

namespace softgl::gl {

inline float normalized(GLubyte c) {
  return static_cast<float>(c) / 255.0f;
}
inline float normalized(GLbyte c) {
  return (2.0f * static_cast<float>(c) + 1.0f) / 255.0f;
}
inline float normalized(GLushort c) {
  return static_cast<float>(c) / 65535.0f;
}
inline float normalized(GLshort c) {
  return (2.0f * static_cast<float>(c) + 1.0f) / 65535.0f;
}
inline float normalized(GLuint c) {
  return static_cast<float>(static_cast<double>(c) / 4294967295.0);
}
inline float normalized(GLint c) {
  return static_cast<float>((2.0 * static_cast<double>(c) + 1.0) / 4294967295.0);
}
inline float normalized(GLfloat c) {
  return c;
}
inline float normalized(GLdouble c) {
  return static_cast<float>(c);
}

// Reads component `i` of an array of GL `type`; `normalize` applies table 2.9.
// An enum passed through a float parameter (glFogf(GL_FOG_MODE, ...), glTexParameterf): the
// float converted only when it is an integer in GLenum's range, else 0, which is no enum any
// of these commands accepts (a direct conversion of -1.0f or 1e30f would be undefined).
inline GLenum enum_from_float(float v) {
  if (!(v >= 0.0f && v < 4294967296.0f) || v != static_cast<float>(static_cast<std::uint32_t>(v)))
    return 0;
  return static_cast<GLenum>(v);
}

// Colours returned as integers map [-1, 1] to the whole GLint range (section 6.1.2),
// truncated as Mesa does (the spec leaves the rounding open).
inline GLint color_to_int(float v) {
  if (!(v == v)) return 0;  // NaN (a material given as NaN): converting it would be undefined
  return static_cast<GLint>(std::clamp(static_cast<double>(v), -1.0, 1.0) * 2147483647.0);
}

float read_component(const void* base, GLenum type, int i, bool normalize);
// sizeof one component of `type`, 0 for a type this layer does not read.
int component_size(GLenum type);

}  // namespace softgl::gl
