#pragma once
// The output-merging target: an RGBA8 colour buffer and a depth buffer of the same size.
// Row 0 is the bottom row, as in GL window coordinates; PNG output flips it upright.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "softgl/rect.hpp"

namespace softgl {

// A clear of the whole buffer not yet written (Framebuffer::clear_color, clear_depth).
struct PendingClear {
  bool color = false, depth = false;
  std::uint32_t color_value = 0;  // packed RGBA8
  float depth_value = 1.0f;
  bool any() const { return color || depth; }
};

// The tiles a tiled draw splits the buffer into: `width` x `height` pixels each, from (0, 0)
// row by row.
struct TileShape {
  int width = 0, height = 0;
  bool operator==(const TileShape&) const = default;
};

class Framebuffer {
 public:
  // The largest width or height accepted (GL_MAX_VIEWPORT_DIMS of many drivers); larger sizes
  // throw softgl::Error before anything is allocated.
  static constexpr int kMaxDimension = 16384;

  Framebuffer(int width, int height);
  // Renders colour into memory the caller owns and keeps alive: width x height RGBA8 pixels,
  // row 0 at the bottom, rows `row_length` pixels apart (>= width). OSMesa programs hand
  // softgl their buffer this way, and the pixels land there with no copy. Depth is owned.
  Framebuffer(int width, int height, std::uint32_t* external_color, int row_length);
  Framebuffer(const Framebuffer&);
  Framebuffer& operator=(const Framebuffer&);
  Framebuffer(Framebuffer&&) noexcept = default;
  Framebuffer& operator=(Framebuffer&&) noexcept = default;

  int width() const { return width_; }
  int height() const { return height_; }

  // glClearColor + glClear(GL_COLOR_BUFFER_BIT), honouring the colour mask and, when given,
  // the scissor rectangle (GL 2.1 section 4.2.3).
  void clear_color(const glm::vec4& rgba, glm::bvec4 mask = glm::bvec4(true),
                   const std::optional<PixelRect>& scissor = std::nullopt);
  // glClearDepth + glClear(GL_DEPTH_BUFFER_BIT); 1.0 is the far plane.
  void clear_depth(float depth = 1.0f, const std::optional<PixelRect>& scissor = std::nullopt);

  // Deferred clears. A clear of every pixel (all channels, no scissor or one covering the
  // buffer) is only recorded; it is written when that buffer's pixels are next read or
  // written through an accessor below (the colour accessors write a pending colour clear,
  // the depth accessors a pending depth clear), or by a tiled draw, each tile as it starts
  // (take_pending_clear, apply_clear), while the tile is in the cache (docs/ARCHITECTURE.md
  // "Clears"). A tiled draw gives back the depth clear of the tiles it drew nothing in
  // (defer_depth_clear): a frame that covers a fifth of the target does not write the rest
  // of its depth. Writing a pending clear from a const accessor makes a framebuffer with one
  // unsafe to read from two threads at once; draw() takes or writes it before its threads
  // start.
  bool has_pending_clear() const { return pending_.any() || !deferred_depth_tiles_.empty(); }
  bool has_pending_color_clear() const { return pending_.color; }
  // The pending whole-buffer clear, no longer pending: the caller writes it (apply_clear) to
  // every pixel. Depth left pending in tiles (defer_depth_clear) stays.
  PendingClear take_pending_clear();
  // The tiles, of shape `tiles_shape`, whose depth a tiled draw left
  // to be cleared to *value: their non-zero entries, swapped into `tiles` (its old contents
  // are dropped, its memory kept for the next hand-over). Taken: the caller clears them, or
  // gives them back. `tiles` comes back empty when none are (tiles of another size are
  // written first).
  void take_deferred_depth_tiles(TileShape tiles_shape, float* value,
                                 std::vector<std::uint8_t>& tiles);
  // Records that the depth of the tiles `tiles` marks (as take_deferred_depth_tiles hands
  // them out) is still to be cleared to `value`; nothing else of the depth may be pending.
  // Swapped in: `tiles` gets the framebuffer's spare memory back, so a draw loop allocates
  // nothing once warm.
  void defer_depth_clear(TileShape tiles_shape, float value, std::vector<std::uint8_t>& tiles);
  // Writes `clear` to the pixels of `rect` (inside the buffer).
  void apply_clear(const PendingClear& clear, const PixelRect& rect) const;
  // Writes every pending clear. The GL layer writes the colour where OSMesa's user reads
  // the buffer's memory (glFinish, glFlush, ...: resolve_pending_color_clear).
  void resolve_pending_clear() const {
    resolve_pending_color_clear();
    resolve_pending_depth_clear();
  }
  void resolve_pending_color_clear() const {
    if (pending_.color) write_pending_color_clear();
  }
  void resolve_pending_depth_clear() const {
    if (pending_.depth || !deferred_depth_tiles_.empty()) write_pending_depth_clear();
  }

