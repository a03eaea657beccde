#include "gl/arrays.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "gl/convert.hpp"

namespace softgl::gl {

const std::byte* Context::array_data(const ClientArray& a, std::size_t& available) const {
  if (a.buffer == 0) {
    available = SIZE_MAX;
    return static_cast<const std::byte*>(a.pointer);
  }
  const auto it = buffers.find(a.buffer);
  if (it == buffers.end()) return nullptr;
  const std::size_t offset = reinterpret_cast<std::uintptr_t>(a.pointer);
  if (offset > it->second.data.size()) return nullptr;
  available = it->second.data.size() - offset;
  return it->second.data.data() + offset;
}

namespace {

// Element `index` of array `a`, components normalised (colours, normals) or not.
bool fetch(const Context& c, const ClientArray& a, std::size_t index, bool normalize,
           glm::vec4& out) {
  std::size_t available = 0;
  const std::byte* base = c.array_data(a, available);
  if (base == nullptr) return false;
  const std::size_t element = static_cast<std::size_t>(a.size * component_size(a.type));
  const std::size_t stride = a.stride ? static_cast<std::size_t>(a.stride) : element;
  if (available != SIZE_MAX && (index * stride + element > available)) return false;
  out = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  for (int k = 0; k < a.size; ++k)
    out[k] = read_component(base + index * stride, a.type, k, normalize);
  return true;
}

}  // namespace

bool fetch_array_vertex(const Context& c, std::size_t index, ArrayVertex& out) {
  glm::vec4 v;
  if (c.normal_array.enabled) {
    if (!fetch(c, c.normal_array, index, true, v)) return false;
    out.normal = glm::vec3(v);
  }
  if (c.color_array.enabled) {
    if (!fetch(c, c.color_array, index, true, v)) return false;
    out.color = v;
  }
  if (c.texcoord_array.enabled) {
    if (!fetch(c, c.texcoord_array, index, false, v)) return false;
    out.texcoord = v;
  }
  if (c.vertex_array.enabled) {
    if (!fetch(c, c.vertex_array, index, false, v)) return false;
    out.position = v;
  }
  return true;
}

namespace {

// Appends the vertices of the array elements `element(0) ... element(count - 1)` to `batch`.
template <class Element>
bool gather(const Context& c, std::size_t count, Element&& element, VertexBatch& batch) {
  if (!c.vertex_array.enabled) return true;  // section 2.8: without positions nothing is drawn
  ArrayVertex v;
  for (std::size_t n = 0; n < count; ++n) {
    if (!fetch_array_vertex(c, element(n), v)) return false;
    batch.positions.push_back(*v.position);
    batch.normals.push_back(v.normal.value_or(c.current_normal));
    batch.colors.push_back(v.color.value_or(c.current_color));
    batch.texcoords.push_back(v.texcoord.value_or(c.current_texcoord));
  }
  return true;
}

// The elements first ... first + count - 1, without a list of them (a mesh's range can hold
// millions: a list would be allocated, and faulted in, every frame).
bool gather_range(const Context& c, std::size_t first, std::size_t count, VertexBatch& batch) {
  return gather(
      c, count, [first](std::size_t n) { return first + n; }, batch);
}

}  // namespace

bool gather_arrays(const Context& c, std::span<const std::size_t> indices, VertexBatch& batch) {
  return gather(
      c, indices.size(), [indices](std::size_t n) { return indices[n]; }, batch);
}

std::size_t elements_in_buffers(const Context& c) {
  std::size_t limit = SIZE_MAX;
  for (const ClientArray* a :
       {&c.vertex_array, &c.normal_array, &c.color_array, &c.texcoord_array}) {
    if (!a->enabled || a->buffer == 0) continue;
    std::size_t available = 0;
    if (c.array_data(*a, available) == nullptr) return 0;
    const std::size_t element = static_cast<std::size_t>(a->size * component_size(a->type));
    const std::size_t stride = a->stride ? static_cast<std::size_t>(a->stride) : element;
    limit = std::min(limit, available < element ? 0 : (available - element) / stride + 1);
  }
  return limit;
}

bool gather_elements(const Context& c, std::span<const std::size_t> elements, VertexBatch& batch) {
  batch.clear();
  if (elements.empty() || !c.vertex_array.enabled) return true;
  const auto [lo, hi] = std::minmax_element(elements.begin(), elements.end());
  const std::size_t range = *hi - *lo + 1;
  bool in_order = range == elements.size();
  for (std::size_t i = 0; in_order && i < elements.size(); ++i) in_order = elements[i] == *lo + i;
  if (in_order) return gather_range(c, *lo, range, batch);  // glDrawArrays: no indices needed
  if (range > 2 * elements.size() + 1024 || range > UINT32_MAX) {
    return gather_arrays(c, elements, batch);  // sparse: fetch only what is drawn
  }
  if (!gather_range(c, *lo, range, batch)) return false;
  batch.indices.reserve(elements.size());
  for (const std::size_t e : elements) batch.indices.push_back(static_cast<std::uint32_t>(e - *lo));
  return true;
}

namespace {

// A view of array `a` from element `first` on, `count` elements; false when it does not hold
// aligned floats (the others are converted by gather_* instead).
bool view_of(const Context& c, const ClientArray& a, std::size_t first, std::size_t count,
             AttributeArray& out) {
  if (a.type != GL_FLOAT) return false;
  std::size_t available = 0;
  const std::byte* base = c.array_data(a, available);
  const std::size_t element = static_cast<std::size_t>(a.size) * sizeof(float);
  const std::size_t stride = a.stride ? static_cast<std::size_t>(a.stride) : element;
  if (base == nullptr || stride % alignof(float) != 0 ||
      reinterpret_cast<std::uintptr_t>(base) % alignof(float) != 0) {
    return false;
  }
  out = {reinterpret_cast<const float*>(base + first * stride), a.size, stride, count};
  return true;
}

}  // namespace

template <class Elements>
bool direct_arrays(const Context& c, const Elements& elements, std::vector<std::uint32_t>& indices,
                   DirectArrays& out, const ElementRange* known_range) {
  out = DirectArrays{};
  out.stream.current_normal = c.current_normal;
  out.stream.current_color = c.current_color;
  out.stream.current_texcoord = c.current_texcoord;
  if (!c.vertex_array.enabled || elements.size() == 0) {
    out.draws_nothing = true;  // section 2.8: without positions nothing is drawn
    return true;
  }
  ElementRange found{SIZE_MAX, 0};
  if (known_range == nullptr) {
    for (std::size_t i = 0; i < elements.size(); ++i) {
      found.smallest = std::min(found.smallest, elements[i]);
      found.largest = std::max(found.largest, elements[i]);
    }
  }
  const ElementRange& bounds = known_range != nullptr ? *known_range : found;
  const std::size_t* lo = &bounds.smallest;
  const std::size_t* hi = &bounds.largest;
  const std::size_t range = *hi - *lo + 1;
  if (range > 2 * elements.size() + 1024 || range > UINT32_MAX) return false;  // sparse
  if (*hi >= elements_in_buffers(c)) {  // as gather_*: an element the buffers lack
    out.draws_nothing = true;
    return true;
  }
  VertexStream& s = out.stream;
  if (!view_of(c, c.vertex_array, *lo, range, s.positions)) return false;
  if (c.normal_array.enabled && !view_of(c, c.normal_array, *lo, range, s.normals)) return false;
  if (c.color_array.enabled && !view_of(c, c.color_array, *lo, range, s.colors)) return false;
  if (c.texcoord_array.enabled && !view_of(c, c.texcoord_array, *lo, range, s.texcoords)) {
    return false;
  }
  bool in_order = range == elements.size();
  if (!bounds.consecutive) {  // glDrawArrays' and ordered glDrawElements' are known
    for (std::size_t i = 0; in_order && i < elements.size(); ++i) in_order = elements[i] == *lo + i;
  }
  if (in_order) {
    indices.clear();
    s.vertex_count = range;
    return true;
  }
  if constexpr (std::is_same_v<Elements, TypedIndices<std::uint32_t>>) {
    // 32-bit indices from 0 on are the pipeline's own kind: it reads the program's (or the
    // buffer object's) indices themselves, no copy (12 MB a frame for a 1M-triangle mesh).
    if (*lo == 0 &&
        reinterpret_cast<std::uintptr_t>(elements.bytes) % alignof(std::uint32_t) == 0) {
      indices.clear();
      s.indices = std::span<const std::uint32_t>(
          reinterpret_cast<const std::uint32_t*>(elements.bytes), elements.size());
      return true;
    }
  }
  indices.resize(elements.size());  // not cleared first: no zero-fill of a same-sized list
  const std::size_t first = *lo;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    indices[i] = static_cast<std::uint32_t>(elements[i] - first);
  }
  s.indices = indices;
  return true;
}

