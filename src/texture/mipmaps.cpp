// Mipmaps derived from the base level (GL_GENERATE_MIPMAP): a 2x2 box filter per level.
#include <algorithm>

#include "softgl/texture.hpp"

namespace softgl {

void generate_mipmaps(Texture2D& texture) {
  const auto b = static_cast<std::size_t>(texture.base_level);
  if (b >= texture.levels.size() || texture.levels[b].width <= 0) return;
  texture.levels.resize(b + 1);
  while (texture.levels.back().width > 1 || texture.levels.back().height > 1) {
    const TextureImage& src = texture.levels.back();
    TextureImage dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.texels.resize(static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height));
    for (int y = 0; y < dst.height; ++y) {
      for (int x = 0; x < dst.width; ++x) {
        // The 2x2 texels (or 2x1, 1x2 where a side is already 1) averaged, rounded.
        glm::uvec4 sum(0);
        int n = 0;
        for (int dy = 0; dy < (src.height > 1 ? 2 : 1); ++dy) {
          for (int dx = 0; dx < (src.width > 1 ? 2 : 1); ++dx) {
            sum += glm::uvec4(
                src.at(std::min(2 * x + dx, src.width - 1), std::min(2 * y + dy, src.height - 1)));
            ++n;
          }
        }
        dst.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(dst.width) +
                   static_cast<std::size_t>(x)] =
            glm::u8vec4((sum + glm::uvec4(static_cast<unsigned>(n / 2))) /
                        static_cast<unsigned>(n));
      }
    }
    texture.levels.push_back(std::move(dst));
  }
}

}  // namespace softgl
