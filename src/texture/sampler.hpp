#pragma once
// Texture sampling (GL 2.1 sections 3.8.8-3.8.9) and the texture environment (3.13): the
// level of detail from the screen-space derivatives of the texture coordinates, the level or
// two it selects, nearest or bilinear filtering in each, and the wrap modes.
#include <glm/glm.hpp>

#include "softgl/texture.hpp"

namespace softgl::texture {

// The derivatives of (s, t) with respect to window x and y at a fragment, in texture
// coordinates (not texels).
struct Derivatives {
  glm::vec2 d_dx{0.0f};
  glm::vec2 d_dy{0.0f};
};

// lambda = log2(rho), rho the larger of the lengths of the two derivative vectors scaled to
// level 0's texels (equation 3.17 with the spec's "max of the two lengths" choice of rho),
// clamped to [min_lod, max_lod]. As llvmpipe (measured on Mesa 22.3: docs/GL.md "Textures"),
// lambda is half of piecewise_linear_log2(rho^2): exact where rho^2 is a power of two, at
// most 0.043 below log2(rho) between them. The spec lets lambda be approximated (3.8.8:
// "rho ... may be approximated"); following Mesa keeps the blend of two levels the same.
float level_of_detail(const Texture2D& texture, const Derivatives& derivatives);

// log2(x) for finite x > 0, linear between powers of two: e + (m - 1) for x = m * 2^e,
// m in [1, 2) (llvmpipe's lp_build_fast_log2). Exact at powers of two, at most 0.086 below.
float piecewise_linear_log2(float x);

// The filtered texel at (s, t) for level of detail `lambda`, as floats in [0, 1].
glm::vec4 sample(const Texture2D& texture, glm::vec2 st, float lambda);

// The texel of one level at (s, t) under one filter (Nearest or Linear), wrap modes applied.
glm::vec4 sample_level(const Texture2D& texture, int level, TextureFilter filter, glm::vec2 st);

// Table 3.22-3.23: the fragment colour `fragment` combined with the texel `texel` of a texture
// of base format `format` under `state`'s environment.
glm::vec4 apply_environment(const TextureState& state, TextureFormat format,
                            const glm::vec4& fragment, const glm::vec4& texel);

}  // namespace softgl::texture
