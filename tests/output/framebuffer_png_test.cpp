// Framebuffer clears and masks, RGBA8 rounding, and PNG output (upright, atomic, errors).
#include <gtest/gtest.h>
#include <spng.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "softgl/error.hpp"
#include "softgl/image.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

std::vector<unsigned char> decode_png(const std::filesystem::path& path, std::uint32_t& w,
                                      std::uint32_t& h) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)), {});
  spng_ctx* ctx = spng_ctx_new(0);
  spng_set_png_buffer(ctx, file.data(), file.size());
  spng_ihdr ihdr{};
  EXPECT_EQ(spng_get_ihdr(ctx, &ihdr), 0);
  w = ihdr.width;
  h = ihdr.height;
  std::size_t size = 0;
  spng_decoded_image_size(ctx, SPNG_FMT_RGBA8, &size);
  std::vector<unsigned char> pixels(size);
  EXPECT_EQ(spng_decode_image(ctx, pixels.data(), size, SPNG_FMT_RGBA8, 0), 0);
  spng_ctx_free(ctx);
  return pixels;
}

TEST(Framebuffer, PackRoundsToNearestAndClamps) {
  EXPECT_EQ(unpack_rgba8(pack_rgba8({0.5f, 1.0f / 255.0f * 0.49f, 2.0f, -1.0f})),
            glm::u8vec4(128, 0, 255, 0));
  EXPECT_EQ(unpack_rgba8(pack_rgba8({std::nanf(""), 0.2f, 0.4f, 1.0f})),
            glm::u8vec4(0, 51, 102, 255));
}

// pack_rgba8 (SSE2 on x86) against GL's conversion written out per channel: NaN 0, clamped
// to [0, 1], v * 255 + 0.5 truncated; each value in every channel position, beside values
// of other kinds in the others, over a fine sweep of [-0.1, 1.1], the floats either side of
// every rounding boundary (k + 1/2) / 255, and the special values.
TEST(Framebuffer, PackMatchesTheConversionChannelByChannel) {
  const auto reference = [](float v) {
    const float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    return static_cast<std::uint32_t>(clamped * 255.0f + 0.5f);
  };
  std::vector<float> values = {std::nanf(""), -std::nanf(""), INFINITY, -INFINITY, 0.0f,  -0.0f,
                               1.0f,          1e-30f,         -1e-30f,  3e38f,     -3e38f};
  for (int i = -10000; i <= 110000; ++i) values.push_back(static_cast<float>(i) * 1e-5f);
  for (int k = 0; k < 256; ++k) {
    const float boundary = (static_cast<float>(k) + 0.5f) / 255.0f;
    float below = boundary, above = boundary;
    for (int step = 0; step < 4; ++step) {
      values.push_back(below = std::nextafter(below, -INFINITY));
      values.push_back(above = std::nextafter(above, INFINITY));
    }
  }
  const float others[4] = {std::nanf(""), 0.25f, 2.0f, -1.0f};
  for (const float v : values) {
    for (int c = 0; c < 4; ++c) {
      glm::vec4 rgba(others[0], others[1], others[2], others[3]);
      rgba[c] = v;
      std::uint32_t expected = 0;
      for (int k = 0; k < 4; ++k) expected |= reference(rgba[k]) << (8 * k);
      ASSERT_EQ(pack_rgba8(rgba), expected) << v << " in channel " << c;
    }
  }
}

TEST(Framebuffer, ClearHonoursTheColourMask) {
  Framebuffer fb(4, 3);
  fb.clear_color({1, 1, 1, 1});
  fb.clear_color({0, 0.5f, 0, 0}, glm::bvec4(false, true, false, true));
  EXPECT_EQ(fb.rgba(2, 1), glm::u8vec4(255, 128, 255, 0));
  fb.clear_depth(0.25f);
  EXPECT_EQ(fb.depth(3, 2), 0.25f);
}

TEST(Framebuffer, ImpossibleSizesThrowBeforeAllocating) {
  EXPECT_THROW(Framebuffer(0, 10), Error);
  EXPECT_THROW(Framebuffer(-5, 10), Error);
  EXPECT_THROW(Framebuffer(10, Framebuffer::kMaxDimension + 1), Error);
}

