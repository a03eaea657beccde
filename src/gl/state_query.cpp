#include "gl/state_query.hpp"

#include "gl/attrib_stack.hpp"

#include <GL/glext.h>

namespace softgl::gl {

namespace {

struct Builder {
  StateValue& out;
  bool set(ValueKind kind, std::initializer_list<double> v) {
    out.kind = kind;
    out.count = 0;
    for (double x : v) out.values[out.count++] = x;
    return true;
  }
  bool ints(std::initializer_list<double> v) { return set(ValueKind::Integer, v); }
  bool floats(std::initializer_list<double> v) { return set(ValueKind::Float, v); }
  bool normalized(std::initializer_list<double> v) { return set(ValueKind::Normalized, v); }
  bool boolean(bool b) { return set(ValueKind::Boolean, {b ? 1.0 : 0.0}); }
  bool vec4(ValueKind kind, const glm::vec4& v) { return set(kind, {v.x, v.y, v.z, v.w}); }
  bool matrix(const glm::mat4& m) {
    out.kind = ValueKind::Float;
    out.count = 16;
    for (int i = 0; i < 16; ++i) out.values[i] = m[i / 4][i % 4];
    return true;
  }
};

const ClientArray* array_of(const Context& c, GLenum pname) {
  switch (pname) {
    case GL_VERTEX_ARRAY_SIZE:
    case GL_VERTEX_ARRAY_TYPE:
    case GL_VERTEX_ARRAY_STRIDE:
    case GL_VERTEX_ARRAY_BUFFER_BINDING:
      return &c.vertex_array;
    case GL_NORMAL_ARRAY_TYPE:
    case GL_NORMAL_ARRAY_STRIDE:
    case GL_NORMAL_ARRAY_BUFFER_BINDING:
      return &c.normal_array;
    case GL_COLOR_ARRAY_SIZE:
    case GL_COLOR_ARRAY_TYPE:
    case GL_COLOR_ARRAY_STRIDE:
    case GL_COLOR_ARRAY_BUFFER_BINDING:
      return &c.color_array;
    case GL_TEXTURE_COORD_ARRAY_SIZE:
    case GL_TEXTURE_COORD_ARRAY_TYPE:
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
      return &c.texcoord_array;
    default:
      return nullptr;
  }
}

bool array_state(const Context& c, GLenum pname, Builder& b) {
  switch (pname) {
    case GL_VERTEX_ARRAY:
      return b.boolean(c.vertex_array.enabled);
    case GL_NORMAL_ARRAY:
      return b.boolean(c.normal_array.enabled);
    case GL_COLOR_ARRAY:
      return b.boolean(c.color_array.enabled);
    case GL_TEXTURE_COORD_ARRAY:
      return b.boolean(c.texcoord_array.enabled);
    case GL_ARRAY_BUFFER_BINDING:
      return b.ints({static_cast<double>(c.array_buffer)});
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:
      return b.ints({static_cast<double>(c.element_array_buffer)});
    default:
      break;
  }
  const ClientArray* a = array_of(c, pname);
  if (a == nullptr) return false;
  switch (pname) {
    case GL_VERTEX_ARRAY_SIZE:
    case GL_COLOR_ARRAY_SIZE:
    case GL_TEXTURE_COORD_ARRAY_SIZE:
      return b.ints({static_cast<double>(a->size)});
    case GL_VERTEX_ARRAY_TYPE:
    case GL_NORMAL_ARRAY_TYPE:
    case GL_COLOR_ARRAY_TYPE:
    case GL_TEXTURE_COORD_ARRAY_TYPE:
      return b.ints({static_cast<double>(a->type)});
    case GL_VERTEX_ARRAY_STRIDE:
    case GL_NORMAL_ARRAY_STRIDE:
    case GL_COLOR_ARRAY_STRIDE:
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
      return b.ints({static_cast<double>(a->stride)});
    default:
      return b.ints({static_cast<double>(a->buffer)});
  }
}

}  // namespace

bool get_state(const Context& c, GLenum pname, StateValue& out) {
  Builder b{out};
  if (bool* flag = const_cast<Context&>(c).capability(pname)) return b.boolean(*flag);
  const auto d = [](auto v) { return static_cast<double>(v); };
  switch (pname) {
    case GL_MATRIX_MODE:
      return b.ints({d(c.matrices.mode())});
    case GL_MODELVIEW_MATRIX:
      return b.matrix(c.matrices.top(GL_MODELVIEW));
    case GL_PROJECTION_MATRIX:
      return b.matrix(c.matrices.top(GL_PROJECTION));
    case GL_TEXTURE_MATRIX:
      return b.matrix(c.matrices.top(GL_TEXTURE));
    case GL_MODELVIEW_STACK_DEPTH:
      return b.ints({d(c.matrices.depth(GL_MODELVIEW))});
    case GL_PROJECTION_STACK_DEPTH:
      return b.ints({d(c.matrices.depth(GL_PROJECTION))});
    case GL_TEXTURE_STACK_DEPTH:
      return b.ints({d(c.matrices.depth(GL_TEXTURE))});
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      return b.ints({d(kMaxModelviewDepth)});
    case GL_MAX_PROJECTION_STACK_DEPTH:
      return b.ints({d(kMaxProjectionDepth)});
    case GL_MAX_TEXTURE_STACK_DEPTH:
      return b.ints({d(kMaxTextureDepth)});
    case GL_VIEWPORT:
      return b.ints({d(c.viewport[0]), d(c.viewport[1]), d(c.viewport[2]), d(c.viewport[3])});
    case GL_MAX_VIEWPORT_DIMS:
      return b.ints({d(Framebuffer::kMaxDimension), d(Framebuffer::kMaxDimension)});
    case GL_DEPTH_RANGE:
      return b.normalized({c.depth_near, c.depth_far});
    case GL_SCISSOR_BOX:
      return b.ints(
          {d(c.scissor_box[0]), d(c.scissor_box[1]), d(c.scissor_box[2]), d(c.scissor_box[3])});
    case GL_CURRENT_COLOR:
      return b.vec4(ValueKind::Normalized, c.current_color);
    case GL_CURRENT_NORMAL:
      return b.normalized({c.current_normal.x, c.current_normal.y, c.current_normal.z});
    case GL_CURRENT_TEXTURE_COORDS:
      return b.vec4(ValueKind::Float, c.current_texcoord);
    case GL_COLOR_CLEAR_VALUE:
      return b.vec4(ValueKind::Normalized, c.clear_color);
    case GL_DEPTH_CLEAR_VALUE:
      return b.normalized({c.clear_depth});
    case GL_DEPTH_FUNC:
      return b.ints({d(c.depth_func)});
    case GL_DEPTH_WRITEMASK:
      return b.boolean(c.depth_mask);
    case GL_COLOR_WRITEMASK:
      return b.set(ValueKind::Boolean,
                   {d(c.color_mask.r), d(c.color_mask.g), d(c.color_mask.b), d(c.color_mask.a)});
    case GL_CULL_FACE_MODE:
      return b.ints({d(c.cull_mode)});
    case GL_FRONT_FACE:
      return b.ints({d(c.front_face)});
    case GL_SHADE_MODEL:
      return b.ints({d(c.shade_model)});
    case GL_LIGHT_MODEL_AMBIENT:
      return b.vec4(ValueKind::Normalized, c.light.global_ambient);
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      return b.boolean(c.light.local_viewer);
    case GL_LIGHT_MODEL_TWO_SIDE:
      return b.boolean(c.light.two_sided);
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return b.ints({d(c.light.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR)});
    case GL_COLOR_MATERIAL_FACE:
      return b.ints({d(c.color_material_face)});
    case GL_COLOR_MATERIAL_PARAMETER:
      return b.ints({d(c.color_material_mode)});
    case GL_MAX_LIGHTS:
      return b.ints({d(kMaxLights)});
    case GL_BLEND_SRC:
      return b.ints({d(c.blend_src)});
    case GL_BLEND_DST:
      return b.ints({d(c.blend_dst)});
    case GL_BLEND_EQUATION:
      return b.ints({d(c.blend_equation)});
    case GL_BLEND_COLOR:
      return b.vec4(ValueKind::Normalized, c.blend_color);
    case GL_ALPHA_TEST_FUNC:
      return b.ints({d(c.alpha_func)});
    case GL_ALPHA_TEST_REF:
      return b.normalized({c.alpha_ref});
    case GL_POLYGON_MODE:
      return b.ints({d(c.polygon_mode_front), d(c.polygon_mode_back)});
    case GL_POLYGON_OFFSET_FACTOR:
      return b.floats({c.polygon_offset_factor});
    case GL_POLYGON_OFFSET_UNITS:
      return b.floats({c.polygon_offset_units});
    case GL_LINE_WIDTH:
      return b.floats({c.line_width});
    case GL_POINT_SIZE:
      return b.floats({c.point_size});
    case GL_PACK_ALIGNMENT:
      return b.ints({d(c.pack_alignment)});
    case GL_UNPACK_ALIGNMENT:
      return b.ints({d(c.unpack_alignment)});
    case GL_PACK_ROW_LENGTH:
      return b.ints({d(c.pack_row_length)});
    case GL_PACK_SKIP_ROWS:
      return b.ints({d(c.pack_skip_rows)});
    case GL_PACK_SKIP_PIXELS:
      return b.ints({d(c.pack_skip_pixels)});
    case GL_UNPACK_ROW_LENGTH:
      return b.ints({d(c.unpack_row_length)});
    case GL_UNPACK_SKIP_ROWS:
      return b.ints({d(c.unpack_skip_rows)});
    case GL_UNPACK_SKIP_PIXELS:
      return b.ints({d(c.unpack_skip_pixels)});
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
      return b.ints({8});
    case GL_ALPHA_BITS:
      return b.ints({c.format() == GL_RGB ? 0.0 : 8.0});
    case GL_DEPTH_BITS:
      return b.ints({d(c.depth_bits())});
    case GL_STENCIL_BITS:
      return b.ints({d(c.stencil_bits())});
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS:
      return b.ints({d(c.accum_bits())});
    case GL_SUBPIXEL_BITS:
      return b.ints({8});
    case GL_RGBA_MODE:
      return b.boolean(true);
    case GL_DOUBLEBUFFER:
    case GL_STEREO:
      return b.boolean(false);
    case GL_AUX_BUFFERS:
      return b.ints({0});
    case GL_DRAW_BUFFER:
      return b.ints({d(c.draw_buffer)});
    case GL_READ_BUFFER:
      return b.ints({d(c.read_buffer)});
    case GL_TEXTURE_BINDING_1D:
      return b.ints({d(c.texture_binding_1d)});
    case GL_TEXTURE_BINDING_2D:
      return b.ints({d(c.texture_binding_2d)});
    case GL_MAX_TEXTURE_SIZE:
      return b.ints({d(kMaxTextureSize)});
    case GL_ALIASED_LINE_WIDTH_RANGE:
      return b.floats({1.0, kMaxLineWidth});
    case GL_ALIASED_POINT_SIZE_RANGE:
      return b.floats({1.0, kMaxPointSize});
    case GL_MAX_CLIP_PLANES:
      return b.ints({d(kMaxClipPlanes)});
    case GL_FOG_MODE:
      return b.ints({d(c.fog_mode)});
    case GL_FOG_COORD_SRC:
      return b.ints({d(c.fog_coord_src)});
    case GL_FOG_DENSITY:
      return b.floats({c.fog_density});
    case GL_FOG_START:
      return b.floats({c.fog_start});
    case GL_FOG_END:
      return b.floats({c.fog_end});
    case GL_FOG_INDEX:
      return b.floats({c.fog_index});
    case GL_FOG_COLOR:
      return b.vec4(ValueKind::Normalized, c.fog_color);
    case GL_LIST_BASE:
      return b.ints({d(c.list_base)});
    case GL_LIST_INDEX:
      return b.ints({d(c.compiling_list)});
    case GL_LIST_MODE:
      return b.ints({c.compiling_list ? d(c.compile_mode) : 0.0});
    case GL_ATTRIB_STACK_DEPTH:
      return b.ints({d(c.attrib_stack.size())});
    case GL_CLIENT_ATTRIB_STACK_DEPTH:
      return b.ints({d(c.client_attrib_stack.size())});
    case GL_MAX_ATTRIB_STACK_DEPTH:
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
      return b.ints({d(kMaxAttribStackDepth)});
    case GL_MAX_LIST_NESTING:
      return b.ints({64});
    case GL_PACK_SWAP_BYTES:
      return b.boolean(c.pack_swap_bytes);
    case GL_PERSPECTIVE_CORRECTION_HINT:
    case GL_POINT_SMOOTH_HINT:
    case GL_LINE_SMOOTH_HINT:
    case GL_POLYGON_SMOOTH_HINT:
    case GL_FOG_HINT: {
      const auto it = c.hints.find(pname);
      return b.ints({d(it == c.hints.end() ? GL_DONT_CARE : it->second)});
    }
    default: {
      const auto it = c.other_pixel_store.find(pname);
      if (it != c.other_pixel_store.end()) return b.ints({d(it->second)});
      return array_state(c, pname, b);
    }
  }
}

}  // namespace softgl::gl
