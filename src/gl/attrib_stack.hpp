#pragma once
// glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (GL 2.1 section
// 6.1.14, table 6.3-6.36's "attribute" column): a push saves the context's server (or client)
// state, a pop restores the groups the push named.
#include <vector>

#include "gl/context.hpp"

namespace softgl::gl {

inline constexpr int kMaxAttribStackDepth = 16;  // GL's minimum and Mesa's value

// Everything glPushAttrib can save, kept whole; the mask decides what a pop restores.
struct ServerAttribs {
  GLbitfield mask = 0;
  glm::vec4 current_color, current_texcoord;
  glm::vec3 current_normal;
  std::vector<std::pair<GLenum, bool>> enables;
  std::array<bool, kMaxLights> light_enabled;
  std::array<bool, kMaxClipPlanes> clip_plane_enabled;
  std::array<glm::vec4, kMaxClipPlanes> clip_planes;
  GLenum fog_mode, fog_coord_src, draw_buffer, read_buffer, tex_env_mode;
  GLuint texture_binding_1d, texture_binding_2d;
  glm::vec4 tex_env_color;
  GLfloat fog_density, fog_start, fog_end, fog_index;
  glm::vec4 fog_color;
  GLenum depth_func, cull_mode, front_face, shade_model, blend_src, blend_dst, alpha_func,
      polygon_mode_front, polygon_mode_back, color_material_face, color_material_mode, matrix_mode;
  bool depth_mask;
  glm::bvec4 color_mask;
  std::array<GLint, 4> scissor_box, viewport;
  GLclampd depth_near, depth_far, clear_depth;
  glm::vec4 clear_color, blend_color;
  GLenum blend_equation;
  GLfloat alpha_ref, polygon_offset_factor, polygon_offset_units, line_width, point_size;
  LightingState light;
  std::map<GLenum, GLenum> hints;
  GLuint list_base;
};

struct ClientAttribs {
  GLbitfield mask = 0;
  ClientArray vertex_array, normal_array, color_array, texcoord_array;
  GLuint array_buffer, element_array_buffer;
  bool pack_swap_bytes;
  std::map<GLenum, GLint> other_pixel_store;
  GLint pack_alignment, unpack_alignment, pack_row_length, pack_skip_rows, pack_skip_pixels,
      unpack_row_length, unpack_skip_rows, unpack_skip_pixels;
};

ServerAttribs save_server_attribs(Context& c, GLbitfield mask);
void restore_server_attribs(Context& c, const ServerAttribs& saved);
ClientAttribs save_client_attribs(const Context& c, GLbitfield mask);
void restore_client_attribs(Context& c, const ClientAttribs& saved);

}  // namespace softgl::gl