TEST(Png, WritesUprightRgba) {
  Framebuffer fb(3, 2);
  fb.clear_color({0, 0, 0, 1});
  fb.color_data()[fb.index(0, 0)] = pack_rgba8({1, 0, 0, 1});  // bottom-left in GL
  fb.color_data()[fb.index(2, 1)] = pack_rgba8({0, 0, 1, 1});  // top-right in GL
  const auto path = test::output_dir() / "upright.png";
  write_png(fb, path);
  std::uint32_t w = 0, h = 0;
  const auto px = decode_png(path, w, h);
  ASSERT_EQ(w, 3u);
  ASSERT_EQ(h, 2u);
  // PNG row 0 is the top: the blue pixel at its right end, the red one at the start of row 1.
  EXPECT_EQ(px[(0 * 3 + 2) * 4 + 2], 255);
  EXPECT_EQ(px[(1 * 3 + 0) * 4 + 0], 255);
  EXPECT_EQ(px[(1 * 3 + 0) * 4 + 2], 0);
}

TEST(Png, FailedWritesNameThePathAndLeaveNoFileBehind) {
  Framebuffer fb(2, 2);
  EXPECT_THROW(write_png(fb, test::output_dir() / "no-such-folder" / "x.png"), Error);
  EXPECT_THROW(write_png(fb, test::output_dir()), Error);  // a directory
  // Replacing an existing file goes through a temporary that does not stay around.
  const auto path = test::output_dir() / "replace.png";
  write_png(fb, path);
  write_png(fb, path);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".softgl-tmp"));
  EXPECT_GT(std::filesystem::file_size(path), 0u);
}

}  // namespace
}  // namespace softgl

