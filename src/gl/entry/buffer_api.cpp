// GL 1.5 buffer objects (GL 2.1 section 2.9) for the ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER
// targets. None of these commands is compiled into display lists.
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>

#include "gl/context.hpp"

using namespace softgl::gl;

namespace {

GLuint* binding(Context& c, GLenum target) {
  if (target == GL_ARRAY_BUFFER) return &c.array_buffer;
  if (target == GL_ELEMENT_ARRAY_BUFFER) return &c.element_array_buffer;
  return nullptr;
}

// The object bound to `target`, or null after reporting the error.
BufferObject* bound_buffer(Context& c, GLenum target) {
  GLuint* b = binding(c, target);
  if (b == nullptr) return c.error(GL_INVALID_ENUM), nullptr;
  if (*b == 0) return c.error(GL_INVALID_OPERATION), nullptr;
  return &c.buffers[*b];
}

bool is_usage(GLenum u) {
  return u == GL_STREAM_DRAW || u == GL_STREAM_READ || u == GL_STREAM_COPY || u == GL_STATIC_DRAW ||
         u == GL_STATIC_READ || u == GL_STATIC_COPY || u == GL_DYNAMIC_DRAW ||
         u == GL_DYNAMIC_READ || u == GL_DYNAMIC_COPY;
}

}  // namespace

void GLAPIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  call<kNotCompiled>([=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE);
    GLuint name = 1;
    for (GLsizei i = 0; i < n; ++i) {
      while (c.buffers.count(name) || c.generated_buffers.count(name)) ++name;
      c.generated_buffers.insert(name);
      buffers[i] = name;
    }
  });
}

void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  call<kNotCompiled>([=](Context& c) {
    if (n < 0) return c.error(GL_INVALID_VALUE);
    for (GLsizei i = 0; i < n; ++i) {
      const GLuint name = buffers[i];
      if (name == 0) continue;
      // Section 2.9: bindings to a deleted object revert to zero.
      for (GLuint* b : {&c.array_buffer, &c.element_array_buffer})
        if (*b == name) *b = 0;
      for (ClientArray* a : {&c.vertex_array, &c.normal_array, &c.color_array, &c.texcoord_array})
        if (a->buffer == name) a->buffer = 0, a->pointer = nullptr;
      c.buffers.erase(name);
      c.generated_buffers.erase(name);
    }
  });
}

GLboolean GLAPIENTRY glIsBuffer(GLuint buffer) {
  return query<GLboolean>(GL_FALSE, [=](Context& c) -> GLboolean {
    return buffer != 0 && c.buffers.count(buffer) ? GL_TRUE : GL_FALSE;
  });
}

// Binding a name for the first time creates the object (section 2.9).
void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  call<kNotCompiled>([=](Context& c) {
    GLuint* b = binding(c, target);
    if (b == nullptr) return c.error(GL_INVALID_ENUM);
    if (buffer != 0) c.buffers.try_emplace(buffer);
    *b = buffer;
  });
}

void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const GLvoid* data, GLenum usage) {
  call<kNotCompiled>([=](Context& c) {
    if (binding(c, target) == nullptr || !is_usage(usage)) return c.error(GL_INVALID_ENUM);
    if (size < 0) return c.error(GL_INVALID_VALUE);
    BufferObject* b = bound_buffer(c, target);
    if (b == nullptr) return;
    if (b->mapped) return c.error(GL_INVALID_OPERATION);
    b->forget_index_range();
    b->data.assign(static_cast<std::size_t>(size), std::byte{0});
    if (data != nullptr && size > 0)
      std::memcpy(b->data.data(), data, static_cast<std::size_t>(size));
    b->usage = usage;
  });
}

void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size,
                                const GLvoid* data) {
  call<kNotCompiled>([=](Context& c) {
    BufferObject* b = bound_buffer(c, target);
    if (b == nullptr) return;
    if (offset < 0 || size < 0 ||
        static_cast<std::size_t>(offset) + static_cast<std::size_t>(size) > b->data.size())
      return c.error(GL_INVALID_VALUE);
    if (b->mapped) return c.error(GL_INVALID_OPERATION);
    b->forget_index_range();
    if (size > 0) std::memcpy(b->data.data() + offset, data, static_cast<std::size_t>(size));
  });
}

void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid* data) {
  call<kNotCompiled>([=](Context& c) {
    BufferObject* b = bound_buffer(c, target);
    if (b == nullptr) return;
    if (offset < 0 || size < 0 ||
        static_cast<std::size_t>(offset) + static_cast<std::size_t>(size) > b->data.size())
      return c.error(GL_INVALID_VALUE);
    if (b->mapped) return c.error(GL_INVALID_OPERATION);
    if (size > 0) std::memcpy(data, b->data.data() + offset, static_cast<std::size_t>(size));
  });
}

void* GLAPIENTRY glMapBuffer(GLenum target, GLenum access) {
  return query<void*>(nullptr, [=](Context& c) -> void* {
    if (binding(c, target) == nullptr ||
        (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE))
      return c.error(GL_INVALID_ENUM), nullptr;
    BufferObject* b = bound_buffer(c, target);
    if (b == nullptr) return nullptr;
    if (b->mapped) return c.error(GL_INVALID_OPERATION), nullptr;
    b->mapped = true;
    b->access = access;
    b->forget_index_range();  // the program may write it while mapped
    return b->data.data();
  });
}

GLboolean GLAPIENTRY glUnmapBuffer(GLenum target) {
  return query<GLboolean>(GL_FALSE, [=](Context& c) -> GLboolean {
    BufferObject* b = bound_buffer(c, target);
    if (b == nullptr) return GL_FALSE;
    if (!b->mapped) return c.error(GL_INVALID_OPERATION), GL_FALSE;
    b->mapped = false;
    b->forget_index_range();
    return GL_TRUE;
  });
}

void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  query<int>(0, [=](Context& c) {
    if (binding(c, target) == nullptr) return c.error(GL_INVALID_ENUM), 0;
    BufferObject* b = bound_buffer(c, target);
    if (b == nullptr) return 0;
    switch (pname) {
      case GL_BUFFER_SIZE:
        *params = static_cast<GLint>(b->data.size());
        break;
      case GL_BUFFER_USAGE:
        *params = static_cast<GLint>(b->usage);
        break;
      case GL_BUFFER_ACCESS:
        *params = static_cast<GLint>(b->access);
        break;
      case GL_BUFFER_MAPPED:
        *params = b->mapped ? GL_TRUE : GL_FALSE;
        break;
      default:
        c.error(GL_INVALID_ENUM);
    }
    return 0;
  });
}
