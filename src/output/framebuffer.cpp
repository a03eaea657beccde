// Output merging target (course text slide 4, "output merging"): colour and depth buffers.
#include "softgl/framebuffer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "output/fill_rows.hpp"
#include "softgl/error.hpp"

namespace softgl {

namespace {

std::size_t checked_pixel_count(int width, int height) {
  if (width <= 0 || height <= 0 || width > Framebuffer::kMaxDimension ||
      height > Framebuffer::kMaxDimension) {
    throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(Framebuffer::kMaxDimension) +
                " in each dimension");
  }
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

}  // namespace

Framebuffer::Framebuffer(int width, int height)
    : width_(width),
      height_(height),
      row_length_(width),
      owned_color_(checked_pixel_count(width, height), 0u),
      color_(owned_color_.data()),
      depth_(owned_color_.size(), 1.0f) {}

Framebuffer::Framebuffer(int width, int height, std::uint32_t* external_color, int row_length)
    : width_(width),
      height_(height),
      row_length_(row_length),
      color_(external_color),
      depth_(checked_pixel_count(width, height), 1.0f) {
  if (external_color == nullptr) throw Error("framebuffer: no colour memory given");
  if (row_length < width) {
    throw Error("framebuffer: row length " + std::to_string(row_length) +
                " is shorter than the width " + std::to_string(width));
  }
}

Framebuffer::Framebuffer(const Framebuffer& other)
    : width_(other.width_),
      height_(other.height_),
      row_length_(other.width_),
      owned_color_(static_cast<std::size_t>(other.width_) * other.height_),
      color_(owned_color_.data()),
      depth_(other.depth_),
      fragment_counts_(other.fragment_counts_),
      pending_(other.pending_),
      deferred_depth_tiles_(other.deferred_depth_tiles_),
      deferred_tile_shape_(other.deferred_tile_shape_),
      deferred_depth_value_(other.deferred_depth_value_) {
  // A copy always owns its pixels, packed: copying an external buffer's view would alias it.
  for (int y = 0; y < height_; ++y) {
    std::copy_n(other.color_ + other.index(0, y), width_, color_ + index(0, y));
  }
}

Framebuffer& Framebuffer::operator=(const Framebuffer& other) {
  if (this != &other) *this = Framebuffer(other);
  return *this;
}

namespace {

PixelRect clamp_rect(const std::optional<PixelRect>& r, int width, int height) {
  if (!r) return {0, 0, width, height};
  // A rectangle wholly off the buffer comes out empty (x1 = x0), never inverted.
  const int x0 = std::clamp(r->x0, 0, width), y0 = std::clamp(r->y0, 0, height);
  return {x0, y0, std::clamp(r->x1, x0, width), std::clamp(r->y1, y0, height)};
}

}  // namespace

PendingClear Framebuffer::take_pending_clear() {
  const PendingClear clear = pending_;
  pending_ = PendingClear{};
  if (clear.depth) deferred_depth_tiles_.clear();  // the whole clear covers them
  return clear;
}

void Framebuffer::apply_clear(const PendingClear& clear, const PixelRect& rect) const {
  // The pixels are written through const: a pending clear is part of the picture the
  // accessors show, written when first looked at (has_pending_clear). The depth values live
  // in heap memory the vector allocated, never const objects.
  float* depth = const_cast<float*>(depth_.data());
  if (rect.x0 >= rect.x1 || rect.y0 >= rect.y1) return;
  output::RowFill fills[2];
  std::size_t count = 0;
  if (clear.color) {
    fills[count++] = {color_ + index(rect.x0, rect.y0), static_cast<std::size_t>(row_length_),
                      clear.color_value};
  }
  if (clear.depth) {
    // The buffer's floats written as the words of their bytes (fill_rows' words).
    static_assert(sizeof(std::uint32_t) == sizeof(float));
    fills[count++] = {reinterpret_cast<std::uint32_t*>(depth + depth_index(rect.x0, rect.y0)),
                      static_cast<std::size_t>(width_),
                      std::bit_cast<std::uint32_t>(clear.depth_value)};
  }
  output::fill_rows(fills, count, static_cast<std::size_t>(rect.y1 - rect.y0),
                    static_cast<std::size_t>(rect.x1 - rect.x0));
}

void Framebuffer::write_pending_color_clear() const {
  PendingClear clear = pending_;
  clear.depth = false;
  pending_.color = false;
  apply_clear(clear, {0, 0, width_, height_});
}

void Framebuffer::write_pending_depth_clear() const {
  PendingClear clear = pending_;
  clear.color = false;
  pending_.depth = false;
  if (clear.depth) {  // a whole clear after the tiles were deferred covers them
    deferred_depth_tiles_.clear();
    apply_clear(clear, {0, 0, width_, height_});
    return;
  }
  clear.depth = true;
  clear.depth_value = deferred_depth_value_;
  const auto [tile_width, tile_height] = deferred_tile_shape_;
  const int columns = (width_ + tile_width - 1) / tile_width;
  for (std::size_t tile = 0; tile < deferred_depth_tiles_.size(); ++tile) {
    if (deferred_depth_tiles_[tile] == 0) continue;
    const int x0 = static_cast<int>(tile) % columns * tile_width;
    const int y0 = static_cast<int>(tile) / columns * tile_height;
    apply_clear(clear,
                {x0, y0, std::min(x0 + tile_width, width_), std::min(y0 + tile_height, height_)});
  }
  deferred_depth_tiles_.clear();
}

void Framebuffer::take_deferred_depth_tiles(TileShape tiles_shape, float* value,
                                            std::vector<std::uint8_t>& tiles) {
  tiles.clear();
  if (deferred_depth_tiles_.empty()) return;
  if (tiles_shape != deferred_tile_shape_) {
    resolve_pending_depth_clear();
    return;
  }
  *value = deferred_depth_value_;
  tiles.swap(deferred_depth_tiles_);
}

void Framebuffer::defer_depth_clear(TileShape tiles_shape, float value,
                                    std::vector<std::uint8_t>& tiles) {
  if (tiles_shape.width <= 0 || tiles_shape.height <= 0) {
    throw Error("framebuffer: deferred depth tiles of no size");
  }
  if (pending_.depth || !deferred_depth_tiles_.empty()) {
    throw Error("framebuffer: a depth clear deferred over a pending one");
  }
  const int columns = (width_ + tiles_shape.width - 1) / tiles_shape.width;
  const int rows = (height_ + tiles_shape.height - 1) / tiles_shape.height;
  if (tiles.size() != static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows)) {
    throw Error("framebuffer: deferred depth tiles do not match the buffer");
  }
  if (std::none_of(tiles.begin(), tiles.end(), [](std::uint8_t t) { return t != 0; })) return;
  deferred_depth_tiles_.swap(tiles);
  tiles.clear();
  deferred_tile_shape_ = tiles_shape;
  deferred_depth_value_ = value;
}