namespace softgl {
namespace {

TEST(Framebuffer, RendersIntoExternalMemoryWithARowLength) {
  std::vector<std::uint32_t> memory(5 * 3, 0xDEADBEEFu);  // 3 rows of 5, the picture 4 wide
  Framebuffer fb(4, 3, memory.data(), 5);
  fb.clear_color({0, 0, 1, 1});
  fb.resolve_pending_clear();  // a whole clear waits until looked at (see below)
  EXPECT_EQ(memory[1 * 5 + 3], pack_rgba8({0, 0, 1, 1}));
  EXPECT_EQ(memory[1 * 5 + 4], 0xDEADBEEFu);  // beyond the width: untouched
  fb.color_data()[fb.index(2, 2)] = 7u;
  EXPECT_EQ(memory[2 * 5 + 2], 7u);
  const Framebuffer copy = fb;  // a copy owns packed pixels
  EXPECT_EQ(copy.row_length(), 4);
  EXPECT_EQ(copy.pixel(2, 2), 7u);
  EXPECT_THROW(Framebuffer(4, 3, memory.data(), 3), Error);
  EXPECT_THROW(Framebuffer(4, 3, nullptr, 4), Error);
}

TEST(Framebuffer, ClearsHonourTheScissorRectangle) {
  Framebuffer fb(6, 4);
  fb.clear_color({0, 0, 0, 1});
  fb.clear_depth(1.0f);
  fb.clear_color({1, 1, 1, 1}, glm::bvec4(true), PixelRect{1, 1, 3, 9});
  fb.clear_depth(0.5f, PixelRect{-5, 2, 2, 3});
  int white = 0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) white += fb.rgba(x, y).r == 255;
  EXPECT_EQ(white, 2 * 3);  // x 1..2, y 1..3
  EXPECT_EQ(fb.depth(0, 2), 0.5f);
  EXPECT_EQ(fb.depth(1, 2), 0.5f);
  EXPECT_EQ(fb.depth(2, 2), 1.0f);
  EXPECT_EQ(fb.depth(0, 1), 1.0f);
}

TEST(Framebuffer, WholeClearsWaitUntilThePixelsAreLookedAt) {
  std::vector<std::uint32_t> memory(5 * 3, 7u);
  Framebuffer fb(4, 3, memory.data(), 5);
  fb.clear_color({1, 0, 0, 1});
  fb.clear_depth(0.25f);
  EXPECT_TRUE(fb.has_pending_clear());
  EXPECT_EQ(memory[0], 7u) << "a whole clear is recorded, not written";
  EXPECT_EQ(fb.rgba(3, 2), glm::u8vec4(255, 0, 0, 255));
  EXPECT_FALSE(fb.has_pending_color_clear());
  EXPECT_TRUE(fb.has_pending_clear()) << "the depth clear waits for a look at the depth";
  EXPECT_EQ(memory[5 * 2 + 3], pack_rgba8({1, 0, 0, 1}));
  EXPECT_EQ(memory[4], 7u) << "past the width of a row: not the framebuffer's";
  EXPECT_EQ(fb.depth(0, 0), 0.25f);
  EXPECT_FALSE(fb.has_pending_clear());

  // A clear of part of the buffer (a colour mask, a scissor) writes the pending one first.
  fb.clear_color({0, 0, 1, 1});
  fb.clear_color({0, 1, 0, 1}, glm::bvec4(false, true, false, false));
  EXPECT_EQ(fb.rgba(0, 0), glm::u8vec4(0, 255, 255, 255));
  fb.clear_depth(1.0f);
  fb.clear_depth(0.5f, PixelRect{0, 0, 1, 1});
  EXPECT_EQ(fb.depth(0, 0), 0.5f);
  EXPECT_EQ(fb.depth(1, 0), 1.0f);

  // A copy keeps the pending clear; take + apply writes it where the caller says.
  fb.clear_color({1, 1, 1, 1});
  const Framebuffer copy = fb;
  EXPECT_EQ(copy.rgba(2, 1), glm::u8vec4(255, 255, 255, 255));
  const PendingClear clear = fb.take_pending_clear();
  EXPECT_TRUE(clear.color);
  EXPECT_FALSE(clear.depth) << "depth was written by the scissored clear";
  EXPECT_FALSE(fb.has_pending_clear());
  fb.apply_clear(clear, PixelRect{1, 1, 3, 2});
  EXPECT_EQ(fb.rgba(1, 1), glm::u8vec4(255, 255, 255, 255));
  EXPECT_EQ(fb.rgba(3, 1), glm::u8vec4(0, 255, 255, 255));
  EXPECT_EQ(fb.rgba(1, 0), glm::u8vec4(0, 255, 255, 255));
}

// apply_clear writes rows of several vectors and a rest (fill_rows): every word of the
// rectangle, in colour and depth, and none around it, in the rows' padding or past the row.
TEST(Framebuffer, ClearsOfWideRectanglesWriteExactlyTheirPixels) {
  constexpr int kWidth = 77, kRowLength = 83, kHeight = 9;
  std::vector<std::uint32_t> memory(kRowLength * kHeight, 7u);
  Framebuffer fb(kWidth, kHeight, memory.data(), kRowLength);
  fb.clear_depth(0.5f);
  fb.resolve_pending_clear();
  fb.clear_color({1, 0, 0, 1});
  fb.clear_depth(0.25f);
  const PendingClear clear = fb.take_pending_clear();
  ASSERT_TRUE(clear.color && clear.depth);
  const PixelRect rect{3, 2, 70, 8};
  fb.apply_clear(clear, rect);
  const std::uint32_t red = pack_rgba8({1, 0, 0, 1});
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kRowLength; ++x) {
      const bool inside = x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1;
      EXPECT_EQ(memory[static_cast<std::size_t>(y * kRowLength + x)], inside ? red : 7u)
          << x << ", " << y;
      if (x < kWidth) {
        EXPECT_EQ(fb.depth(x, y), inside ? 0.25f : 0.5f) << x << ", " << y;
      }
    }
  }
}

