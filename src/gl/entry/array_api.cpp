// Client vertex arrays and the draws that read them (GL 2.1 section 2.8). Drawing commands
// read the arrays when they are called, also while a display list is compiled (section 5.4):
// the list keeps the vertices, not the pointers.
#include <GL/gl.h>

#include <cstring>
#include <limits>
#include <memory>
#include <numeric>

#include "gl/arrays.hpp"
#include "gl/context.hpp"
#include "gl/convert.hpp"

using namespace softgl::gl;
using softgl::PrimitiveType;

namespace {

bool one_of(GLenum v, std::initializer_list<GLenum> set) {
  for (GLenum s : set)
    if (s == v) return true;
  return false;
}

void set_pointer(ClientArray Context::*array, GLint size, GLenum type, GLsizei stride,
                 const void* pointer, bool size_ok, bool type_ok) {
  call<kNotCompiled>([=](Context& c) {
    if (!size_ok || stride < 0) return c.error(GL_INVALID_VALUE);
    if (!type_ok) return c.error(GL_INVALID_ENUM);
    ClientArray& a = c.*array;
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointer = pointer;
    a.buffer = c.array_buffer;  // section 2.9.1: the binding in effect when the pointer is set
  });
}

ClientArray* client_array(Context& c, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &c.vertex_array;
    case GL_NORMAL_ARRAY:
      return &c.normal_array;
    case GL_COLOR_ARRAY:
      return &c.color_array;
    case GL_TEXTURE_COORD_ARRAY:
      return &c.texcoord_array;
    default:
      return nullptr;
  }
}

void set_client_state(GLenum array, bool on) {
  call<kNotCompiled>([=](Context& c) {
    ClientArray* a = client_array(c, array);
    if (a == nullptr) return c.error(GL_INVALID_ENUM);
    a->enabled = on;
  });
}

// Section 2.9.3: drawing from a buffer object that is mapped is GL_INVALID_OPERATION.
bool reads_mapped_buffer(const Context& c) {
  const auto mapped = [&](GLuint name) {
    const auto it = c.buffers.find(name);
    return name != 0 && it != c.buffers.end() && it->second.mapped;
  };
  for (const ClientArray* a : {&c.vertex_array, &c.normal_array, &c.color_array, &c.texcoord_array})
    if (a->enabled && mapped(a->buffer)) return true;
  return mapped(c.element_array_buffer);
}

// The elements as a list of size_t, for gather_elements: the list itself, or the program's
// indices widened into the context's scratch list.
std::span<const std::size_t> element_list(Context&, std::span<const std::size_t> list) {
  return list;
}
std::span<const std::size_t> element_list(Context& c, const ConsecutiveElements& elements) {
  std::vector<std::size_t>& list = c.element_scratch;
  list.resize(elements.size());
  std::iota(list.begin(), list.end(), elements.first);
  return list;
}
template <class Index>
std::span<const std::size_t> element_list(Context& c, const TypedIndices<Index>& indices) {
  std::vector<std::size_t>& list = c.element_scratch;
  list.resize(indices.size());  // not cleared first: no zero-fill of a same-sized list
  for (std::size_t i = 0; i < list.size(); ++i) list[i] = indices[i];
  return list;
}

