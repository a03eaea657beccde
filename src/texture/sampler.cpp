// Texture sampling, GL 2.1 sections 3.8.8 (filters and level of detail), 3.8.10 (texture
// completeness) and 3.13 (texture environments), written as the spec states each rule.
#include "texture/sampler.hpp"

#include <algorithm>
#include <cmath>

namespace softgl {

bool Texture2D::complete() const {
  const auto b = static_cast<std::size_t>(std::max(0, base_level));
  if (b >= levels.size()) return false;
  const TextureImage& base = levels[b];
  if (base.width <= 0 || base.height <= 0) return false;
  if (!uses_mipmaps()) return true;
  int w = base.width, h = base.height;
  for (std::size_t level = b + 1; w > 1 || h > 1; ++level) {
    if (static_cast<int>(level) > max_level) return true;  // the chain may stop at max_level
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
    if (level >= levels.size() || levels[level].width != w || levels[level].height != h) {
      return false;
    }
  }
  return true;
}

namespace texture {

namespace {

glm::vec4 to_float(const glm::u8vec4& t) {
  return glm::vec4(t) / 255.0f;
}

// floor(v) as an int, defined for every float: NaN gives 0 and the rest is clamped to
// +-2^30, far beyond any texel index (a texture coordinate of 1e30 or a q of 0 must not make
// the conversion undefined).
int floor_to_int(float v) {
  if (!(v == v)) return 0;
  return static_cast<int>(std::clamp(std::floor(v), -1073741824.0f, 1073741824.0f));
}

int repeat(int i, int size) {
  const int m = i % size;
  return m < 0 ? m + size : m;
}

// GL 1.4's mirrored repeat on a texel index: the image, then its mirror image, repeated.
int mirror(int i, int size) {
  const int m = repeat(i, 2 * size);
  return m < size ? m : 2 * size - 1 - m;
}

// The texel index along one axis for nearest filtering of coordinate `s` (section 3.8.8:
// i = floor(u), u = s * size, wrapped).
int nearest_index(float s, int size, TextureWrap wrap) {
  const float fsize = static_cast<float>(size);
  if (wrap == TextureWrap::Repeat) return repeat(floor_to_int(s * fsize), size);
  if (wrap == TextureWrap::MirroredRepeat) {
    return mirror(floor_to_int(s * fsize), size);
  }
  if (wrap == TextureWrap::ClampToBorder) {  // -1 and size are the border
    const float u = std::clamp(s, -0.5f / fsize, 1.0f + 0.5f / fsize) * fsize;
    return std::clamp(floor_to_int(u), -1, size);
  }
  // GL_CLAMP and GL_CLAMP_TO_EDGE agree for nearest: s in [0, 1], the texel at s = 1 is the last.
  const float u = std::clamp(s, 0.0f, 1.0f) * static_cast<float>(size);
  return std::clamp(floor_to_int(u), 0, size - 1);
}

// A texel, or the border colour for an index outside the image (GL_CLAMP's linear filter).
glm::vec4 texel_or_border(const Texture2D& tex, const TextureImage& image, int i, int j) {
  if (i < 0 || j < 0 || i >= image.width || j >= image.height) return tex.border_color;
  return to_float(image.at(i, j));
}

// The two texels and the weight of the second for linear filtering along one axis: i0 =
// floor(u - 1/2), i1 = i0 + 1, alpha = frac(u - 1/2). GL_CLAMP clamps s to [0, 1] and may
// reach the border (index -1 or size), as GL_CLAMP_TO_BORDER does from [-1/2N, 1 + 1/2N];
// GL_CLAMP_TO_EDGE clamps the indices to the image.
struct LinearTaps {
  int i0, i1;
  float alpha;
};

LinearTaps linear_taps(float s, int size, TextureWrap wrap) {
  if (wrap == TextureWrap::Clamp) s = std::clamp(s, 0.0f, 1.0f);
  if (wrap == TextureWrap::ClampToBorder) {
    const float half_texel = 0.5f / static_cast<float>(size);
    s = std::clamp(s, -half_texel, 1.0f + half_texel);
  }
  const float u = s * static_cast<float>(size) - 0.5f;
  const float floor_u = std::floor(u);
  const float alpha = u - floor_u;
  LinearTaps taps{floor_to_int(u), floor_to_int(u) + 1, alpha == alpha ? alpha : 0.0f};
  if (wrap == TextureWrap::Repeat) {
    taps.i0 = repeat(taps.i0, size);
    taps.i1 = repeat(taps.i1, size);
  } else if (wrap == TextureWrap::MirroredRepeat) {
    taps.i0 = mirror(taps.i0, size);
    taps.i1 = mirror(taps.i1, size);
  } else if (wrap == TextureWrap::ClampToEdge) {
    taps.i0 = std::clamp(taps.i0, 0, size - 1);
    taps.i1 = std::clamp(taps.i1, 0, size - 1);
  }
  return taps;
}

// Equation 3.29's (1 - f) tau1 + f tau2 in llvmpipe's 8-bit arithmetic, measured on Mesa 22.3
// (docs/GL.md "Textures"): f truncated to 1/256ths, each component
// a + ((b - a) * w + 128) >> 8 on the levels' 8-bit values (the shift floors). Texels are
// 8-bit, so the quantisation is within half a step of the real-valued blend.
glm::vec4 blend_levels(const glm::vec4& tau1, const glm::vec4& tau2, float f) {
  const int weight = std::clamp(static_cast<int>(f * 256.0f), 0, 255);
  glm::vec4 blended;
  for (int c = 0; c < 4; ++c) {
    const int a = static_cast<int>(std::lround(std::clamp(tau1[c], 0.0f, 1.0f) * 255.0f));
    const int b = static_cast<int>(std::lround(std::clamp(tau2[c], 0.0f, 1.0f) * 255.0f));
    // Floor division by 256 of a possibly negative product (>> on negative ints is
    // implementation-defined before C++20, and spelled out here for the reader).
    const int delta = (b - a) * weight + 128;
    const int step = delta >= 0 ? delta / 256 : -((-delta + 255) / 256);
    blended[c] = static_cast<float>(a + step) / 255.0f;
  }
  return blended;
}

}  // namespace

float piecewise_linear_log2(float x) {
  int exponent = 0;
  const float mantissa = std::frexp(x, &exponent);  // x = mantissa * 2^exponent, [0.5, 1)
  return static_cast<float>(exponent - 1) + (2.0f * mantissa - 1.0f);
}

float level_of_detail(const Texture2D& texture, const Derivatives& d) {
  const TextureImage& base = texture.levels[static_cast<std::size_t>(texture.base_level)];
  const glm::vec2 size(static_cast<float>(base.width), static_cast<float>(base.height));
  const glm::vec2 dx = d.d_dx * size, dy = d.d_dy * size;
  const float rho_squared = std::max(glm::dot(dx, dx), glm::dot(dy, dy));
  // lambda = log2(rho) = log2(rho^2) / 2, log2 taken piecewise linearly, as llvmpipe does.
  const bool usable = rho_squared > 0.0f && std::isfinite(rho_squared);
  const float lambda = usable ? 0.5f * piecewise_linear_log2(rho_squared)
                              : (rho_squared > 0.0f ? 1000.0f : -1000.0f);
  return std::clamp(lambda, texture.min_lod, texture.max_lod);
}

glm::vec4 sample_level(const Texture2D& texture, int level, TextureFilter filter, glm::vec2 st) {
  const TextureImage& image = texture.levels[static_cast<std::size_t>(level)];
  if (filter == TextureFilter::Nearest) {
    return texel_or_border(texture, image, nearest_index(st.x, image.width, texture.wrap_s),
                           nearest_index(st.y, image.height, texture.wrap_t));
  }
  const LinearTaps s = linear_taps(st.x, image.width, texture.wrap_s);
  const LinearTaps t = linear_taps(st.y, image.height, texture.wrap_t);
  // Equation 3.23: the four texels weighted by (1 - a)(1 - b), a(1 - b), (1 - a)b, ab.
  return (1.0f - s.alpha) * (1.0f - t.alpha) * texel_or_border(texture, image, s.i0, t.i0) +
         s.alpha * (1.0f - t.alpha) * texel_or_border(texture, image, s.i1, t.i0) +
         (1.0f - s.alpha) * t.alpha * texel_or_border(texture, image, s.i0, t.i1) +
         s.alpha * t.alpha * texel_or_border(texture, image, s.i1, t.i1);
}

glm::vec4 sample(const Texture2D& texture, glm::vec2 st, float lambda) {
  if (!(lambda == lambda)) lambda = 0.0f;  // NaN (a NaN GL_TEXTURE_MIN_LOD, say): level b
  const int b = texture.base_level;
  // Section 3.8.9 (GL 2.1) puts the switch-over point c at 1/2 for a linear magnification
  // filter with a NEAREST_MIPMAP_* minification filter; GL 3.1 and later allow c = 0 always,
  // which is what llvmpipe does, and so does softgl (docs/GL.md "Textures").
  const float c = 0.0f;
  if (lambda <= c) return sample_level(texture, b, texture.mag_filter, st);
  switch (texture.min_filter) {
    case TextureFilter::Nearest:
    case TextureFilter::Linear:
      return sample_level(texture, b, texture.min_filter, st);
    default:
      break;
  }
  // q: the last level of the chain (section 3.8.10), b + log2 of the larger side at most.
  const TextureImage& base = texture.levels[static_cast<std::size_t>(b)];
  const int chain = static_cast<int>(std::floor(std::log2(std::max(base.width, base.height))));
  const int q = std::max(b, std::min(texture.max_level, b + chain));
  const float room = static_cast<float>(q - b);
  const TextureFilter filter = (texture.min_filter == TextureFilter::NearestMipmapNearest ||
                                texture.min_filter == TextureFilter::NearestMipmapLinear)
                                   ? TextureFilter::Nearest
                                   : TextureFilter::Linear;
  if (texture.min_filter == TextureFilter::NearestMipmapNearest ||
      texture.min_filter == TextureFilter::LinearMipmapNearest) {
    // Equation 3.27: d = b for lambda <= 1/2, b + ceil(lambda + 1/2) - 1 up to q.
    int d = b;
    if (lambda > 0.5f) {
      d = lambda <= room + 0.5f ? b + static_cast<int>(std::ceil(lambda + 0.5f)) - 1 : q;
    }
    return sample_level(texture, d, filter, st);
  }
  // Equations 3.28-3.29: the levels floor(lambda) and the next, blended by frac(lambda).
  const int d1 = lambda >= room ? q : b + static_cast<int>(std::floor(lambda));
  const int d2 = lambda >= room ? q : d1 + 1;
  const float f = lambda - std::floor(lambda);
  const glm::vec4 t1 = sample_level(texture, d1, filter, st);
  if (d1 == d2) return t1;
  return blend_levels(t1, sample_level(texture, d2, filter, st), f);
}

glm::vec4 apply_environment(const TextureState& state, TextureFormat format,
                            const glm::vec4& fragment, const glm::vec4& texel) {
  const glm::vec3 cf(fragment), cc(state.env_color);
  const float af = fragment.a, ac = state.env_color.a;
  glm::vec3 ct(texel);
  float at = texel.a;
  // What the format supplies (table 3.15): colour, alpha, or both.
  bool has_color = true, has_alpha = true;
  switch (format) {
    case TextureFormat::Alpha:
      has_color = false;
      break;
    case TextureFormat::Luminance:
    case TextureFormat::RGB:
      has_alpha = false;
      break;
    case TextureFormat::Intensity:
      at = texel.r;
      ct = glm::vec3(texel.r);
      break;
    default:
      break;
  }
  glm::vec3 c = cf;
  float a = af;
  switch (state.env_mode) {
    case TextureEnvMode::Replace:
      if (has_color) c = ct;
      if (has_alpha) a = at;
      break;
    case TextureEnvMode::Modulate:
      if (has_color) c = cf * ct;
      if (has_alpha) a = af * at;
      break;
    case TextureEnvMode::Decal:
      // Defined for RGB and RGBA only (table 3.22); other formats leave the fragment as it is.
      if (format == TextureFormat::RGB) c = ct;
      if (format == TextureFormat::RGBA) c = cf * (1.0f - at) + ct * at;
      break;
    case TextureEnvMode::Blend:
      if (has_color) c = cf * (glm::vec3(1.0f) - ct) + cc * ct;
      if (has_alpha) a = format == TextureFormat::Intensity ? af * (1.0f - at) + ac * at : af * at;
      break;
    case TextureEnvMode::Add:
      if (has_color) c = cf + ct;
      if (has_alpha) a = format == TextureFormat::Intensity ? af + at : af * at;
      break;
  }
  return glm::clamp(glm::vec4(c, a), 0.0f, 1.0f);
}

}  // namespace texture
}  // namespace softgl