TEST(Framebuffer, DeferredDepthTilesAreWrittenWhenTheDepthIsLookedAt) {
  // 5 x 3 pixels in tiles of 2: 3 x 2 tiles, the last column and row partial.
  Framebuffer fb(5, 3);
  fb.clear_depth(0.5f, PixelRect{0, 0, 5, 2});  // scissored: written now
  std::vector<std::uint8_t> tiles{0, 1, 0, 0, 0, 1};
  fb.defer_depth_clear({2, 2}, 0.75f, tiles);
  EXPECT_TRUE(tiles.empty()) << "swapped in: the caller gets spare memory back";
  EXPECT_TRUE(fb.has_pending_clear());
  EXPECT_FALSE(fb.has_pending_color_clear());
  tiles = {0, 0, 1, 0, 0, 0};
  EXPECT_THROW(fb.defer_depth_clear({2, 2}, 0.1f, tiles), Error) << "over a pending one";
  const Framebuffer copy = fb;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      const bool deferred = (x / 2 == 1 && y / 2 == 0) || (x / 2 == 2 && y / 2 == 1);
      const float before = y < 2 ? 0.5f : 1.0f;
      EXPECT_EQ(fb.depth(x, y), deferred ? 0.75f : before) << x << ", " << y;
      EXPECT_EQ(copy.depth(x, y), fb.depth(x, y)) << "a copy keeps them pending too";
    }
  }
  EXPECT_FALSE(fb.has_pending_clear());

  // Taken by a draw of the same tiles; another size writes them first.
  tiles = {1, 0, 0, 0, 0, 0};
  fb.defer_depth_clear({2, 2}, 0.25f, tiles);
  float value = 0.0f;
  tiles = {9};
  fb.take_deferred_depth_tiles({3, 3}, &value, tiles);
  EXPECT_TRUE(tiles.empty());
  EXPECT_EQ(fb.depth_data()[0], 0.25f) << "written, not lost";
  tiles = {0, 0, 1, 0, 0, 0};
  fb.defer_depth_clear({2, 2}, 0.125f, tiles);
  fb.take_deferred_depth_tiles({2, 2}, &value, tiles);
  EXPECT_EQ(tiles, (std::vector<std::uint8_t>{0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(value, 0.125f);
  EXPECT_FALSE(fb.has_pending_clear());
  EXPECT_EQ(fb.depth(4, 0), 0.5f) << "taken: the taker writes them";

  // A whole clear covers deferred tiles, whether written or taken.
  tiles.assign(6, 1);
  fb.defer_depth_clear({2, 2}, 0.125f, tiles);
  fb.clear_depth(0.875f);
  EXPECT_EQ(fb.depth(0, 0), 0.875f);
  tiles.assign(6, 1);
  fb.defer_depth_clear({2, 2}, 0.125f, tiles);
  fb.clear_depth(0.625f);
  const PendingClear taken = fb.take_pending_clear();
  EXPECT_TRUE(taken.depth);
  EXPECT_FALSE(fb.has_pending_clear()) << "the taken clear covers the deferred tiles";
  tiles.assign(5, 1);
  EXPECT_THROW(fb.defer_depth_clear({2, 2}, 0.1f, tiles), Error);
  tiles.assign(6, 1);
  EXPECT_THROW(fb.defer_depth_clear({0, 2}, 0.1f, tiles), Error) << "tiles of no width";
}

TEST(Framebuffer, DeferredDepthTilesMayBeWiderThanTall) {
  // 5 x 3 pixels in tiles of 4 x 2 (the tiled draw's are wider than tall): 2 x 2 tiles.
  Framebuffer fb(5, 3);
  std::vector<std::uint8_t> tiles{1, 0, 0, 1};
  fb.defer_depth_clear({4, 2}, 0.25f, tiles);
  float value = 0.0f;
  tiles.clear();
  fb.take_deferred_depth_tiles({2, 4}, &value, tiles);  // another shape: written first
  EXPECT_TRUE(tiles.empty());
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      const bool deferred = (x < 4 && y < 2) || (x == 4 && y == 2);
      EXPECT_EQ(fb.depth(x, y), deferred ? 0.25f : 1.0f) << x << ", " << y;
    }
  }
}

}  // namespace
}  // namespace softgl
