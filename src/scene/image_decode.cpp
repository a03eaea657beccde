#include "scene/image_decode.hpp"

#include <spng.h>

// jpeglib.h needs FILE and size_t declared first.
#include <jpeglib.h>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <memory>
#include <string>
#include <vector>

#include "softgl/error.hpp"

namespace softgl::scene {

namespace {

// Rows arrive top first; GL's level stores the bottom row first.
TextureImage from_top_down_rgba(int width, int height, const std::uint8_t* rgba) {
  TextureImage image;
  image.width = width;
  image.height = height;
  image.texels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row =
        rgba + static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) * 4;
    std::memcpy(&image.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width)], row,
                static_cast<std::size_t>(width) * 4);
  }
  return image;
}

struct SpngDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

TextureImage decode_png(std::span<const std::uint8_t> bytes) {
  std::unique_ptr<spng_ctx, SpngDeleter> ctx(spng_ctx_new(0));
  if (!ctx) throw Error("PNG: out of memory");
  spng_set_image_limits(ctx.get(), kMaxTextureSide, kMaxTextureSide);
  spng_set_crc_action(ctx.get(), SPNG_CRC_USE, SPNG_CRC_USE);  // decode what can be decoded
  spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
  spng_ihdr header{};
  if (const int e = spng_get_ihdr(ctx.get(), &header); e != 0)
    throw Error(std::string("PNG: ") + spng_strerror(e));
  std::size_t size = 0;
  if (const int e = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size); e != 0)
    throw Error(std::string("PNG: ") + spng_strerror(e));
  std::vector<std::uint8_t> rgba(size);
  if (const int e =
          spng_decode_image(ctx.get(), rgba.data(), rgba.size(), SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
      e != 0)
    throw Error(std::string("PNG: ") + spng_strerror(e));
  return from_top_down_rgba(static_cast<int>(header.width), static_cast<int>(header.height),
                            rgba.data());
}

// libjpeg reports errors through error_exit, which must not return: it jumps back to the
// decoder with the message kept (no C++ object lives between setjmp and the jump).
struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_error_exit(j_common_ptr info) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

void jpeg_quiet(j_common_ptr, int) {}  // warnings (corrupt data) are not printed

// Decodes into `rgba` (resized here) and returns false with error.message set on failure.
bool decode_jpeg_into(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>& rgba,
                      int& width, int& height, JpegError& error) {
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = jpeg_error_exit;
  error.manager.emit_message = jpeg_quiet;
  if (setjmp(error.jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  if (info.image_width > static_cast<unsigned>(kMaxTextureSide) ||
      info.image_height > static_cast<unsigned>(kMaxTextureSide)) {
    std::snprintf(error.message, sizeof error.message, "%ux%u is larger than %dx%d",
                  info.image_width, info.image_height, kMaxTextureSide, kMaxTextureSide);
    jpeg_destroy_decompress(&info);
    return false;
  }
  info.out_color_space = JCS_EXT_RGBA;  // libjpeg-turbo's extension: four bytes a pixel
  jpeg_start_decompress(&info);
  width = static_cast<int>(info.output_width);
  height = static_cast<int>(info.output_height);
  rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = rgba.data() + static_cast<std::size_t>(info.output_scanline) *
                                     static_cast<std::size_t>(width) * 4;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

TextureImage decode_jpeg(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  JpegError error{};
  if (!decode_jpeg_into(bytes, rgba, width, height, error))
    throw Error(std::string("JPEG: ") + error.message);
  return from_top_down_rgba(width, height, rgba.data());
}

}  // namespace

TextureImage decode_image(std::span<const std::uint8_t> bytes) {
  static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0) return decode_png(bytes);
  if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff)
    return decode_jpeg(bytes);
  throw Error("not a PNG or JPEG image");
}

}  // namespace softgl::scene