namespace {

// Every index equal to the first plus its position in the index type, where that sum does not
// wrap (byte indices 250..255, 0..249 are consecutive modulo 256, not in order). All in the
// index type, so that the loop vectorises; inlined into each clone of element_range.
template <class Index>
[[gnu::always_inline]] inline ElementRange scan_element_range(const TypedIndices<Index>& typed) {
  const Index max_index = std::numeric_limits<Index>::max();
  Index smallest = max_index, largest = 0, mismatch = 0;
  const auto first = static_cast<Index>(typed[0]);
  Index expected = first;
  for (std::size_t i = 0; i < typed.size(); ++i) {
    const auto index = static_cast<Index>(typed[i]);
    smallest = std::min(smallest, index);
    largest = std::max(largest, index);
    mismatch |= static_cast<Index>(index ^ expected);
    ++expected;
  }
  return {smallest, largest, mismatch == 0 && typed.size() - 1 <= std::size_t{max_index} - first};
}

}  // namespace

// Baseline x86-64 has SSE2 only, which lacks unsigned 32-bit min and max: tiny_1m's 3M
// indices took 6 instructions each there.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SOFTGL_INDEX_SCAN_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SOFTGL_INDEX_SCAN_CLONES
#endif

SOFTGL_INDEX_SCAN_CLONES ElementRange element_range(const TypedIndices<std::uint8_t>& indices) {
  return scan_element_range(indices);
}
SOFTGL_INDEX_SCAN_CLONES ElementRange element_range(const TypedIndices<std::uint16_t>& indices) {
  return scan_element_range(indices);
}
SOFTGL_INDEX_SCAN_CLONES ElementRange element_range(const TypedIndices<std::uint32_t>& indices) {
  return scan_element_range(indices);
}

