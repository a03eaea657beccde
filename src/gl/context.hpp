#pragma once
// The GL 1.x state machine of one OSMesa context (GL 2.1 spec chapter 6, "State and State
// Requests", tables 6.5-6.36 list what is kept here). Every draw turns this state into a
// softgl::DrawState value (submit.cpp) and hands it to softgl::draw(); nothing here rasterizes.
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <set>
#include <vector>

#include "gl/matrices.hpp"
#include "gl/textures.hpp"
#include "softgl/draw.hpp"
#include "softgl/framebuffer.hpp"

namespace softgl::gl {

// The vertices of one glBegin/glEnd (or one expanded vertex-array draw), with every
// attribute given per vertex.
struct VertexBatch {
  std::vector<glm::vec4> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;
  std::vector<glm::vec4> texcoords;
  // Empty: the vertices are drawn in order. Else the vertices drawn, by index: an indexed
  // draw keeps its indices so that each vertex is processed once (docs/GL.md "Arrays").
  std::vector<std::uint32_t> indices;
  void clear() {
    positions.clear();
    normals.clear();
    colors.clear();
    texcoords.clear();
    indices.clear();
  }
};

// One client array (GL 2.1 section 2.8): where it is and how to read it. With a buffer bound
// to GL_ARRAY_BUFFER when the pointer was given, `pointer` is an offset into that buffer.
struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  GLuint buffer = 0;
};

// The smallest and largest of a draw's elements (glDrawElements' indices).
struct ElementRange {
  std::size_t smallest = 0, largest = 0;
  bool consecutive = false;  // known to be smallest, smallest + 1, ... in order
};

// A GL 1.5 buffer object (section 2.9).
struct BufferObject {
  std::vector<std::byte> data;
  GLenum usage = GL_STATIC_DRAW;
  bool mapped = false;
  GLenum access = GL_READ_WRITE;

  // The range of the indices last drawn from it as an element array (glDrawElements' offset,
  // count and type), kept until its data may change (forget_index_range: glBufferData,
  // glBufferSubData, glMapBuffer, glUnmapBuffer): a mesh drawn every frame from one element
  // buffer has its millions of indices scanned once, not every frame. (Mesa's vbo module
  // keeps such a cache of index bounds too.)
  struct IndexScan {
    std::size_t offset = 0, count = 0, index_size = 0;  // index_size 0: nothing kept
    ElementRange range;
  };
  IndexScan index_scan;
  void forget_index_range() { index_scan = {}; }
};

// A display list: recorded commands, each replaying one GL call on a context (section 5.4).
using Command = std::function<void(class Context&)>;
using DisplayList = std::vector<Command>;

// The buffer the program gave OSMesaMakeCurrent and how its pixels are laid out.
struct UserBuffer {
  void* pixels = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  int width = 0;
  int height = 0;
  int row_length = 0;  // OSMESA_ROW_LENGTH; 0 means width
  bool y_up = true;    // OSMESA_Y_UP
};

inline constexpr int kMaxClipPlanes = 8;
inline constexpr float kMaxLineWidth = 255.0f;  // GL_ALIASED_LINE_WIDTH_RANGE, Mesa's
inline constexpr float kMaxPointSize =
    255.0f;  // GL_ALIASED_POINT_SIZE_RANGE  // GL_MAX_CLIP_PLANES, Mesa's (GL asks for 6)

struct ServerAttribs;  // gl/attrib_stack.hpp
struct ClientAttribs;

class Context {
 public:
  Context(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits);
  ~Context();  // in context.cpp, where the attribute stacks' types are complete

  // --- OSMesa binding (context.cpp) ---
  GLenum format() const { return format_; }
  GLint depth_bits() const { return depth_bits_; }
  GLint stencil_bits() const { return stencil_bits_; }
  GLint accum_bits() const { return accum_bits_; }
  // Binds `buffer`; the first binding sets the viewport and scissor box to its size.
  void bind(const UserBuffer& buffer);
  const UserBuffer& user_buffer() const { return user_; }
  void set_row_length(int pixels);
  void set_y_up(bool y_up);
  bool bound() const { return framebuffer_ != nullptr; }
  Framebuffer& framebuffer() { return *framebuffer_; }
  // Writes a deferred clear (Framebuffer::has_pending_clear), then copies the internal
  // framebuffer into the user's buffer when they differ in layout.
  void sync_user_buffer();

  // --- errors (errors.cpp): the first error sticks until glGetError (section 2.5) ---
  void error(GLenum code) {
    if (error_ == GL_NO_ERROR) error_ = code;
  }
  GLenum take_error() {
    const GLenum e = error_;
    error_ = GL_NO_ERROR;
    return e;
  }

