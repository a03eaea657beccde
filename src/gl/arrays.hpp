#pragma once
#include <cstring>
// Vertex arrays (GL 2.1 section 2.8): the enabled client arrays read at the given element
// indices and converted to the float vertices of a VertexBatch. Disabled arrays take the
// current normal, colour and texture coordinates.
#include <optional>
#include <span>

#include "gl/context.hpp"

namespace softgl::gl {

// The attributes of one array element (glArrayElement); those whose array is disabled are empty.
struct ArrayVertex {
  std::optional<glm::vec4> position, color, texcoord;
  std::optional<glm::vec3> normal;
};

// False when an enabled array cannot supply element `index` (its buffer is gone or too small).
bool fetch_array_vertex(const Context& c, std::size_t index, ArrayVertex& out);

// How many elements the enabled arrays that live in buffer objects can supply (SIZE_MAX when
// none does: client memory is the program's to size). A draw reaching beyond draws nothing.
std::size_t elements_in_buffers(const Context& c);

// The vertices of `indices` in order, appended to `batch`; false as above.
bool gather_arrays(const Context& c, std::span<const std::size_t> indices, VertexBatch& batch);

// The vertices the array elements `elements` draw, in `batch` (cleared first): the elements
// from the smallest to the largest index once each, with batch.indices naming them in the
// order drawn, so that a vertex used by several primitives is fetched and processed once; or,
// when the indices are sparse (their range much larger than their count), each element in
// order without indices. False as above.
bool gather_elements(const Context& c, std::span<const std::size_t> elements, VertexBatch& batch);

// A draw of float arrays without copying them (the common case: GL_FLOAT arrays in client
// memory or buffer objects): the pipeline reads the arrays through views, from the smallest
// element to the largest, with indices relative to the smallest when they are not in order.
struct DirectArrays {
  VertexStream stream;         // views of the enabled arrays; current values for the others
  bool draws_nothing = false;  // an element beyond what a buffer object holds (section 2.9)
};

// True when every enabled array holds aligned floats and `elements` are dense (their range at
// most about twice their count): then `out` views the arrays, and `indices` (reused scratch)
// holds the elements relative to the smallest unless they are in order. False: gather them.
// `range`, where the caller knows them: the smallest and largest element (else found here).
// (ElementRange: gl/context.hpp, where buffer objects keep one.)
// The program's own element indices of type Index (glDrawElements' GL_UNSIGNED_BYTE, _SHORT,
// _INT), read as the unsigned integers they are whatever their alignment: a mesh's millions
// of indices go to direct_arrays without a widened copy.
template <class Index>
struct TypedIndices {
  const unsigned char* bytes = nullptr;
  std::size_t count = 0;
  std::size_t size() const { return count; }
  std::size_t operator[](std::size_t i) const {
    Index index;
    std::memcpy(&index, bytes + i * sizeof(Index), sizeof(Index));
    return index;
  }
};

// The smallest and largest of `indices` (at least one) and whether they are consecutive, in
// one pass in the index type; on x86 built for AVX2 too and picked at load time (GCC's
// target_clones): glDrawElements runs it on the GL thread before every draw.
ElementRange element_range(const TypedIndices<std::uint8_t>& indices);
ElementRange element_range(const TypedIndices<std::uint16_t>& indices);
ElementRange element_range(const TypedIndices<std::uint32_t>& indices);

// glDrawArrays' elements first, first + 1, ..., first + count - 1, never stored as a list.
struct ConsecutiveElements {
  std::size_t first = 0, count = 0;
  std::size_t size() const { return count; }
  std::size_t operator[](std::size_t i) const { return first + i; }
};

// For `Elements` std::span<const std::size_t>, TypedIndices<GLubyte, GLushort, GLuint> and
// ConsecutiveElements.
template <class Elements>
bool direct_arrays(const Context& c, const Elements& elements, std::vector<std::uint32_t>& indices,
                   DirectArrays& out, const ElementRange* range = nullptr);

// Sets the arrays glInterleavedArrays(format) describes (table 2.5); false for an unknown format.
bool set_interleaved_arrays(Context& c, GLenum format, GLsizei stride, const void* pointer);

}  // namespace softgl::gl
