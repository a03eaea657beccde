#pragma once
// The fast fragment loop: one run of covered pixels of one triangle on one row, shaded,
// depth-tested and written several pixels at a time with Google Highway (SSE4, AVX2 or
// AVX-512, chosen at run time). It covers the common state: flat or Gouraud colours, any depth
// function, depth writes on or off, polygon offset, colour masks; no alpha test, blending,
// fog, texture or overdraw counting (those take the per-fragment path in triangle_stage.cpp).
//
// Every lane computes what the per-fragment path computes for its pixel, in the same IEEE
// operations in the same order (the build turns off floating-point contraction), so the
// picture is the same bytes whichever path, target or thread drew it.
#include <cstdint>
#include <glm/glm.hpp>

#include "softgl/draw.hpp"

namespace softgl::pipeline {

// What the loop needs of one set-up triangle. Weight k of a pixel is edge function k of it
// (the edge opposite vertex k) divided by twice the area: edge_a/b/c hold those edges.
struct SpanTriangle {
  std::int64_t edge_a[3] = {};  // per 1/256 pixel in x
  std::int64_t edge_b[3] = {};  // per 1/256 pixel in y
  std::int64_t edge_c[3] = {};
  double inv_twice_area = 0.0;
  float inv_w[3] = {};
  float z0 = 0.0f, dz1 = 0.0f, dz2 = 0.0f;  // z = z0 + s1 dz1 + s2 dz2, screen weights s
  float depth_offset = 0.0f;                // glPolygonOffset's, or 0
  glm::vec4 color[3]{};                     // Gouraud: the vertex colours
  std::uint32_t flat_color = 0;             // flat: the packed colour of every fragment
  bool gouraud = false;
};

// The draw's part of the loop's state.
struct SpanState {
  bool depth_test = false;
  bool depth_write = true;
  DepthFunc depth_func = DepthFunc::Less;
  double depth_steps = 16777215.0;  // 2^depth_bits - 1
  std::uint32_t write_mask = 0xFFFFFFFFu;
};

// Shades pixels x_begin <= x < x_end of row y (pixel centres (x + 1/2, y + 1/2)); color_row
// and depth_row point at pixel x = 0 of the row. Returns how many passed the depth test.
std::uint32_t shade_span(const SpanState& state, const SpanTriangle& triangle, int y, int x_begin,
                         int x_end, std::uint32_t* color_row, float* depth_row);

}  // namespace softgl::pipeline
