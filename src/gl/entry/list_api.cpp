// Display lists (GL 2.1 section 5.4): commands are recorded as closures over their arguments
// (gl/context.hpp's call<kCompiled>) and replayed by glCallList. glCallList and glCallLists
// are themselves compiled, and allowed between glBegin and glEnd.
#include <GL/gl.h>

#include <cstring>

#include "gl/context.hpp"

using namespace softgl::gl;

namespace {

constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING

void execute_list(Context& c, GLuint name) {
  const auto it = c.lists.find(name);
  if (it == c.lists.end() || c.list_nesting >= kMaxListNesting) return;
  ++c.list_nesting;
  // Copy: a list may delete or redefine itself (glDeleteLists is not compiled, but glNewList
  // inside glCallList of a COMPILE_AND_EXECUTE list is) while it runs.
  const DisplayList list = it->second;
  for (const Command& command : list) command(c);
  --c.list_nesting;
}

// Element i of glCallLists' array of `type` (table 5.1), or false for an unknown type.
bool list_offset(const void* lists, GLenum type, GLsizei i, GLuint& out) {
  const auto* b = static_cast<const GLubyte*>(lists);
  const std::size_t k = static_cast<std::size_t>(i);
  switch (type) {
    case GL_BYTE:
      out = static_cast<GLuint>(static_cast<GLint>(reinterpret_cast<const GLbyte*>(b)[k]));
      return true;
    case GL_UNSIGNED_BYTE:
      out = b[k];
      return true;
    case GL_SHORT: {
      GLshort s;
      std::memcpy(&s, b + 2 * k, 2);
      out = static_cast<GLuint>(static_cast<GLint>(s));
      return true;
    }
    case GL_UNSIGNED_SHORT: {
      GLushort s;
      std::memcpy(&s, b + 2 * k, 2);
      out = s;
      return true;
    }
    case GL_INT: {
      GLint s;
      std::memcpy(&s, b + 4 * k, 4);
      out = static_cast<GLuint>(s);
      return true;
    }
    case GL_UNSIGNED_INT:
      std::memcpy(&out, b + 4 * k, 4);
      return true;
    case GL_FLOAT: {
      GLfloat f;
      std::memcpy(&f, b + 4 * k, 4);
      // A float that is not an integer GLint names no list (converting it would be undefined
      // behaviour); list 0 never exists, but the list base is added, so use the offset that
      // wraps to a name past every list a program can make.
      if (!(f >= -2147483648.0f && f < 2147483648.0f)) {
        out = 0x80000000u;
        return true;
      }
      out = static_cast<GLuint>(static_cast<GLint>(f));
      return true;
    }
    case GL_2_BYTES:
      out = static_cast<GLuint>(b[2 * k] << 8 | b[2 * k + 1]);
      return true;
    case GL_3_BYTES:
      out = static_cast<GLuint>(b[3 * k] << 16 | b[3 * k + 1] << 8 | b[3 * k + 2]);
      return true;
    case GL_4_BYTES:
      out = static_cast<GLuint>(b[4 * k]) << 24 | static_cast<GLuint>(b[4 * k + 1]) << 16 |
            static_cast<GLuint>(b[4 * k + 2]) << 8 | b[4 * k + 3];
      return true;
    default:
      return false;
  }
}

}  // namespace

GLuint GLAPIENTRY glGenLists(GLsizei range) {
  return query<GLuint>(0, [=](Context& c) -> GLuint {
    if (range < 0) return c.error(GL_INVALID_VALUE), 0u;
    if (range == 0) return 0u;
    // The first run of `range` unused names; an empty list marks each as used.
    GLuint first = 1;
    for (GLuint n = 1; n - first < static_cast<GLuint>(range); ++n)
      if (c.lists.count(n)) first = n + 1;
    for (GLuint n = first; n < first + static_cast<GLuint>(range); ++n) c.lists[n];
    return first;
  });
}

void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  call<kNotCompiled>([=](Context& c) {
    if (list == 0) return c.error(GL_INVALID_VALUE);
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c.error(GL_INVALID_ENUM);
    if (c.compiling_list != 0) return c.error(GL_INVALID_OPERATION);
    c.compiling_list = list;
    c.compile_mode = mode;
    c.compiling.clear();
  });
}

// The list replaces any old one of that name only now (section 5.4).
void GLAPIENTRY glEndList(void) {
  call<kNotCompiled>([](Context& c) {
    if (c.compiling_list == 0) return c.error(GL_INVALID_OPERATION);
    c.lists[c.compiling_list] = std::move(c.compiling);
    c.compiling.clear();
    c.compiling_list = 0;
  });
}

void GLAPIENTRY glCallList(GLuint list) {
  call<kCompiled | kInsideBeginEnd>([=](Context& c) { execute_list(c, list); });
}

void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  Context* c = current_context();
  if (c == nullptr) return;
  // The names are read now, also when the call itself is compiled.
  std::vector<GLuint> names;
  GLenum error = n < 0 ? GL_INVALID_VALUE : GL_NO_ERROR;
  GLuint probe = 0;
  if (error == GL_NO_ERROR && !list_offset("\0\0\0\0", type, 0, probe)) error = GL_INVALID_ENUM;
  for (GLsizei i = 0; error == GL_NO_ERROR && i < n; ++i) {
    list_offset(lists, type, i, probe);
    names.push_back(probe);
  }
  call<kCompiled | kInsideBeginEnd>([=](Context& ctx) {
    if (error != GL_NO_ERROR) return ctx.error(error);
    for (const GLuint offset : names) execute_list(ctx, ctx.list_base + offset);
  });
}

void GLAPIENTRY glListBase(GLuint base) {
  call<kCompiled>([=](Context& c) { c.list_base = base; });
}

void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  call<kNotCompiled>([=](Context& c) {
    if (range < 0) return c.error(GL_INVALID_VALUE);
    // Only the lists that exist are visited: a range of two billion names costs nothing.
    const std::uint64_t end = static_cast<std::uint64_t>(list) + static_cast<std::uint64_t>(range);
    c.lists.erase(c.lists.lower_bound(list),
                  end > UINT32_MAX ? c.lists.end() : c.lists.lower_bound(static_cast<GLuint>(end)));
  });
}

GLboolean GLAPIENTRY glIsList(GLuint list) {
  return query<GLboolean>(
      GL_FALSE, [=](Context& c) -> GLboolean { return c.lists.count(list) ? GL_TRUE : GL_FALSE; });
}
