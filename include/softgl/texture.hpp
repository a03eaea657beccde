#pragma once
// 2D textures as OpenGL 1.x samples them (GL 2.1 section 3.8): texel images level by level,
// the minification and magnification filters, the wrap modes, and the texture environment
// that combines the texel with the fragment's colour (section 3.13, tables 3.22-3.23).
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace softgl {

// glTexParameter GL_TEXTURE_MIN_FILTER / GL_TEXTURE_MAG_FILTER (the magnification filter is
// Nearest or Linear).
enum class TextureFilter {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear,
};

// GL_TEXTURE_WRAP_S / _T: GL 1.0's REPEAT and CLAMP, 1.2's CLAMP_TO_EDGE, 1.3's
// CLAMP_TO_BORDER and 1.4's MIRRORED_REPEAT.
enum class TextureWrap { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };

// The base internal format, which decides what the environment takes from a texel
// (table 3.15: A, L, LA, I, RGB, RGBA).
enum class TextureFormat { Alpha, Luminance, LuminanceAlpha, Intensity, RGB, RGBA };

// glTexEnv GL_TEXTURE_ENV_MODE.
enum class TextureEnvMode { Modulate, Replace, Decal, Blend, Add };

// One mipmap level, texels as RGBA8 in [0, 255] with the base format's missing components
// already filled as table 3.15 says (L -> (L, L, L, 1), A -> (0, 0, 0, A), ...), bottom row
// first (t = 0).
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<glm::u8vec4> texels;
  glm::u8vec4 at(int x, int y) const {
    return texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
};

struct Texture2D {
  std::vector<TextureImage> levels;  // level 0 first; only the levels used need be complete
  TextureFormat format = TextureFormat::RGBA;
  TextureFilter min_filter = TextureFilter::NearestMipmapLinear;  // GL's initial values
  TextureFilter mag_filter = TextureFilter::Linear;
  TextureWrap wrap_s = TextureWrap::Repeat;
  TextureWrap wrap_t = TextureWrap::Repeat;
  glm::vec4 border_color{0.0f};  // GL_TEXTURE_BORDER_COLOR, what GL_CLAMP blends in at edges
  float min_lod = -1000.0f, max_lod = 1000.0f;
  int base_level = 0, max_level = 1000;

  bool uses_mipmaps() const {
    return min_filter != TextureFilter::Nearest && min_filter != TextureFilter::Linear;
  }
  // Section 3.8.10: every level the filters can reach is there, each half the size of the
  // one before (rounded down, at least 1), ending at 1 x 1 when mipmapping.
  bool complete() const;
};

// Rebuilds levels base+1 ... 1x1 from the base level by 2x2 box filtering, rounded
// (GL_GENERATE_MIPMAP, GL 2.1 section 3.8.8: levels "derived from the base level"; the model
// importer builds a model's textures' mipmaps the same way).
void generate_mipmaps(Texture2D& texture);

// What one draw samples: a complete texture, or none (texturing off or incomplete: the
// fragment keeps its colour, section 3.8.15).
struct TextureState {
  const Texture2D* texture = nullptr;
  TextureEnvMode env_mode = TextureEnvMode::Modulate;
  glm::vec4 env_color{0.0f};  // GL_TEXTURE_ENV_COLOR, used by Blend
};

}  // namespace softgl