// Reads `elements` from the arrays now and draws them when the command executes.
template <class Elements>
void draw_elements_now(Context& c, GLenum error, GLenum mode, const Elements& elements,
                       const ElementRange* range = nullptr) {
  if (error == GL_NO_ERROR && reads_mapped_buffer(c)) error = GL_INVALID_OPERATION;
  // Drawn at once (not into a display list) from float arrays: the pipeline reads the arrays
  // themselves (direct_arrays), nothing is copied.
  if (error == GL_NO_ERROR && c.compiling_list == 0 && !c.in_begin_end) {
    DirectArrays direct;
    if (direct_arrays(c, elements, c.direct_indices, direct, range)) {
      call<kCompiled>([&](Context& ctx) {
        if (!direct.draws_nothing) ctx.draw_stream(static_cast<PrimitiveType>(mode), direct.stream);
      });
      return;
    }
  }
  // A draw recorded into a display list keeps its vertices (section 5.4: arrays are read at
  // compile time); one executed at once reuses the context's batch, so that drawing a mesh
  // every frame allocates nothing once warm.
  std::shared_ptr<VertexBatch> recorded;
  if (c.compiling_list != 0) recorded = std::make_shared<VertexBatch>();
  VertexBatch& batch = recorded ? *recorded : c.array_batch;
  if (error != GL_NO_ERROR || !gather_elements(c, element_list(c, elements), batch)) batch.clear();
  call<kCompiled>([=](Context& ctx) {
    if (error != GL_NO_ERROR) return ctx.error(error);
    ctx.draw_batch(static_cast<PrimitiveType>(mode), recorded ? *recorded : ctx.array_batch);
  });
}

}  // namespace

void GLAPIENTRY glEnableClientState(GLenum array) {
  set_client_state(array, true);
}
void GLAPIENTRY glDisableClientState(GLenum array) {
  set_client_state(array, false);
}

void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(&Context::vertex_array, size, type, stride, ptr, size >= 2 && size <= 4,
              one_of(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(&Context::normal_array, 3, type, stride, ptr, true,
              one_of(type, {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(&Context::color_array, size, type, stride, ptr, size == 3 || size == 4,
              one_of(type, {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                            GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE}));
}

void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(&Context::texcoord_array, size, type, stride, ptr, size >= 1 && size <= 4,
              one_of(type, {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}));
}

void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  call<kNotCompiled>([=](Context& c) {
    if (stride < 0) return c.error(GL_INVALID_VALUE);
    if (!set_interleaved_arrays(c, format, stride, pointer)) c.error(GL_INVALID_ENUM);
  });
}

// The error checks follow Mesa's order (count, then mode), which the spec leaves open.
void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* c = current_context();
  if (c == nullptr) return;
  GLenum error = GL_NO_ERROR;
  if (first < 0 || count < 0)
    error = GL_INVALID_VALUE;
  else if (mode > GL_POLYGON)
    error = GL_INVALID_ENUM;
  // Without the vertex array nothing is drawn (section 2.8), and elements beyond what the
  // arrays' buffer objects hold draw nothing: both checked first, so a count of two billion
  // costs nothing. The elements are consecutive: no list of them is made (ConsecutiveElements)
  // unless they must be gathered.
  const bool fits =
      error == GL_NO_ERROR && c->vertex_array.enabled &&
      static_cast<std::size_t>(first) + static_cast<std::size_t>(count) <= elements_in_buffers(*c);
  const ConsecutiveElements elements{static_cast<std::size_t>(first < 0 ? 0 : first),
                                     fits ? static_cast<std::size_t>(count) : 0};
  const ElementRange range{elements.first, elements.first + elements.count - 1, true};
  draw_elements_now(*c, error, mode, elements, elements.count != 0 ? &range : nullptr);
}

namespace {

// glDrawElements and glDrawRangeElements; `error` is what the caller found already.
void draw_elements(GLenum error, GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  Context* c = current_context();
  if (c == nullptr) return;
  if (error == GL_NO_ERROR && count < 0)
    error = GL_INVALID_VALUE;
  else if (mode > GL_POLYGON)
    error = GL_INVALID_ENUM;
  else if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    error = GL_INVALID_ENUM;
  if (error == GL_NO_ERROR) {
    // Section 2.9.2: with an element array buffer bound, `indices` is an offset into it.
    const void* base = indices;
    std::size_t available = SIZE_MAX;
    BufferObject* element_buffer = nullptr;
    const std::size_t offset = reinterpret_cast<std::uintptr_t>(indices);
    if (c->element_array_buffer != 0) {
      BufferObject& b = c->buffers[c->element_array_buffer];
      element_buffer = &b;
      available = offset <= b.data.size() ? b.data.size() - offset : 0;
      base = b.data.data() + std::min(offset, b.data.size());
    }
    const std::size_t size = static_cast<std::size_t>(component_size(type));
    if (static_cast<std::size_t>(count) * size <= available) {
      // One loop per index type (the element list of a large mesh is millions long), over
      // the program's own indices: their range here, then direct_arrays (or the fallback's
      // list) reads them again, with no widened copy in between.
      const auto draw_typed = [&]<class Index>(Index) {
        const TypedIndices<Index> typed{static_cast<const unsigned char*>(base),
                                        static_cast<std::size_t>(count)};
        // Their range, and whether they are consecutive (a draw of the mesh's vertices in
        // order, which direct_arrays then need not check), in one vectorised pass.
        // A buffer object's indices are scanned once until their data changes
        // (BufferObject::index_scan); the program's own memory every draw.
        if (typed.size() == 0) return draw_elements_now(*c, error, mode, typed);
        if (element_buffer == nullptr) {
          const ElementRange range = element_range(typed);
          return draw_elements_now(*c, error, mode, typed, &range);
        }
        BufferObject::IndexScan& kept = element_buffer->index_scan;
        if (kept.index_size != sizeof(Index) || kept.offset != offset ||
            kept.count != typed.size()) {
          kept = {offset, typed.size(), sizeof(Index), element_range(typed)};
        }
        const ElementRange range = kept.range;
        draw_elements_now(*c, error, mode, typed, &range);
      };
      if (type == GL_UNSIGNED_BYTE) return draw_typed(GLubyte{});
      if (type == GL_UNSIGNED_SHORT) return draw_typed(GLushort{});
      return draw_typed(GLuint{});
    }
  }
  draw_elements_now(*c, error, mode, std::span<const std::size_t>());
}

}  // namespace

void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  draw_elements(GL_NO_ERROR, mode, count, type, indices);
}