void Framebuffer::clear_color(const glm::vec4& rgba, glm::bvec4 mask,
                              const std::optional<PixelRect>& scissor) {
  const std::uint32_t value = pack_rgba8(rgba);
  std::uint32_t keep = 0;
  for (int c = 0; c < 4; ++c) {
    if (!mask[c]) keep |= 0xFFu << (8 * c);
  }
  const PixelRect r = clamp_rect(scissor, width_, height_);
  if (keep == 0 && r == PixelRect{0, 0, width_, height_}) {
    pending_.color = true;  // written later, and only once (has_pending_clear)
    pending_.color_value = value;
    return;
  }
  resolve_pending_color_clear();
  if (keep == 0) {  // every channel written: the rectangle's rows filled as a pending clear's
    apply_clear({.color = true, .color_value = value}, r);
    return;
  }
  for (int y = r.y0; y < r.y1; ++y) {
    std::uint32_t* row = color_ + index(0, y);
    for (int x = r.x0; x < r.x1; ++x) row[x] = (row[x] & keep) | (value & ~keep);
  }
}

void Framebuffer::clear_depth(float depth, const std::optional<PixelRect>& scissor) {
  const float value = std::clamp(depth, 0.0f, 1.0f);
  const PixelRect r = clamp_rect(scissor, width_, height_);
  if (r == PixelRect{0, 0, width_, height_}) {
    pending_.depth = true;  // it covers any tiles deferred before (write_pending_depth_clear)
    pending_.depth_value = value;
    return;
  }
  resolve_pending_depth_clear();
  apply_clear({.depth = true, .depth_value = value}, r);  // the rectangle's rows filled
}

glm::u8vec4 Framebuffer::rgba(int x, int y) const {
  return unpack_rgba8(pixel(x, y));
}

}  // namespace softgl
