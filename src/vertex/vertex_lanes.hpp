#pragma once
// Vertex processing on SIMD lanes (Google Highway, the best of SSE4, AVX2 and AVX-512 picked
// at run time): process_vertex for several vertices at once, one a lane, with the lighting
// equation for the state shade::LightingConstants covers.
#include <cstddef>

#include "core/vertex.hpp"
#include "shade/lighting_constants.hpp"
#include "softgl/draw.hpp"
#include "vertex/vertex_processing.hpp"

namespace softgl::vertex {

// Processes vertices [begin, end) of `stream` into out[begin, end): the transforms of
// process_vertex in the same float operations in the same order (so positions, normals and
// texture coordinates are the same bits), and with `lighting` non-null the lit front and back
// colours of flat and Gouraud shading (shade/lighting_lanes-inl.hpp: within a few ulps of
// evaluate_lighting); with it null the vertex colour, as process_vertex does with lighting
// off or under Phong shading.
// With `screen` mapped, also each vertex's outcodes and window vertex (screen_vertex's
// comparisons and float operations, in lanes); then `out` may be null: no ClipVertex records
// are written, and the window vertices point at none (WindowVertex::varyings null).
void process_vertices_lanes(const DrawState& state, const VertexTransforms& transforms,
                            const shade::LightingConstants* lighting, const VertexStream& stream,
                            std::size_t begin, std::size_t end, ClipVertex* out,
                            const ScreenOutputs& screen);

}  // namespace softgl::vertex