// GL 1.2 (section 2.8): glDrawElements with a promise that every index is in [start, end],
// which only speeds implementations up; it draws the same.
void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                    GLenum type, const GLvoid* indices) {
  draw_elements(end < start ? GL_INVALID_VALUE : GL_NO_ERROR, mode, count, type, indices);
}

void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
  query<int>(0, [=](Context& c) {
    switch (pname) {
      case GL_VERTEX_ARRAY_POINTER:
        *params = const_cast<void*>(c.vertex_array.pointer);
        break;
      case GL_NORMAL_ARRAY_POINTER:
        *params = const_cast<void*>(c.normal_array.pointer);
        break;
      case GL_COLOR_ARRAY_POINTER:
        *params = const_cast<void*>(c.color_array.pointer);
        break;
      case GL_TEXTURE_COORD_ARRAY_POINTER:
        *params = const_cast<void*>(c.texcoord_array.pointer);
        break;
      default:
        c.error(GL_INVALID_ENUM);
    }
    return 0;
  });
}

// Section 2.8: the element's attributes as if given by glNormal, glColor, glTexCoord and
// finally glVertex (which only makes a vertex between glBegin and glEnd).
void GLAPIENTRY glArrayElement(GLint i) {
  Context* c = current_context();
  if (c == nullptr) return;
  ArrayVertex v;
  if (i < 0 || !fetch_array_vertex(*c, static_cast<std::size_t>(i), v)) v = ArrayVertex{};
  call<kCompiled | kInsideBeginEnd>([=](Context& ctx) {
    if (v.normal) ctx.current_normal = *v.normal;
    if (v.color) ctx.set_color(*v.color);
    if (v.texcoord) ctx.current_texcoord = *v.texcoord;
    if (v.position && ctx.in_begin_end) ctx.emit_vertex(*v.position);
  });
}