template bool direct_arrays(const Context&, const std::span<const std::size_t>&,
                            std::vector<std::uint32_t>&, DirectArrays&, const ElementRange*);
template bool direct_arrays(const Context&, const TypedIndices<GLubyte>&,
                            std::vector<std::uint32_t>&, DirectArrays&, const ElementRange*);
template bool direct_arrays(const Context&, const TypedIndices<GLushort>&,
                            std::vector<std::uint32_t>&, DirectArrays&, const ElementRange*);
template bool direct_arrays(const Context&, const TypedIndices<GLuint>&,
                            std::vector<std::uint32_t>&, DirectArrays&, const ElementRange*);
template bool direct_arrays(const Context&, const ConsecutiveElements&, std::vector<std::uint32_t>&,
                            DirectArrays&, const ElementRange*);

bool set_interleaved_arrays(Context& c, GLenum format, GLsizei stride, const void* pointer) {
  // Table 2.5: texcoord size, colour size and type, whether a normal, vertex size, and the
  // offsets pc, pn, pv and the packed size s, in bytes (f = 4, c = 4 bytes of colour).
  struct Layout {
    GLenum format;
    int st, sc;
    GLenum tc;
    bool normal;
    int sv, pc, pn, pv, s;
  };
  static constexpr Layout kLayouts[] = {
      {GL_V2F, 0, 0, 0, false, 2, 0, 0, 0, 8},
      {GL_V3F, 0, 0, 0, false, 3, 0, 0, 0, 12},
      {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, 4, 12},
      {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, 4, 16},
      {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3, 0, 0, 12, 24},
      {GL_N3F_V3F, 0, 0, 0, true, 3, 0, 0, 12, 24},
      {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3, 0, 16, 28, 40},
      {GL_T2F_V3F, 2, 0, 0, false, 3, 0, 0, 8, 20},
      {GL_T4F_V4F, 4, 0, 0, false, 4, 0, 0, 16, 32},
      {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3, 8, 0, 12, 24},
      {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3, 8, 0, 20, 32},
      {GL_T2F_N3F_V3F, 2, 0, 0, true, 3, 0, 8, 20, 32},
      {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3, 8, 24, 36, 48},
      {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4, 16, 32, 44, 60},
  };
  const Layout* layout = nullptr;
  for (const Layout& l : kLayouts)
    if (l.format == format) layout = &l;
  if (layout == nullptr) return false;
  const GLsizei s = stride ? stride : layout->s;
  // Integer arithmetic: with a buffer bound the pointer is an offset, possibly 0.
  const auto at = [&](int offset) {
    return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(pointer) +
                                         static_cast<std::uintptr_t>(offset));
  };
  const auto set = [&](ClientArray& a, bool on, int size, GLenum type, int offset) {
    a.enabled = on;
    if (!on) return;
    a = ClientArray{true, size, type, s, at(offset), c.array_buffer};
  };
  set(c.texcoord_array, layout->st > 0, layout->st, GL_FLOAT, 0);
  set(c.color_array, layout->sc > 0, layout->sc, layout->tc, layout->pc);
  set(c.normal_array, layout->normal, 3, GL_FLOAT, layout->pn);
  set(c.vertex_array, true, layout->sv, GL_FLOAT, layout->pv);
  return true;
}

}  // namespace softgl::gl