  // Draws `batch` with the current state (submit.cpp).
  void draw_batch(PrimitiveType type, const VertexBatch& batch);
  // The same for vertices the stream views (direct_arrays); draw_batch builds one too.
  void draw_stream(PrimitiveType type, const VertexStream& stream);

  // --- state, public: the entry points read and write it directly ---
  MatrixStacks matrices;

  // glBegin/glEnd (immediate.cpp)
  bool in_begin_end = false;
  PrimitiveType begin_mode = PrimitiveType::Points;
  VertexBatch immediate;
  VertexBatch array_batch;  // the vertices of a vertex-array draw not recorded into a list
  // The element list of a glDrawArrays/glDrawElements, reused from draw to draw.
  std::vector<std::size_t> element_scratch;
  std::vector<std::uint32_t> direct_indices;  // direct_arrays' relative indices, reused
  glm::vec4 current_color{1.0f};
  glm::vec3 current_normal{0.0f, 0.0f, 1.0f};
  glm::vec4 current_texcoord{0.0f, 0.0f, 0.0f, 1.0f};
  void emit_vertex(const glm::vec4& position);
  void set_color(const glm::vec4& color);  // also tracks glColorMaterial

  // Enables (state.cpp) and the per-fragment state they govern.
  bool depth_test = false, cull_face = false, lighting = false, normalize = false,
       rescale_normal = false, color_material = false, blend = false, scissor_test = false,
       alpha_test = false, polygon_offset_fill = false, polygon_offset_line = false,
       polygon_offset_point = false, texture_2d = false, texture_1d = false, dither = true,
       line_smooth = false, point_smooth = false, polygon_smooth = false, fog = false,
       stencil_test = false;
  std::array<bool, kMaxLights> light_enabled{};
  std::array<bool, kMaxClipPlanes> clip_plane_enabled{};
  // Returns the flag behind `cap`, or null for a capability this layer does not know.
  bool* capability(GLenum cap);

  GLenum depth_func = GL_LESS;
  bool depth_mask = true;
  GLenum cull_mode = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum shade_model = GL_SMOOTH;
  glm::bvec4 color_mask{true};
  std::array<GLint, 4> scissor_box{0, 0, 0, 0};
  // The scissor box as a pixel rectangle, its far sides clamped to the int range (a box at
  // x = 2^31 - 10 of width 2^31 - 1 must not overflow).
  PixelRect scissor_rect() const {
    const auto end = [](GLint origin, GLint size) {
      return static_cast<int>(std::min<std::int64_t>(std::int64_t{origin} + size, INT32_MAX));
    };
    return {scissor_box[0], scissor_box[1], end(scissor_box[0], scissor_box[2]),
            end(scissor_box[1], scissor_box[3])};
  }
  std::array<GLint, 4> viewport{0, 0, 0, 0};
  bool viewport_initialised = false;
  GLclampd depth_near = 0.0, depth_far = 1.0;
  glm::vec4 clear_color{0.0f};
  GLclampd clear_depth = 1.0;
  // Stored, not yet drawn (docs/GL.md "Known gaps").
  GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
  GLenum blend_equation = GL_FUNC_ADD;
  glm::vec4 blend_color{0.0f};
  GLenum alpha_func = GL_ALWAYS;
  GLfloat alpha_ref = 0.0f;
  GLenum polygon_mode_front = GL_FILL, polygon_mode_back = GL_FILL;
  GLfloat polygon_offset_factor = 0.0f, polygon_offset_units = 0.0f;
  GLfloat line_width = 1.0f, point_size = 1.0f;
  // glClipPlane (section 2.12), in eye coordinates.
  std::array<glm::vec4, kMaxClipPlanes> clip_planes{};
  // glFog (section 3.10; fog_api.cpp).
  GLenum fog_mode = GL_EXP, fog_coord_src = GL_FRAGMENT_DEPTH;
  GLfloat fog_density = 1.0f, fog_start = 0.0f, fog_end = 1.0f, fog_index = 0.0f;
  glm::vec4 fog_color{0.0f};
  // glDrawBuffer / glReadBuffer (section 4.2.1, 4.3.2): OSMesa's one buffer is both the front
  // and the back buffer, as in Mesa; GL_NONE draws no colour.
  GLenum draw_buffer = GL_FRONT, read_buffer = GL_FRONT;

  // Lighting (lighting.cpp); positions and spot directions in eye coordinates.
  LightingState light;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;

