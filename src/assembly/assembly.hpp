#pragma once
// Primitive assembly (course text slide 4, "primitives are defined"): turns the vertex order
// of a draw into points, lines and triangles, each with its provoking vertex (GL 2.1 section
// 2.6.1 and table 2.12; gl-rules "Flat shading").
#include <cstdint>
#include <span>
#include <vector>

#include "softgl/draw.hpp"

namespace softgl::assembly {

struct Primitive {
  std::uint32_t v[3] = {0, 0, 0};  // vertex ids (after the index buffer); count of them used
  std::uint32_t provoking = 0;     // vertex id whose colour flat shading uses
  std::uint8_t count = 0;          // 1 point, 2 line, 3 triangle
  // Bit i set: the edge v[i] -> v[i+1 mod 3] lies on the boundary of the primitive the program
  // drew (GL's edge flags, GL 2.1 section 2.6.2). The diagonals that split quads and polygons
  // into triangles are not boundary edges; glPolygonMode(GL_LINE / GL_POINT) draws only
  // boundary edges and the vertices that start them.
  std::uint8_t boundary_edges = 0b111;
};

// Which diagonal splits a GL_QUADS quad v0 v1 v2 v3 into two triangles (GL leaves it to the
// implementation, GL 2.1 section 2.6.1). Mesa's llvmpipe, measured (tests/gl/programs/
// clipped_quad.c, quad_split.c): a draw none of whose vertices leaves the view volume is split
// along v0-v2, as (v0 v1 v2) (v0 v2 v3); a draw that needs clipping goes through Mesa's draw
// pipeline, which splits every quad of it along v1-v3, as (v0 v1 v3) (v1 v2 v3). Either way
// v3 provokes both halves. Quad strips are split along the same diagonal in both cases.
enum class QuadSplit { AlongV0V2, AlongV1V3 };

// Appends the primitives of one draw to `out`. `indices` maps element i of the draw to a
// vertex id (empty: element i is vertex i); `element_count` is the number of elements.
// Triangle strips alternate the order of odd triangles so that every triangle keeps the
// strip's winding; quads are split as `quad_split` says and quad strips along their v0-v2
// diagonal (as llvmpipe does); polygons become a fan around their first vertex, which is also their
// provoking vertex. Incomplete trailing primitives are dropped, as GL drops them.
void assemble_primitives(PrimitiveType type, std::size_t element_count,
                         std::span<const std::uint32_t> indices, std::vector<Primitive>& out,
                         QuadSplit quad_split = QuadSplit::AlongV0V2);

// How many primitives assemble_primitives makes of `element_count` elements.
std::size_t primitive_count(PrimitiveType type, std::size_t element_count);

// How many of the first elements those primitives use: the rest, an incomplete trailing
// primitive, is dropped.
std::size_t elements_used(PrimitiveType type, std::size_t element_count);

// Primitives [first, last) of what assemble_primitives makes (last <= primitive_count), into
// out[0, last - first): each primitive follows from its number alone, so that threads can
// assemble parts of one draw. Returns the largest vertex id of those primitives (0 for none):
// the draw checks its indices against its vertices with it, in the pass that reads them.
std::uint32_t assemble_primitive_range(PrimitiveType type, std::size_t element_count,
                                       std::span<const std::uint32_t> indices, std::size_t first,
                                       std::size_t last, Primitive* out,
                                       QuadSplit quad_split = QuadSplit::AlongV0V2);

// The primitives of one draw, each made from its number when asked (assemble_primitive_range),
// never stored: the tiled draw assembles a batch of them where it bins them, and one again in
// a tile that draws it the general way, instead of an array of them written by one pass and
// read back by the next (20 bytes a triangle; a 1M-triangle mesh's assembly pass scaled worst
// of the passes).
struct PrimitiveSource {
  PrimitiveType type = PrimitiveType::Triangles;
  std::size_t element_count = 0;
  std::span<const std::uint32_t> indices;  // empty: element i is vertex i
  QuadSplit quad_split = QuadSplit::AlongV0V2;

  std::size_t count() const { return primitive_count(type, element_count); }
  // Primitives [first, last) into out[0 ..]; their largest vertex id.
  std::uint32_t assemble(std::size_t first, std::size_t last, Primitive* out) const {
    return assemble_primitive_range(type, element_count, indices, first, last, out, quad_split);
  }
  Primitive at(std::size_t i) const {
    Primitive p;
    assemble(i, i + 1, &p);
    return p;
  }
};

// Throws softgl::Error naming the first of indices[from, to) that is not below
// `vertex_count` ("draw: index N is out of range (M positions)"), if there is one.
void check_indices(std::span<const std::uint32_t> indices, std::size_t from, std::size_t to,
                   std::size_t vertex_count);

}  // namespace softgl::assembly
