// Primitive assembly for the ten glBegin modes (GL 2.1 section 2.6.1), with the provoking
// vertex of each primitive from GL 2.1 table 2.12 (gl-rules "Flat shading").
#include "assembly/assembly.hpp"

#include <algorithm>
#include <string>

#include "softgl/error.hpp"

namespace softgl::assembly {

namespace {

// Writes primitives one after another into `out`, mapping elements to vertex ids.
struct Emitter {
  std::span<const std::uint32_t> indices;
  Primitive* out;
  std::uint32_t largest = 0;  // the largest vertex id emitted

  std::uint32_t id(std::size_t element) const {
    return indices.empty() ? static_cast<std::uint32_t>(element) : indices[element];
  }
  void point(std::size_t a) {
    const std::uint32_t v = id(a);
    largest = std::max(largest, v);
    *out++ = {{v, 0, 0}, v, 1};
  }
  void line(std::size_t a, std::size_t b, std::size_t provoking) {
    const Primitive p{{id(a), id(b), 0}, id(provoking), 2};
    largest = std::max({largest, p.v[0], p.v[1], p.provoking});
    *out++ = p;
  }
  void triangle(std::size_t a, std::size_t b, std::size_t c, std::size_t provoking,
                std::uint8_t boundary_edges = 0b111) {
    const Primitive p{{id(a), id(b), id(c)}, id(provoking), 3, boundary_edges};
    largest = std::max({largest, p.v[0], p.v[1], p.v[2], p.provoking});
    *out++ = p;
  }
};

}  // namespace

std::size_t primitive_count(PrimitiveType type, std::size_t n) {
  switch (type) {
    case PrimitiveType::Points:
      return n;
    case PrimitiveType::Lines:
      return n / 2;
    case PrimitiveType::LineStrip:
      return n < 2 ? 0 : n - 1;
    case PrimitiveType::LineLoop:  // the strip's segments and the closing one
      return n < 2 ? 0 : n;
    case PrimitiveType::Triangles:
      return n / 3;
    case PrimitiveType::TriangleStrip:
    case PrimitiveType::TriangleFan:
    case PrimitiveType::Polygon:
      return n < 3 ? 0 : n - 2;
    case PrimitiveType::Quads:  // two triangles a quad
      return 2 * (n / 4);
    case PrimitiveType::QuadStrip:
      return n < 4 ? 0 : 2 * ((n - 2) / 2);
  }
  return 0;
}

std::size_t elements_used(PrimitiveType type, std::size_t n) {
  const std::size_t primitives = primitive_count(type, n);
  if (primitives == 0) return 0;
  switch (type) {
    case PrimitiveType::Lines:
      return 2 * primitives;
    case PrimitiveType::Triangles:
      return 3 * primitives;
    case PrimitiveType::Quads:  // four elements, two primitives a quad
      return 2 * primitives;
    case PrimitiveType::QuadStrip:  // q quads: 2q primitives of 2q + 2 elements
      return primitives + 2;
    default:  // points, line strips and loops, triangle strips and fans, polygons
      return n;
  }
}

std::uint32_t assemble_primitive_range(PrimitiveType type, std::size_t n,
                                       std::span<const std::uint32_t> indices, std::size_t first,
                                       std::size_t last, Primitive* out, QuadSplit quad_split) {
  Emitter emit{indices, out};
  switch (type) {
    case PrimitiveType::Points:
      for (std::size_t i = first; i < last; ++i) emit.point(i);
      break;
    case PrimitiveType::Lines:  // segment i: vertices 2i, 2i+1; provoking 2i+1
      for (std::size_t i = first; i < last; ++i) emit.line(2 * i, 2 * i + 1, 2 * i + 1);
      break;
    case PrimitiveType::LineStrip:  // segment i: vertices i, i+1; provoking i+1
    case PrimitiveType::LineLoop:
      for (std::size_t i = first; i < last; ++i) {
        // The closing segment of a loop runs from the last vertex to the first, which provokes.
        if (i + 1 == n) {
          emit.line(n - 1, 0, 0);
        } else {
          emit.line(i, i + 1, i + 1);
        }
      }
      break;
    case PrimitiveType::Triangles:  // triangle i: 3i, 3i+1, 3i+2; provoking 3i+2
      for (std::size_t i = first; i < last; ++i) {
        emit.triangle(3 * i, 3 * i + 1, 3 * i + 2, 3 * i + 2);
      }
      break;
    case PrimitiveType::TriangleStrip:
      // Triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i, so that every
      // triangle has the winding of the first; the provoking vertex is i+2 either way.
      for (std::size_t i = first; i < last; ++i) {
        if (i % 2 == 0) {
          emit.triangle(i, i + 1, i + 2, i + 2);
        } else {
          emit.triangle(i + 1, i, i + 2, i + 2);
        }
      }
      break;
    case PrimitiveType::TriangleFan:  // triangle i: 0, i+1, i+2; provoking i+2
      for (std::size_t i = first; i < last; ++i) emit.triangle(0, i + 1, i + 2, i + 2);
      break;
    case PrimitiveType::Quads:
      // Quad q is 4q..4q+3, provoking 4q+3, split along the diagonal `quad_split` names into
      // primitives 2q and 2q+1.
      for (std::size_t p = first; p < last; ++p) {
        const std::size_t i = 4 * (p / 2);
        const bool second = p % 2 == 1;
        if (quad_split == QuadSplit::AlongV0V2) {
          if (!second) emit.triangle(i, i + 1, i + 2, i + 3, 0b011);  // v2 -> v0: the diagonal
          if (second) emit.triangle(i, i + 2, i + 3, i + 3, 0b110);   // v0 -> v2: the diagonal
        } else {
          if (!second) emit.triangle(i, i + 1, i + 3, i + 3, 0b101);     // v1 -> v3
          if (second) emit.triangle(i + 1, i + 2, i + 3, i + 3, 0b011);  // v3 -> v1
        }
      }
      break;
    case PrimitiveType::QuadStrip:
      // Quad i has the corners 2i, 2i+1, 2i+3, 2i+2 in boundary order and is provoked by 2i+3.
      for (std::size_t p = first; p < last; ++p) {
        const std::size_t i = p / 2;
        const std::size_t v0 = 2 * i, v1 = 2 * i + 1, v2 = 2 * i + 3, v3 = 2 * i + 2;
        // The quad's boundary runs v0 v1 v2 v3; v0 -> v2 is the diagonal. Of the strip's
        // quads only the outline counts: the shared edges 2i+2 - 2i+3 are boundary edges too
        // (each quad of a strip is a polygon of its own in GL).
        if (p % 2 == 0) {
          emit.triangle(v0, v1, v2, v2, 0b011);
        } else {
          emit.triangle(v0, v2, v3, v2, 0b110);
        }
      }
      break;
    case PrimitiveType::Polygon:
      // A fan around vertex 0, which is the polygon's provoking vertex (the exception).
      for (std::size_t p = first; p < last; ++p) {
        const std::size_t i = p + 1;
        // Boundary edges of the fan triangle (0, i, i+1): i -> i+1 always; 0 -> i only for the
        // first triangle, i+1 -> 0 only for the last.
        const std::uint8_t edges =
            static_cast<std::uint8_t>(0b010 | (i == 1 ? 0b001 : 0) | (i + 2 == n ? 0b100 : 0));
        emit.triangle(0, i, i + 1, 0, edges);
      }
      break;
  }
  return emit.largest;
}

void assemble_primitives(PrimitiveType type, std::size_t n, std::span<const std::uint32_t> indices,
                         std::vector<Primitive>& out, QuadSplit quad_split) {
  const std::size_t first = out.size(), count = primitive_count(type, n);
  out.resize(first + count);
  assemble_primitive_range(type, n, indices, 0, count, out.data() + first, quad_split);
}

void check_indices(std::span<const std::uint32_t> indices, std::size_t from, std::size_t to,
                   std::size_t vertex_count) {
  for (std::size_t i = from; i < to; ++i) {
    if (indices[i] >= vertex_count) {
      throw Error("draw: index " + std::to_string(indices[i]) + " is out of range (" +
                  std::to_string(vertex_count) + " positions)");
    }
  }
}

}  // namespace softgl::assembly
