#include "gl/attrib_stack.hpp"

namespace softgl::gl {

namespace {

// The capabilities of glEnable, each with the attribute groups that save it (table 6.x):
// every one is in GL_ENABLE_BIT, most also in their own group.
struct Capability {
  GLenum cap;
  GLbitfield groups;
};
constexpr Capability kCapabilities[] = {
    {GL_DEPTH_TEST, GL_DEPTH_BUFFER_BIT},
    {GL_CULL_FACE, GL_POLYGON_BIT},
    {GL_LIGHTING, GL_LIGHTING_BIT},
    {GL_NORMALIZE, GL_TRANSFORM_BIT},
    {GL_RESCALE_NORMAL, GL_TRANSFORM_BIT},
    {GL_COLOR_MATERIAL, GL_LIGHTING_BIT},
    {GL_BLEND, GL_COLOR_BUFFER_BIT},
    {GL_SCISSOR_TEST, GL_SCISSOR_BIT},
    {GL_ALPHA_TEST, GL_COLOR_BUFFER_BIT},
    {GL_POLYGON_OFFSET_FILL, GL_POLYGON_BIT},
    {GL_POLYGON_OFFSET_LINE, GL_POLYGON_BIT},
    {GL_POLYGON_OFFSET_POINT, GL_POLYGON_BIT},
    {GL_TEXTURE_1D, GL_TEXTURE_BIT},
    {GL_TEXTURE_2D, GL_TEXTURE_BIT},
    {GL_DITHER, GL_COLOR_BUFFER_BIT},
    {GL_LINE_SMOOTH, GL_LINE_BIT},
    {GL_POINT_SMOOTH, GL_POINT_BIT},
    {GL_POLYGON_SMOOTH, GL_POLYGON_BIT},
    {GL_FOG, GL_FOG_BIT},
    {GL_STENCIL_TEST, GL_STENCIL_BUFFER_BIT},
};
// The clip-plane enables (GL_ENABLE_BIT and GL_TRANSFORM_BIT) are saved as an array.

}  // namespace

ServerAttribs save_server_attribs(Context& c, GLbitfield mask) {
  ServerAttribs s;
  s.mask = mask;
  s.current_color = c.current_color;
  s.current_texcoord = c.current_texcoord;
  s.current_normal = c.current_normal;
  for (const Capability& k : kCapabilities) s.enables.emplace_back(k.cap, *c.capability(k.cap));
  s.light_enabled = c.light_enabled;
  s.clip_plane_enabled = c.clip_plane_enabled;
  s.clip_planes = c.clip_planes;
  s.fog_mode = c.fog_mode;
  s.fog_coord_src = c.fog_coord_src;
  s.fog_density = c.fog_density;
  s.fog_start = c.fog_start;
  s.fog_end = c.fog_end;
  s.fog_index = c.fog_index;
  s.fog_color = c.fog_color;
  s.draw_buffer = c.draw_buffer;
  s.tex_env_mode = c.tex_env_mode;
  s.tex_env_color = c.tex_env_color;
  s.texture_binding_1d = c.texture_binding_1d;
  s.texture_binding_2d = c.texture_binding_2d;
  s.read_buffer = c.read_buffer;
  s.depth_func = c.depth_func;
  s.cull_mode = c.cull_mode;
  s.front_face = c.front_face;
  s.shade_model = c.shade_model;
  s.blend_src = c.blend_src;
  s.blend_dst = c.blend_dst;
  s.alpha_func = c.alpha_func;
  s.polygon_mode_front = c.polygon_mode_front;
  s.polygon_mode_back = c.polygon_mode_back;
  s.color_material_face = c.color_material_face;
  s.color_material_mode = c.color_material_mode;
  s.matrix_mode = c.matrices.mode();
  s.depth_mask = c.depth_mask;
  s.color_mask = c.color_mask;
  s.scissor_box = c.scissor_box;
  s.viewport = c.viewport;
  s.depth_near = c.depth_near;
  s.depth_far = c.depth_far;
  s.clear_depth = c.clear_depth;
  s.clear_color = c.clear_color;
  s.blend_color = c.blend_color;
  s.blend_equation = c.blend_equation;
  s.alpha_ref = c.alpha_ref;
  s.polygon_offset_factor = c.polygon_offset_factor;
  s.polygon_offset_units = c.polygon_offset_units;
  s.line_width = c.line_width;
  s.point_size = c.point_size;
  s.light = c.light;
  s.hints = c.hints;
  s.list_base = c.list_base;
  return s;
}

void restore_server_attribs(Context& c, const ServerAttribs& s) {
  const auto has = [&](GLbitfield group) { return (s.mask & group) != 0; };
  for (std::size_t i = 0; i < s.enables.size(); ++i) {
    if (has(GL_ENABLE_BIT | kCapabilities[i].groups))
      *c.capability(s.enables[i].first) = s.enables[i].second;
  }
  if (has(GL_ENABLE_BIT | GL_LIGHTING_BIT)) c.light_enabled = s.light_enabled;
  if (has(GL_ENABLE_BIT | GL_TRANSFORM_BIT)) c.clip_plane_enabled = s.clip_plane_enabled;
  if (has(GL_TRANSFORM_BIT)) c.clip_planes = s.clip_planes;
  if (has(GL_FOG_BIT)) {
    c.fog_mode = s.fog_mode;
    c.fog_coord_src = s.fog_coord_src;
    c.fog_density = s.fog_density;
    c.fog_start = s.fog_start;
    c.fog_end = s.fog_end;
    c.fog_index = s.fog_index;
    c.fog_color = s.fog_color;
  }
  if (has(GL_COLOR_BUFFER_BIT)) c.draw_buffer = s.draw_buffer;
  if (has(GL_TEXTURE_BIT)) {
    c.tex_env_mode = s.tex_env_mode;
    c.tex_env_color = s.tex_env_color;
    // A binding is restored only while its texture still exists (deleted ones revert to 0).
    const auto alive = [&](GLuint name) { return name == 0 || c.textures.count(name) != 0; };
    c.texture_binding_1d = alive(s.texture_binding_1d) ? s.texture_binding_1d : 0;
    c.texture_binding_2d = alive(s.texture_binding_2d) ? s.texture_binding_2d : 0;
  }
  if (has(GL_PIXEL_MODE_BIT)) c.read_buffer = s.read_buffer;
  if (has(GL_CURRENT_BIT)) {
    c.current_color = s.current_color;
    c.current_normal = s.current_normal;
    c.current_texcoord = s.current_texcoord;
  }
  if (has(GL_DEPTH_BUFFER_BIT)) {
    c.depth_func = s.depth_func;
    c.depth_mask = s.depth_mask;
    c.clear_depth = s.clear_depth;
  }
  if (has(GL_COLOR_BUFFER_BIT)) {
    c.alpha_func = s.alpha_func;
    c.alpha_ref = s.alpha_ref;
    c.blend_src = s.blend_src;
    c.blend_dst = s.blend_dst;
    c.color_mask = s.color_mask;
    c.clear_color = s.clear_color;
    c.blend_color = s.blend_color;
    c.blend_equation = s.blend_equation;
  }
  if (has(GL_LIGHTING_BIT)) {
    c.light = s.light;
    c.shade_model = s.shade_model;
    c.color_material_face = s.color_material_face;
    c.color_material_mode = s.color_material_mode;
  }
  if (has(GL_POLYGON_BIT)) {
    c.cull_mode = s.cull_mode;
    c.front_face = s.front_face;
    c.polygon_mode_front = s.polygon_mode_front;
    c.polygon_mode_back = s.polygon_mode_back;
    c.polygon_offset_factor = s.polygon_offset_factor;
    c.polygon_offset_units = s.polygon_offset_units;
  }
  if (has(GL_VIEWPORT_BIT)) {
    c.viewport = s.viewport;
    c.depth_near = s.depth_near;
    c.depth_far = s.depth_far;
  }
  if (has(GL_SCISSOR_BIT)) c.scissor_box = s.scissor_box;
  if (has(GL_TRANSFORM_BIT)) c.matrices.set_mode(s.matrix_mode);
  if (has(GL_LINE_BIT)) c.line_width = s.line_width;
  if (has(GL_POINT_BIT)) c.point_size = s.point_size;
  if (has(GL_HINT_BIT)) c.hints = s.hints;
  if (has(GL_LIST_BIT)) c.list_base = s.list_base;
}

ClientAttribs save_client_attribs(const Context& c, GLbitfield mask) {
  return ClientAttribs{mask,
                       c.vertex_array,
                       c.normal_array,
                       c.color_array,
                       c.texcoord_array,
                       c.array_buffer,
                       c.element_array_buffer,
                       c.pack_swap_bytes,
                       c.other_pixel_store,
                       c.pack_alignment,
                       c.unpack_alignment,
                       c.pack_row_length,
                       c.pack_skip_rows,
                       c.pack_skip_pixels,
                       c.unpack_row_length,
                       c.unpack_skip_rows,
                       c.unpack_skip_pixels};
}

void restore_client_attribs(Context& c, const ClientAttribs& s) {
  if (s.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    c.vertex_array = s.vertex_array;
    c.normal_array = s.normal_array;
    c.color_array = s.color_array;
    c.texcoord_array = s.texcoord_array;
    c.array_buffer = s.array_buffer;
    c.element_array_buffer = s.element_array_buffer;
  }
  if (s.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    c.pack_swap_bytes = s.pack_swap_bytes;
    c.other_pixel_store = s.other_pixel_store;
    c.pack_alignment = s.pack_alignment;
    c.unpack_alignment = s.unpack_alignment;
    c.pack_row_length = s.pack_row_length;
    c.pack_skip_rows = s.pack_skip_rows;
    c.pack_skip_pixels = s.pack_skip_pixels;
    c.unpack_row_length = s.unpack_row_length;
    c.unpack_skip_rows = s.unpack_skip_rows;
    c.unpack_skip_pixels = s.unpack_skip_pixels;
  }
}

}  // namespace softgl::gl
