// OSMesa contexts and their buffers. Where the user's buffer is RGBA bytes with row 0 at the
// bottom (OSMesa's default Y_UP), softgl renders straight into it; for BGRA, RGB or a top-down
// buffer (OSMESA_Y_UP false) it renders into a framebuffer of its own and converts into the
// user's buffer at glFinish, glFlush, glReadPixels, OSMesaGetColorBuffer, OSMesaMakeCurrent
// and OSMesaDestroyContext (docs/GL.md, "Buffers").
#include "gl/context.hpp"

#include "gl/attrib_stack.hpp"

#include <GL/osmesa.h>

#include <cstring>

namespace softgl::gl {

namespace {

thread_local Context* g_current = nullptr;

int bytes_per_pixel(GLenum format) {
  return format == GL_RGB ? 3 : 4;
}

// Where GL pixel (x, y) lives in the user's buffer.
std::uint8_t* user_pixel(const UserBuffer& b, GLenum format, int x, int y) {
  const int row = b.y_up ? y : b.height - 1 - y;
  const int length = b.row_length > 0 ? b.row_length : b.width;
  return static_cast<std::uint8_t*>(b.pixels) +
         (static_cast<std::size_t>(row) * static_cast<std::size_t>(length) +
          static_cast<std::size_t>(x)) *
             static_cast<std::size_t>(bytes_per_pixel(format));
}

}  // namespace

Context* current_context() {
  return g_current;
}
void make_current(Context* context) {
  g_current = context;
}

Context::Context(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits)
    : format_(format),
      depth_bits_(depth_bits),
      stencil_bits_(stencil_bits),
      accum_bits_(accum_bits) {}

Context::~Context() = default;

void Context::bind(const UserBuffer& buffer) {
  if (framebuffer_) sync_user_buffer();
  // Depth survives a rebinding of the same size (OSMESA_ROW_LENGTH, OSMESA_Y_UP changes).
  std::vector<float> depth;
  if (framebuffer_ && framebuffer_->width() == buffer.width &&
      framebuffer_->height() == buffer.height) {
    depth.assign(framebuffer_->depth_data(),
                 framebuffer_->depth_data() + static_cast<std::size_t>(buffer.width) *
                                                  static_cast<std::size_t>(buffer.height));
  }
  user_ = buffer;
  const int length = buffer.row_length > 0 ? buffer.row_length : buffer.width;
  // In place only when rows do not overlap: a row length shorter than the width (which Mesa
  // accepts) is drawn into softgl's own buffer and copied, later rows over earlier ones.
  direct_ = format_ == GL_RGBA && buffer.y_up && length >= buffer.width &&
            reinterpret_cast<std::uintptr_t>(buffer.pixels) % alignof(std::uint32_t) == 0;
  if (direct_) {
    framebuffer_ = std::make_unique<Framebuffer>(
        buffer.width, buffer.height, static_cast<std::uint32_t*>(buffer.pixels), length);
  } else {
    framebuffer_ = std::make_unique<Framebuffer>(buffer.width, buffer.height);
    // What the user's buffer holds is the initial picture, as if rendered into it directly.
    for (int y = 0; y < buffer.height; ++y) {
      for (int x = 0; x < buffer.width; ++x) {
        const std::uint8_t* p = user_pixel(user_, format_, x, y);
        std::uint8_t rgba[4] = {p[0], p[1], p[2], 255};
        if (format_ == OSMESA_BGRA) rgba[0] = p[2], rgba[2] = p[0], rgba[3] = p[3];
        if (format_ == GL_RGBA) rgba[3] = p[3];
        std::uint32_t packed;
        std::memcpy(&packed, rgba, 4);
        framebuffer_->color_data()[framebuffer_->index(x, y)] = packed;
      }
    }
  }
  if (!depth.empty()) std::memcpy(framebuffer_->depth_data(), depth.data(), depth.size() * 4);
  if (!viewport_initialised) {
    // Section 2.11.1: the viewport (and scissor box) start as the window's size, set when the
    // context is first made current.
    viewport = {0, 0, buffer.width, buffer.height};
    scissor_box = viewport;
    viewport_initialised = true;
  }
}

void Context::set_row_length(int pixels) {
  UserBuffer b = user_;
  b.row_length = pixels;
  if (bound())
    bind(b);
  else
    user_ = b;
}

void Context::set_y_up(bool y_up) {
  UserBuffer b = user_;
  b.y_up = y_up;
  if (bound())
    bind(b);
  else
    user_ = b;
}

void Context::sync_user_buffer() {
  if (!framebuffer_) return;
  // A deferred colour clear (Framebuffer::has_pending_clear) reaches the pixels here at the
  // latest, as llvmpipe's deferred clears and draws reach them at its flushes. The depth
  // buffer is softgl's own (OSMesaGetDepthBuffer hands out a copy): its clear waits for the
  // next look at it.
  framebuffer_->resolve_pending_color_clear();
  if (direct_) return;
  for (int y = 0; y < user_.height; ++y) {
    for (int x = 0; x < user_.width; ++x) {
      const glm::u8vec4 c = framebuffer_->rgba(x, y);
      std::uint8_t* p = user_pixel(user_, format_, x, y);
      if (format_ == OSMESA_BGRA) {
        p[0] = c.b, p[1] = c.g, p[2] = c.r, p[3] = c.a;
      } else {
        p[0] = c.r, p[1] = c.g, p[2] = c.b;
        if (format_ == GL_RGBA) p[3] = c.a;
      }
    }
  }
}

bool* Context::capability(GLenum cap) {
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &light_enabled[cap - GL_LIGHT0];
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes)
    return &clip_plane_enabled[cap - GL_CLIP_PLANE0];
  switch (cap) {
    case GL_DEPTH_TEST:
      return &depth_test;
    case GL_CULL_FACE:
      return &cull_face;
    case GL_LIGHTING:
      return &lighting;
    case GL_NORMALIZE:
      return &normalize;
    case GL_RESCALE_NORMAL:
      return &rescale_normal;
    case GL_COLOR_MATERIAL:
      return &color_material;
    case GL_BLEND:
      return &blend;
    case GL_SCISSOR_TEST:
      return &scissor_test;
    case GL_ALPHA_TEST:
      return &alpha_test;
    case GL_POLYGON_OFFSET_FILL:
      return &polygon_offset_fill;
    case GL_POLYGON_OFFSET_LINE:
      return &polygon_offset_line;
    case GL_POLYGON_OFFSET_POINT:
      return &polygon_offset_point;
    case GL_TEXTURE_2D:
      return &texture_2d;
    case GL_TEXTURE_1D:
      return &texture_1d;
    case GL_DITHER:
      return &dither;
    case GL_LINE_SMOOTH:
      return &line_smooth;
    case GL_POINT_SMOOTH:
      return &point_smooth;
    case GL_POLYGON_SMOOTH:
      return &polygon_smooth;
    case GL_FOG:
      return &fog;
    case GL_STENCIL_TEST:
      return &stencil_test;
    default:
      return nullptr;
  }
}

}  // namespace softgl::gl
