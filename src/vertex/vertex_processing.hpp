#pragma once
// Vertex processing (course text slide 4): object coordinates to clip coordinates, normals to
// eye space, and per-vertex lighting for flat and Gouraud shading (GL 2.1 sections 2.11-2.14).
#include <vector>

#include "clip/clip.hpp"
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

// Whether a draw reads the second part of its vertices' varyings (Varyings: the second cache
// line of a ClipVertex): the back colour under two-sided lighting, texture coordinates when
// texturing, the secondary colours under GL_SEPARATE_SPECULAR_COLOR. Without it the SIMD loop
// leaves that part as an earlier draw left it, and every reader takes the first part instead
// (shade::facing_color) or reads none of it.
inline bool needs_second_varyings(const DrawState& state) {
  return (state.lighting && (state.light.two_sided || state.light.separate_specular)) ||
         state.texture.texture != nullptr;
}

// Transforms vertex `index` of `stream` and computes its varyings (all of them).
ClipVertex process_vertex(const DrawState& state, const VertexTransforms& transforms,
                          const VertexStream& stream, std::size_t index);

// Processes vertices 0..count-1 of `stream` into `out` (resized to count).
void process_vertices(const DrawState& state, const VertexStream& stream, std::size_t count,
                      std::vector<ClipVertex>& out);

// What a draw makes of each processed vertex besides it, in the same pass: its outcodes
// (clip::VertexCodes) and, inside the guard band, its window vertex.
struct ScreenMapping {
  clip::ClipPlanes planes{};  // the guard band and the user clip planes in clip coordinates
  ViewportTransform viewport{};
  // A window vertex with |x| or |y| beyond this is not made (raster::kMaxWindowCoordinate:
  // what float precision lets slip past the clipper near 1e36 must not reach setup).
  float max_window_coordinate = 0.0f;
  // Whether the window vertex gets its copies of the eye position and normal, which only
  // Phong's span loop reads (pipeline::span_phong_of); the SIMD loop skips them otherwise,
  // leaving an earlier draw's values (the scalar path copies them always).
  bool eye_copies = true;
};

// Where: codes[i - first] for vertex i and, where that code is windowed, window[i - first],
// which points at the processed vertex's varyings (`first`: the vertex at the arrays' start,
// for a draw that makes a few vertices at a time into arrays of its own).
// With `ask_for_writing` the SIMD loop asks for the lines of each batch's codes and window
// vertices as the batch starts (ask_lines_for_writing): where the draw's later passes run on
// other threads, another core read many of them in the last draw.
struct ScreenOutputs {
  const ScreenMapping* mapping = nullptr;
  clip::VertexCodes* codes = nullptr;
  WindowVertex* window = nullptr;
  std::size_t first = 0;
  bool ask_for_writing = false;
};

// The outcodes and window vertex of one processed vertex (what the SIMD loop computes in
// lanes, in the same operations).
void screen_vertex(const ScreenMapping& mapping, const ClipVertex& vertex, clip::VertexCodes& code,
                   WindowVertex& window);

// One draw's vertex processing, decided once: the transforms, and whether the SIMD loop
// (vertex_lanes.hpp) covers the state — every state without lighting at the vertices
// (lighting off, Phong shading), and lit flat and Gouraud shading where
// shade::LightingConstants covers the lighting and GL_SEPARATE_SPECULAR_COLOR is off. The
// rest takes process_vertex one vertex at a time. Either way every vertex of a draw takes the
// same path, so the picture does not depend on how the vertices are split among threads.
class VertexProcessor {
 public:
  explicit VertexProcessor(const DrawState& state);

  // Vertices [begin, end) of `stream` into out[begin, end), and their outcodes and window
  // vertices into `screen`'s arrays at the same indices when it has a mapping. `out` may be
  // null where makes_window_vertices_alone() and `screen` is mapped: the codes and window
  // vertices alone (their `varyings` null), bit for bit those a full pass makes.
  void process(const VertexStream& stream, std::size_t begin, std::size_t end, ClipVertex* out,
               const ScreenOutputs& screen = {}) const;
  bool makes_window_vertices_alone() const { return path_ != Path::PerVertex; }

 private:
  enum class Path { PerVertex, LanesUnlit, LanesLit };
  const DrawState& state_;
  VertexTransforms transforms_;
  shade::LightingConstants lighting_;
  Path path_ = Path::PerVertex;
};

}  // namespace softgl::vertex
