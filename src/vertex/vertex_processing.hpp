#pragma once
// Vertex processing (course text slide 4): object coordinates to clip coordinates, normals to
// eye space, and per-vertex lighting for flat and Gouraud shading (GL 2.1 sections 2.11-2.14).
#include <vector>

#include "core/vertex.hpp"
#include "shade/lighting_constants.hpp"
#include "softgl/draw.hpp"

namespace softgl::vertex {

struct VertexTransforms {
  glm::mat4 modelview{1.0f};
  glm::mat4 modelview_projection{1.0f};
  // The inverse transpose of the modelview's upper 3x3 (GL 2.1 section 2.11.3): it keeps
  // normals perpendicular to surfaces under non-uniform scaling.
  glm::mat3 normal_matrix{1.0f};
};

VertexTransforms make_transforms(const DrawState& state);

// Transforms vertex `index` of `stream` and computes its varyings.
ClipVertex process_vertex(const DrawState& state, const VertexTransforms& transforms,
                          const VertexStream& stream, std::size_t index);

// Processes vertices 0..count-1 of `stream` into `out` (resized to count).
void process_vertices(const DrawState& state, const VertexStream& stream, std::size_t count,
                      std::vector<ClipVertex>& out);

// One draw's vertex processing, decided once: the transforms, and whether the SIMD loop
// (vertex_lanes.hpp) covers the state — every state without lighting at the vertices
// (lighting off, Phong shading), and lit flat and Gouraud shading where
// shade::LightingConstants covers the lighting and GL_SEPARATE_SPECULAR_COLOR is off. The
// rest takes process_vertex one vertex at a time. Either way every vertex of a draw takes the
// same path, so the picture does not depend on how the vertices are split among threads.
class VertexProcessor {
 public:
  explicit VertexProcessor(const DrawState& state);

  // Vertices [begin, end) of `stream` into out[begin, end).
  void process(const VertexStream& stream, std::size_t begin, std::size_t end,
               ClipVertex* out) const;

 private:
  enum class Path { PerVertex, LanesUnlit, LanesLit };
  const DrawState& state_;
  VertexTransforms transforms_;
  shade::LightingConstants lighting_;
  Path path_ = Path::PerVertex;
};

}  // namespace softgl::vertex