  // Pixel storage (queries.cpp)
  bool pack_swap_bytes = false;
  std::map<GLenum, GLint> other_pixel_store;  // modes that only bitmaps and 3D images read
  std::map<GLenum, GLenum> hints;             // glHint; every mode draws the same here
  GLint pack_alignment = 4, unpack_alignment = 4, pack_row_length = 0, pack_skip_rows = 0,
        pack_skip_pixels = 0, unpack_row_length = 0, unpack_skip_rows = 0, unpack_skip_pixels = 0;

  // Client arrays and buffer objects (arrays.cpp)
  ClientArray vertex_array, normal_array, color_array, texcoord_array;
  GLuint array_buffer = 0, element_array_buffer = 0;
  std::map<GLuint, BufferObject> buffers;  // objects that have been bound
  std::set<GLuint> generated_buffers;      // names glGenBuffers handed out
  // The data of client array `a` (a pointer or an offset into its buffer), or null.
  const std::byte* array_data(const ClientArray& a, std::size_t& available) const;

  // Texture objects (textures.cpp, entry/texture_api.cpp). Object 0 of each target is the
  // default texture, which always exists.
  std::map<GLuint, TextureObject> textures;
  std::set<GLuint> generated_textures;  // names glGenTextures handed out, not yet bound
  TextureObject default_texture_1d, default_texture_2d;
  GLuint texture_binding_1d = 0, texture_binding_2d = 0;
  GLenum tex_env_mode = GL_MODULATE;
  glm::vec4 tex_env_color{0.0f};
  // The object bound to GL_TEXTURE_1D or GL_TEXTURE_2D, or null for another target.
  TextureObject* bound_texture(GLenum target);

  // Display lists (lists.cpp)
  std::map<GLuint, DisplayList> lists;
  GLuint compiling_list = 0;  // 0: not compiling
  GLenum compile_mode = GL_COMPILE;
  DisplayList compiling;
  GLuint list_base = 0;
  int list_nesting = 0;

  // glPushAttrib / glPushClientAttrib (entry/attrib_api.cpp)
  std::vector<ServerAttribs> attrib_stack;
  std::vector<ClientAttribs> client_attrib_stack;

 private:
  GLenum format_;
  GLint depth_bits_, stencil_bits_, accum_bits_;
  GLenum error_ = GL_NO_ERROR;
  UserBuffer user_;
  std::unique_ptr<Framebuffer> framebuffer_;
  bool direct_ = false;  // rendering straight into the user's memory
};

// The context current on this thread (OSMesa contexts are per thread), or null.
Context* current_context();
void make_current(Context* context);

// The dispatch of every GL entry point (section 2.5 errors, 2.6.3 Begin/End, 5.4 lists):
// with no current context nothing happens; a command not allowed between glBegin and glEnd
// there generates GL_INVALID_OPERATION; a command that display lists compile is recorded
// while a list is being defined and executed too under GL_COMPILE_AND_EXECUTE.
enum CallFlags : unsigned {
  kNotCompiled = 0,
  kCompiled = 1,        // recorded into display lists
  kInsideBeginEnd = 2,  // allowed between glBegin and glEnd
};

// A command that cannot allocate what it needs has no effect beyond GL_OUT_OF_MEMORY
// (section 2.5); nothing escapes a C entry point.
inline void execute(Context& c, unsigned flags, const Command& command) {
  if (!(flags & kInsideBeginEnd) && c.in_begin_end) {
    c.error(GL_INVALID_OPERATION);
    return;
  }
  try {
    command(c);
  } catch (const std::bad_alloc&) {
    c.error(GL_OUT_OF_MEMORY);
  }
}

template <unsigned Flags, class F>
void call(F&& f) {
  Context* c = current_context();
  if (c == nullptr) return;
  if constexpr ((Flags & kCompiled) != 0) {
    if (c->compiling_list != 0) {
      c->compiling.push_back([f](Context& ctx) { execute(ctx, Flags, f); });
      if (c->compile_mode == GL_COMPILE) return;
    }
  }
  execute(*c, Flags, f);
}

// A query or other command that returns a value: not compiled, never inside Begin/End.
template <class R, class F>
R query(R fallback, F&& f) {
  Context* c = current_context();
  if (c == nullptr) return fallback;
  if (c->in_begin_end) {
    c->error(GL_INVALID_OPERATION);
    return fallback;
  }
  try {
    return f(*c);
  } catch (const std::bad_alloc&) {
    c->error(GL_OUT_OF_MEMORY);
    return fallback;
  }
}

}  // namespace softgl::gl