  // Pixels packed as bytes R, G, B, A in memory order, row_length() pixels per row.
  std::uint32_t* color_data() {
    resolve_pending_color_clear();
    return color_;
  }
  const std::uint32_t* color_data() const {
    resolve_pending_color_clear();
    return color_;
  }
  int row_length() const { return row_length_; }
  float* depth_data() {
    resolve_pending_depth_clear();
    return depth_.data();
  }
  const float* depth_data() const {
    resolve_pending_depth_clear();
    return depth_.data();
  }

  // Overdraw counting for `softgl render --show overdraw`: once enabled, every fragment the
  // rasterizer generates for a pixel (before the depth test) increments its count.
  void enable_fragment_counts() { fragment_counts_.assign(depth_.size(), 0u); }
  std::uint32_t* fragment_counts() {
    return fragment_counts_.empty() ? nullptr : fragment_counts_.data();
  }
  const std::vector<std::uint32_t>& fragment_count_buffer() const { return fragment_counts_; }

  std::uint32_t pixel(int x, int y) const {
    resolve_pending_color_clear();
    return color_[index(x, y)];
  }
  glm::u8vec4 rgba(int x, int y) const;
  float depth(int x, int y) const {
    resolve_pending_depth_clear();
    return depth_[depth_index(x, y)];
  }
  // Index of pixel (x, y) in color_data().
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(row_length_) +
           static_cast<std::size_t>(x);
  }
  // Index of pixel (x, y) in depth_data() and the fragment counts (always width per row).
  std::size_t depth_index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }

 private:
  void write_pending_color_clear() const;
  void write_pending_depth_clear() const;

  int width_;
  int height_;
  int row_length_;
  std::vector<std::uint32_t> owned_color_;  // empty when rendering into external memory
  std::uint32_t* color_;
  std::vector<float> depth_;
  std::vector<std::uint32_t> fragment_counts_;
  mutable PendingClear pending_;
  // defer_depth_clear's tiles (empty: none), their size and depth value.
  mutable std::vector<std::uint8_t> deferred_depth_tiles_;
  TileShape deferred_tile_shape_;
  float deferred_depth_value_ = 1.0f;
};

// Packs a colour in [0, 1] to RGBA8. GL's conversion of a colour in [0, 1] to an 8-bit
// unsigned normalised value rounds to nearest (GL 2.1 section 2.14.9); NaN becomes 0. Inline:
// every fragment written goes through it. On x86 the four channels in one SSE2 vector (the
// scalar loop was about 58 instructions; GCC kept it out of line): MAXPS returns its second
// operand, 0, where the channel is NaN; the same products, sums and truncations.
inline std::uint32_t pack_rgba8(const glm::vec4& rgba) {
#if defined(__SSE2__)
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
  const __m128 v = _mm_loadu_ps(&rgba.x);
  const __m128 clamped = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  const __m128i channels =
      _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
  const __m128i words = _mm_packs_epi32(channels, channels);  // 0..255: no saturation
  return static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(words, words)));
#else
  std::uint32_t packed = 0;
  for (int c = 0; c < 4; ++c) {
    const float v = std::isnan(rgba[c]) ? 0.0f : std::clamp(rgba[c], 0.0f, 1.0f);
    packed |= static_cast<std::uint32_t>(v * 255.0f + 0.5f) << (8 * c);
  }
  return packed;
#endif
}

inline glm::u8vec4 unpack_rgba8(std::uint32_t packed) {
  return glm::u8vec4(packed & 0xFFu, (packed >> 8) & 0xFFu, (packed >> 16) & 0xFFu,
                     (packed >> 24) & 0xFFu);
}

}  // namespace softgl
